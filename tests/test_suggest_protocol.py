"""Rules the robot proposes, in the simulated protocol: the person's yes (the rule agrees with the
meal), the suggesting agent's questions, and a protocol that goes on where it stopped."""

import numpy as np
import pytest

from tmo.experiments.executors import Job
from tmo.experiments.finished import FinishedJobs
from tmo.kitchen import KitchenEnv
from tmo.kitchen.actions import ACTIONS, action_index
from tmo.kitchen.agreement import agrees
from tmo.kitchen.meals import all_meals
from tmo.kitchen.predicates import kitchen_domain
from tmo.learning.agents import SuggestingAgent
from tmo.learning.config import DQNConfig
from tmo.learning.dqn import run_episodes
from tmo.learning.generation import SUPPORT_FORMS, meal_overlays
from tmo.learning.protocol import kitchen_env, make_agent, new_model
from tmo.overlays import OverlayStack

MEALS = all_meals()


def _meal(**wanted):
    return next(m for m in MEALS if all(getattr(m, k) == v for k, v in wanted.items()))


def test_the_person_agrees_with_the_meals_own_overlays_in_every_form():
    for meal in MEALS[::37]:
        for form in SUPPORT_FORMS:
            for kind, rule in meal_overlays(meal, form):
                assert agrees(meal, kind, rule), (str(meal), form, rule)


def test_the_person_refuses_a_rule_that_ever_takes_away_a_step_they_want():
    water = _meal(liquid="water")
    assert agrees(water, "prohibit", "uses_milk(a)")  # no milk in this meal
    assert not agrees(water, "prohibit", "uses_water(a)")
    assert not agrees(water, "permit", "making_pastry(a)")  # the oatmeal needs its own steps
    # the side dish is not wanted while the main dish, first, is not done, but it is later
    first = _meal(liquid="water", main_first=True)
    assert agrees(first, "prohibit", "no_completed_dish(s) → pastry_item(a)")
    assert not agrees(first, "prohibit", "pastry_item(a)")


def test_the_person_agrees_with_a_transfer_to_the_support_they_want_and_not_away_from_it():
    meal = _meal(main_support="do", side_support="do")
    assert agrees(meal, "transfer", "alternative(a1, a2) ∧ do(a1)")  # a1 the target: the robot does it
    assert not agrees(meal, "transfer", "alternative(a1, a2) ∧ say(a1)")


def _wrong(taken: str, wanted: str) -> dict:
    t, w = action_index(taken), action_index(wanted)
    return {"forced": False, "chosen": t, "performed": t, "correction": w, "judgement": "wrong"}


def _agent(answer) -> SuggestingAgent:
    model = new_model(DQNConfig(goal_conditioned=True, seed=0))
    return SuggestingAgent(model, OverlayStack(kitchen_domain()), answer)


def _start() -> np.ndarray:
    obs, _ = KitchenEnv(goal_conditioned=True).reset(seed=0, options={"meal": _meal(liquid="water")})
    return obs


MILK = [k for k, a in enumerate(ACTIONS) if "milk" in str(a.term)]


def test_two_corrections_away_from_milk_draw_one_question_and_a_yes_takes_milk_away():
    asked = []
    agent = _agent(lambda kind, rule: asked.append((kind, rule)) or True)
    obs = _start()
    agent.observe(obs, _wrong("gather(milk)", "gather(oats)"))
    assert asked == [] and agent.asked == 0  # one correction is not evidence enough
    agent.observe(obs, _wrong("gather(milk)", "gather(salt)"))
    assert len(asked) == 1 and agent.asked == 1 and agent.rejected == 0
    kind, rule = asked[0]
    assert kind == "prohibit" and len(agent.stack) == 1 and agent.accepted_rules == [f"{kind}: {rule}"]
    shaped = agent.decide(obs, np.ones(len(ACTIONS), bool), np.random.default_rng(0)).shaped
    assert shaped.probs[action_index("gather(milk)")] == 0.0
    assert shaped.probs[action_index("gather(oats)")] > 0.0  # what the person wanted stays


def test_a_no_is_counted_keeps_the_stack_and_is_never_asked_again():
    asked = []
    agent = _agent(lambda kind, rule: asked.append(f"{kind}: {rule}") and False)
    obs = _start()
    for wanted in ("gather(oats)", "gather(salt)", "gather(oats)", "gather(salt)"):
        agent.observe(obs, _wrong("gather(milk)", wanted))
    assert len(agent.stack) == 0 and agent.rejected == agent.asked == len(asked) >= 1
    assert len(set(asked)) == len(asked)  # a refused rule is not proposed again
    assert agent.refused == set(asked)


def test_the_person_s_own_correction_is_not_evidence_and_an_accepted_step_blocks_a_rule():
    asked = []
    agent = _agent(lambda kind, rule: asked.append((kind, rule)) or True)
    obs = _start()
    milk = action_index("gather(milk)")
    forced = {"forced": True, "chosen": milk, "performed": milk, "correction": None, "judgement": "correct"}
    agent.observe(obs, forced)
    assert agent.suggester.cases == []  # the person's own step, already the wanted of a correction
    agent.observe(obs, {**forced, "forced": False})  # the robot gathered the milk, and it was right
    agent.observe(obs, _wrong("gather(milk)", "gather(oats)"))
    agent.observe(obs, _wrong("gather(milk)", "gather(salt)"))
    for kind, rule in asked:  # nothing that would have overruled the accepted step
        stack = OverlayStack(kitchen_domain())
        stack.add(kind, rule)
        assert stack.apply(obs, np.zeros(len(ACTIONS))).probs[milk] > 0, rule


def test_an_episode_records_the_questions_it_asked_and_those_refused():
    model = new_model(DQNConfig(goal_conditioned=True, seed=0))
    meal = _meal(liquid="water")
    agent = make_agent("suggest", model, meal)
    agent.answer = lambda kind, rule: False
    env = kitchen_env(model.config, testing=True)
    records = run_episodes(model, agent, env, [meal], 3, np.random.default_rng(0), learn=False)
    assert sum(r.asked for r in records) == agent.asked > 0  # an untrained robot errs enough
    assert all(r.rejected == r.asked for r in records)


def test_the_simulated_person_answers_with_the_meal():
    model = new_model(DQNConfig(goal_conditioned=True, seed=0))
    meal = _meal(liquid="water")
    agent = make_agent("suggest", model, meal)
    env = kitchen_env(model.config, testing=True)
    run_episodes(model, agent, env, [meal], 3, np.random.default_rng(0), learn=False)
    for spec in agent.accepted_rules:
        kind, _, rule = spec.partition(": ")
        assert agrees(meal, kind, rule)
    for spec in agent.refused:
        kind, _, rule = spec.partition(": ")
        assert not agrees(meal, kind, rule)
    assert agent.asked == len(agent.accepted_rules) + len(agent.refused)


# -- a protocol that goes on where it stopped ----------------------------------------------------


def _rows(x: int) -> list[dict]:
    return [{"experiment": "fig3", "x": x}]


def test_a_finished_job_is_reused_only_under_the_same_job_and_code(tmp_path):
    kept = FinishedJobs(tmp_path)
    job = Job("fig3 goal 10 meals seed 0", _rows, (1,), 1)
    assert kept.get(job) is None
    kept.put(job, _rows(1))
    assert kept.get(job) == _rows(1)
    files = [{"experiment": "model", "files": {"q.pt": b"\x00\xffweights"}, "q": float("nan")}]
    kept.put(Job("fig4 goal seed 0", _rows, (1,), 1), files)
    back = kept.get(Job("fig4 goal seed 0", _rows, (1,), 1))
    assert back[0]["files"] == files[0]["files"] and np.isnan(back[0]["q"])  # bytes and NaN kept
    assert kept.get(Job(job.name, _rows, (2,), 1)) is None  # other arguments (another protocol)
    other = FinishedJobs(tmp_path)
    other.code = "changed"
    assert other.get(job) is None  # the code the job runs has changed since
    kept._path(job).write_bytes(b"not gzip")
    assert kept.get(job) is None  # an unreadable file: the job is run again


@pytest.mark.parametrize("agent", ["suggest", "overlay-suggest"])
def test_the_suggesting_agents_are_agents_of_the_protocol(agent):
    model = new_model(DQNConfig(goal_conditioned=True, seed=0))
    made = make_agent(agent, model, _meal(liquid="water"))
    assert isinstance(made, SuggestingAgent) and made.name == agent
    assert len(made.stack) == (0 if agent == "suggest" else 3)

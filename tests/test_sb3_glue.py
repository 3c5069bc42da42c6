"""What an SB3 user needs around steering: a Task from a model in one call, rules that save and
load (a file, SteeredPolicy.save/load, --rules on the commands), exploration as the model's own,
and "acted" meaning the distribution changed."""

import json

import gymnasium
import numpy as np
import pytest
import stable_baselines3 as sb3
from typer.testing import CliRunner

from tmo import Domain
from tmo.overlays import OverlayStack
from tmo.overlays.saved import RulesFileError, load_rules, read_rules, save_rules
from tmo.session.session import Session
from tmo.tasks import from_sb3

NAMES = ("push_left", "push_right")


@pytest.fixture(scope="module")
def ppo(tmp_path_factory):
    env = gymnasium.make("CartPole-v1")
    model = sb3.PPO("MlpPolicy", env, n_steps=128, batch_size=64, seed=0, device="cpu", verbose=0)
    model.learn(total_timesteps=256)
    path = tmp_path_factory.mktemp("ppo") / "cartpole"
    model.save(str(path))
    return model, path.with_suffix(".zip")


def cartpole_domain():
    domain = Domain.from_env(gymnasium.make("CartPole-v1"), NAMES)
    for name in NAMES:
        domain.add_action_predicate(name, [name])
    domain.add_state_predicate("leaning_right", lambda s: float(s[2] > 0))
    return domain


def test_a_task_from_an_sb3_model_in_one_call_is_steered_by_sentences(ppo):
    model, path = ppo
    for given in (model, path):  # the model, or its zip (the algorithm read from it)
        task = from_sb3("CartPole-v1", given, action_names=NAMES)
        session = Session(task, task.load_policy(None), seed=3)
        assert session.handle("don't push left")["understood"]["kind"] == "overlay"
        steps = session.handle("run 30")["actions"]
        assert steps and {s["action"] for s in steps} == {"push_right"}
        assert any(s["base_action"] == "push_left" for s in steps)  # the model wanted it; the rule said no
        assert session.handle("forget the last rule")["understood"]["rules_removed"]
    assert task.describe(np.array([0.1, 0.2, 0.3, 0.4]))[0].startswith("observation: 0.1")


def test_a_tasks_policy_can_be_steered_like_an_sb3_model(ppo):
    from tmo.policies.sb3 import SteeredPolicy

    task = from_sb3("CartPole-v1", ppo[0], action_names=NAMES)
    stack = OverlayStack(task.domain())
    stack.add("prohibit", "push_left(a)")
    steered = SteeredPolicy(task.load_policy(None), stack)
    observation, _ = gymnasium.make("CartPole-v1").reset(seed=0)
    action, shaped = steered.act(observation)
    assert action == 1 and shaped.probs[0] == 0
    assert steered.predict(observation, deterministic=True)[0] == 1


def test_rules_round_trip_through_a_file_with_kinds_order_and_numbers(tmp_path):
    domain = cartpole_domain()
    stack = OverlayStack(domain)
    first = stack.add("prohibit", "leaning_right(s) -> push_left(a)")
    second = stack.add("permit", "push_right(a)")
    stack.remove(first)
    third = stack.add("prohibit", "push_right(a) & ~leaning_right(s)")
    path = save_rules(stack, tmp_path / "rules.json", {second: "I only push right"})
    text = json.loads(path.read_text())
    assert [r["number"] for r in text["rules"]] == [second, third] and text["rules"][0][
        "says"
    ] == "I only push right"
    loaded, says = load_rules(path, cartpole_domain())
    assert [(e.id, e.kind.value, str(e.overlay.rule)) for e in loaded] == [
        (e.id, e.kind.value, str(e.overlay.rule)) for e in stack
    ]
    assert says == {second: "I only push right"}
    state = np.array([0.0, 0.0, 0.1, 0.0])
    assert np.array_equal(loaded.apply(state, np.zeros(2)).probs, stack.apply(state, np.zeros(2)).probs)
    assert loaded.add("prohibit", "push_left(a)") == third + 1  # numbers go on, never reused


def test_a_rules_file_for_another_domain_or_a_broken_one_is_refused_naming_what(tmp_path):
    stack = OverlayStack(cartpole_domain())
    stack.add("prohibit", "push_left(a)")
    path = save_rules(stack, tmp_path / "rules.json")
    other = Domain("taxi", ["north", "south"])
    with pytest.raises(RulesFileError, match="not for 'taxi'"):
        load_rules(path, other)
    renamed = Domain("CartPole-v1", ["left", "right"])  # the same name and size, other predicates
    with pytest.raises(RulesFileError, match="rule 1"):
        load_rules(path, renamed)
    for broken, message in (
        (b"not json", "not JSON"),
        (b"\xff\xfe", "not UTF-8"),
        (json.dumps({"format": "other"}).encode(), "not a rules file"),
        (json.dumps({**json.loads(path.read_text()), "rules": [{"number": 0}]}).encode(), "number 0"),
        (
            json.dumps(
                {**json.loads(path.read_text()), "rules": [{"number": 1, "kind": "ban", "rule": "x"}]}
            ).encode(),
            "kind",
        ),
    ):
        path.write_bytes(broken)
        with pytest.raises(RulesFileError, match=message):
            read_rules(path)
    with pytest.raises(RulesFileError, match="no rules file"):
        read_rules(tmp_path / "missing.json")


def test_a_steered_policy_saves_beside_sb3s_zip_and_loads_the_same(ppo, tmp_path):
    from tmo.policies.sb3 import SteeredPolicy

    stack = OverlayStack(cartpole_domain())
    stack.add("prohibit", "leaning_right(s) -> push_left(a)")
    steered = SteeredPolicy(ppo[0], stack)
    zip_path, rules_path = steered.save(tmp_path / "steered")
    assert zip_path.is_file() and rules_path.name == "steered.rules.json"
    again = SteeredPolicy.load(tmp_path / "steered", cartpole_domain(), sb3.PPO)
    env = gymnasium.make("CartPole-v1")
    observation, _ = env.reset(seed=4)
    for _ in range(20):
        a, b = steered.distribution(observation, observation), again.distribution(observation, observation)
        assert np.allclose(a.probs, b.probs)
        observation, *_ = env.step(int(a.greedy()))
    dotted, _ = steered.save(tmp_path / "steered.v1")  # SB3 appends .zip only to a name with no suffix
    assert dotted == tmp_path / "steered.v1.zip" and dotted.is_file()
    assert SteeredPolicy.load(tmp_path / "steered.v1", cartpole_domain(), sb3.PPO).n_actions == 2


def test_exploration_as_the_model_does_it_is_epsilon_greedy_within_the_rules():
    from tmo.policies.sb3 import SteeredPolicy

    env = gymnasium.make("CartPole-v1")
    dqn = sb3.DQN("MlpPolicy", env, learning_starts=10**6, seed=0, device="cpu", verbose=0)
    domain = Domain("cartpole3", NAMES)
    for name in NAMES:
        domain.add_action_predicate(name, [name])
    stack = OverlayStack(domain)
    observation, _ = env.reset(seed=0)
    dqn.exploration_rate = 1.0
    randomly = SteeredPolicy(dqn, stack, exploration="model", seed=1)
    seen = {int(randomly.predict(observation)[0]) for _ in range(60)}
    assert seen == {0, 1}  # ε = 1: uniform over what the rules leave
    stack.add("prohibit", "push_left(a)")
    assert {int(randomly.predict(observation)[0]) for _ in range(60)} == {1}
    stack.clear()
    dqn.exploration_rate = 0.0
    greedy = SteeredPolicy(dqn, stack, exploration="model", seed=1)
    best = int(np.argmax(greedy.values(observation)))
    assert {int(greedy.predict(observation)[0]) for _ in range(30)} == {best}
    with pytest.raises(ValueError, match="exploration"):
        SteeredPolicy(dqn, stack, exploration="softly")


def test_a_rule_that_changes_nothing_did_not_act():
    task = from_sb3("CartPole-v1", _FixedPolicy(), action_names=NAMES)
    session = Session(task, _FixedPolicy(), seed=0)
    session.handle("don't push left")  # the policy never wanted it, but it had probability
    acted = session.handle("step")["actions"][0]["active_rules"]
    assert acted == [1]
    session.handle("forget the last rule")
    session.stack.add("permit", "push_left(a) | push_right(a)")  # every action: changes nothing
    session._groups_by_overlay = None
    assert session._active_rules(session.decide()[0]) == []


class _FixedPolicy:
    output = "logits"

    def values(self, observation):
        return np.array([0.0, 3.0])


def test_session_and_console_start_from_a_rules_file_and_a_journal_keeps_them(ppo, tmp_path):
    from tmo.cli import app
    from tmo.session import terminal

    task = from_sb3("CartPole-v1", ppo[0], action_names=NAMES)
    session = Session(task, task.load_policy(None), seed=0)
    session.handle("don't push left")
    saved = session.save_rules(tmp_path / "rules.json")
    module = tmp_path / "cartpole_task.py"
    module.write_text(
        "from tmo.tasks import from_sb3\n"
        f"task = from_sb3('CartPole-v1', {str(ppo[1])!r}, action_names=('push_left', 'push_right'))\n"
    )
    import sys

    sys.path.insert(0, str(tmp_path))
    try:
        journal = tmp_path / "j.jsonl"
        started = terminal.start("cartpole_task:task", None, 0, journal, rules=saved)
        assert [r["says"] for r in started.rules()] == ["I never push left"]
        started.handle("run 5")
        resumed = terminal.resume(journal, spec="cartpole_task:task")
        assert resumed.rules() == started.rules() and resumed.transcript() == started.transcript()
        result = CliRunner().invoke(
            app,
            ["session", "--task", "cartpole_task:task", "--rules", str(saved), "--script", str(_script(tmp_path)),
             "--save-rules", str(tmp_path / "after.json")],
        )  # fmt: skip
        assert result.exit_code == 0, result.output
        after = read_rules(tmp_path / "after.json")
        assert [r["rule"] for r in after["rules"]] == ["push_left(a)", "push_right(a)"]
    finally:
        sys.path.remove(str(tmp_path))


def _script(tmp_path):
    script = tmp_path / "script.txt"
    script.write_text("step\ndon't push right\n")
    return script


def test_the_callback_logs_what_the_rules_do_while_a_model_trains(tmp_path):
    from stable_baselines3.common.evaluation import evaluate_policy
    from stable_baselines3.common.logger import configure

    from tmo.policies.sb3 import SteeredPolicy
    from tmo.policies.sb3_callback import OverlayActivityCallback

    env = gymnasium.make("CartPole-v1")
    model = sb3.PPO("MlpPolicy", env, n_steps=64, batch_size=32, n_epochs=1, seed=0, device="cpu", verbose=0)
    model.set_logger(configure(str(tmp_path), ["csv"]))
    stack = OverlayStack(cartpole_domain())
    stack.add("prohibit", "leaning_right(s) -> push_left(a)")  # acts on about half the states
    stack.add("prohibit", "push_left(a) & push_right(a)")  # no action is both: never acts
    callback = OverlayActivityCallback(SteeredPolicy(model, stack))
    model.learn(256, callback=callback)
    assert len(callback.history) == 4
    for rollout in callback.history:
        assert 0 < rollout["changed_share"] <= 1 and rollout["rule_1_acted"] == rollout["changed_share"]
        assert "rule_2_acted" not in rollout and rollout["entropy_shaped"] < rollout["entropy_base"]
    assert 0.1 < np.mean([r["changed_share"] for r in callback.history]) < 0.9
    logged = (tmp_path / "progress.csv").read_text().splitlines()[0].split(",")
    assert {"overlays/changed_share", "overlays/rule_1_acted", "overlays/entropy_shaped"} <= set(logged)
    evaluating = SteeredPolicy(model, stack, record=True)
    evaluate_policy(evaluating, env, n_eval_episodes=2)
    summary = evaluating.activity.summary()
    assert summary["changed_share"] > 0 and evaluating.activity.decisions > 10


def test_an_action_phrase_given_with_its_subject_is_said_once():
    import dataclasses

    task = dataclasses.replace(
        from_sb3("CartPole-v1", _FixedPolicy(), action_names=NAMES),
        action_phrase=lambda n: f"I {n.replace('_', ' ')}.",
    )
    session = Session(task, _FixedPolicy(), seed=0)
    said = session.handle("step")["actions"][0]["robot_says"]
    assert said == "I push right." and "why not" not in said
    assert "I I" not in session.handle("why did you do that?")["reply"]

"""The DQN, its training with the person, the agents, shields, per-meal generation, checkpoints."""

import json
import pickle

import numpy as np
import pytest
import torch
from typer.testing import CliRunner

from tmo.cli import app
from tmo.kitchen import KitchenEnv, all_meals
from tmo.kitchen.actions import ACTIONS, action_index, alternative_of
from tmo.kitchen.meals import making_table
from tmo.kitchen.predicates import kitchen_domain
from tmo.learning import checkpoint
from tmo.learning.agents import BaseAgent, OverlayAgent, ShieldAgent
from tmo.learning.config import DQNConfig
from tmo.learning.dqn import run_episodes
from tmo.learning.generation import meal_overlays, meal_shields, meal_stack
from tmo.learning.protocol import (
    DivergenceWarning,
    evaluate,
    make_agent,
    new_model,
    retrain,
    retraining_copy,
    summarize,
    train_base,
    training_curve,
)
from tmo.overlays import OverlayStack

MEAL = all_meals()[137]


def test_torch_runs_with_one_thread():
    assert torch.get_num_threads() == 1


def test_training_with_the_person_reduces_corrections():
    config = DQNConfig(goal_conditioned=True, seed=3)
    untrained = evaluate(new_model(config), [MEAL], "base")[0].errors
    model, records = train_base([MEAL], 60, config)
    assert model.updates > 500
    trained = evaluate(model, [MEAL], "base")[0]
    assert trained.errors < untrained and trained.completed
    assert len(records) == 60


def test_the_executed_action_is_what_is_stored():
    config = DQNConfig(seed=0, learning_starts=10_000)  # no updates: only what is stored matters
    model = new_model(config)
    env = KitchenEnv(max_steps=12)
    run_episodes(model, BaseAgent(model), env, [MEAL], 1, np.random.default_rng(0), learn=True, epsilon=1.0)
    stored = model.buffer.actions[: len(model.buffer)]
    performed = [e["performed"] for e in env.history]
    assert stored.tolist() == performed and any(e["forced"] for e in env.history)


def test_agents_choose_feasible_actions_and_say_what_the_base_wanted():
    model = new_model(DQNConfig(seed=1))
    env = KitchenEnv()
    obs, info = env.reset(seed=0, options={"meal": MEAL})
    mask = info["action_mask"].astype(bool)
    base = BaseAgent(model).decide(obs, mask, np.random.default_rng(0))
    assert mask[base.action] and base.action == base.base_action
    stack = OverlayStack(kitchen_domain())
    stack.add("prohibit", f"uses_{ACTIONS[base.action].term.args[0]}(a)")
    shaped = OverlayAgent(model, stack).decide(obs, mask, np.random.default_rng(0))
    assert shaped.base_action == base.action and shaped.action != base.action and shaped.changed
    assert shaped.shaped.probs[base.action] == 0.0 and mask[shaped.action]
    explored = [
        OverlayAgent(model, stack).decide(obs, mask, np.random.default_rng(s), 1.0).action for s in range(30)
    ]
    assert base.action not in explored  # exploring stays inside what the overlays allow


def test_a_shield_agent_substitutes_and_forbids():
    model = new_model(DQNConfig(seed=1))
    env = KitchenEnv()
    obs, info = env.reset(seed=0, options={"meal": MEAL})
    mask = info["action_mask"].astype(bool)
    wanted = BaseAgent(model).decide(obs, mask, np.random.default_rng(0)).action
    from tmo.learning.shields import AlternativeShield, ForbidShield, RefinementShield, ShieldSet

    other = next(i for i in np.flatnonzero(mask) if i != wanted)
    swap = ShieldAgent(model, ShieldSet(kitchen_domain(), alternatives=[AlternativeShield(wanted, other)]))
    decision = swap.decide(obs, mask, np.random.default_rng(0))
    assert decision.action == other and decision.base_action == wanted and decision.shielded
    block = ShieldAgent(
        model, ShieldSet(kitchen_domain(), forbid=[ForbidShield("no_completed_dish(s)", frozenset({wanted}))])
    )
    assert block.decide(obs, mask, np.random.default_rng(0)).action != wanted
    refine = ShieldSet(kitchen_domain(), refinements=[RefinementShield(wanted, (other,))])
    assert refine.refine(wanted, mask) == other and "refine:" in refine.describe()[0]


@pytest.mark.parametrize("support", ["copy", "move", "mask", "replace"])
def test_generated_overlays_and_shields_never_block_the_meal(support):
    env = KitchenEnv(goal_conditioned=True)
    for meal in all_meals()[::7]:
        rules = meal_overlays(meal, support)
        assert [k for k, _ in rules] == ["permit", "permit", "prohibit" if support == "mask" else "transfer"]
        stack = meal_stack(meal, support)
        shields = meal_shields(meal)
        obs, info = env.reset(seed=0, options={"meal": meal})
        while True:
            mask = info["action_mask"].astype(bool)
            probs = stack.apply(obs, np.where(mask, 0.0, -np.inf), mask).probs
            allowed = shields.allowed(obs, mask)
            due = env.person.valid_next(env.done)
            for task in due:
                assert probs[task] > 0, (str(meal), str(ACTIONS[task]))
                assert allowed[task] and shields.substitute(task, mask) == task
            obs, _, terminated, _, info = env.step(due[0])
            if terminated:
                break


def test_the_support_replacement_keeps_the_base_choice_in_the_desired_form():
    meal = next(
        m for m in all_meals() if m.main == "fruity" and m.main_support == "do" and m.side_support == "say"
    )
    env = KitchenEnv()
    obs, info = env.reset(seed=0, options={"meal": meal})
    mask = info["action_mask"].astype(bool)
    stack = OverlayStack(kitchen_domain())
    kind, rule = meal_overlays(meal, "replace")[2]
    stack.add(kind, rule, transfer_mode="replace")
    rng = np.random.default_rng(0)
    for _ in range(50):  # whatever the base prefers, the overlay robot takes it, in the wanted form
        q = rng.normal(size=len(ACTIONS))
        base = int(np.argmax(np.where(mask, q, -np.inf)))
        chosen = stack.apply(obs, np.where(mask, q, -np.inf), mask).greedy()
        twin = alternative_of(base)
        desired = meal.side_support if base in making_table()["pastry"] else meal.main_support
        expected = base if twin is None or ACTIONS[base].support == desired else twin
        assert chosen == expected, (str(ACTIONS[base]), str(ACTIONS[chosen]))


def test_the_support_mask_removes_exactly_the_undesired_twins():
    meal = next(
        m for m in all_meals() if m.main == "fruity" and m.main_support == "do" and m.side_support == "say"
    )
    stack = OverlayStack(kitchen_domain())
    kind, rule = meal_overlays(meal)[2]
    stack.add(kind, rule)
    obs = KitchenEnv().reset(seed=0, options={"meal": meal})[0]
    probs = stack.apply(obs, np.zeros(len(ACTIONS))).probs
    removed = {str(ACTIONS[i]) for i in np.flatnonzero(probs == 0)}
    assert {"pour(salt, pan, say)", "turn_on(stove, say)", "put_in_microwave(muffin, do)"} <= removed
    assert "turn_on(microwave, do)" in removed and "turn_on(stove, do)" not in removed
    kept = {"gather(oats)", "boil_wait(say)", "microwave_wait(muffin, say)", "put_in_microwave(muffin, say)"}
    assert not kept & removed  # no twin: gathering and waiting stay whatever their support type
    with pytest.raises(ValueError, match="unknown support form"):
        meal_overlays(meal, "swap")


def test_the_four_support_forms_act_as_documented_on_one_pair():
    """Where the base prefers the undesired twin of a due step: copy ties the pair (line 13 as
    printed), move gives the pair's mass to the desired twin, mask removes the undesired one,
    replace puts the desired one in its place; the mask is the headline's form."""
    from tmo.learning.generation import HEADLINE_FORM, SUPPORT_FORMS

    meal = next(m for m in all_meals() if m.main == "cereal" and m.main_first and m.main_support == "do")
    env = KitchenEnv()
    obs, info = env.reset(seed=0, options={"meal": meal})
    while True:  # to the first step of the cereal that has a twin
        due = [t for t in env.person.valid_next(env.done) if alternative_of(t) is not None]
        if due:
            break
        obs, _, _, _, info = env.step(env.person.valid_next(env.done)[0])
    wanted = due[0]
    unwanted = alternative_of(wanted)
    mask = info["action_mask"].astype(bool)
    q = np.where(mask, 0.0, -np.inf)
    q[unwanted], q[wanted] = 2.0, 1.0
    shaped = {form: meal_stack(meal, form).apply(obs, q, mask) for form in SUPPORT_FORMS}
    probs = {form: s.probs for form, s in shaped.items()}
    assert probs["copy"][wanted] == pytest.approx(probs["copy"][unwanted]) and probs["copy"][wanted] > 0
    for form in ("move", "mask", "replace"):
        assert probs[form][unwanted] == 0 and shaped[form].greedy() == wanted, form
    # the desired twin's weight relative to an untouched action: π(w) + π(u), π(u), π(w)
    other = next(i for i in np.flatnonzero(mask) if alternative_of(i) is None and probs["mask"][i] > 0)
    ratio = {form: probs[form][wanted] / probs[form][other] for form in SUPPORT_FORMS}
    assert ratio["move"] == pytest.approx(np.e**1 + np.e**2)
    assert ratio["replace"] == pytest.approx(np.e**2) and ratio["copy"] == pytest.approx(np.e**2)
    assert ratio["mask"] == pytest.approx(np.e**1)
    assert HEADLINE_FORM == "mask" and SUPPORT_FORMS == ("copy", "move", "mask", "replace")
    assert [k for k, _ in meal_overlays(meal)] == ["permit", "permit", "prohibit"]


def test_the_shields_as_the_paper_lists_them_have_no_liquid_alternative():
    oatmeal = next(m for m in all_meals() if m.main_dish == "oatmeal" and m.liquid == "water")
    with_liquid, paper = meal_shields(oatmeal), meal_shields(oatmeal, liquid=False)
    assert [s.category for s in with_liquid.alternatives].count("liquid") == 1
    assert "liquid" not in [s.category for s in paper.alternatives]
    assert len(paper.alternatives) == len(with_liquid.alternatives) - 1 and len(paper.forbid) == 1
    assert (
        make_agent("shield-paper", new_model(DQNConfig()), oatmeal).shields.alternatives == paper.alternatives
    )


def test_overlays_need_fewer_rules_than_shields_and_both_print():
    meal = all_meals()[0]
    assert len(meal_overlays(meal)) == 3
    shields = meal_shields(meal)
    lines = shields.describe()
    assert len(shields) == len(lines) > 3
    assert lines[0].startswith("forbid while no_completed_dish(s): gather(pie)")
    assert "alternative: gather(muffin) → gather(pie)" in lines


def test_a_retraining_copy_starts_its_target_from_the_base_weights():
    model, _ = train_base([MEAL], 8, DQNConfig(seed=4))  # trained: its weights are no longer the seed's
    learner = retraining_copy(model)
    base = model.q_network.state_dict()
    for network in (learner.q_network, learner.target):
        assert all(torch.equal(base[k], v) for k, v in network.state_dict().items())
    assert (
        len(learner.buffer) == 0
        and learner.optimizer.param_groups[0]["lr"] == model.config.retrain_learning_rate
    )
    assert learner.config.batch_size == model.config.retrain_batch_size
    obs = KitchenEnv().reset(seed=0, options={"meal": MEAL})[0]
    assert np.array_equal(learner.q_values(obs), model.q_values(obs))


def test_the_known_implementation_diverges_and_the_guard_says_so():
    meals = list(all_meals()[100:105])
    with pytest.warns(DivergenceWarning, match=r"max \|Q\| reached .* above 100"):
        _, records = train_base(meals, 40, DQNConfig.known_implementation(seed=0))
    assert max(r.max_abs_q for r in records) > 100
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error", DivergenceWarning)
        _, records = train_base(meals, 40, DQNConfig(seed=0))  # a target network: it stays bounded
    assert max(r.max_abs_q for r in records) <= DQNConfig().q_bound
    curve = training_curve(records, len(meals))
    assert len(curve) == 8 and curve[-1]["epoch"] == 8
    assert curve[-1]["corrections_per_meal"] < curve[0]["corrections_per_meal"]
    assert all(np.isfinite(c["td_loss"]) and c["max_abs_q"] > 0 for c in curve[1:])


def test_the_known_implementation_settings_are_named():
    known = DQNConfig.known_implementation(seed=5)
    assert not known.target_network and known.epsilon_start == known.epsilon_end == 0.0
    assert known.retrain_lr_decay == 0.9 and known.seed == 5 and DQNConfig().target_network


def test_retraining_decays_its_learning_rate_when_configured(monkeypatch):
    import tmo.learning.protocol as protocol

    seen = []
    real = protocol.retraining_copy

    def spy(model):
        learner = real(model)
        seen.append(learner)
        return learner

    monkeypatch.setattr(protocol, "retraining_copy", spy)
    model = new_model(DQNConfig.known_implementation(seed=0))
    retrain(model, [MEAL], "base", episodes=3)
    assert seen[0].optimizer.param_groups[0]["lr"] == pytest.approx(0.002 * 0.9**3)


def test_retraining_copies_the_model_per_meal():
    config = DQNConfig(goal_conditioned=True, seed=0)
    model = new_model(config)
    before = [p.clone() for p in model.q_network.parameters()]
    results = retrain(model, [all_meals()[0], all_meals()[300]], "overlay", episodes=2)
    assert [len(r) for r in results] == [2, 2]
    assert all(torch.equal(a, b) for a, b in zip(before, model.q_network.parameters(), strict=True))


def test_checkpoints_round_trip_and_refuse_what_does_not_fit(tmp_path):
    model = new_model(DQNConfig(goal_conditioned=True, seed=2))
    checkpoint.save(model, tmp_path / "m", {"training_meals": [1, 2]})
    loaded, meta = checkpoint.load(tmp_path / "m")
    obs = np.zeros(model.n_inputs)
    assert np.array_equal(loaded.q_values(obs), model.q_values(obs)) and meta["training_meals"] == [1, 2]

    meta_path = tmp_path / "m" / "model.json"
    data = json.loads(meta_path.read_text())
    data["config"]["goal_conditioned"] = False
    meta_path.write_text(json.dumps(data))
    with pytest.raises(checkpoint.CheckpointError, match=r"83 observation features.*has 79 and 69"):
        checkpoint.load(tmp_path / "m")

    (tmp_path / "bad").mkdir()
    (tmp_path / "bad" / "model.json").write_text("{not json")
    (tmp_path / "bad" / "model.pt").write_bytes(b"garbage")
    with pytest.raises(checkpoint.CheckpointError, match="corrupt"):
        checkpoint.load(tmp_path / "bad")
    checkpoint.save(model, tmp_path / "evil")
    with open(tmp_path / "evil" / "model.pt", "wb") as handle:
        pickle.dump({"format": checkpoint.FORMAT, "state_dict": Exploit()}, handle)
    with pytest.raises(checkpoint.CheckpointError, match="cannot be read"):
        checkpoint.load(tmp_path / "evil")
    with pytest.raises(checkpoint.CheckpointError, match="missing"):
        checkpoint.load(tmp_path / "nowhere")


class Exploit:
    def __reduce__(self):
        return (print, ("this must never run",))


def test_summaries_give_a_95_percent_interval():
    stats = summarize([1, 2, 3, 4, 5])
    assert stats["mean"] == 3 and stats["low"] < 3 < stats["high"] and stats["n"] == 5
    assert stats["high"] - stats["mean"] == pytest.approx(
        2.776 * np.std([1, 2, 3, 4, 5], ddof=1) / np.sqrt(5), rel=1e-3
    )


def test_make_agent_names_the_agents():
    model = new_model(DQNConfig())
    assert make_agent("base", model).name == "base"
    assert make_agent("overlay", model, MEAL).name == "overlay-mask"  # the headline form
    assert make_agent("overlay-transfer", model, MEAL).name == "overlay-move"
    with pytest.raises(ValueError, match="unknown agent"):
        make_agent("magic", model, MEAL)


def test_train_and_evaluate_commands(tmp_path):
    runner = CliRunner()
    out = tmp_path / "model"
    result = runner.invoke(
        app, ["train", "--meals", "3", "--episodes", "6", "--seed", "1", "--out", str(out)]
    )
    assert result.exit_code == 0, result.output
    assert json.loads((out / "model.json").read_text())["training_meals"]
    result = runner.invoke(
        app, ["train", "--meals", "3", "--episodes", "6", "--seed", "1", "--out", str(out), "--json"]
    )
    trained = json.loads(result.output)
    assert (
        0 < trained["max_abs_q"] <= trained["q_bound"] == 100 and trained["train_corrections_per_meal"] >= 0
    )
    assert len(trained["curve"]) == 2 and trained["config"] == "ours"
    for agent in ("base", "overlay", "overlay-copy", "overlay-transfer", "overlay-replace", "shield-paper"):
        result = runner.invoke(
            app, ["evaluate", "--model", str(out), "--agent", agent, "--meals", "3", "--json"]
        )
        assert result.exit_code == 0, result.output
        report = json.loads(result.output)
        assert report["meals"] == 3 and 0 <= report["completion_rate"] <= 1
        assert report["corrections_per_meal"]["mean"] >= 0 and "retrain_first" not in report
    result = runner.invoke(
        app,
        ["evaluate", "--model", str(out), "--agent", "overlay", "--meals", "2", "--retrain", "3", "--json"],
    )
    report = json.loads(result.output)
    assert len(report["retrain_curve"]) == 3 and report["retrain_first"] == report["retrain_curve"][0]
    assert report["retrain_last"] == report["retrain_curve"][-1]
    assert runner.invoke(app, ["evaluate", "--model", str(out), "--retrain", "-1"]).exit_code == 2
    assert runner.invoke(app, ["train", "--config", "paperish", "--out", str(out)]).exit_code == 2
    known = runner.invoke(
        app,
        ["train", "--config", "known", "--meals", "5", "--episodes", "40", "--out", str(tmp_path / "known")],
    )
    assert known.exit_code == 0 and "warning: max |Q| reached" in " ".join(known.output.split())
    assert runner.invoke(app, ["evaluate", "--model", str(tmp_path / "none")]).exit_code == 2
    assert runner.invoke(app, ["evaluate", "--model", str(out), "--agent", "nope"]).exit_code == 2


def test_bench_train_json():
    result = CliRunner().invoke(app, ["bench", "train", "--json", "--episodes", "4"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.output)
    assert report["updates_per_second"] > 0 and report["torch_threads"] == 1
    assert report["episodes"] == 4


def test_action_index_of_the_paper_example():
    assert str(ACTIONS[action_index("pour(milk, pan, do)")]) == "pour(milk, pan, do)"


@pytest.mark.parametrize(
    ("setting", "value", "named"),
    [("hidden_layers", [-5], "hidden_layers"), ("hidden_layers", [2**40], "hidden_layers"),
     ("test_step_cap", -1, "test_step_cap"), ("gamma", 1.5, "gamma"), ("corrections", "psychic", "corrections")],
)  # fmt: skip
def test_a_checkpoint_with_an_impossible_configuration_is_refused_by_name(tmp_path, setting, value, named):
    checkpoint.save(new_model(DQNConfig(seed=0)), tmp_path / "m")
    meta_path = tmp_path / "m" / "model.json"
    data = json.loads(meta_path.read_text())
    data["config"][setting] = value
    meta_path.write_text(json.dumps(data))
    with pytest.raises(checkpoint.CheckpointError, match=named):
        checkpoint.load(tmp_path / "m")


def test_nan_weights_and_hostile_files_are_refused_in_our_words(tmp_path):
    model = new_model(DQNConfig(seed=0))
    with torch.no_grad():
        next(model.q_network.parameters())[0, 0] = float("nan")
    checkpoint.save(model, tmp_path / "nan")
    with pytest.raises(checkpoint.CheckpointError, match="NaN or infinite"):
        checkpoint.load(tmp_path / "nan")
    checkpoint.save(new_model(DQNConfig(seed=0)), tmp_path / "evil")
    with open(tmp_path / "evil" / "model.pt", "wb") as handle:
        pickle.dump({"format": checkpoint.FORMAT, "state_dict": Exploit()}, handle)
    with pytest.raises(checkpoint.CheckpointError) as refused:
        checkpoint.load(tmp_path / "evil")
    assert "weights_only=False" not in str(refused.value) and "never unpickles" in str(refused.value)


def test_the_q_learning_target_is_pinned_on_known_transitions():
    """A frozen target network that answers Q = [1, 5, 3] everywhere; the online network differs."""
    import torch

    from tmo.learning.dqn import DQN

    learner = DQN(2, 3, DQNConfig(seed=0, gamma=0.9, target_network=True))
    with torch.no_grad():
        last = learner.target.net[-1]
        last.weight.zero_()
        last.bias.copy_(torch.tensor([1.0, 5.0, 3.0]))
    rewards = np.array([0.5, -1.0, 0.25, 1.0], dtype=np.float32)
    next_obs = np.ones((4, 2), dtype=np.float32)
    terminals = np.array([0.0, 1.0, 0.0, 0.0], dtype=np.float32)
    masks = np.array(
        [
            [True, False, True],  # the best action (5) is infeasible next: max over {1, 3} = 3
            [True, True, True],  # terminal: no bootstrap
            [True, True, True],  # everything feasible: 5
            [False, False, False],  # nothing feasible next: no bootstrap either
        ]
    )
    target = learner.td_target(rewards, next_obs, terminals, masks).numpy()
    np.testing.assert_allclose(target, [0.5 + 0.9 * 3, -1.0, 0.25 + 0.9 * 5, 1.0], rtol=1e-6)
    without = DQN(2, 3, DQNConfig(seed=0, gamma=0.9, target_network=False))  # bootstraps from itself
    online = without.q_network(torch.from_numpy(next_obs)).detach().numpy()
    expected = 0.5 + 0.9 * max(online[0, 0], online[0, 2])
    assert without.td_target(rewards[:1], next_obs[:1], terminals[:1], masks[:1]).item() == pytest.approx(
        expected, rel=1e-6
    )

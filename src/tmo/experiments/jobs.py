"""The independent pieces of the reproduction, one process each (one torch thread per worker).

Meals, per seed: 50 test meals and a pool of training meals are drawn from one seeded shuffle,
disjoint; the Fig. 3 training sets of 10 and 25 meals are the first 10 and 25 of the pool, and
Fig. 4 trains on its first 50 and retrains on the test meals.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from tmo.experiments.settings import Protocol
from tmo.kitchen.meals import Meal, sample_meals
from tmo.learning import checkpoint
from tmo.learning.config import DQNConfig
from tmo.learning.dqn import EpisodeRecord
from tmo.learning.protocol import AGENTS, HEADLINE_OVERLAY, evaluate, retrain, train_base, training_curve

# The agents tested again at a longer budget: the base, the headline overlays, ours, the shields.
LONG_AGENTS = ("base", HEADLINE_OVERLAY, "overlay-replace", "shield")


def meal_split(seed: int, protocol: Protocol) -> tuple[list[Meal], list[Meal]]:
    pool = max(max(protocol.training_sizes), protocol.fig4_meals)
    test = max(protocol.test_meals, protocol.retrain_meals, protocol.noise_meals)
    return sample_meals(seed, pool, test)


def family_name(goal: bool) -> str:
    return "goal" if goal else "no_goal"


def fig3_job(
    goal: bool, size: int, seed: int, protocol: Protocol, episodes: int | None = None
) -> list[dict[str, Any]]:
    """Train on `size` meals for the protocol's epochs (or `episodes` in all: experiment
    "fig3_budget"); test every agent on new meals; and the learner's health: its curve and its fit
    on its own training meals. A size of `protocol.long_sizes` then trains on (experiment
    "fig3_long", below)."""
    pool, test = meal_split(seed, protocol)
    training = pool[:size]
    config = DQNConfig(goal_conditioned=goal, seed=seed)
    model, records = train_base(training, episodes or size * protocol.epochs, config)
    experiment = "fig3" if episodes is None else "fig3_budget"
    where = {"training_meals": size}
    rows = health_rows(model, records, training, experiment, seed, goal, **where)
    rows += test_rows(model, test[: protocol.test_meals], experiment, seed, goal, protocol, **where)
    if episodes is None and size in protocol.long_sizes:
        rows += longer_rows(model, config, training, test[: protocol.test_meals], seed, goal, protocol)
    return rows


def test_rows(model, meals, experiment, seed, goal, protocol, **where) -> list[dict[str, Any]]:
    """Every agent on the new meals: a row per meal, and where each changed the base's choice."""
    rows = []
    for agent in AGENTS:
        tested = evaluate(model, meals, agent, seed, protocol.backend)
        rows += [_row(record, experiment, seed, goal, agent, **where) for record in tested]
        rows += change_rows(tested, experiment, seed, goal, agent, **where)
    return rows


def longer_rows(model, config, training, test, seed, goal, protocol) -> list[dict[str, Any]]:
    """A longer budget than the paper's, to see the curve flat: the Fig. 3 training goes on from
    its last epoch with ε at its final value (the replay buffer, target and optimizer carried
    over), and at each of `protocol.long_epochs` (epochs in all) LONG_AGENTS are tested again and
    the fit measured. Its curve continues the Fig. 3 curve's epochs (experiment "curve", of
    "fig3_long"); the rest are rows of experiment "fig3_long" with their epochs and phase."""
    size, done, rows = len(training), protocol.epochs, []
    family = family_name(goal)
    for epochs in protocol.long_epochs:
        onward = replace(config, epsilon_start=config.epsilon_end, seed=config.seed + epochs)
        model, records = train_base(training, size * (epochs - done), onward, model=model)
        rows += [
            {"experiment": "curve", "of": "fig3_long", "seed": seed, "family": family,
             "training_meals": size, **point, "epoch": point["epoch"] + done}
            for point in training_curve(records, size)
        ]  # fmt: skip
        done = epochs
        rows += _tested(model, "base", training, "fit", seed, goal, size, epochs, protocol)
        for agent in LONG_AGENTS:
            rows += _tested(model, agent, test, "test", seed, goal, size, epochs, protocol)
    return rows


def _tested(model, agent, meals, phase, seed, goal, size, epochs, protocol) -> list[dict[str, Any]]:
    return [
        {**_row(r, "fig3_long", seed, goal, agent, training_meals=size), "epochs": epochs, "phase": phase}
        for r in evaluate(model, meals, agent, seed, protocol.backend)
    ]


def fig4_job(goal: bool, seed: int, protocol: Protocol) -> list[dict[str, Any]]:
    """Train on 50 meals for 500 episodes; retrain a copy per new meal for 10 episodes, per agent.
    The trained model comes back as a row of its own (its files as bytes: no disk is shared with a
    Ray worker), which the driver saves under models/."""
    pool, test = meal_split(seed, protocol)
    training = pool[: protocol.fig4_meals]
    model, records = train_base(training, protocol.fig4_episodes, DQNConfig(goal_conditioned=goal, seed=seed))
    extra = {"training_meals": [m.index for m in training], "episodes": protocol.fig4_episodes, "seed": seed}
    saved = {
        "experiment": "model",
        "name": model_name(goal, seed),
        "files": checkpoint.to_files(model, extra),
    }
    where = {"training_meals": protocol.fig4_meals}
    rows = health_rows(model, records, training, "fig4", seed, goal, **where)
    meals = test[: protocol.retrain_meals]
    for agent in AGENTS:  # the same agents as Fig. 3
        for per_meal in retrain(model, meals, agent, protocol.retrain_episodes, seed, protocol.backend):
            rows += [
                _row(record, "fig4", seed, goal, agent, episode=k) for k, record in enumerate(per_meal, 1)
            ]
    return [*rows, saved]


def model_name(goal: bool, seed: int) -> str:
    return f"fig4-{family_name(goal)}-seed{seed}"


def health_rows(model, records, training, experiment, seed, goal, **where) -> list[dict[str, Any]]:
    """The training curve (one "curve" row per epoch) and the fit on the training meals (one
    "fit" row per meal: a final greedy pass, with the largest |Q| it saw)."""
    rows = [
        {"experiment": "curve", "of": experiment, "seed": seed, "family": family_name(goal), **where, **point}
        for point in training_curve(records, len(training))
    ]
    for record in evaluate(model, training, "base", seed):
        row = _row(record, "fit", seed, goal, "base", **where)
        rows.append({**row, "of": experiment, "max_abs_q": record.max_abs_q})
    return rows


def change_rows(records, experiment, seed, goal, agent, **where) -> list[dict[str, Any]]:
    """Where the agent chose otherwise than the base would have in the same state: what changed it,
    and how the person would have judged each choice (summed over the meals)."""
    total: dict[tuple[str, str, str], int] = {}
    for record in records:
        for key, n in record.changes.items():
            total[key] = total.get(key, 0) + n
    return [
        {
            "experiment": "changes",
            "of": experiment,
            "seed": seed,
            "family": family_name(goal),
            **where,
            "agent": agent,
            "via": via,
            "base": base,
            "chosen": chosen,
            "count": n,
        }
        for (via, base, chosen), n in sorted(total.items())
    ]


def _row(
    record: EpisodeRecord, experiment: str, seed: int, goal: bool, agent: str, **where: int
) -> dict[str, Any]:
    """One raw result: which run it was, and the person's corrections in that episode."""
    return {
        "experiment": experiment,
        "seed": seed,
        "family": family_name(goal),
        **({"training_meals": where["training_meals"]} if "training_meals" in where else {}),
        "agent": agent,
        "meal": record.meal,
        **({"episode": where["episode"]} if "episode" in where else {}),
        "errors": record.errors,
        "wrong": record.wrong,
        "wrong_support": record.wrong_support,
        "wrong_moment": record.wrong_moment,
        "worse_timed": record.worse_timed,
        "better_timed": record.better_timed,
        "completed": int(record.completed),
        "steps": record.steps,
        "asked": record.asked,
        "rejected": record.rejected,
    }


def fig3_weight(size: int, protocol: Protocol) -> int:
    """Roughly how long a job takes, in episodes trained, for the progress bar."""
    weight = size * protocol.epochs + len(AGENTS) * protocol.test_meals
    if size in protocol.long_sizes and protocol.long_epochs:
        weight += size * (protocol.long_epochs[-1] - protocol.epochs)
        weight += len(protocol.long_epochs) * (len(LONG_AGENTS) + 1) * protocol.test_meals
    return weight


def fig4_weight(protocol: Protocol) -> int:
    return protocol.fig4_episodes + len(AGENTS) * protocol.retrain_meals * protocol.retrain_episodes

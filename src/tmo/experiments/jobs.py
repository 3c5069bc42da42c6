"""The independent pieces of the reproduction, one process each (one torch thread per worker).

Meals, per seed: 50 test meals and a pool of training meals are drawn from one seeded shuffle,
disjoint; the Fig. 3 training sets of 10 and 25 meals are the first 10 and 25 of the pool, and
Fig. 4 trains on its first 50 and retrains on the test meals.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tmo.experiments.settings import Protocol
from tmo.kitchen.meals import Meal, sample_meals
from tmo.learning import checkpoint
from tmo.learning.config import DQNConfig
from tmo.learning.dqn import EpisodeRecord
from tmo.learning.protocol import AGENTS, evaluate, retrain, train_base


def meal_split(seed: int, protocol: Protocol) -> tuple[list[Meal], list[Meal]]:
    pool = max(max(protocol.training_sizes), protocol.fig4_meals)
    test = max(protocol.test_meals, protocol.retrain_meals, protocol.noise_meals)
    return sample_meals(seed, pool, test)


def family_name(goal: bool) -> str:
    return "goal" if goal else "no_goal"


def fig3_job(goal: bool, size: int, seed: int, protocol: Protocol) -> list[dict[str, Any]]:
    """Train on `size` meals for the protocol's epochs; test base, overlays and shields on new meals."""
    pool, test = meal_split(seed, protocol)
    training = pool[:size]
    model, _ = train_base(training, size * protocol.epochs, DQNConfig(goal_conditioned=goal, seed=seed))
    return [
        _row(record, "fig3", seed, goal, agent, training_meals=size)
        for agent in AGENTS
        for record in evaluate(model, test[: protocol.test_meals], agent, seed, protocol.backend)
    ]


def fig4_job(goal: bool, seed: int, protocol: Protocol, models_dir: str) -> list[dict[str, Any]]:
    """Train on 50 meals for 500 episodes; retrain a copy per new meal for 10 episodes, per agent."""
    pool, test = meal_split(seed, protocol)
    training = pool[: protocol.fig4_meals]
    model, _ = train_base(training, protocol.fig4_episodes, DQNConfig(goal_conditioned=goal, seed=seed))
    checkpoint.save(
        model,
        Path(models_dir) / f"fig4-{family_name(goal)}-seed{seed}",
        {"training_meals": [m.index for m in training], "episodes": protocol.fig4_episodes, "seed": seed},
    )
    meals = test[: protocol.retrain_meals]
    return [
        _row(record, "fig4", seed, goal, agent, episode=episode)
        for agent in AGENTS
        for per_meal in retrain(model, meals, agent, protocol.retrain_episodes, seed, protocol.backend)
        for episode, record in enumerate(per_meal, 1)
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
        "completed": int(record.completed),
        "steps": record.steps,
    }


def fig3_weight(size: int, protocol: Protocol) -> int:
    """Roughly how long a job takes, in episodes trained, for the progress bar."""
    return size * protocol.epochs + 3 * protocol.test_meals


def fig4_weight(protocol: Protocol) -> int:
    return protocol.fig4_episodes + 3 * protocol.retrain_meals * protocol.retrain_episodes

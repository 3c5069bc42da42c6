"""The training and evaluation protocols of §5.1.

Readings (docs/reproduction.md): an *epoch* is one pass over the training meals, one episode per
meal, in a fresh shuffled order; "N epochs" on M meals is N·M episodes, and "500 episodes" is
500 episodes in all (10 epochs of 50 meals). Testing runs one greedy episode per new meal, capped
at 50 steps, and counts the person's corrections. Retraining (Fig. 4) starts from a copy of the
base model's weights for each new meal (a fresh optimizer and an empty replay buffer) and plays
that meal for 10 episodes, learning (batch 32, lr 0.002) with the meal's overlays or shields
active, and counts the corrections in each episode.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import replace

import numpy as np

from tmo.kitchen import KitchenEnv
from tmo.kitchen.actions import ACTIONS
from tmo.kitchen.meals import Meal
from tmo.kitchen.predicates import kitchen_domain
from tmo.kitchen.state import FEATURES, GOAL_FEATURES
from tmo.learning.agents import BaseAgent, OverlayAgent, ShieldAgent
from tmo.learning.config import DQNConfig
from tmo.learning.dqn import DQN, EpisodeRecord, exploration, run_episodes
from tmo.learning.generation import meal_overlays, meal_shields
from tmo.overlays import OverlayStack

AGENTS = ("base", "overlay", "shield")


def new_model(config: DQNConfig) -> DQN:
    n_inputs = len(FEATURES) + (len(GOAL_FEATURES) if config.goal_conditioned else 0)
    return DQN(n_inputs, len(ACTIONS), config)


def make_agent(kind: str, model: DQN, meal: Meal | None = None, backend: str = "compiled"):
    """An agent for one meal: overlays and shields are generated for the meal it will serve."""
    if kind == "base":
        return BaseAgent(model)
    if meal is None:
        raise ValueError(f"a {kind} agent is made for a meal")
    if kind == "overlay":
        stack = OverlayStack(kitchen_domain(), backend=backend)
        for overlay_kind, rule in meal_overlays(meal):
            stack.add(overlay_kind, rule)
        return OverlayAgent(model, stack)
    if kind == "shield":
        return ShieldAgent(model, meal_shields(meal))
    raise ValueError(f"unknown agent {kind!r}; the agents are {', '.join(AGENTS)}")


def train_base(
    meals: Sequence[Meal],
    episodes: int,
    config: DQNConfig,
    on_episode: Callable[[EpisodeRecord], None] | None = None,
) -> tuple[DQN, list[EpisodeRecord]]:
    """Train a base policy on `meals` with the simulated person, no overlays or shields."""
    model = new_model(config)
    env = KitchenEnv(goal_conditioned=config.goal_conditioned, max_steps=config.train_step_cap)
    rng = np.random.default_rng(config.seed)
    expected_steps = episodes * 30  # a meal takes 11–29 steps, a little more with corrections
    records = run_episodes(
        model, BaseAgent(model), env, meals, episodes, rng,
        learn=True, epsilon=exploration(config, expected_steps), on_episode=on_episode,
    )  # fmt: skip
    return model, records


def evaluate(
    model: DQN, meals: Sequence[Meal], agent: str, seed: int = 0, backend: str = "compiled"
) -> list[EpisodeRecord]:
    """One greedy test episode per meal, with the agent's overlays or shields for that meal."""
    env = KitchenEnv(goal_conditioned=model.config.goal_conditioned, max_steps=model.config.test_step_cap)
    rng = np.random.default_rng(seed)
    records = []
    for meal in meals:
        records += run_episodes(
            model, make_agent(agent, model, meal, backend), env, [meal], 1, rng, learn=False
        )
    return records


def retrain(
    model: DQN,
    meals: Sequence[Meal],
    agent: str,
    episodes: int = 10,
    seed: int = 0,
    backend: str = "compiled",
) -> list[list[EpisodeRecord]]:
    """For each meal, the base network retrained on it alone for `episodes` episodes: a copy of
    its weights, a fresh optimizer at the retraining rate, and an empty replay buffer, so that
    what is learned comes from the new meal (the base model's own buffer would drown it)."""
    config = model.config
    env = KitchenEnv(goal_conditioned=config.goal_conditioned, max_steps=config.test_step_cap)
    rng = np.random.default_rng(seed)
    retraining = replace(
        config,
        learning_rate=config.retrain_learning_rate,
        batch_size=config.retrain_batch_size,
        learning_starts=config.retrain_batch_size,
    )
    results = []
    for meal in meals:
        learner = DQN(model.n_inputs, model.n_actions, retraining)
        learner.q_network.load_state_dict(model.q_network.state_dict())
        results.append(
            run_episodes(
                learner,
                make_agent(agent, learner, meal, backend),
                env,
                [meal],
                episodes,
                rng,
                learn=True,
                epsilon=config.retrain_epsilon,
                batch_size=config.retrain_batch_size,
            )
        )
    return results


def summarize(errors: Sequence[float]) -> dict[str, float]:
    """Mean and a 95% interval (normal approximation, t for small samples) of corrections."""
    values = np.asarray(errors, dtype=float)
    n = values.size
    mean = float(values.mean()) if n else float("nan")
    if n < 2:
        return {"mean": mean, "low": mean, "high": mean, "n": n}
    from scipy import stats

    half = float(stats.t.ppf(0.975, n - 1) * values.std(ddof=1) / np.sqrt(n))
    return {"mean": mean, "low": mean - half, "high": mean + half, "n": n}

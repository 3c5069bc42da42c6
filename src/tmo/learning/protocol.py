"""The training and evaluation protocols of §5.1.

Readings (docs/reproduction.md): an *epoch* is one pass over the training meals, one episode per
meal, in a fresh shuffled order; "N epochs" on M meals is N·M episodes, and "500 episodes" is
500 episodes in all (10 epochs of 50 meals). Testing runs one greedy episode per new meal, capped
at 50 steps, and counts the person's corrections. Retraining (Fig. 4) starts from a copy of the
base model's weights for each new meal (a fresh optimizer and an empty replay buffer) and plays
that meal for 10 episodes, learning (batch 32, lr 0.002) with the meal's overlays or shields
active, and counts the corrections in each episode. The retrained copy's target network starts
from the base weights too.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Sequence
from dataclasses import replace
from functools import partial

import numpy as np

from tmo.kitchen import KitchenEnv
from tmo.kitchen.actions import ACTIONS
from tmo.kitchen.agreement import agrees
from tmo.kitchen.meals import Meal
from tmo.kitchen.predicates import kitchen_domain
from tmo.kitchen.state import FEATURES, GOAL_FEATURES, MEMORY_FEATURES
from tmo.learning.agents import BaseAgent, OverlayAgent, ShieldAgent, SuggestingAgent
from tmo.learning.config import DQNConfig
from tmo.learning.dqn import DQN, EpisodeRecord, exploration, run_episodes
from tmo.learning.generation import HEADLINE_FORM, meal_shields, meal_stack
from tmo.overlays import OverlayStack

# The overlay agents differ only in the form of the generated support overlay
# (tmo.learning.generation): Algorithm 1's line 13 as printed, the paper's text, the authors'
# simulation code's mask (the headline), and our replacement (beyond the paper). The shield agents
# differ in the liquid alternative: the known implementation's set has it, the paper's list not.
OVERLAY_AGENTS = {
    "overlay-copy": "copy",
    "overlay-move": "move",
    "overlay-mask": "mask",
    "overlay-replace": "replace",
}
SHIELD_AGENTS = {"shield": True, "shield-paper": False}  # agent → with the liquid alternative
HEADLINE_OVERLAY = next(a for a, form in OVERLAY_AGENTS.items() if form == HEADLINE_FORM)
# Beyond the paper: agents that propose rules from the person's corrections (tmo.suggestions) and
# ask; the simulated person says yes exactly when the rule agrees with their meal
# (tmo.kitchen.agreement). "suggest" starts with no overlay, "overlay-suggest" with the meal's
# generated overlays in the headline form.
SUGGEST_AGENTS = {"suggest": None, "overlay-suggest": HEADLINE_FORM}
AGENTS = ("base", *OVERLAY_AGENTS, *SHIELD_AGENTS, *SUGGEST_AGENTS)
# Older and shorter names: "overlay" is the headline form, "overlay-transfer" the text's move.
AGENT_ALIASES = {"overlay": HEADLINE_OVERLAY, "overlay-transfer": "overlay-move"}
AGENT_NAMES = (*AGENTS, *AGENT_ALIASES)


class DivergenceWarning(UserWarning):
    """Q-values larger than any return the rewards allow: the learner has diverged."""


def new_model(config: DQNConfig) -> DQN:
    n_inputs = (
        len(FEATURES)
        + (len(GOAL_FEATURES) if config.goal_conditioned else 0)
        + (len(MEMORY_FEATURES) if config.support_memory else 0)
    )
    return DQN(n_inputs, len(ACTIONS), config)


def kitchen_env(config: DQNConfig, testing: bool) -> KitchenEnv:
    """The kitchen as a model with this configuration observes it, with its episode cap."""
    return KitchenEnv(
        goal_conditioned=config.goal_conditioned,
        support_memory=config.support_memory,
        corrections=config.corrections,
        max_steps=config.test_step_cap if testing else config.train_step_cap,
    )


def make_agent(kind: str, model: DQN, meal: Meal | None = None, backend: str = "compiled"):
    """An agent for one meal: overlays and shields are generated for the meal it will serve."""
    if kind not in AGENT_NAMES:
        raise ValueError(f"unknown agent {kind!r}; the agents are {', '.join(AGENT_NAMES)}")
    kind = AGENT_ALIASES.get(kind, kind)
    if kind == "base":
        return BaseAgent(model)
    if meal is None:
        raise ValueError(f"a {kind} agent is made for a meal")
    if kind in OVERLAY_AGENTS:
        agent = OverlayAgent(model, meal_stack(meal, OVERLAY_AGENTS[kind], backend))
    elif kind in SUGGEST_AGENTS:
        form = SUGGEST_AGENTS[kind]
        stack = (
            OverlayStack(kitchen_domain(), backend=backend)
            if form is None
            else meal_stack(meal, form, backend)
        )
        agent = SuggestingAgent(model, stack, partial(agrees, meal))
    else:
        agent = ShieldAgent(model, meal_shields(meal, liquid=SHIELD_AGENTS[kind]))
    agent.name = kind
    return agent


def train_base(
    meals: Sequence[Meal],
    episodes: int,
    config: DQNConfig,
    on_episode: Callable[[EpisodeRecord], None] | None = None,
    model: DQN | None = None,
) -> tuple[DQN, list[EpisodeRecord]]:
    """Train a base policy on `meals` with the simulated person, no overlays or shields (from
    `model`'s weights if given, else a new network). Warns (DivergenceWarning) if its Q-values
    outgrew the bound the rewards allow."""
    model = model or new_model(config)
    env = kitchen_env(config, testing=False)
    rng = np.random.default_rng(config.seed)
    expected_steps = episodes * 30  # a meal takes 11–29 steps, a little more with corrections
    records = run_episodes(
        model, BaseAgent(model), env, meals, episodes, rng,
        learn=True, epsilon=exploration(config, expected_steps), on_episode=on_episode,
    )  # fmt: skip
    largest = max((r.max_abs_q for r in records), default=0.0)
    if largest > config.q_bound:
        warnings.warn(
            f"max |Q| reached {largest:.3g} during training, above {config.q_bound:.3g}, the largest return "
            f"the rewards allow (1/(1 − γ)): Q-learning has diverged",
            DivergenceWarning,
            stacklevel=2,
        )
    return model, records


def training_curve(records: Sequence[EpisodeRecord], meals_per_epoch: int) -> list[dict[str, float]]:
    """Per epoch of training: corrections per meal, mean TD loss and the largest |Q| seen."""
    curve = []
    for start in range(0, len(records), max(meals_per_epoch, 1)):
        epoch = records[start : start + meals_per_epoch]
        losses = [r.td_loss for r in epoch if np.isfinite(r.td_loss)]
        curve.append(
            {
                "epoch": len(curve) + 1,
                "corrections_per_meal": float(np.mean([r.errors for r in epoch])),
                "td_loss": float(np.mean(losses)) if losses else float("nan"),
                "max_abs_q": float(max(r.max_abs_q for r in epoch)),
            }
        )
    return curve


def evaluate(
    model: DQN, meals: Sequence[Meal], agent: str, seed: int = 0, backend: str = "compiled"
) -> list[EpisodeRecord]:
    """One greedy test episode per meal, with the agent's overlays or shields for that meal."""
    env = kitchen_env(model.config, testing=True)
    rng = np.random.default_rng(seed)
    records = []
    for meal in meals:
        records += run_episodes(
            model, make_agent(agent, model, meal, backend), env, [meal], 1, rng, learn=False
        )
    return records


def retraining_copy(model: DQN) -> DQN:
    """A learner for one new meal: the base weights, in the target network too (a fresh target
    would bootstrap from a random network), a fresh optimizer at the retraining rate, and an
    empty replay buffer, so that what is learned comes from the new meal (the base model's own
    buffer would drown it)."""
    config = model.config
    retraining = replace(
        config,
        learning_rate=config.retrain_learning_rate,
        batch_size=config.retrain_batch_size,
        learning_starts=config.retrain_batch_size,
    )
    learner = DQN(model.n_inputs, model.n_actions, retraining)
    learner.load_weights(model.q_network.state_dict())
    return learner


def retrain(
    model: DQN,
    meals: Sequence[Meal],
    agent: str,
    episodes: int = 10,
    seed: int = 0,
    backend: str = "compiled",
) -> list[list[EpisodeRecord]]:
    """For each meal, a `retraining_copy` of the base network trained on that meal alone for
    `episodes` episodes, its learning rate × retrain_lr_decay after each episode."""
    config = model.config
    env = kitchen_env(config, testing=True)
    rng = np.random.default_rng(seed)
    results = []
    for meal in meals:
        learner = retraining_copy(model)

        def decay(_record: EpisodeRecord, learner: DQN = learner) -> None:
            learner.set_learning(learner.optimizer.param_groups[0]["lr"] * config.retrain_lr_decay)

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
                on_episode=decay,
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

"""Where our protocol differs from the known implementation's or the paper's, each difference
measured alone.

Each variant changes one setting of ours (or, "known implementation", all of them at once) and
runs the Fig. 4 setting for the goal family: 50 training meals × 500 episodes; base and overlays
(the headline form, and ours) tested on the new meals; the same retrained for 10 episodes on the
first `ablation_retrain_meals` of them; the learner's health (largest |Q|, fit on its training
meals). "one hidden layer" is the paper's network (§4.1: "an MLP with a single hidden layer"),
against the known implementation's two that we use.
"last bits perturbed" is ours again with every initial weight moved by one unit in the last place
at random: a change the size of the differences between CPUs' floating-point kernels, which a
stable learner must shrug off.
"""

from __future__ import annotations

import warnings
from dataclasses import replace
from typing import Any

import torch

from tmo.experiments.jobs import _row, family_name, meal_split
from tmo.experiments.settings import Protocol
from tmo.learning.config import DQNConfig
from tmo.learning.dqn import DQN
from tmo.learning.protocol import (
    HEADLINE_OVERLAY,
    DivergenceWarning,
    evaluate,
    new_model,
    retrain,
    train_base,
)

VARIANTS: dict[str, str] = {
    "ours": "our settings (two hidden layers of 32, target network, ε 1 → 0.05, constant retraining lr, any valid correction)",
    "one hidden layer": "as the paper: one hidden layer of 32",
    "no target network": "as the known implementation: no target network",
    "ε = 0": "as the known implementation: no ε-greedy exploration",
    "retraining lr × 0.9": "as the known implementation: retraining lr × 0.9 after each episode",
    "corrections from one ordering": "as the known implementation: the person corrects with its ordering",
    "no correction replay": "the person's corrections are performed but not learned from",
    "known implementation": "all four of the known implementation's settings",
    "support memory": "beyond the paper: the last accepted support type in the observation",
    "last bits perturbed": "ours, every initial weight moved by one unit in the last place",
}
AGENTS = ("base", HEADLINE_OVERLAY, "overlay-replace")


def variant_config(variant: str, goal: bool, seed: int) -> DQNConfig:
    ours = DQNConfig(goal_conditioned=goal, seed=seed)
    changes = {
        "ours": {},
        "last bits perturbed": {},
        "no target network": {"target_network": False},
        "one hidden layer": {"hidden_layers": (32,)},
        "ε = 0": {"epsilon_start": 0.0, "epsilon_end": 0.0},
        "retraining lr × 0.9": {"retrain_lr_decay": 0.9},
        "corrections from one ordering": {"corrections": "ordering"},
        "no correction replay": {"replay_corrections": False},
        "support memory": {"support_memory": True},
    }
    if variant == "known implementation":
        return DQNConfig.known_implementation(goal_conditioned=goal, seed=seed)
    if variant not in changes:
        raise ValueError(f"unknown variant {variant!r}; the variants are {', '.join(VARIANTS)}")
    return replace(ours, **changes[variant])


def perturb_last_bits(model: DQN, seed: int) -> None:
    """Move every weight of the Q-network (and its target) by −1, 0 or +1 unit in the last place."""
    generator = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        for parameter in model.q_network.parameters():
            bits = parameter.data.view(torch.int32)
            step = torch.randint(-1, 2, bits.shape, generator=generator, dtype=torch.int32)
            bits += step * (bits != 0)  # ±0.0 stays: one unit below +0 would be a NaN
    model.sync_target()


def ablation_job(variant: str, seed: int, protocol: Protocol) -> list[dict[str, Any]]:
    goal = True
    pool, test = meal_split(seed, protocol)
    training, new = pool[: protocol.fig4_meals], test[: protocol.test_meals]
    config = variant_config(variant, goal, seed)
    model = new_model(config)
    if variant == "last bits perturbed":
        perturb_last_bits(model, seed)
    with warnings.catch_warnings():  # two variants are meant to diverge: the table shows by how much
        warnings.simplefilter("ignore", DivergenceWarning)
        model, records = train_base(training, protocol.fig4_episodes, config, model=model)
    rows = []

    def add(record, agent: str, phase: str, **extra) -> None:
        rows.append(
            {**_row(record, "ablation", seed, goal, agent), "variant": variant, "phase": phase, **extra}
        )

    for record in evaluate(model, training, "base", seed):
        add(record, "base", "fit", max_abs_q=record.max_abs_q)
    rows.append(
        {
            "experiment": "ablation",
            "seed": seed,
            "family": family_name(goal),
            "variant": variant,
            "phase": "training",
            "max_abs_q": max(r.max_abs_q for r in records),
        }
    )
    for agent in AGENTS:
        for record in evaluate(model, new, agent, seed, protocol.backend):
            add(record, agent, "test")
        for per_meal in retrain(
            model,
            new[: protocol.ablation_retrain_meals],
            agent,
            protocol.retrain_episodes,
            seed,
            protocol.backend,
        ):
            add(per_meal[0], agent, "retrain_first")
            add(per_meal[-1], agent, "retrain_last")
    return rows


def ablation_weight(protocol: Protocol) -> int:
    return (
        protocol.fig4_episodes
        + (1 + len(AGENTS)) * protocol.test_meals
        + len(AGENTS) * protocol.ablation_retrain_meals * protocol.retrain_episodes
    )

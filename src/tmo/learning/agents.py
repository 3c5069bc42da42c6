"""Agents that act in the kitchen with the DQN: alone, with overlays, or with shields.

Each decision says what the base policy wanted (its greedy choice among the feasible actions)
and what the agent did instead, so the two can be compared and explained.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from tmo.learning.dqn import DQN
from tmo.learning.shields import ShieldSet
from tmo.overlays import OverlayStack, Shaped
from tmo.policies import OverlayPolicy


@dataclass
class Decision:
    action: int
    base_action: int  # the base policy's greedy choice among the feasible actions
    q_values: np.ndarray
    explored: bool = False
    shaped: Shaped | None = None  # overlays: the shaped distribution
    shielded: bool = False  # shields: a shield changed the action
    via: str = ""  # what made the action differ from the base's: overlays, forbid or alternative:<what>

    @property
    def changed(self) -> bool:
        return self.action != self.base_action


def _greedy(q: np.ndarray, mask: np.ndarray) -> int:
    return int(np.argmax(np.where(mask, q, -np.inf)))


def _explore(mask: np.ndarray, rng: np.random.Generator) -> int:
    choices = np.flatnonzero(mask)
    return int(choices[rng.integers(choices.size)])


class BaseAgent:
    name = "base"

    def __init__(self, model: DQN):
        self.model = model

    def decide(
        self, obs: Any, feasible: np.ndarray, rng: np.random.Generator, epsilon: float = 0.0
    ) -> Decision:
        q = self.model.q_values(obs)
        base = _greedy(q, feasible)
        if epsilon > 0.0 and rng.random() < epsilon:
            return Decision(_explore(feasible, rng), base, q, explored=True)
        return Decision(base, base, q)


class OverlayAgent(BaseAgent):
    """The overlay stack shapes π(·|s) = softmax(Q/T) on every decision; the agent takes the most
    probable action of π̂ (exploring, it samples uniformly among the actions π̂ still allows)."""

    name = "overlay"

    def __init__(self, model: DQN, stack: OverlayStack, temperature: float = 1.0):
        super().__init__(model)
        self.stack = stack
        self.policy = OverlayPolicy(stack, "q_values", temperature)

    def decide(
        self, obs: Any, feasible: np.ndarray, rng: np.random.Generator, epsilon: float = 0.0
    ) -> Decision:
        q = self.model.q_values(obs)
        shaped = self.policy.distribution(obs, q, feasible)
        base = _greedy(q, feasible)
        if epsilon > 0.0 and rng.random() < epsilon:
            return Decision(_explore(shaped.probs > 0, rng), base, q, explored=True, shaped=shaped)
        return Decision(shaped.greedy(), base, q, shaped=shaped, via="overlays")


class ShieldAgent(BaseAgent):
    """Forbid shields remove actions before the policy chooses; alternative shields replace the
    chosen action after; refinement shields take over with their sequence."""

    name = "shield"

    def __init__(self, model: DQN, shields: ShieldSet):
        super().__init__(model)
        self.shields = shields

    def decide(
        self, obs: Any, feasible: np.ndarray, rng: np.random.Generator, epsilon: float = 0.0
    ) -> Decision:
        q = self.model.q_values(obs)
        base = _greedy(q, feasible)
        allowed = self.shields.allowed(obs, feasible)
        explored = epsilon > 0.0 and rng.random() < epsilon
        chosen = _explore(allowed, rng) if explored else _greedy(q, allowed)
        substituted = self.shields.substitute(chosen, feasible)
        action = self.shields.refine(substituted, feasible)
        via = "refinement" if action != substituted else ""
        if substituted != chosen:
            via = f"alternative:{self.shields.category(chosen, substituted)}"
        elif chosen != base:
            via = "forbid"
        return Decision(action, base, q, explored=explored, shielded=action != base, via=via)

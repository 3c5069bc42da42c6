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
from tmo.suggestions import Suggester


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
    asked = rejected = 0  # questions the agent asked the person, and those refused (SuggestingAgent)

    def __init__(self, model: DQN):
        self.model = model

    def observe(self, obs: Any, info: dict[str, Any]) -> None:
        """What became of the step the agent just took from `obs` (the environment's info)."""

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


class SuggestingAgent(OverlayAgent):
    """An overlay agent that also proposes rules from the person's corrections (tmo.suggestions),
    as the session does: after every step it records the step as a correction (the robot's choice
    and the one the person wanted, in the state where the robot chose) or as accepted, and once a
    candidate explains enough corrections and changes no accepted action it asks the person about
    it, one question at a time. `answer(kind, rule)` is the person's reply: yes adds the rule to the
    stack (it acts from the next decision on), no refuses it for the rest of the session. The
    session is the agent's life: one meal, over every episode the agent plays. Transfers are added
    in the session's form for the person's transfers (replace)."""

    name = "suggest"

    def __init__(
        self, model: DQN, stack: OverlayStack, answer, min_evidence: int = 2, transfer_mode: str = "replace"
    ):
        super().__init__(model, stack)
        self.answer, self.transfer_mode = answer, transfer_mode
        self.suggester = Suggester(stack.domain, min_evidence)
        self.in_force = [str(e.overlay) for e in stack.entries]
        self.refused: set[str] = set()
        self.asked = self.rejected = 0  # questions over the agent's life
        self.accepted_rules: list[str] = []
        self._may_ask = False

    def observe(self, obs: Any, info: dict[str, Any]) -> None:
        """The step just taken from `obs` and what became of it (the environment's info)."""
        if info["forced"]:
            return  # the person's own correction, recorded as wanted with the robot's step before
        if info["correction"] is not None:
            self.suggester.correction(obs, info["chosen"], info["correction"])
            self._may_ask = True
        elif info["judgement"] == "correct":
            self.suggester.accepted(obs, info["performed"])
        # An accepted step only adds to what candidates would change: a candidate can become
        # worth asking only with a new correction, or once an answer has settled the evidence.
        candidate = self.suggester.best(self.in_force, self.refused) if self._may_ask else None
        if candidate is None:
            self._may_ask = False
            return
        self.asked += 1
        if self.answer(candidate.kind, candidate.rule):
            mode = self.transfer_mode if candidate.kind == "transfer" else None
            self.stack.add(candidate.kind, candidate.rule, transfer_mode=mode)
            self.in_force.append(candidate.spec)
            self.accepted_rules.append(candidate.spec)
        else:
            self.refused.add(candidate.spec)
            self.rejected += 1
        self.suggester.settle(candidate)

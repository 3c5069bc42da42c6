"""The action-shielding baseline of van Waveren et al., as the paper adapts it (§4.2.1).

- A forbid shield blocks actions from being considered by the policy while a condition holds.
- An alternative shield re-parameterizes the policy's chosen action: a → a′ (any argument, not
  just the item, as the paper extends it).
- A refinement shield falls back to a predefined sequence of actions when the policy chooses a
  trigger action. Implemented, and left out of the simulations as the paper does: it would hand
  over the whole answer.

Shielded training reinforces only the action performed, the substitute a′, never the policy's a.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tmo.logic.ast import Const, Rule
from tmo.logic.parser import parse_rule


@dataclass(frozen=True)
class ForbidShield:
    condition: str  # a state formula, e.g. "no_completed_dish(s)"
    actions: frozenset[int]
    description: str = ""


@dataclass(frozen=True)
class AlternativeShield:
    source: int
    target: int
    category: str = "item"  # what it re-parameterizes, for reports: e.g. pastry, liquid, support


@dataclass(frozen=True)
class RefinementShield:
    trigger: int
    sequence: tuple[int, ...]


@dataclass
class ShieldSet:
    domain: Any
    forbid: list[ForbidShield] = field(default_factory=list)
    alternatives: list[AlternativeShield] = field(default_factory=list)
    refinements: list[RefinementShield] = field(default_factory=list)

    def __post_init__(self) -> None:
        self._conditions = [
            self.domain.compile(Rule(post=Const(True), pre=parse_rule(f.condition).post)).pre
            for f in self.forbid
        ]
        self._substitute = {s.source: s.target for s in self.alternatives}
        self._category = {(s.source, s.target): s.category for s in self.alternatives}
        self._refine = {r.trigger: r.sequence for r in self.refinements}
        self._queue: list[int] = []

    def __len__(self) -> int:
        return len(self.forbid) + len(self.alternatives) + len(self.refinements)

    def allowed(self, state: Any, feasible: np.ndarray) -> np.ndarray:
        """The feasible actions no active forbid shield blocks (all feasible ones if none is left)."""
        mask = feasible.copy()
        for shield, condition in zip(self.forbid, self._conditions, strict=True):
            if condition(state) > 0.0:
                mask[list(shield.actions)] = False
        return mask if mask.any() else feasible

    def substitute(self, action: int, feasible: np.ndarray) -> int:
        """Apply an alternative shield to the chosen action, if one fits and a′ is feasible."""
        target = self._substitute.get(action)
        return target if target is not None and feasible[target] else action

    def category(self, source: int, target: int) -> str:
        return self._category.get((source, target), "item")

    def refine(self, action: int, feasible: np.ndarray) -> int:
        """Refinement shields: a chosen trigger starts its sequence, followed step by step."""
        if not self._queue and action in self._refine:
            self._queue = list(self._refine[action])
        while self._queue:
            nxt = self._queue.pop(0)
            if feasible[nxt]:
                return nxt
        return action

    def describe(self) -> list[str]:
        names = [str(a) for a in self.domain.actions]
        lines = [
            f"forbid while {f.condition}: {', '.join(sorted(names[i] for i in f.actions))}"
            for f in self.forbid
        ]
        lines += [f"alternative: {names[s.source]} → {names[s.target]}" for s in self.alternatives]
        lines += [
            f"refine: {names[r.trigger]} → {' → '.join(names[i] for i in r.sequence)}"
            for r in self.refinements
        ]
        return lines

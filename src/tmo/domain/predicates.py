"""Grounded predicates: a name, a kind, and the classifier that gives its degrees in [0, 1].

Action and relational predicates are evaluated once, when they are added to a domain, into a
vector or matrix — or, for a relation given by a key, into groups: one group id per action, two
different actions related when their ids are equal (O(A), never the A×A matrix). State and
state-action predicates are evaluated per state; a batch classifier can be given so that a batch
of states costs one call.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tmo.errors import PredicateValueError
from tmo.logic.grounding import PredicateKind

_ONE_BITS = np.float64(1.0).view(np.uint64)
_UNSIGNED_MAX = np.maximum.reduce


@dataclass(eq=False)
class Predicate:
    name: str
    kind: PredicateKind
    doc: str = ""
    values: np.ndarray | None = None  # ACTION: (A,), RELATION: (A, A), read-only; None when keyed
    groups: np.ndarray | None = None  # a RELATION by key: (A,) group ids, read-only
    fn: Callable[[Any], Any] | None = None  # STATE: state -> degree; STATE_ACTION: state -> (A,)
    batch_fn: Callable[[Sequence[Any]], Any] | None = None
    n_actions: int = 0
    # STATE: the degree for one state; STATE_ACTION: the (A,) vector for one state.
    # Bound once, since it runs on every decision.
    at: Callable[[Any], Any] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self.at = self._state_degree if self.kind is PredicateKind.STATE else self._state_action_vector
        self._vector_shape = (self.n_actions,)

    @property
    def keyed(self) -> bool:
        """A relation given by a key: kept as groups, never as a matrix."""
        return self.groups is not None

    def matrix(self) -> np.ndarray:
        """A relation's A×A matrix [a1, a2]; for a keyed relation built on demand (A² memory:
        for small domains, tests and the Prolog backend; the engine never asks for it)."""
        if self.values is not None or self.groups is None:
            return self.values
        related = self.groups[:, None] == self.groups[None, :]
        np.fill_diagonal(related, False)
        return related.astype(float)

    def related_pairs(self) -> np.ndarray:
        """The (i, j) index pairs with a positive degree, shape (N, 2), i ≠ j for a keyed one;
        O(N) for a keyed relation (no matrix)."""
        if self.groups is None:
            return np.argwhere(self.values > 0)
        order = np.argsort(self.groups, kind="stable")
        _, starts, sizes = np.unique(self.groups[order], return_index=True, return_counts=True)
        pairs = [
            (int(i), int(j))
            for start, size in zip(starts[sizes > 1], sizes[sizes > 1], strict=True)
            for i in order[start : start + size]
            for j in order[start : start + size]
            if i != j
        ]
        return np.array(sorted(pairs), dtype=int).reshape(-1, 2)

    def over(self, states: Sequence[Any]) -> np.ndarray:
        n = len(states)
        if self.kind is PredicateKind.STATE:
            if self.batch_fn is None:
                return np.fromiter((self._state_degree(s) for s in states), dtype=float, count=n)
            return self._checked(np.asarray(self.batch_fn(states), dtype=float), (n,))
        if self.batch_fn is None:
            return (
                np.stack([self._state_action_vector(s) for s in states])
                if n
                else np.zeros((0, self.n_actions))
            )
        return self._checked(np.asarray(self.batch_fn(states), dtype=float), (n, self.n_actions))

    def _state_degree(self, state: Any) -> float:
        value = self.fn(state)
        kind = type(value)
        if kind is bool or kind is np.bool_:
            return 1.0 if value else 0.0
        try:
            degree = float(value)
        except (TypeError, ValueError):
            raise PredicateValueError(
                f"state predicate {self.name}(s) returned {value!r}, not a degree in [0, 1]"
            ) from None
        if not 0.0 <= degree <= 1.0:  # also false for NaN
            raise PredicateValueError(f"state predicate {self.name}(s) returned {degree!r}, outside [0, 1]")
        return degree

    def _state_action_vector(self, state: Any) -> np.ndarray:
        values = self.fn(state)
        if type(values) is not np.ndarray or values.dtype != np.float64:
            values = np.asarray(values, dtype=float)
        # Every decision passes here, so the range check is one reduction: read as unsigned
        # integers, the floats in [+0, 1] are exactly those whose bits are at most 1.0's (IEEE
        # orders non-negative floats like their bits; NaN, infinities, negatives and −0.0 are
        # all above). −0.0, a valid 0, takes the slower exact check below.
        if values.shape == self._vector_shape and _UNSIGNED_MAX(values.view(np.uint64)) <= _ONE_BITS:
            return values
        return self._checked(values, (self.n_actions,))

    def _checked(self, values: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
        if values.shape != shape:
            raise PredicateValueError(
                f"predicate {self.name}{self.kind.signature} returned shape {values.shape}, expected {shape}"
            )
        if values.size and not (values.min() >= 0.0 and values.max() <= 1.0):  # NaN fails both
            bad = ~((values >= 0.0) & (values <= 1.0))
            raise PredicateValueError(
                f"predicate {self.name}{self.kind.signature} returned {float(values[bad][0])!r}, outside [0, 1]"
            )
        return values

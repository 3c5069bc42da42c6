"""What the compiler needs from a domain: predicates by name, with their kind and values.

The logic layer knows predicates only as names with a kind (which variables they take);
a domain (tmo.domain) supplies the classifiers behind them.
"""

from __future__ import annotations

from collections.abc import Sequence
from enum import Enum
from typing import Any, Protocol

import numpy as np


class PredicateKind(Enum):
    """Which variables a predicate takes."""

    STATE = "state"  # c(s): a degree per state
    ACTION = "action"  # c(a): a degree per action, computed once
    RELATION = "relation"  # c(a1, a2): an A×A matrix, computed once
    STATE_ACTION = "state_action"  # c(s, a): a degree per action, per state

    @property
    def signature(self) -> str:
        return {
            PredicateKind.STATE: "(s)",
            PredicateKind.ACTION: "(a)",
            PredicateKind.RELATION: "(a1, a2)",
            PredicateKind.STATE_ACTION: "(s, a)",
        }[self]


class GroundedPredicate(Protocol):
    name: str
    kind: PredicateKind

    # ACTION predicates: a read-only (A,) vector. RELATION predicates: a read-only (A, A) matrix.
    values: np.ndarray | None

    # STATE predicates: a float degree; STATE_ACTION predicates: an (A,) vector.
    def at(self, state: Any) -> Any: ...

    # STATE predicates: a (B,) vector; STATE_ACTION predicates: a (B, A) matrix.
    def over(self, states: Sequence[Any]) -> np.ndarray: ...


class Grounding(Protocol):
    """A domain as the compiler sees it."""

    @property
    def n_actions(self) -> int: ...

    def predicate(self, name: str) -> GroundedPredicate | None: ...

    def predicate_names(self) -> list[str]: ...

"""A transfer's l_post(a1, a2) over relations by key, held without its A×A matrix.

A relation given by a key relates two different actions with the same key; the domain keeps it
as one group id per action. A postcondition made of such relations, action predicates, state
predicates and state-action predicates depends on a pair (a1, a2), a1 ≠ a2, only through

- the target's class: the degrees of the predicates the rule reads of a1 (its target side),
- the source's class: the same for a2,
- the pattern: for each relation by key i, whether a1 and a2 share its group (bit i),

so l_post(a1, a2) = table[target_class[a1], source_class[a2], pattern(a1, a2)]: a table of
(target classes × source classes × 2^m) degrees and three O(A) index arrays. The table is folded
by the walk of expr.py from the same degrees as the matrix would be, so every entry equals the
matrix's to the bit (`PairDegrees.dense()` builds that matrix, for small domains and tests).

A side that reads a state-action predicate has one class per action (its degrees change with the
state). A rule with a relation given as a matrix is compiled as a matrix (compiled.py): the user
gave A² degrees.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tmo.logic.ast import SOURCE, TARGET, Formula, Pred, predicates_of
from tmo.logic.expr import Expr, compile_formula
from tmo.logic.grounding import Grounding, PredicateKind

MAX_KEYED = 6  # relations by key in one rule: 2^6 patterns
TABLE_ENTRIES_PER_ACTION = 64  # a larger table (soft degrees of many values on both sides): a matrix


@dataclass(frozen=True, slots=True)
class PairDegrees:
    """l_post(a1, a2) = table[target_class[a1], source_class[a2], pattern(a1, a2)] for a1 ≠ a2."""

    table: np.ndarray  # (Dt, Ds, 2^m)
    target_class: np.ndarray  # (A,) int
    source_class: np.ndarray  # (A,) int
    groups: tuple[np.ndarray, ...]  # m arrays of (A,) group ids: bit i of the pattern

    @property
    def n_actions(self) -> int:
        return self.target_class.shape[0]

    def pattern(self, targets: np.ndarray, sources: np.ndarray) -> np.ndarray:
        """The pattern of each pair (targets[k], sources[k]): bit i when they share group i."""
        pattern = np.zeros(np.broadcast_shapes(targets.shape, sources.shape), dtype=np.intp)
        for bit, groups in enumerate(self.groups):
            pattern |= (groups[targets] == groups[sources]).astype(np.intp) << bit
        return pattern

    def degrees(self, targets: np.ndarray, sources: np.ndarray) -> np.ndarray:
        """l_post of the pairs (targets[k], sources[k]), which must differ."""
        return self.table[
            self.target_class[targets], self.source_class[sources], self.pattern(targets, sources)
        ]

    def dense(self) -> np.ndarray:
        """The A×A matrix [a1, a2] the rule compiled over all actions gives (A² memory)."""
        n = self.n_actions
        rows, columns = np.arange(n)[:, None], np.arange(n)[None, :]
        pattern = self.pattern(rows, columns)
        np.fill_diagonal(pattern, 0)  # a relation by key never relates an action to itself
        return self.table[self.target_class[:, None], self.source_class[None, :], pattern]


def keyed_relations(post: Formula, grounding: Grounding) -> list[str] | None:
    """The relations by key that `post` relates a1 and a2 with, in order of first mention; None
    when it also reads a relation given as a matrix (or too many by key): compile it as a matrix."""
    names: list[str] = []
    for pred in predicates_of(post):
        grounded = grounding.predicate(pred.name)
        if grounded is None or grounded.kind is not PredicateKind.RELATION:
            continue
        if len(set(pred.args)) == 1:  # c(a1, a1): its diagonal, a predicate of one action
            if getattr(grounded, "groups", None) is None:
                return None
            continue
        if getattr(grounded, "groups", None) is None:
            return None
        if grounded.name not in names:
            names.append(grounded.name)
    return names if len(names) <= MAX_KEYED else None


class PairForm:
    """A relational postcondition compiled into a table over classes of actions (see above)."""

    def __init__(self, post: Formula, grounding: Grounding, relations: Sequence[str]):
        self.n_actions = n = int(grounding.n_actions)
        self.relations = tuple(relations)
        self.groups = tuple(np.asarray(grounding.predicate(r).groups) for r in self.relations)
        preds = predicates_of(post)
        target = _Side(n, [p for p in preds if _side(p, grounding) == TARGET], grounding)
        source = _Side(n, [p for p in preds if _side(p, grounding) == SOURCE], grounding)
        self.target, self.source = target, source
        patterns = 1 << len(self.relations)
        self.shape = (target.classes, source.classes, patterns)
        self.fits = target.classes * source.classes * patterns <= max(1 << 16, TABLE_ENTRIES_PER_ACTION * n)
        if not self.fits:
            return
        bits = {
            name: ((np.arange(patterns) >> i) & 1).astype(float).reshape(1, 1, -1)
            for i, name in enumerate(self.relations)
        }
        expr = compile_formula(post, lambda pred: self._leaf(pred, grounding, bits))
        self._expr = expr
        self.state_leaves = expr.state_leaves
        self.keyable = not expr.has_state_action
        self.constant: PairDegrees | None = None
        if expr.const is not None:
            self.constant = self._degrees(np.broadcast_to(np.asarray(expr.const, dtype=float), self.shape))

    @property
    def depends_on_state(self) -> bool:
        return self.constant is None

    def at(self, state: Any) -> PairDegrees:
        if self.constant is not None:
            return self.constant
        table = np.broadcast_to(np.asarray(self._expr.one(state), dtype=float), self.shape)
        return self._degrees(table)

    def _degrees(self, table: np.ndarray) -> PairDegrees:
        source_class = self.source.index
        if self.source.per_action:  # one class per action: merge the sources that look alike
            columns = np.ascontiguousarray(table.transpose(1, 0, 2).reshape(self.n_actions, -1))
            _, first, source_class = np.unique(
                columns.view(np.uint64), axis=0, return_index=True, return_inverse=True
            )
            table = table[:, first, :]
            source_class = source_class.reshape(-1)
        table = np.array(table, dtype=float)  # contiguous, and its own
        table.setflags(write=False)
        return PairDegrees(table, self.target.index, source_class, self.groups)

    def _leaf(self, pred: Pred, grounding: Grounding, bits: dict[str, np.ndarray]) -> Expr:
        grounded = grounding.predicate(pred.name)
        kind = grounded.kind
        if kind is PredicateKind.STATE:
            return Expr(None, grounded.at, lambda ss: grounded.over(ss).reshape(-1, 1, 1, 1), (grounded,))
        if kind is PredicateKind.RELATION and len(set(pred.args)) == 2:
            return Expr.constant(bits[grounded.name])
        side = self.target if _side(pred, grounding) == TARGET else self.source
        shape = (-1, 1, 1) if side is self.target else (1, -1, 1)
        if kind is PredicateKind.STATE_ACTION:
            n = self.n_actions
            many_shape = (n, 1, 1) if side is self.target else (1, n, 1)
            return Expr(
                None,
                lambda s: grounded.at(s).reshape(shape),
                lambda ss: grounded.over(ss).reshape((len(ss), *many_shape)),
                has_state_action=True,
            )
        return Expr.constant(side.values(pred.name).reshape(shape))


def _side(pred: Pred, grounding: Grounding) -> str | None:
    """Which action a predicate of one action reads: TARGET (a1) or SOURCE (a2); None otherwise."""
    kind = grounding.predicate(pred.name).kind
    if kind is PredicateKind.STATE:
        return None
    if kind is PredicateKind.RELATION:
        return pred.args[0] if len(set(pred.args)) == 1 else None
    return pred.args[-1]


class _Side:
    """The predicates a rule reads of one action (a1 or a2), and the classes they cut it into:
    actions with the same degrees, bit for bit, on all of them. A side that reads a state-action
    predicate has one class per action."""

    def __init__(self, n: int, preds: list[Pred], grounding: Grounding):
        self.per_action = any(grounding.predicate(p.name).kind is PredicateKind.STATE_ACTION for p in preds)
        constant = [p for p in preds if grounding.predicate(p.name).kind is not PredicateKind.STATE_ACTION]
        names = list(dict.fromkeys(p.name for p in constant))
        columns = np.zeros((n, len(names)))
        for k, name in enumerate(names):
            grounded = grounding.predicate(name)
            if grounded.kind is PredicateKind.RELATION:
                if grounded.values is not None:  # pragma: no cover - keyed_relations refuses these
                    columns[:, k] = np.diagonal(grounded.values)
                # a relation by key never relates an action to itself: its diagonal is 0
            else:
                columns[:, k] = grounded.values
        self._column = {name: k for k, name in enumerate(names)}
        if self.per_action:
            self.index = np.arange(n)
            self._values = columns
        elif names:
            _, first, index = np.unique(
                np.ascontiguousarray(columns).view(np.uint64), axis=0, return_index=True, return_inverse=True
            )
            self.index = index.reshape(-1)
            self._values = columns[first]
        else:
            self.index = np.zeros(n, dtype=np.intp)
            self._values = columns[:1]
        self.index.setflags(write=False)
        self.classes = self._values.shape[0]

    def values(self, name: str) -> np.ndarray:
        """A predicate's degree in each class of this side."""
        return np.ascontiguousarray(self._values[:, self._column[name]])

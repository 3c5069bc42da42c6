"""A rule compiled once against a domain into vectorized evaluators.

`l_pre(s)` is a scalar per state. `l_post(s, ·)` is a vector over all actions, or an A×A matrix
(target a1 × source a2) for relational rules. Everything that does not depend on the state is
computed here, once: a postcondition made of action predicates is a constant array and costs
nothing per decision.

A relational postcondition whose relations are all given by key is held factored instead
(pairs.py: a small table over classes of actions, O(A)); `pairs(state)` gives it, and `post(state)`
builds its matrix only when asked (small domains, tests, references).

Axes: a rule's postcondition has rank 1 (over a1) or 2 (over a1, a2). For one state a value has
that rank's shape, broadcastable: (A,) or (A, 1)/(1, A)/(A, A). Over a batch of B states a leading
axis of length B comes first, and numpy's broadcasting from the right lines everything up.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from tmo.errors import RuleCompileError, UnknownPredicateError
from tmo.logic.ast import (
    ACTION_VARIABLES,
    SOURCE,
    STATE,
    TARGET,
    Pred,
    Rule,
    check_size,
    predicates_of,
    variables_of,
)
from tmo.logic.expr import Expr, compile_formula
from tmo.logic.grounding import Grounding, PredicateKind
from tmo.logic.pairs import PairDegrees, PairForm, keyed_relations
from tmo.logic.printer import format_formula

_VARIABLE_HELP = "variables are s (the state), a or a1 (the action being shaped), a2 (a transfer's source)"


class CompiledRule:
    """`pre(state)`, `post(state)` and their batch forms for one rule on one domain."""

    def __init__(self, rule: Rule, grounding: Grounding):
        self.rule = rule
        self.n_actions = int(grounding.n_actions)
        check_size(rule)  # first: every check after it walks the tree by recursion
        self.rank = 2 if rule.relational else 1
        _check_variables(rule)
        for pred in predicates_of(rule.pre) + predicates_of(rule.post):
            _grounded(pred, grounding)  # unknown names, arities and argument kinds, in order
        pre = _compile(rule.pre, grounding, 0) if rule.pre is not None else Expr.constant(1.0)
        self._full_shape = (self.n_actions,) * self.rank

        self.pre_const: float | None = None if pre.const is None else float(pre.const)
        if pre.const is None:
            self.pre: Callable[[Any], float] = pre.one
            self._pre_many = pre.many
        else:
            value = self.pre_const
            self.pre = lambda _state: value

        # A relational postcondition over relations by key: factored, never a matrix.
        self.factored: PairForm | None = None
        if self.rank == 2:
            relations = keyed_relations(rule.post, grounding)
            if relations is not None:
                form = PairForm(rule.post, grounding, relations)
                self.factored = form if form.fits else None
        self.post_const: np.ndarray | None = None
        if self.factored is not None:
            self._post_varies = self.factored.depends_on_state
            self._post_leaves = self.factored.state_leaves
            self._post_keyable = self.factored.keyable
            return
        post = _compile(rule.post, grounding, self.rank)
        if post.const is not None:
            self.post_const = _frozen(np.broadcast_to(np.asarray(post.const, dtype=float), self._full_shape))
        self._post_varies = post.const is None
        self._post = post
        self._post_leaves = post.state_leaves
        self._post_keyable = not post.has_state_action
        if post.const is None and self.rank == 1 and post.has_state_action:
            # A state-action predicate gives (A,) in every state, so the formula does too: bind its
            # evaluator as l_post itself (this runs on every decision, for every such overlay).
            self.post: Callable[[Any], np.ndarray] = post.one

    @property
    def post_depends_on_state(self) -> bool:
        return self._post_varies

    def pre_many(self, states: Sequence[Any]) -> np.ndarray:
        """l_pre for each of B states: shape (B,)."""
        if self.pre_const is not None:
            return np.full(len(states), self.pre_const)
        return np.asarray(self._pre_many(states), dtype=float).reshape(len(states))

    def post(self, state: Any) -> np.ndarray:
        """l_post for one state: (A,), or (A, A) indexed [target a1, source a2] (for a factored
        rule built from its table: A² memory, for small domains; the engine reads `pairs`)."""
        if self.post_const is not None:
            return self.post_const
        if self.factored is not None:
            return self.factored.at(state).dense()
        value = self._post.one(state)
        if type(value) is np.ndarray and value.shape == self._full_shape:
            return value  # the common case; broadcast_to alone costs more than a product
        return np.broadcast_to(value, self._full_shape)

    def pairs(self, state: Any) -> PairDegrees | np.ndarray:
        """A relational l_post for one state as the engine reads it: factored (PairDegrees) when
        every relation it reads is given by key, else the (A, A) matrix."""
        return self.factored.at(state) if self.factored is not None else self.post(state)

    def post_many(self, states: Sequence[Any]) -> np.ndarray:
        """l_post for each of B states: (B, A) or (B, A, A)."""
        shape = (len(states), *self._full_shape)
        if self.post_const is not None:
            return np.broadcast_to(self.post_const, shape)
        if self.factored is not None:
            return np.stack([self.post(s) for s in states]) if states else np.zeros(shape)
        return np.broadcast_to(self._post.many(states), shape)

    def post_key(self, state: Any) -> tuple[float, ...] | None:
        """A key such that equal keys mean equal postconditions; None when there is no such key.

        The postcondition depends on the state only through its state predicates, so their
        degrees are the key. A state-action predicate varies by action, so it has no key.
        """
        if not self._post_keyable:
            return None
        return tuple(leaf.at(state) for leaf in self._post_leaves)


def _check_variables(rule: Rule) -> None:
    for pred in predicates_of(rule.pre) + predicates_of(rule.post):
        for arg in pred.args:
            if arg not in (STATE, *ACTION_VARIABLES):
                raise RuleCompileError(
                    f"unknown variable {arg!r} in {_show(pred)}{_where(pred)}; {_VARIABLE_HELP}"
                )
    if rule.pre is not None:
        actions = variables_of(rule.pre) - {STATE}
        if actions:
            raise RuleCompileError(
                f"the precondition {format_formula(rule.pre)} mentions the action variable "
                f"{'/'.join(sorted('a' if v == TARGET else v for v in actions))}; "
                "a precondition may depend only on the state s"
            )


def _compile(node, grounding: Grounding, rank: int) -> Expr:
    return compile_formula(node, lambda pred: _leaf(pred, grounding, rank))


def _grounded(pred: Pred, grounding: Grounding):
    """The predicate a rule names, checked: it exists, and takes these arguments."""
    grounded = grounding.predicate(pred.name)
    if grounded is None:
        names = grounding.predicate_names()
        suggestions = difflib.get_close_matches(pred.name, names, n=3, cutoff=0.6)
        raise UnknownPredicateError(pred.name, suggestions, _where(pred))
    kind = grounded.kind
    expected = {
        PredicateKind.STATE: 1,
        PredicateKind.ACTION: 1,
        PredicateKind.RELATION: 2,
        PredicateKind.STATE_ACTION: 2,
    }[kind]
    if len(pred.args) != expected:
        raise RuleCompileError(
            f"{pred.name}{kind.signature} is {_article(kind)} predicate and takes {expected} "
            f"argument{'s' if expected > 1 else ''}; {_show(pred)}{_where(pred)} has {len(pred.args)}"
        )
    if kind is PredicateKind.STATE:
        _expect(pred, kind, 0, (STATE,))
    elif kind in (PredicateKind.ACTION, PredicateKind.RELATION):
        _expect(pred, kind, 0, ACTION_VARIABLES)
        if kind is PredicateKind.RELATION:
            _expect(pred, kind, 1, ACTION_VARIABLES)
    else:
        _expect(pred, kind, 0, (STATE,))
        _expect(pred, kind, 1, ACTION_VARIABLES)
    return grounded


def _leaf(pred: Pred, grounding: Grounding, rank: int) -> Expr:
    grounded = _grounded(pred, grounding)
    kind = grounded.kind
    if kind is PredicateKind.STATE:
        return Expr(None, grounded.at, lambda ss: grounded.over(ss).reshape((-1,) + (1,) * rank), (grounded,))
    if kind is PredicateKind.ACTION:
        return Expr.constant(_place(grounded.values, pred.args[0], rank))
    if kind is PredicateKind.RELATION:
        matrix = grounded.values if getattr(grounded, "groups", None) is None else grounded.matrix()
        return Expr.constant(_relation(matrix, pred.args, rank))
    one_shape = _shape_for(pred.args[1], rank)
    many_shape = tuple(grounding.n_actions if d == -1 else d for d in one_shape)
    return Expr(
        None,
        grounded.at if rank == 1 else lambda s: grounded.at(s).reshape(one_shape),  # (A,) already
        lambda ss: grounded.over(ss).reshape((len(ss), *many_shape)),
        has_state_action=True,
    )


def _expect(pred: Pred, kind: PredicateKind, position: int, allowed: tuple[str, ...]) -> None:
    arg = pred.args[position]
    if arg not in allowed:
        wanted = "the state s" if allowed == (STATE,) else "an action variable (a, a1 or a2)"
        raise RuleCompileError(
            f"{pred.name}{kind.signature} is {_article(kind)} predicate: argument {position + 1} must be "
            f"{wanted}, got {arg!r} in {_show(pred)}{_where(pred)}"
        )


def _shape_for(var: str, rank: int) -> tuple[int, ...]:
    if rank == 1:
        return (-1,)
    return (-1, 1) if var == TARGET else (1, -1)


def _place(vector: np.ndarray, var: str, rank: int) -> np.ndarray:
    if rank == 1 and var == SOURCE:  # pragma: no cover - a rank-1 rule has no a2 by definition
        raise RuleCompileError("a2 appears in a rule that is not relational")
    return vector.reshape(_shape_for(var, rank))


def _relation(matrix: np.ndarray, args: tuple[str, ...], rank: int) -> np.ndarray:
    first, second = args
    if first == second:  # c(a1, a1): the diagonal, a predicate of one action
        return _place(np.diagonal(matrix).copy(), first, rank)
    return matrix if first == TARGET else matrix.T


def _frozen(array: np.ndarray) -> np.ndarray:
    array = np.array(array, dtype=float)
    array.setflags(write=False)
    return array


def _article(kind: PredicateKind) -> str:
    return f"{'an' if kind is PredicateKind.ACTION else 'a'} {kind.value.replace('_', '-')}"


def _show(pred: Pred) -> str:
    return f"{pred.name}({', '.join(pred.args)})"


def _where(pred: Pred) -> str:
    return f" (line {pred.line}, column {pred.column})" if pred.line else ""

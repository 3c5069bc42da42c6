"""A formula compiled into evaluators, with every part that does not depend on the state folded
into a constant — the one place where the order of the fuzzy operations is decided.

`compile_formula(node, leaf)` walks a formula; `leaf(pred)` gives each predicate's compiled form
(a constant array, or evaluators for one state and for a batch). The action-space compiler
(compiled.py: leaves over all actions) and the factored one for relations by key (pairs.py:
leaves over classes of actions) share this walk, so that a degree computed either way goes
through the same floating-point operations in the same order and comes out the same to the bit.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tmo.logic.ast import And, Const, Formula, Implies, Not, Pred
from tmo.logic.fuzzy import f_and, f_implies, f_not, f_or
from tmo.logic.grounding import GroundedPredicate


@dataclass(slots=True)
class Expr:
    """A compiled subformula: a constant, or evaluators for one state and for a batch."""

    const: Any  # float or ndarray when the subformula does not depend on the state, else None
    one: Callable[[Any], Any] | None
    many: Callable[[Sequence[Any]], np.ndarray] | None
    state_leaves: tuple[GroundedPredicate, ...] = ()
    has_state_action: bool = False

    @staticmethod
    def constant(value: Any) -> Expr:
        return Expr(value, None, None)


def compile_formula(node: Formula, leaf: Callable[[Pred], Expr]) -> Expr:
    if isinstance(node, Const):
        return Expr.constant(1.0 if node.value else 0.0)
    if isinstance(node, Pred):
        return leaf(node)
    if isinstance(node, Not):
        return _unary(f_not, compile_formula(node.child, leaf))
    if isinstance(node, Implies):
        left = compile_formula(node.antecedent, leaf)
        right = compile_formula(node.consequent, leaf)
        return _combine(f_implies, [left, right], ordered=True)
    op = f_and if isinstance(node, And) else f_or
    return _combine(op, [compile_formula(child, leaf) for child in node.children])


def _unary(op: Callable, inner: Expr) -> Expr:
    if inner.const is not None:
        return Expr.constant(op(inner.const))
    one, many = inner.one, inner.many
    return Expr(
        None, lambda s: op(one(s)), lambda ss: op(many(ss)), inner.state_leaves, inner.has_state_action
    )


def _combine(op: Callable, parts: list[Expr], ordered: bool = False) -> Expr:
    """Fold an associative connective; constant operands are folded at compile time."""
    if not ordered:
        consts = [p.const for p in parts if p.const is not None]
        varying = [p for p in parts if p.const is None]
        if consts:
            folded = consts[0]
            for value in consts[1:]:
                folded = op(folded, value)
            if not varying:
                return Expr.constant(folded)
            parts = [*varying, Expr.constant(folded)]
    elif all(p.const is not None for p in parts):
        return Expr.constant(op(parts[0].const, parts[1].const))

    ones = [p.one if p.const is None else _constant_fn(p.const) for p in parts]
    manys = [p.many if p.const is None else _constant_fn(p.const) for p in parts]

    if len(parts) == 2 and parts[0].const is None and parts[1].const is not None:
        # one varying operand and the folded constants, as in `slow(s, a) ∧ by_carry(a)`: one
        # call per decision instead of a loop over evaluators
        varying_one, folded_value = parts[0].one, parts[1].const

        def one(state: Any) -> Any:
            return op(varying_one(state), folded_value)
    else:

        def one(state: Any) -> Any:
            value = ones[0](state)
            for f in ones[1:]:
                value = op(value, f(state))
            return value

    def many(states: Sequence[Any]) -> np.ndarray:
        value = manys[0](states)
        for f in manys[1:]:
            value = op(value, f(states))
        return value

    leaves = tuple(dict.fromkeys(leaf for p in parts for leaf in p.state_leaves))
    return Expr(None, one, many, leaves, any(p.has_state_action for p in parts))


def _constant_fn(value: Any) -> Callable[[Any], Any]:
    return lambda _states: value

"""The syntax tree of a rule: formulas over predicates applied to variables.

Nodes are immutable and compare structurally. And/Or are n-ary and flatten on construction,
so a rule has one canonical tree and printing it parses back to an equal tree.
"""

from __future__ import annotations

from dataclasses import dataclass, field

STATE = "s"
TARGET = "a1"  # the action being shaped; written `a` in rules that have no `a2`
SOURCE = "a2"  # the second action of a relational predicate (a transfer's source a_j)
ACTION_VARIABLES = (TARGET, SOURCE)
VARIABLES = (STATE, TARGET, SOURCE)

# Spellings accepted for the canonical variables: the paper writes a, a_i, a_j, a1, a2.
VARIABLE_ALIASES = {
    "s": STATE,
    "s_t": STATE,
    "a": TARGET,
    "a1": TARGET,
    "a_i": TARGET,
    "ai": TARGET,
    "a2": SOURCE,
    "a_j": SOURCE,
    "aj": SOURCE,
}


def canonical_variable(name: str) -> str:
    """The canonical name of a variable spelling; unknown names are kept for the compiler to reject."""
    return VARIABLE_ALIASES.get(name, name)


@dataclass(frozen=True, slots=True)
class Const:
    value: bool


@dataclass(frozen=True, slots=True)
class Pred:
    name: str
    args: tuple[str, ...]
    line: int = field(default=0, compare=False)
    column: int = field(default=0, compare=False)


@dataclass(frozen=True, slots=True)
class Not:
    child: Formula


@dataclass(frozen=True, slots=True)
class And:
    children: tuple[Formula, ...]


@dataclass(frozen=True, slots=True)
class Or:
    children: tuple[Formula, ...]


@dataclass(frozen=True, slots=True)
class Implies:
    antecedent: Formula
    consequent: Formula


Formula = Const | Pred | Not | And | Or | Implies


def conj(*items: Formula) -> Formula:
    """n-ary conjunction, flattening nested conjunctions."""
    return _flat(And, items)


def disj(*items: Formula) -> Formula:
    """n-ary disjunction, flattening nested disjunctions."""
    return _flat(Or, items)


def _flat(kind: type, items: tuple[Formula, ...]) -> Formula:
    flat: list[Formula] = []
    for item in items:
        flat.extend(item.children if isinstance(item, kind) else (item,))
    if not flat:
        raise ValueError(f"{kind.__name__} needs at least one operand")
    return flat[0] if len(flat) == 1 else kind(tuple(flat))


@dataclass(frozen=True, slots=True)
class Rule:
    """IF pre THEN post. `pre is None` means the rule has no precondition (l_pre = 1)."""

    post: Formula
    pre: Formula | None = None

    @property
    def relational(self) -> bool:
        """True when the postcondition relates two actions (mentions a2): a transfer rule."""
        return SOURCE in variables_of(self.post)

    def __str__(self) -> str:
        from tmo.logic.printer import format_rule

        return format_rule(self)


def predicates_of(formula: Formula | None) -> list[Pred]:
    """Every predicate application in a formula, left to right."""
    if formula is None or isinstance(formula, Const):
        return []
    if isinstance(formula, Pred):
        return [formula]
    if isinstance(formula, Not):
        return predicates_of(formula.child)
    if isinstance(formula, Implies):
        return predicates_of(formula.antecedent) + predicates_of(formula.consequent)
    return [p for child in formula.children for p in predicates_of(child)]


def variables_of(formula: Formula | None) -> set[str]:
    return {arg for pred in predicates_of(formula) for arg in pred.args}

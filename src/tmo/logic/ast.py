"""The syntax tree of a rule: formulas over predicates applied to variables.

Nodes are immutable and compare structurally. And/Or are n-ary and flatten on construction,
so a rule has one canonical tree and printing it parses back to an equal tree.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from tmo.errors import RuleTooLargeError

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


# Limits on one rule, the same on every backend (docs/rules.md): far beyond any rule a person
# writes, and low enough that no evaluator (numpy, Prolog, the printer) runs out of stack.
MAX_DEPTH = 64  # connectives (¬ ∧ ∨ →) on the longest path from the top of a formula to a predicate
MAX_SIZE = 1024  # predicates and constants in a rule, pre- and postcondition together


def check_size(rule: Rule) -> None:
    """Refuse a rule beyond MAX_DEPTH or MAX_SIZE, with a message saying which and by how much.
    Walks the tree with a stack of its own, so even a rule far too deep is measured, not crashed on."""
    size, deepest = 0, 0
    pending: list[tuple[Formula, int]] = [(f, 0) for f in (rule.pre, rule.post) if f is not None]
    while pending:
        formula, depth = pending.pop()
        if isinstance(formula, Pred | Const):
            size += 1
            continue
        depth += 1
        deepest = max(deepest, depth)
        if deepest > MAX_DEPTH:
            raise too_deep()
        if isinstance(formula, Not):
            pending.append((formula.child, depth))
        elif isinstance(formula, Implies):
            pending.extend(((formula.antecedent, depth), (formula.consequent, depth)))
        else:
            pending.extend((child, depth) for child in formula.children)
    if size > MAX_SIZE:
        raise RuleTooLargeError(
            f"the rule has {size} predicates and constants, more than the {MAX_SIZE} a rule may have; "
            "split it into several rules, or name part of it as a predicate of its own"
        )


def too_deep() -> RuleTooLargeError:
    return RuleTooLargeError(
        f"the rule is nested more than {MAX_DEPTH} connectives deep (¬ ∧ ∨ →); split it into "
        "several rules, or name part of it as a predicate of its own"
    )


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

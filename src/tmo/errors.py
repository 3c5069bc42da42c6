"""Every error tmo raises on bad input. Each message names the offending input."""

from __future__ import annotations

from collections.abc import Sequence


class TmoError(Exception):
    """Base class of tmo's own errors."""


class RuleSyntaxError(TmoError, ValueError):
    """A rule's text does not parse. Carries the line, column and what was expected there."""

    def __init__(self, text: str, line: int, column: int, expected: Sequence[str], found: str):
        self.text = text
        self.line = line
        self.column = column
        self.expected = tuple(expected)
        self.found = found
        lines = text.splitlines() or [""]
        source = lines[line - 1] if 0 < line <= len(lines) else ""
        caret = " " * max(column - 1, 0) + "^"
        wanted = ", ".join(self.expected) if self.expected else "nothing more"
        super().__init__(
            f"rule syntax error at line {line}, column {column}: found {found}, "
            f"expected {wanted}\n    {source}\n    {caret}"
        )


class UnknownPredicateError(TmoError, KeyError):
    """A rule names a predicate the domain does not define."""

    def __init__(self, name: str, suggestions: Sequence[str], where: str = ""):
        self.name = name
        self.suggestions = tuple(suggestions)
        hint = (
            f"; did you mean {', '.join(self.suggestions)}?"
            if self.suggestions
            else "; the domain defines no predicate with a similar name"
        )
        super().__init__(f"unknown predicate {name!r}{where}{hint}")

    def __str__(self) -> str:  # KeyError would quote the message
        return str(self.args[0])


class RuleCompileError(TmoError, ValueError):
    """A rule parses but cannot be grounded: wrong arity, unknown variable, misplaced variable."""


class RuleTooLargeError(RuleCompileError):
    """A rule nested deeper, or with more predicates, than tmo.logic.ast's documented limits."""


class OverlayError(TmoError, ValueError):
    """An overlay cannot be built from this kind and rule, or cannot be found in a stack."""


class DomainError(TmoError, ValueError):
    """A domain definition is inconsistent: duplicate names, degrees outside [0, 1], bad shapes."""


class PredicateValueError(TmoError, ValueError):
    """A predicate's classifier returned something that is not a degree in [0, 1]."""


class PolicyInputError(TmoError, ValueError):
    """Q-values, logits, probabilities or a mask given to tmo are unusable (NaN, wrong length…)."""


class ConflictError(TmoError, RuntimeError):
    """The overlays leave no action with positive probability and the policy is to raise."""

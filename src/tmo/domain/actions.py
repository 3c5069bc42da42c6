"""Action terms: the printable form of an enumerated action, e.g. `pour(milk, pan, do)`."""

from __future__ import annotations

import re
from dataclasses import dataclass

from tmo.errors import DomainError

_TERM = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*(?:\(\s*(.*?)\s*\))?\s*$")
_ARG = re.compile(r"^[A-Za-z0-9_.\-]+$")


@dataclass(frozen=True, slots=True)
class ActionTerm:
    """A functor with constant arguments. Two terms are the same action when they print the same."""

    functor: str
    args: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", self.functor):
            raise DomainError(f"an action's functor must be a name, got {self.functor!r}")
        for arg in self.args:
            if not isinstance(arg, str) or not _ARG.fullmatch(arg):
                raise DomainError(f"action argument {arg!r} of {self.functor} must be a plain constant")

    @classmethod
    def parse(cls, text: str) -> ActionTerm:
        match = _TERM.match(text)
        if match is None:
            raise DomainError(f"not an action term: {text!r} (expected e.g. 'pour(milk, pan, do)')")
        functor, inside = match.groups()
        args = tuple(a.strip() for a in inside.split(",")) if inside else ()
        return cls(functor, args)

    def replace(self, position: int, value: str) -> ActionTerm:
        """The same action with argument `position` set to `value`."""
        args = list(self.args)
        args[position] = value
        return ActionTerm(self.functor, tuple(args))

    def __str__(self) -> str:
        return f"{self.functor}({', '.join(self.args)})" if self.args else self.functor


def as_term(action: ActionTerm | str) -> ActionTerm:
    return action if isinstance(action, ActionTerm) else ActionTerm.parse(action)

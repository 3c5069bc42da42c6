"""A domain: an enumerated action set and the named predicates over its states and actions."""

from __future__ import annotations

import difflib
from collections.abc import Callable, Hashable, Iterable, Mapping, Sequence
from typing import Any

import numpy as np

from tmo.domain.actions import ActionTerm, as_term
from tmo.domain.predicates import Predicate
from tmo.errors import DomainError
from tmo.logic.ast import Rule
from tmo.logic.compiled import CompiledRule
from tmo.logic.grounding import PredicateKind
from tmo.logic.parser import parse_rule

Degree = float | bool


class Domain:
    """Actions are fixed at construction; predicates are added, never replaced.

    >>> d = Domain("toy", ["go(left)", "go(right)", "wait"])
    >>> _ = d.add_action_predicate("moving", lambda a: a.functor == "go")
    >>> d.compile("moving(a)").post(None).tolist()
    [1.0, 1.0, 0.0]
    """

    def __init__(self, name: str, actions: Iterable[ActionTerm | str]):
        self.name = name
        self.actions: tuple[ActionTerm, ...] = tuple(as_term(a) for a in actions)
        if not self.actions:
            raise DomainError(f"domain {name!r} has no actions")
        self._index: dict[str, int] = {}
        for i, action in enumerate(self.actions):
            key = str(action)
            if key in self._index:
                raise DomainError(f"domain {name!r} lists action {key} twice")
            self._index[key] = i
        self._predicates: dict[str, Predicate] = {}
        self._aliases: dict[str, str] = {}

    @classmethod
    def from_space(cls, space: Any, names: Sequence[str] | None = None, name: str = "env") -> Domain:
        """A domain over a Gymnasium `Discrete` space's actions, in the space's order (action
        `space.start + i` is the domain's action i). `names` default to `action_<n>`; see
        `from_env` for the env's own action meanings."""
        if not (hasattr(space, "n") and hasattr(space, "contains") and np.ndim(space.n) == 0):
            raise DomainError(
                f"a domain is built from a Discrete action space; {space!r} is not one "
                "(a MultiDiscrete or Box space has no enumerated actions)"
            )
        count, start = int(space.n), int(getattr(space, "start", 0))
        if names is None:
            names = [f"action_{start + i}" for i in range(count)]
        names = [_action_name(n) for n in names]
        if len(names) != count:
            raise DomainError(f"{len(names)} action names for a space of {count} actions")
        return cls(name, names)

    @classmethod
    def from_env(cls, env: Any, names: Sequence[str] | None = None) -> Domain:
        """`from_space(env.action_space)`, named after the env (its spec id), with the env's own
        action meanings as names where it has them (`get_action_meanings()`, as Atari's)."""
        unwrapped = getattr(env, "unwrapped", env)
        if names is None and hasattr(unwrapped, "get_action_meanings"):
            names = list(unwrapped.get_action_meanings())
        spec = getattr(env, "spec", None)
        return cls.from_space(
            env.action_space, names, name=getattr(spec, "id", None) or type(unwrapped).__name__
        )

    # -- actions -------------------------------------------------------------------------

    @property
    def n_actions(self) -> int:
        return len(self.actions)

    def index(self, action: ActionTerm | str) -> int:
        key = str(as_term(action))
        try:
            return self._index[key]
        except KeyError:
            close = difflib.get_close_matches(key, list(self._index), n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise DomainError(f"domain {self.name!r} has no action {key}{hint}") from None

    def action_mask(self, actions: Iterable[ActionTerm | str]) -> np.ndarray:
        """A Boolean vector over all actions, true for the given ones."""
        mask = np.zeros(self.n_actions, dtype=bool)
        for action in actions:
            mask[self.index(action)] = True
        return mask

    # -- predicates ----------------------------------------------------------------------

    @property
    def predicates(self) -> Mapping[str, Predicate]:
        return dict(self._predicates)

    def predicate(self, name: str) -> Predicate | None:
        return self._predicates.get(self._aliases.get(name, name))

    def predicate_names(self) -> list[str]:
        return sorted([*self._predicates, *self._aliases])

    def add_state_predicate(
        self,
        name: str,
        fn: Callable[[Any], Degree],
        *,
        batch: Callable[[Sequence[Any]], Any] | None = None,
        doc: str = "",
    ) -> Predicate:
        """c(s): `fn(state)` gives a degree; `batch(states)` optionally gives all B degrees at once."""
        return self._add(Predicate(name, PredicateKind.STATE, doc, fn=fn, batch_fn=batch))

    def add_state_action_predicate(
        self,
        name: str,
        fn: Callable[[Any], Sequence[float]],
        *,
        batch: Callable[[Sequence[Any]], Any] | None = None,
        doc: str = "",
    ) -> Predicate:
        """c(s, a): `fn(state)` gives a degree for every action, shape (A,)."""
        predicate = Predicate(
            name, PredicateKind.STATE_ACTION, doc, fn=fn, batch_fn=batch, n_actions=self.n_actions
        )
        return self._add(predicate)

    def add_action_predicate(
        self, name: str, fn: Callable[[ActionTerm], Degree] | Iterable[ActionTerm | str], *, doc: str = ""
    ) -> Predicate:
        """c(a): a classifier `fn(action) -> degree`, or the set of actions for which it is true."""
        if callable(fn):
            values = [self._degree(name, fn(a), a) for a in self.actions]
            vector = np.array(values, dtype=float)
        else:
            vector = self.action_mask(fn).astype(float)
        return self._add(Predicate(name, PredicateKind.ACTION, doc, values=_read_only(vector)))

    def add_relation(
        self,
        name: str,
        fn: Callable[[ActionTerm, ActionTerm], Degree] | None = None,
        *,
        matrix: np.ndarray | None = None,
        doc: str = "",
    ) -> Predicate:
        """c(a1, a2): a classifier over pairs of actions, or its A×A matrix [a1, a2] directly."""
        if (fn is None) == (matrix is None):
            raise DomainError(f"relation {name!r}: give exactly one of fn or matrix")
        if matrix is None:
            matrix = np.array(
                [[self._degree(name, fn(a1, a2), a1, a2) for a2 in self.actions] for a1 in self.actions],
                dtype=float,
            )
        matrix = np.asarray(matrix, dtype=float)
        if matrix.shape != (self.n_actions, self.n_actions):
            raise DomainError(
                f"relation {name!r}: matrix has shape {matrix.shape}, expected {(self.n_actions,) * 2}"
            )
        bad = ~((matrix >= 0.0) & (matrix <= 1.0))
        if bad.any():
            i, j = np.argwhere(bad)[0]
            raise DomainError(
                f"relation {name}({self.actions[i]}, {self.actions[j]}) is {float(matrix[i, j])!r}, outside [0, 1]"
            )
        return self._add(Predicate(name, PredicateKind.RELATION, doc, values=_read_only(matrix)))

    def add_relation_by_key(
        self, name: str, key: Callable[[ActionTerm], Hashable], *, doc: str = ""
    ) -> Predicate:
        """c(a1, a2) true when two different actions have the same key, in O(A) calls and O(A)
        memory: kept as one group id per action, never as an A×A matrix, and evaluated by groups
        (docs/overlays.md, "How it stays fast").

        For "the same action but for its support type", key an action by the action with that
        argument blanked out.
        """
        ids: dict[Hashable, int] = {}
        groups = np.array([ids.setdefault(key(a), len(ids)) for a in self.actions], dtype=np.intp)
        groups.setflags(write=False)
        return self._add(Predicate(name, PredicateKind.RELATION, doc, groups=groups))

    def alias(self, alias: str, name: str) -> None:
        """Let rules say `alias` for the predicate `name` (e.g. the paper's two spellings of one)."""
        if name not in self._predicates:
            raise DomainError(f"cannot alias {alias!r} to unknown predicate {name!r}")
        if alias in self._predicates or alias in self._aliases:
            raise DomainError(f"predicate name {alias!r} is already defined in domain {self.name!r}")
        self._aliases[alias] = name

    # -- rules ---------------------------------------------------------------------------

    def compile(self, rule: Rule | str) -> CompiledRule:
        return CompiledRule(parse_rule(rule) if isinstance(rule, str) else rule, self)

    # -- helpers -------------------------------------------------------------------------

    def _add(self, predicate: Predicate) -> Predicate:
        name = predicate.name
        if not name.isidentifier() or name.lower() in {"if", "then", "and", "or", "not", "true", "false"}:
            raise DomainError(f"predicate name {name!r} is not usable in rules")
        if name in self._predicates or name in self._aliases:
            raise DomainError(f"predicate {name!r} is already defined in domain {self.name!r}")
        self._predicates[name] = predicate
        return predicate

    @staticmethod
    def _degree(name: str, value: Any, *actions: ActionTerm) -> float:
        try:
            degree = float(value)
        except (TypeError, ValueError):
            degree = float("nan")
        if not 0.0 <= degree <= 1.0:
            where = ", ".join(str(a) for a in actions)
            raise DomainError(f"predicate {name}({where}) is {value!r}, not a degree in [0, 1]")
        return degree

    def __repr__(self) -> str:
        return f"Domain({self.name!r}, {self.n_actions} actions, {len(self._predicates)} predicates)"


def _read_only(array: np.ndarray) -> np.ndarray:
    array = np.array(array, dtype=float)
    array.setflags(write=False)
    return array


def _action_name(name: str) -> str:
    """An action's name as a term: "UPRIGHT" -> upright, "Pick up" -> pick_up."""
    text = str(name).strip()
    if "(" in text:
        return text
    cleaned = "".join(c if c.isalnum() else "_" for c in text.lower()).strip("_")
    if not cleaned or not (cleaned[0].isalpha() or cleaned[0] == "_"):
        cleaned = f"action_{cleaned}"
    return cleaned

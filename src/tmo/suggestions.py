"""Rules the robot proposes: overlays induced from the person's corrections.

A correction is a state, the action the robot took (or was about to take) and the one the person
wanted instead; an accepted action is one the person let stand. From these, over the domain's own
predicates, the suggester proposes rules in the rule language:

- prohibit P(a): the rejected actions have the property P and the wanted ones lack it;
- permit P(a): the wanted actions have P and the rejected ones lack it;
- transfer R(a1, a2) ∧ Q(a1) [∧ P(a1)]: the wanted action is the rejected one's twin by the
  relation R ("the same step, the other way") with the property Q (say rather than do), for
  the steps with P where that is needed;

each under a precondition C(s) or ¬C(s) from a state predicate where that separates the cases
(the rule would otherwise have changed an accepted action). A candidate *explains* the
corrections it would have made unnecessary and *changes* the accepted actions it would have
overruled (and the wanted actions it would forbid). Candidates are ranked by explains (more),
changes (fewer), no condition before one, the weaker kind first (a prohibit before a transfer
before a permit, which allows nothing else), then the fewest actions touched (the most specific
property), and a candidate
that repeats or contradicts a rule in force is never proposed.

What it cannot learn: a property no predicate names (the person's reason may be one the domain
has no word for), and a condition no state predicate gives. It reads degrees ≥ 0.5 as true.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tmo.logic.grounding import PredicateKind

TRUE = 0.5
KIND_ORDER = {"prohibit": 0, "transfer": 1, "permit": 2}  # the weaker form first, on a tie


@dataclass(frozen=True)
class Candidate:
    kind: str  # prohibit, permit or transfer
    rule: str  # in the rule language
    property: str  # the action predicate it is about
    condition: str | None  # "C" or "¬C": the state predicate it holds under, if any
    explains: int
    changes: int
    touched: int  # how many actions the property holds of
    cases: tuple[int, ...] = ()  # the corrections it explains, by their place in the evidence

    @property
    def spec(self) -> str:
        return f"{self.kind}: {self.rule}"

    def key(self) -> tuple:
        return (-self.explains, self.changes, self.condition is not None, KIND_ORDER[self.kind], self.touched)


@dataclass(frozen=True)
class _Case:
    state: Any
    taken: int
    wanted: int | None  # None: accepted


class Suggester:
    """Collects a session's corrections and accepted actions, and proposes rules over `domain`."""

    def __init__(self, domain: Any, min_evidence: int = 2):
        if min_evidence < 1:
            raise ValueError(f"min_evidence is at least 1, got {min_evidence!r}")
        self.domain, self.min_evidence = domain, min_evidence
        self.cases: list[_Case] = []
        predicates = domain.predicates.values()
        self._actions = {
            p.name: np.asarray(p.values, dtype=float) >= TRUE
            for p in predicates
            if p.kind is PredicateKind.ACTION and p.values is not None
        }
        self._states = [p for p in predicates if p.kind is PredicateKind.STATE]
        self._relations = [p for p in predicates if p.kind is PredicateKind.RELATION]

    # -- evidence --------------------------------------------------------------------------------

    def correction(self, state: Any, taken: int, wanted: int) -> None:
        if taken != wanted:
            self.cases.append(_Case(state, int(taken), int(wanted)))

    def accepted(self, state: Any, action: int) -> None:
        self.cases.append(_Case(state, int(action), None))

    @property
    def corrections(self) -> int:
        return sum(c.wanted is not None for c in self.cases)

    def settle(self, candidate: Candidate) -> None:
        """The person answered about `candidate`: the corrections it explains are accounted for,
        and count for no other candidate (yes or no, they have been asked about)."""
        used = set(candidate.cases)
        self.cases = [c for k, c in enumerate(self.cases) if k not in used]

    # -- candidates ------------------------------------------------------------------------------

    def candidates(self, in_force: Iterable[str] = (), refused: Iterable[str] = ()) -> list[Candidate]:
        """Every candidate that explains at least one correction, best first; never one that
        repeats or contradicts a rule in force (`in_force`: "kind: rule" specs) or was refused."""
        if not self.corrections:
            return []
        in_force, refused = list(in_force), set(refused)
        found: dict[str, Candidate] = {}
        conditions = self._conditions()
        for make in (self._prohibits, self._permits, self._transfers):
            for candidate in make(conditions):
                if candidate.explains and candidate.spec not in refused and not _clashes(candidate, in_force):
                    best = found.get(candidate.spec)
                    if best is None or candidate.key() < best.key():
                        found[candidate.spec] = candidate
        return sorted(found.values(), key=Candidate.key)

    def best(self, in_force: Iterable[str] = (), refused: Iterable[str] = ()) -> Candidate | None:
        """The best candidate if it explains at least `min_evidence` corrections and changes no
        accepted action; else None."""
        for candidate in self.candidates(in_force, refused):
            if candidate.explains >= self.min_evidence and candidate.changes == 0:
                return candidate
        return None

    def _conditions(self) -> list[tuple[str | None, np.ndarray]]:
        """None (always), and each state predicate and its negation, as a mask over the cases."""
        out: list[tuple[str | None, np.ndarray]] = [(None, np.ones(len(self.cases), bool))]
        for predicate in self._states:
            holds = np.array([float(predicate.at(c.state)) >= TRUE for c in self.cases])
            if holds.all() or not holds.any():
                continue  # separates nothing here
            out += [(predicate.name, holds), (f"¬{predicate.name}", ~holds)]
        return out

    def _prohibits(self, conditions) -> Iterable[Candidate]:
        corrected = np.array([c.wanted is not None for c in self.cases])
        for name, has in self._actions.items():
            taken = np.array([has[c.taken] for c in self.cases])
            wanted = np.array([c.wanted is not None and has[c.wanted] for c in self.cases])
            for condition, holds in conditions:
                explained = holds & corrected & taken & ~wanted
                # it would have forbidden an accepted action, or the action the person wanted
                changes = (holds & ~corrected & taken).sum() + (holds & corrected & wanted).sum()
                yield from _candidate(
                    "prohibit", f"{name}(a)", name, condition, explained, changes, has.sum()
                )

    def _permits(self, conditions) -> Iterable[Candidate]:
        corrected = np.array([c.wanted is not None for c in self.cases])
        for name, has in self._actions.items():
            if has.all():
                continue  # a permit of everything permits nothing
            taken = np.array([has[c.taken] for c in self.cases])
            wanted = np.array([c.wanted is not None and has[c.wanted] for c in self.cases])
            for condition, holds in conditions:
                explained = holds & corrected & wanted & ~taken
                changes = (holds & ~corrected & ~taken).sum() + (holds & corrected & ~wanted).sum()
                yield from _candidate("permit", f"{name}(a)", name, condition, explained, changes, has.sum())

    def _transfers(self, conditions) -> Iterable[Candidate]:
        taken = np.array([c.taken for c in self.cases])
        wanted = np.array([-1 if c.wanted is None else c.wanted for c in self.cases])
        corrected = wanted >= 0
        rows = np.arange(len(self.cases))
        for relation in self._relations:
            twins = _twins(relation, self.domain.n_actions)[:, taken].T  # (cases, A): twins of each taken
            is_twin = corrected & twins[rows, np.maximum(wanted, 0)]
            for form, has in self._actions.items():  # the form asked for: say rather than do
                moved = is_twin & has[np.maximum(wanted, 0)] & ~has[taken]
                if not moved.any():
                    continue
                for part, within in [(None, None), *self._actions.items()]:
                    if within is not None and (within.all() or not within[wanted[moved]].all()):
                        continue
                    targets = twins & has & (True if within is None else within)  # what it would take instead
                    explained = corrected & targets[rows, np.maximum(wanted, 0)]
                    # it would have moved a step the person accepted, or moved a corrected one elsewhere
                    moves_other = targets.any(axis=1) & ~has[taken] & ~explained
                    post = f"{relation.name}(a1, a2) ∧ {form}(a1)" + (f" ∧ {part}(a1)" if part else "")
                    touched = has.sum() if within is None else (has & within).sum()
                    for condition, holds in conditions:
                        yield from _candidate(
                            "transfer",
                            post,
                            part or form,
                            condition,
                            holds & explained,
                            (holds & moves_other).sum(),
                            touched,
                        )


def _candidate(kind, post, name, condition, explained, changes, touched) -> Iterable[Candidate]:
    if explained.any():
        rule = post if condition is None else f"{condition}(s) → {post}"
        yield Candidate(
            kind, rule, name, condition, int(explained.sum()), int(changes), int(touched),
            tuple(int(k) for k in np.flatnonzero(explained)),
        )  # fmt: skip


def _twins(relation: Any, n: int) -> np.ndarray:
    """(A, A) bool: [a1, a2] where a1 is a2's twin by the relation."""
    if relation.values is not None:
        twins = np.asarray(relation.values, dtype=float) >= TRUE
    else:
        groups = np.asarray(relation.groups)
        twins = (groups[:, None] == groups[None, :]) & (groups[:, None] >= 0)
    return twins & ~np.eye(n, dtype=bool)


def _clashes(candidate: Candidate, in_force: Sequence[str]) -> bool:
    """Whether a rule in force already says it, or says the opposite of it."""
    opposite = {"prohibit": "permit", "permit": "prohibit"}.get(candidate.kind)
    mention = f"{candidate.property}(a"
    for spec in in_force:
        kind, _, rule = spec.partition(":")
        if kind.strip() in (candidate.kind, opposite) and mention in rule:  # the same rule, or its
            return True  # opposite, under any condition
    return False

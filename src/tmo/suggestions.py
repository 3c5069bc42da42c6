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
(the rule would otherwise have changed an accepted action), or scoped to the situation its
evidence comes from: a state predicate that held in every case it explains ("while no dish is
completed"). Evidence from one situation says nothing of the others — corrections made before
the first dish is done do not tell "never make oatmeal" from "not oatmeal yet" — so a scoped rule
is proposed before the same rule unscoped, and once corrections of the same kind come from
several situations no predicate holds in all of them and the rule is proposed unscoped. A
candidate *explains* the corrections it would have made unnecessary and *changes* the accepted
actions it would have overruled (and the wanted actions it would forbid). Candidates are ranked
by explains (more), changes (fewer), under a state predicate before under a negation before
unconditioned (the narrower reading of the same evidence; of several, the one that held in most
of the evidence: the longest-lasting situation),
the weaker kind first (a transfer, which only changes how a step is done, never which step;
then a prohibit; then a permit, which allows nothing else), then what it takes away (a prohibit
of the fewest actions, a permit of the most; a transfer of the most steps: who does the steps of
a situation is one preference, not one per step). A permit, which forbids every action without its property, waits until the person has also
let at least `min_evidence` actions with the property stand under its condition. A candidate
that repeats a rule in force (the same rule under the same
condition) or contradicts one (a prohibit and a permit of the same property, transfers between
the same twins in opposite directions, a prohibit of every step a transfer moves to, under
conditions that have held together) is never proposed.

What it cannot learn: a property no predicate names (the person's reason may be one the domain
has no word for), and a condition no state predicate gives. It reads degrees ≥ 0.5 as true.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from tmo.logic.grounding import PredicateKind

TRUE = 0.5
KIND_ORDER = {"transfer": 0, "prohibit": 1, "permit": 2}  # the weaker form first, on a tie
_TRANSFER = re.compile(r"^(\w+)\(a1, a2\) ∧ (\w+)\(a1\)(?: ∧ (\w+)\(a1\))?$")
_PROPERTY = re.compile(r"^(\w+)\(a\)$")
_CONDITION = re.compile(r"^(¬?\w+)\(s\) → (.+)$")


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
    support: int = 0  # how many cases of the evidence its condition held in (all, unconditioned)
    kept: int = 0  # a permit: the accepted actions under its condition that have its property

    @property
    def spec(self) -> str:
        return f"{self.kind}: {self.rule}"

    def key(self) -> tuple:
        return (-self.explains, self.changes, self.scope, -self.support, KIND_ORDER[self.kind], self.reach)

    @property
    def reach(self) -> int:
        """What it takes away, fewest first: a prohibit the actions with its property, a permit
        those without it (the broadest permit is the weakest); a transfer is ranked broadest
        first, since it changes only how steps are done and who does a situation's steps is
        one preference, not one per step."""
        return self.touched if self.kind == "prohibit" else -self.touched

    @property
    def scope(self) -> int:
        """0 under a state predicate, 1 under a negation, 2 unconditioned: the narrower reading of
        the same evidence first."""
        return 2 if self.condition is None else 1 if self.condition.startswith("¬") else 0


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
        # the state predicates' truth in every state seen, kept past `settle`: which conditions
        # have held together
        self._seen: set[tuple[bool, ...]] = set()

    # -- evidence --------------------------------------------------------------------------------

    def correction(self, state: Any, taken: int, wanted: int) -> None:
        if taken != wanted:
            self.cases.append(_Case(state, int(taken), int(wanted)))
            self._see(state)

    def accepted(self, state: Any, action: int) -> None:
        self.cases.append(_Case(state, int(action), None))
        self._see(state)

    def _see(self, state: Any) -> None:
        self._seen.add(tuple(float(p.at(state)) >= TRUE for p in self._states))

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
        conditions = self._conditions(in_force)
        for make in (self._prohibits, self._permits, self._transfers):
            for candidate in make(conditions):
                if (
                    candidate.explains
                    and candidate.spec not in refused
                    and not self._clashes(candidate, in_force)
                ):
                    best = found.get(candidate.spec)
                    if best is None or candidate.key() < best.key():
                        found[candidate.spec] = candidate
        return sorted(found.values(), key=Candidate.key)

    def best(self, in_force: Iterable[str] = (), refused: Iterable[str] = ()) -> Candidate | None:
        """The best candidate if it explains at least `min_evidence` corrections and changes no
        accepted action; else None."""
        for candidate in self.candidates(in_force, refused):
            # a permit forbids everything without its property: corrections towards it do not
            # show that nothing else is wanted until the person has also let actions with it stand
            proven = candidate.kind != "permit" or candidate.kept >= self.min_evidence
            if candidate.explains >= self.min_evidence and candidate.changes == 0 and proven:
                return candidate
        return None

    def _conditions(self, in_force: Sequence[str] = ()) -> list[tuple[str | None, np.ndarray]]:
        """None (always), each state predicate that held somewhere in the evidence (a scope where
        it held throughout, a condition where it separates the cases), and its negation where it
        separates them or where a rule in force holds under it (the other situations, for the
        opposite rule), as a mask over the cases. A negation that merely held throughout is no
        situation: of the many things that are not the case, none is the reason."""
        conditioned = {_split(spec.partition(":")[2])[0] for spec in in_force}
        out: list[tuple[str | None, np.ndarray]] = [(None, np.ones(len(self.cases), bool))]
        for predicate in self._states:
            holds = np.array([float(predicate.at(c.state)) >= TRUE for c in self.cases])
            if holds.any():
                out.append((predicate.name, holds))
            if (holds.any() or predicate.name in conditioned) and not holds.all():
                out.append((f"¬{predicate.name}", ~holds))
        return out

    # -- what is in force ------------------------------------------------------------------------

    def _clashes(self, candidate: Candidate, in_force: Sequence[str]) -> bool:
        """Whether a rule in force already says it (the same rule under the same condition), or
        says the opposite of it under a condition that has held together with its own."""
        for spec in in_force:
            kind, _, rule = (part.strip() for part in spec.partition(":"))
            condition, post = _split(rule)
            if (
                kind == candidate.kind
                and condition == candidate.condition
                and post == _split(candidate.rule)[1]
            ):
                return True
            if not self._together(condition, candidate.condition):
                continue
            if {kind, candidate.kind} == {"prohibit", "permit"}:
                named = _PROPERTY.match(post)
                if named is None:  # a rule of another shape: by the property it mentions
                    if f"{candidate.property}(a" in post:
                        return True
                elif named.group(1) == candidate.property:
                    return True
            elif kind == candidate.kind == "transfer" and self._opposite(post, _split(candidate.rule)[1]):
                return True
            elif {kind, candidate.kind} == {"prohibit", "transfer"}:
                prohibit, transfer = (post, _split(candidate.rule)[1])[:: 1 if kind == "prohibit" else -1]
                if self._forbids_target(prohibit, transfer):
                    return True
        return False

    def _targets(self, transfer: str) -> np.ndarray | None:
        """The actions a transfer of the suggester's shape moves probability to."""
        match = _TRANSFER.match(transfer)
        if match is None or match.group(2) not in self._actions:
            return None
        within = self._actions.get(match.group(3)) if match.group(3) else None
        return self._actions[match.group(2)] & (True if within is None else within)

    def _forbids_target(self, prohibit: str, transfer: str) -> bool:
        """Whether a prohibit forbids every step a transfer moves probability to (the form it asks
        for: "the person does it" against "never the person")."""
        named, targets = _PROPERTY.match(prohibit), self._targets(transfer)
        if named is None or targets is None or named.group(1) not in self._actions:
            return False
        return bool(targets.any() and self._actions[named.group(1)][targets].all())

    def _together(self, first: str | None, second: str | None) -> bool:
        """Whether the two conditions (None: always) have held in one state the robot has seen."""
        if first is None or second is None:
            return True
        index = {p.name: k for k, p in enumerate(self._states)}

        def holds(seen: tuple[bool, ...], condition: str) -> bool:
            name = condition.lstrip("¬")
            if name not in index:
                return True  # a condition of no state predicate here: assume it can
            return seen[index[name]] != condition.startswith("¬")

        return any(holds(seen, first) and holds(seen, second) for seen in self._seen)

    def _opposite(self, first: str, second: str) -> bool:
        """Whether two transfers move some pair of twins in opposite directions."""
        a, b = _TRANSFER.match(first), _TRANSFER.match(second)
        if a is None or b is None:
            return False
        if a.group(1) != b.group(1) or a.group(2) == b.group(2):
            return False  # another relation, or the same direction
        relation = self.domain.predicates.get(a.group(1))
        if relation is None or any(g not in self._actions for g in (a.group(2), b.group(2))):
            return False
        twins = _twins(relation, self.domain.n_actions)
        return bool((twins & self._targets(first)[:, None] & self._targets(second)[None, :]).any())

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
                    "prohibit", f"{name}(a)", name, condition, holds, explained, changes, has.sum()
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
                for candidate in _candidate(
                    "permit", f"{name}(a)", name, condition, holds, explained, changes, has.sum()
                ):
                    yield replace(candidate, kept=int((holds & ~corrected & taken).sum()))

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
                            holds,
                            holds & explained,
                            (holds & moves_other).sum(),
                            touched,
                        )


def _candidate(kind, post, name, condition, holds, explained, changes, touched) -> Iterable[Candidate]:
    if explained.any():
        rule = post if condition is None else f"{condition}(s) → {post}"
        yield Candidate(
            kind, rule, name, condition, int(explained.sum()), int(changes), int(touched),
            tuple(int(k) for k in np.flatnonzero(explained)), int(holds.sum()),
        )  # fmt: skip


def _split(rule: str) -> tuple[str | None, str]:
    """A rule's condition literal (None: unconditioned) and its postcondition."""
    match = _CONDITION.match(rule.strip())
    return (match.group(1), match.group(2).strip()) if match else (None, rule.strip())


def _twins(relation: Any, n: int) -> np.ndarray:
    """(A, A) bool: [a1, a2] where a1 is a2's twin by the relation."""
    if relation.values is not None:
        twins = np.asarray(relation.values, dtype=float) >= TRUE
    else:
        groups = np.asarray(relation.groups)
        twins = (groups[:, None] == groups[None, :]) & (groups[:, None] >= 0)
    return twins & ~np.eye(n, dtype=bool)

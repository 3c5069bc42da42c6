"""OverlayStack: the overlays a person has given, applied together on every decision."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tmo.errors import ConflictError, OverlayError, PolicyInputError
from tmo.logic.ast import Rule
from tmo.logic.parser import parse_overlay_spec, parse_rule
from tmo.overlays.algorithm1 import compose, normalize, shape
from tmo.overlays.kinds import ConflictPolicy, OverlayKind, TransferMode
from tmo.overlays.masks import checked_mask
from tmo.overlays.overlay import Overlay
from tmo.overlays.trace import Step, Trace


@dataclass(frozen=True, slots=True)
class Entry:
    id: int
    overlay: Overlay

    @property
    def kind(self) -> OverlayKind:
        return self.overlay.kind

    def __str__(self) -> str:
        return f"[{self.id}] {self.overlay}"


@dataclass(slots=True)
class Shaped:
    """The shaped distribution π̂(·|s) for one state, and how it came about."""

    probs: np.ndarray
    log_weights: np.ndarray  # the base policy's log-weights, as given
    active: tuple[int, ...]  # ids of the overlays that acted (l_pre > τ), in application order
    dropped: tuple[int, ...] = ()  # ids left out in this state to resolve a conflict
    trace: Trace | None = None

    @property
    def base_probs(self) -> np.ndarray:
        return normalize(self.log_weights)

    @property
    def conflict(self) -> bool:
        return bool(self.dropped)

    def greedy(self) -> int:
        """The most probable action under the overlays (first on ties)."""
        return int(np.argmax(self.probs))

    def sample(self, rng: np.random.Generator) -> int:
        return int(rng.choice(self.probs.shape[0], p=self.probs))


@dataclass(slots=True)
class BatchShaped:
    probs: np.ndarray  # (B, A)
    overlay_ids: tuple[int, ...]  # the stack's overlays in application order
    active: np.ndarray  # (B, n_overlays) bool: which overlays acted in which state
    dropped: dict[int, tuple[int, ...]]  # row -> ids left out there to resolve a conflict


class OverlayStack:
    """Any number of overlays over one domain; each can be removed, restoring what was before.

    The base distribution is never modified: every decision starts again from it, so removing an
    overlay restores exactly the distribution the remaining ones give.
    """

    def __init__(
        self,
        domain: Any,
        *,
        tau: float = 0.0,
        transfer_mode: TransferMode | str = TransferMode.MOVE,
        conflicts: ConflictPolicy | str = ConflictPolicy.DROP_NEWEST,
        backend: str | Any = "compiled",
    ):
        """`backend`: "compiled" (numpy, the default), "prolog" (SWI-Prolog, a knowledge base of
        this stack's own), or an object with a compile(rule) method, such as a
        tmo.logic.prolog.backend.KnowledgeBase shared on purpose."""
        if not 0.0 <= float(tau) < 1.0:
            raise OverlayError(f"the threshold τ must be in [0, 1), got {tau!r}")
        self.domain = domain
        self.tau = float(tau)
        self.transfer_mode = TransferMode.parse(transfer_mode)
        self.conflicts = ConflictPolicy.parse(conflicts)
        self._entries: list[Entry] = []  # in the order they were added
        self._sorted: list[tuple[int, Overlay]] = []  # line 5: transfers first, else in order added
        self._next_id = 1
        self._shape = (domain.n_actions,)
        self.backend = backend if isinstance(backend, str) else type(backend).__name__
        self._compile = _compiler(domain, backend)
        self._resort()

    # -- the list O of Algorithm 1 ------------------------------------------------------

    def add(
        self,
        kind: OverlayKind | str | Overlay,
        rule: Rule | str | None = None,
        transfer_mode: TransferMode | str | None = None,
    ) -> int:
        """Add an overlay (lines 3–5); returns its id. `add(overlay)` or `add("permit", "…")`; a
        transfer takes the stack's transfer mode unless given its own."""
        if isinstance(kind, Overlay):
            if rule is not None:
                raise OverlayError("add(overlay) takes no rule: the overlay has one")
            overlay = kind
        else:
            if rule is None:
                raise OverlayError(f"add({kind!r}) needs a rule")
            parsed = parse_rule(rule) if isinstance(rule, str) else rule
            mode = self.transfer_mode if transfer_mode is None else TransferMode.parse(transfer_mode)
            overlay = Overlay(kind, self._compile(parsed), mode)
        if overlay.compiled.n_actions != self.domain.n_actions:
            raise OverlayError(
                f"overlay {overlay} was compiled for {overlay.compiled.n_actions} actions, "
                f"this stack's domain has {self.domain.n_actions}"
            )
        entry = Entry(self._next_id, overlay)
        self._next_id += 1
        self._entries.append(entry)
        self._resort()
        return entry.id

    def add_spec(self, spec: str) -> int:
        """Add from text with a kind prefix: `prohibit: dairy(a)`."""
        kind, rule = parse_overlay_spec(spec)
        if kind is None:
            raise OverlayError(
                f"say which kind of overlay: 'permit: …', 'prohibit: …' or 'transfer: …' ({spec!r})"
            )
        return self.add(kind, rule)

    def remove(self, overlay_id: int) -> Entry:
        for i, entry in enumerate(self._entries):
            if entry.id == overlay_id:
                del self._entries[i]
                self._resort()
                return entry
        known = ", ".join(str(e.id) for e in self._entries) or "none"
        raise OverlayError(f"no overlay with id {overlay_id!r} (the stack holds: {known})")

    def pop(self) -> Entry:
        """Remove the most recently added overlay ("forget the last rule")."""
        if not self._entries:
            raise OverlayError("the stack has no overlays to remove")
        return self.remove(self._entries[-1].id)

    def clear(self) -> None:
        self._entries.clear()
        self._resort()

    def get(self, overlay_id: int) -> Entry:
        for entry in self._entries:
            if entry.id == overlay_id:
                return entry
        raise OverlayError(f"no overlay with id {overlay_id!r}")

    @property
    def entries(self) -> tuple[Entry, ...]:
        return tuple(self._entries)

    def __len__(self) -> int:
        return len(self._entries)

    def __iter__(self) -> Iterator[Entry]:
        return iter(tuple(self._entries))

    def _resort(self) -> None:
        self._sorted = _in_order(self._entries)
        self._has_transfer = any(e.kind is OverlayKind.TRANSFER for e in self._entries)
        self._plans: dict[tuple, list | None] = {}

    # -- one decision -------------------------------------------------------------------

    def apply(
        self, state: Any, log_weights: np.ndarray, feasible: np.ndarray | None = None, trace: bool = False
    ) -> Shaped:
        """π̂(·|s) from the base policy's log-weights (−inf for infeasible actions)."""
        if log_weights.shape != self._shape:
            raise PolicyInputError(
                f"log-weights have shape {log_weights.shape}, but the domain {self.domain.name!r} has "
                f"{self._shape[0]} actions"
            )
        if feasible is not None and (type(feasible) is not np.ndarray or feasible.dtype != bool):
            feasible = checked_mask(feasible, self._shape)  # an int8 mask from Gymnasium, say
        top = log_weights.max()
        if not -math.inf < top < math.inf:  # NaN, +inf, or no feasible action at all
            _check_base(log_weights)
        weights = np.exp(log_weights - top)  # π(·|s) up to a constant factor
        steps: list[Step] | None = [] if trace else None
        if trace:
            shaped, active = shape(state, weights, self._sorted, self.tau, feasible, steps)
        else:
            active, plan = self._plan(state, feasible)
            shaped = weights
            if plan is None:  # a transfer's postcondition depends on the state: Algorithm 1 step by
                # step, over the overlays found active (their preconditions are not read again: a
                # second reading, from a noisy classifier say, cannot disagree with the first)
                for oid, overlay in self._sorted:
                    if oid in active:
                        shaped = overlay.effect(state, feasible).apply(shaped)
            else:
                effects, varying = plan
                for effect in effects:
                    shaped = effect.apply(shaped)
                for post, permit in varying:  # permits and prohibits read in this state: they commute
                    shaped = shaped * post(state) if permit else shaped * (1.0 - post(state))
        total = shaped.sum()
        dropped: tuple[int, ...] = ()
        if total > _UNDERFLOW:
            probs = shaped / total  # line 18 (with nothing active: the base distribution itself)
        else:
            # Everything (nearly) vanished: redo exactly in log space, where nothing underflows,
            # and only then decide whether the overlays really conflict.
            shaped, active, dropped, steps = self._exact(state, log_weights, feasible, trace)
            probs = normalize(shaped)
        record = None
        if steps is not None:
            record = Trace(normalize(log_weights), tuple(steps), dropped, probs)
        return Shaped(probs, log_weights, active if type(active) is tuple else tuple(active), dropped, record)

    def _plan(self, state: Any, feasible: np.ndarray | None) -> tuple[tuple[int, ...], tuple | None]:
        """The active overlays and their plan, cached per set of active overlays (and mask, when
        a transfer is among them): the composed effects of those whose postconditions are
        constant (see algorithm1.compose), and the permits and prohibits whose postconditions
        must be read in each state, applied after them (scales commute, and come after every
        transfer). None when an active transfer's postcondition depends on the state: no plan
        holds for it, and that too is remembered."""
        tau = self.tau
        active = tuple([oid for oid, overlay in self._sorted if overlay.pre(state) > tau])
        key = (active, feasible.tobytes() if self._has_transfer and feasible is not None else None)
        plan = self._plans.get(key, _UNSEEN)
        if plan is _UNSEEN:
            chosen = [overlay for oid, overlay in self._sorted if oid in active]
            varying = [o for o in chosen if o.compiled.post_depends_on_state]
            if any(o.kind is OverlayKind.TRANSFER for o in varying):
                plan = None
            else:
                constant = [o.effect(state, feasible) for o in chosen if not o.compiled.post_depends_on_state]
                # l_post and whether it scales π̂ by l_post (line 15) or by 1 − l_post (line 10)
                reads = tuple((o.compiled.post, o.kind is OverlayKind.PERMIT) for o in varying)
                plan = (compose(constant), reads)
            self._plans[key] = plan
            if len(self._plans) > _PLAN_CACHE:
                self._plans.pop(next(iter(self._plans)))
        return active, plan

    def _exact(self, state: Any, log_weights: np.ndarray, feasible: np.ndarray | None, trace: bool):
        steps: list[Step] | None = [] if trace else None
        shaped, active = shape(state, log_weights, self._sorted, self.tau, feasible, steps, log_space=True)
        if shaped.max() > -np.inf:
            return shaped, active, (), steps
        return self._resolve(state, log_weights, feasible, trace)

    def _resolve(self, state: Any, log_weights: np.ndarray, feasible: np.ndarray | None, trace: bool):
        """Conflict: the active overlays together leave no action possible."""
        if self.conflicts is ConflictPolicy.RAISE:
            names = "; ".join(str(e) for e in self._entries)
            raise ConflictError(f"the overlays leave no action possible in this state: {names}")
        by_age = self._entries if self.conflicts is ConflictPolicy.DROP_NEWEST else self._entries[::-1]
        admitted: list[Entry] = []
        dropped: list[int] = []
        for entry in by_age:
            candidate = _in_order([*admitted, entry])
            shaped, _ = shape(state, log_weights, candidate, self.tau, feasible, log_space=True)
            if shaped.max() > -np.inf:
                admitted.append(entry)
            else:
                dropped.append(entry.id)
        steps: list[Step] | None = [] if trace else None
        shaped, active = shape(
            state, log_weights, _in_order(admitted), self.tau, feasible, steps, log_space=True
        )
        return shaped, active, tuple(dropped), steps

    # -- many decisions at once -----------------------------------------------------------

    def apply_batch(
        self, states: Sequence[Any], log_weights: np.ndarray, feasible: np.ndarray | None = None
    ) -> BatchShaped:
        """π̂ for B states at once: `log_weights` and `feasible` are (B, A)."""
        if feasible is not None and (type(feasible) is not np.ndarray or feasible.dtype != bool):
            feasible = checked_mask(feasible, np.shape(log_weights))
        self._check_batch(states, log_weights, feasible)
        top = log_weights.max(axis=1, keepdims=True)
        broken = ~((top > -np.inf) & (top < np.inf))[:, 0]
        if broken.any():
            row = int(np.flatnonzero(broken)[0])
            try:
                _check_base(log_weights[row])
            except PolicyInputError as error:
                raise PolicyInputError(f"row {row}: {error}") from None
        shifted = np.subtract(log_weights, top, order="F")
        weights = clipped_exp(shifted, log_weights > -np.inf)
        return self.apply_batch_weights(states, weights, feasible, lambda b: log_weights[b])

    def apply_batch_weights(
        self,
        states: Sequence[Any],
        weights: np.ndarray,
        feasible: np.ndarray | None,
        exact_log_weights: Callable[[int], np.ndarray],
    ) -> BatchShaped:
        """The batch core: `weights` (B, A) ∝ π(·|s), modified in place; states whose weights
        vanish (underflow or conflict) are redone one by one from `exact_log_weights(b)`.
        Action-major (Fortran) `weights` make a transfer's column reads and writes contiguous."""
        n = len(states)
        active = np.zeros((n, len(self._sorted)), dtype=bool)
        constant_scales: list[int] = []  # columns of permits/prohibits with a constant l_post
        for column, (_, overlay) in enumerate(self._sorted):  # transfers first (line 5)
            rows = overlay.compiled.pre_many(states) > self.tau
            active[:, column] = rows
            if overlay.kind is not OverlayKind.TRANSFER and not overlay.compiled.post_depends_on_state:
                constant_scales.append(column)
            elif rows.any():
                overlay.apply_many(weights, states, rows, feasible)
        if constant_scales:
            self._scale_by_pattern(weights, active, constant_scales)
        total = weights.sum(axis=1, keepdims=True)
        ids = tuple(oid for oid, _ in self._sorted)
        vanished = ~(total[:, 0] > _UNDERFLOW)
        if not vanished.any():
            return BatchShaped(weights / total, ids, active, {})
        # Rare: underflow or a conflict in some states; those rows take the one-state path.
        probs = weights / np.where(vanished[:, None], 1.0, total)
        dropped: dict[int, tuple[int, ...]] = {}
        for b in np.flatnonzero(vanished):
            row_feasible = None if feasible is None else feasible[b]
            one = self.apply(states[b], exact_log_weights(int(b)), row_feasible)
            probs[b] = one.probs
            if one.dropped:
                dropped[int(b)] = one.dropped
            active[b] = [oid in one.active for oid in ids]
        return BatchShaped(probs, ids, active, dropped)

    def _check_batch(self, states: Sequence[Any], values: np.ndarray, feasible: np.ndarray | None) -> None:
        expected = (len(states), self.domain.n_actions)
        if values.shape != expected:
            raise PolicyInputError(
                f"the batch has shape {values.shape}, expected {expected} (states × actions)"
            )
        if feasible is not None and feasible.dtype != bool:
            raise PolicyInputError(
                f"the feasible-action mask must be Boolean here (checked_mask converts 0/1 integers), got {feasible.dtype}"
            )
        if feasible is not None and feasible.shape != expected:
            raise PolicyInputError(f"feasible mask has shape {feasible.shape}, expected {expected}")

    def _scale_by_pattern(self, weights: np.ndarray, active: np.ndarray, columns: list[int]) -> None:
        """All constant permits and prohibits at once, in place. They commute, so a state needs
        only the product of the scales of those active in it; states share few such patterns."""
        overlays = [self._sorted[c][1] for c in columns]
        if len(columns) > 62:  # too many for a bit pattern in an int64: one by one
            for column, overlay in zip(columns, overlays, strict=True):
                overlay.apply_many(weights, None, active[:, column], None)
            return
        codes = active[:, columns] @ (1 << np.arange(len(columns), dtype=np.int64))
        patterns, which = np.unique(codes, return_inverse=True)
        table = np.ones((patterns.size, weights.shape[1]))
        for bit, overlay in enumerate(overlays):
            on = (patterns >> bit) & 1 == 1
            table[on] *= overlay.effect(None).scale
        weights *= table.T[:, which].T  # gathered action-major, like `weights`

    def __repr__(self) -> str:
        return f"OverlayStack({len(self)} overlays, τ={self.tau}, transfers {self.transfer_mode.value})"


_UNSEEN = object()  # a plan-cache miss (None is a remembered "no plan")
_PLAN_CACHE = 1024  # composed effects kept per stack (sets of active overlays × masks)


def _compiler(domain: Any, backend: str | Any):
    if not isinstance(backend, str):
        return backend.compile
    if backend == "compiled":
        return domain.compile
    if backend == "prolog":
        from tmo.logic.prolog.backend import KnowledgeBase  # needs SWI-Prolog: only on demand

        return KnowledgeBase(domain).compile
    raise OverlayError(f"unknown backend {backend!r}; use 'compiled' or 'prolog'")


# Below this total the weights have lost precision to underflow; the exact log path takes over.
_UNDERFLOW = 1e-250


def clipped_exp(shifted: np.ndarray, possible: np.ndarray | bool, clip: bool = True) -> np.ndarray:
    """exp(shifted) where `possible`, else 0, in place, kept on numpy's fast path: exp is several
    times slower on −inf and on results below the normal range, so clip at −700 first. That
    changes only weights below e^−700 of the largest; a state left with nothing but such weights
    has a total under _UNDERFLOW and is redone exactly in log space. `clip=False` when the caller
    knows nothing is below −700."""
    if clip:
        np.maximum(shifted, -700.0, out=shifted)
    weights = np.exp(shifted, out=shifted)
    weights *= possible
    return weights


def _in_order(entries: Sequence[Entry]) -> list[tuple[int, Overlay]]:
    """Line 5: transfers first, otherwise in the order the overlays were added — whatever order
    `entries` come in (conflict resolution admits them newest first). Ids grow with age."""
    return [(e.id, e.overlay) for e in sorted(entries, key=lambda e: (e.overlay.kind.order, e.id))]


def _check_base(log_weights: np.ndarray) -> None:
    if np.isnan(log_weights).any() or (log_weights == np.inf).any():
        bad = int(np.flatnonzero(np.isnan(log_weights) | (log_weights == np.inf))[0])
        raise PolicyInputError(
            f"log-weight {bad} is {float(log_weights[bad])!r}; log-weights must be finite or -inf"
        )
    if not log_weights.max() > -np.inf:
        raise PolicyInputError(
            "no feasible action: every action has probability 0 before any overlay "
            "(the feasible-action mask rules out every action, or every probability is 0)"
        )

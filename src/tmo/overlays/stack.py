"""OverlayStack: the overlays a person has given, applied together on every decision."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tmo.errors import ConflictError, OverlayError, PolicyInputError
from tmo.logic.ast import Rule
from tmo.logic.parser import parse_overlay_spec, parse_rule
from tmo.overlays.algorithm1 import compose, normalize, shape
from tmo.overlays.effects import ScaleEffect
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
        # plans kept: up to _PLAN_CACHE, and about _PLAN_BYTES of composed effects (six arrays of A)
        self._plan_limit = max(16, min(_PLAN_CACHE, _PLAN_BYTES // (48 * domain.n_actions)))
        self.backend = backend if isinstance(backend, str) else type(backend).__name__
        self._compile = _compiler(domain, backend)
        # A backend that reads each state once per decision (Prolog: tmo.logic.prolog.backend)
        # says when a decision begins and ends; it answers state by state, batches too.
        self._decision = getattr(getattr(self._compile, "__self__", None), "decision", None)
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

    @property
    def version(self) -> int:
        """Grows whenever an overlay is added or removed: what the stack gave for a state stands
        while its version does."""
        return self._version

    def _resort(self) -> None:
        self._version = getattr(self, "_version", -1) + 1
        self._sorted = _in_order(self._entries)
        self._has_transfer = any(e.kind is OverlayKind.TRANSFER for e in self._entries)
        self._plans: dict[tuple, tuple | None] = {}  # by active overlays and mask
        self._bases: dict[tuple, tuple | None] = {}  # by active overlays
        self._products: dict[tuple, ScaleEffect | None] = {}  # by active constant permits/prohibits

    # -- one decision -------------------------------------------------------------------

    def apply(
        self, state: Any, log_weights: np.ndarray, feasible: np.ndarray | None = None, trace: bool = False
    ) -> Shaped:
        """π̂(·|s) from the base policy's log-weights (−inf for infeasible actions)."""
        if self._decision is not None:
            with self._decision():
                return self._apply(state, log_weights, feasible, trace)
        return self._apply(state, log_weights, feasible, trace)

    def _apply(self, state: Any, log_weights: np.ndarray, feasible: np.ndarray | None, trace: bool) -> Shaped:
        if log_weights.shape != self._shape:
            raise PolicyInputError(
                f"log-weights have shape {log_weights.shape}, but the domain {self.domain.name!r} has "
                f"{self._shape[0]} actions"
            )
        if feasible is not None and (
            type(feasible) is not np.ndarray or feasible.dtype != bool or feasible.shape != self._shape
        ):
            feasible = checked_mask(feasible, self._shape)  # an int8 mask from Gymnasium, say
        top = log_weights.max()
        if not -math.inf < top < math.inf:  # NaN, +inf, or no feasible action at all
            _check_base(log_weights)
        weights = np.exp(log_weights - top)  # π(·|s) up to a constant factor
        steps: list[Step] | None = [] if trace else None
        if trace:
            shaped, active = shape(state, weights, self._sorted, self.tau, feasible, steps)
        else:
            shaped, active = self._planned(state, weights, feasible)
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

    def _planned(
        self,
        state: Any,
        weights: np.ndarray,
        feasible: np.ndarray | None,
        active: tuple[int, ...] | None = None,
    ) -> tuple[np.ndarray, tuple[int, ...]]:
        """Lines 6–17 for one state by its plan (see `_plan`): the unnormalized π̂ and the ids
        of the overlays that acted (`active`, when their preconditions were read already)."""
        active, plan = self._plan(state, feasible, active)
        shaped = weights
        if plan is None:  # a transfer's postcondition depends on the state: Algorithm 1 step by
            # step, over the overlays found active (their preconditions are not read again: a
            # second reading, from a noisy classifier say, cannot disagree with the first)
            for oid, overlay in self._sorted:
                if oid in active:
                    shaped = overlay.effect(state, feasible).apply(shaped)
            return shaped, active
        effects, varying, restores = plan
        for effect, restore in zip(effects, restores, strict=True):
            before, shaped = shaped, effect.apply(shaped)
            if restore is not None and feasible is not None:
                _restore_pairs(shaped, before, feasible, *restore)
        for post, permit in varying:  # permits and prohibits read in this state: they commute
            shaped = shaped * post(state) if permit else shaped * (1.0 - post(state))
        return shaped, active

    def _plan(
        self, state: Any, feasible: np.ndarray | None, active: tuple[int, ...] | None = None
    ) -> tuple[tuple[int, ...], tuple | None]:
        """The active overlays and their plan, cached per set of active overlays (and mask, when
        a transfer is among them): the composed effects of those whose postconditions are
        constant (see algorithm1.compose), and the permits and prohibits whose postconditions
        must be read in each state, applied after them (scales commute, and come after every
        transfer). None when an active transfer's postcondition depends on the state: no plan
        holds for it, and that too is remembered."""
        if active is None:
            tau = self.tau
            active = tuple([oid for oid, overlay in self._sorted if overlay.pre(state) > tau])
        plan = self._plans.get((active, _ANY_MASK), _UNSEEN)  # a plan that holds under any mask
        if plan is _UNSEEN:
            key = (active, None if feasible is None else feasible.tobytes())
            plan = self._plans.get(key, _UNSEEN)
            if plan is _UNSEEN:
                base = self._base(active, state)
                plan = None if base is None else self._plan_of(base, state, feasible)
                if plan is not None and plan[3]:  # whatever the mask
                    key = (active, _ANY_MASK)
                self._plans[key] = plan
                if len(self._plans) > self._plan_limit:
                    self._plans.pop(next(iter(self._plans)))
        return active, plan[:3] if plan is not None else None

    @staticmethod
    def _plan_of(base: tuple, state: Any, feasible: np.ndarray | None) -> tuple:
        """The plan for a set of active overlays and a mask: (effects, reads, restores, whether
        it holds under any mask). Transfers that a mask can only call pairs off (Overlay.pairs)
        keep their effect over all actions, and each decision restores the pairs its mask calls
        off; the others are chosen anew under the mask."""
        transfers, scale, reads = base
        any_mask = all(o.pairs is not None for o in transfers)
        if any_mask or feasible is None:
            effects = [o.effect(state) for o in transfers]
        else:
            effects = [o.effect(state, feasible, remember=False) for o in transfers]
        composed = compose([*effects, *scale])
        restores: list[tuple | None] = [None] * len(composed)
        if any_mask:
            for k, overlay in enumerate(transfers):
                # what a pair called off keeps: its scales when they were folded into this effect
                folded = scale[0].scale if scale and k == len(transfers) - 1 else None
                restores[k] = (*overlay.pairs, folded)
        return composed, reads, restores, any_mask

    def _base(self, active: tuple[int, ...], state: Any) -> tuple | None:
        """What a plan holds whatever the mask, per set of active overlays: the active transfers
        (each chooses its sources under the mask), the product of the constant permits' and
        prohibits' scales, and those read in each state. None when an active transfer's
        postcondition depends on the state."""
        base = self._bases.get(active, _UNSEEN)
        if base is _UNSEEN:
            chosen = [overlay for oid, overlay in self._sorted if oid in active]
            varying = [o for o in chosen if o.compiled.post_depends_on_state]
            if any(o.kind is OverlayKind.TRANSFER for o in varying):
                base = None
            else:
                transfers = [o for o in chosen if o.kind is OverlayKind.TRANSFER]
                scaling = tuple(
                    oid
                    for oid, o in self._sorted
                    if oid in active
                    and o.kind is not OverlayKind.TRANSFER
                    and not o.compiled.post_depends_on_state
                )
                product = self._product(scaling)
                # l_post and whether it scales π̂ by l_post (line 15) or by 1 − l_post (line 10)
                reads = tuple((o.compiled.post, o.kind is OverlayKind.PERMIT) for o in varying)
                base = (transfers, [] if product is None else [product], reads)
            self._bases[active] = base
            if len(self._bases) > self._plan_limit:
                self._bases.pop(next(iter(self._bases)))
        return base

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

        buffers = Buffers()

        def block(part: slice, out: np.ndarray | None) -> BatchShaped:
            rows = log_weights[part]
            shifted = np.subtract(rows, top[part], out=buffers.get(rows.shape))
            weights = clipped_exp(shifted, rows > -np.inf)
            return self.apply_batch_weights(
                rows_of(states, part), weights, _part(feasible, part), lambda b: rows[b], out
            )

        return in_blocks(len(states), self.domain.n_actions, block)

    def apply_batch_weights(
        self,
        states: Sequence[Any],
        weights: np.ndarray,
        feasible: np.ndarray | None,
        exact_log_weights: Callable[[int], np.ndarray],
        out: np.ndarray | None = None,
    ) -> BatchShaped:
        """The batch core: `weights` (B, A) ∝ π(·|s), modified in place; states whose weights
        vanish (underflow or conflict) are redone one by one from `exact_log_weights(b)`. The
        probabilities go to `out` (B, A) when given.
        Action-major (Fortran) `weights` make a transfer's column reads and writes contiguous;
        row-major ones (few states of many actions, see `batch_order`) are shaped state by state,
        each by its plan, as one decision is."""
        if self._decision is not None:
            with self._decision():
                return self._one_by_one(states, weights, feasible, exact_log_weights, out)
        if not weights.flags.f_contiguous:
            return self._one_by_one(states, weights, feasible, exact_log_weights, out)
        n = len(states)
        ids = tuple(oid for oid, _ in self._sorted)
        active = np.zeros((n, len(self._sorted)), dtype=bool)
        for column, (_, overlay) in enumerate(self._sorted):
            active[:, column] = overlay.compiled.pre_many(states) > self.tau
        by_action = None  # the masks action-major, for the transfers' column reads
        alone = np.zeros(n, dtype=bool)  # rows where a transfer chooses anew: one by one
        if feasible is not None and self._has_transfer:
            by_action = np.ascontiguousarray(feasible.T)
            for column, (_, overlay) in enumerate(self._sorted):
                anew = overlay.rows_choosing_anew(by_action) if overlay.kind is OverlayKind.TRANSFER else None
                if anew is not None:
                    alone |= active[:, column] & anew
        lone_rows = np.flatnonzero(alone)
        if 2 * lone_rows.size > n:  # most states choose anew: all of them as single decisions,
            # on rows made contiguous (a single decision's arrays are)
            contiguous = np.ascontiguousarray(weights)
            return self._one_by_one(states, contiguous, feasible, exact_log_weights, out, active)
        originals = weights[lone_rows] if lone_rows.size else None
        constant_scales: list[int] = []  # columns of permits/prohibits with a constant l_post
        for column, (_, overlay) in enumerate(self._sorted):  # transfers first (line 5)
            if overlay.kind is not OverlayKind.TRANSFER and not overlay.compiled.post_depends_on_state:
                constant_scales.append(column)
                continue
            rows = active[:, column] & ~alone
            if rows.any():
                overlay.apply_many(weights, states, rows, feasible, by_action)
        if constant_scales:
            self._scale_by_pattern(weights, active, constant_scales)
        total = weights.sum(axis=1, keepdims=True)
        vanished = ~(total[:, 0] > _UNDERFLOW) & ~alone
        if not (vanished.any() or lone_rows.size):
            return BatchShaped(np.divide(weights, total, out=out), ids, active, {})
        # Rare: underflow or a conflict in some states; those rows take the one-state path, and
        # the rows where a transfer chooses anew are shaped as single decisions (by their plans).
        probs = np.divide(weights, np.where(vanished[:, None] | alone[:, None], 1.0, total), out=out)
        dropped: dict[int, tuple[int, ...]] = {}
        for b in np.flatnonzero(vanished):
            row_feasible = None if feasible is None else feasible[b]
            one = self.apply(states[b], exact_log_weights(int(b)), row_feasible)
            probs[b] = one.probs
            if one.dropped:
                dropped[int(b)] = one.dropped
            active[b] = [oid in one.active for oid in ids]
        rows = ((int(b), originals[k]) for k, b in enumerate(lone_rows))
        self._each(rows, states, feasible, exact_log_weights, probs, active, dropped, known=True)
        return BatchShaped(probs, ids, active, dropped)

    def _one_by_one(
        self,
        states: Sequence[Any],
        weights: np.ndarray,
        feasible: np.ndarray | None,
        exact_log_weights: Callable[[int], np.ndarray],
        out: np.ndarray | None,
        active: np.ndarray | None = None,
    ) -> BatchShaped:
        """A block of few states over many actions, state by state by the plans of single
        decisions (their arrays stay in cache, where a block's columns would not); `active`:
        the overlays' preconditions already read, (B, n_overlays)."""
        ids = tuple(oid for oid, _ in self._sorted)
        probs = np.empty(weights.shape) if out is None else out
        known = active is not None
        if active is None:
            active = np.zeros((len(states), len(ids)), dtype=bool)
        dropped: dict[int, tuple[int, ...]] = {}
        self._each(enumerate(weights), states, feasible, exact_log_weights, probs, active, dropped, known)
        return BatchShaped(probs, ids, active, dropped)

    def _each(
        self,
        rows: Iterable[tuple[int, np.ndarray]],
        states: Sequence[Any],
        feasible: np.ndarray | None,
        exact_log_weights: Callable[[int], np.ndarray],
        probs: np.ndarray,
        active: np.ndarray,
        dropped: dict[int, tuple[int, ...]],
        known: bool = False,
    ) -> None:
        """Rows (index, weights) of a batch shaped one by one as single decisions, into `probs`,
        `active` and `dropped`; `known`: `active` holds the preconditions already read (they are
        not read a second time)."""
        ids = [oid for oid, _ in self._sorted]
        column = {oid: k for k, oid in enumerate(ids)}
        for b, weights in rows:
            state = states[b]
            row_feasible = None if feasible is None else feasible[b]
            acting = (
                tuple(oid for oid, on in zip(ids, active[b].tolist(), strict=True) if on) if known else None
            )
            shaped, acted = self._planned(state, weights, row_feasible, acting)
            total = shaped.sum()
            if total > _UNDERFLOW:
                np.divide(shaped, total, out=probs[b])
            else:  # underflow or a conflict: the one-state path, exactly
                one = self.apply(state, exact_log_weights(b), row_feasible)
                probs[b], acted = one.probs, one.active
                if one.dropped:
                    dropped[b] = one.dropped
            active[b] = False
            active[b, [column[oid] for oid in acted]] = True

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
        patterns, which = np.unique(np.packbits(active[:, columns], axis=1), axis=0, return_inverse=True)
        table = np.ones((patterns.shape[0], weights.shape[1]))
        bits = np.unpackbits(patterns, axis=1, count=len(columns)).astype(bool)
        for row, on in enumerate(bits):
            product = self._product(
                tuple(self._sorted[c][0] for c, used in zip(columns, on, strict=True) if used)
            )
            if product is not None:
                table[row] = product.scale
        which = which.reshape(-1)
        if weights.flags.f_contiguous:
            weights *= table.T[:, which].T  # gathered action-major, like `weights`
        else:
            weights *= table[which]

    def _product(self, ids: tuple[int, ...]) -> ScaleEffect | None:
        """The product of the scales of the constant permits and prohibits `ids` (in application
        order), one effect, kept per set (None for no overlay); the single and batch paths share it."""
        product = self._products.get(ids, _UNSEEN)
        if product is _UNSEEN:
            chosen = set(ids)
            scales = [overlay.effect(None) for oid, overlay in self._sorted if oid in chosen]
            composed = compose(scales)
            product = composed[0] if composed else None
            self._products[ids] = product
            if len(self._products) > self._plan_limit:
                self._products.pop(next(iter(self._products)))
        return product

    def __repr__(self) -> str:
        return f"OverlayStack({len(self)} overlays, τ={self.tau}, transfers {self.transfer_mode.value})"


_UNSEEN = object()  # a plan-cache miss (None is a remembered "no plan")
_ANY_MASK = "any mask"  # the key of a plan that holds under every mask
_PLAN_CACHE = 1024  # composed effects kept per stack (sets of active overlays × masks)
_PLAN_BYTES = 32 << 20  # and about this much memory for them


def _compiler(domain: Any, backend: str | Any):
    if not isinstance(backend, str):
        return backend.compile
    if backend == "compiled":
        return domain.compile
    if backend == "prolog":
        from tmo.logic.prolog.backend import KnowledgeBase  # needs SWI-Prolog: only on demand

        return KnowledgeBase(domain).compile
    raise OverlayError(f"unknown backend {backend!r}; use 'compiled' or 'prolog'")


def _restore_pairs(
    shaped: np.ndarray,
    before: np.ndarray,
    feasible: np.ndarray,
    targets: np.ndarray,
    sources: np.ndarray,
    folded: np.ndarray | None,
) -> None:
    """A transfer applied over all actions, with the pairs the mask calls off (a target or its
    source infeasible) given back what they had: in such a pair nothing moves (line 12 over the
    feasible actions finds the target no source), each keeps its own weight, times the scales
    folded into the effect, if any."""
    off = np.flatnonzero(~(feasible[targets] & feasible[sources]))
    if off.size:
        for actions in (targets[off], sources[off]):
            shaped[actions] = before[actions] if folded is None else before[actions] * folded[actions]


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


# A batch is shaped in blocks of about this many (state, action) entries: a block's arrays stay
# in the processor's cache, where one that spans the whole batch is bound by memory bandwidth.
BLOCK_ENTRIES = 1 << 18


def in_blocks(
    rows: int, width: int, shape_block: Callable[[slice, np.ndarray | None], BatchShaped]
) -> BatchShaped:
    """`shape_block(rows, out)` on consecutive blocks of rows, each writing its probabilities
    into its rows of one (rows, width) array, put back together as one batch."""
    step = max(1, BLOCK_ENTRIES // max(1, width))
    if rows <= step:
        return shape_block(slice(0, rows), None)
    probs = np.empty((rows, width))
    actives, dropped, ids = [], {}, ()
    for start in range(0, rows, step):
        part = slice(start, min(start + step, rows))
        shaped = shape_block(part, probs[part])
        actives.append(shaped.active)
        dropped.update({start + row: left_out for row, left_out in shaped.dropped.items()})
        ids = shaped.overlay_ids
    return BatchShaped(probs, ids, np.concatenate(actives), dropped)


class Buffers:
    """Scratch arrays for the blocks of one batch, one per shape, in each block's memory order
    (see `batch_order`): the blocks of a batch reuse one instead of allocating their own."""

    def __init__(self) -> None:
        self._arrays: dict[tuple[int, int], np.ndarray] = {}

    def get(self, shape: tuple[int, int]) -> np.ndarray:
        array = self._arrays.get(shape)
        if array is None:
            array = self._arrays[shape] = np.empty(shape, order=batch_order(*shape))
        return array


def batch_order(rows: int, actions: int) -> str:
    """The memory order of a block's weights: action-major ("F") when it holds many states, so
    that a transfer reads and writes whole columns; row-major ("C") for a few states of many
    actions, which a transfer then takes one by one."""
    return "F" if 16 * rows >= actions else "C"


def rows_of(states: Sequence[Any], part: slice) -> Sequence[Any]:
    """The states of a block of rows (a list, array or any sequence)."""
    try:
        return states[part]
    except TypeError:
        return [states[i] for i in range(*part.indices(len(states)))]


def _part(feasible: np.ndarray | None, part: slice) -> np.ndarray | None:
    return None if feasible is None else feasible[part]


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

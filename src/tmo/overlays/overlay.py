"""An overlay: a kind and a compiled rule, and the effect it has in a given state."""

from __future__ import annotations

from collections import OrderedDict
from typing import Any

import numpy as np

from tmo.errors import OverlayError
from tmo.logic.ast import Rule
from tmo.logic.compiled import CompiledRule
from tmo.logic.printer import format_rule
from tmo.overlays.effects import (
    ScaleEffect,
    TransferEffect,
    permit_effect,
    prohibit_effect,
    transfer_effect,
    transfer_in_place,
)
from tmo.overlays.kinds import OverlayKind, TransferMode
from tmo.overlays.sources import Sources, restricted, sources_for

Effect = ScaleEffect | TransferEffect

_CACHE_SIZE = 256  # effects kept per overlay, for state-dependent posts and recurring masks
_CACHE_BYTES = 16 << 20  # and at most about this much memory for them


class Overlay:
    """IF l_pre THEN l_post, applied as a prohibit, permit or transfer (paper §3.2)."""

    def __init__(self, kind: OverlayKind | str, compiled: CompiledRule, mode: TransferMode | str = "move"):
        self.kind = OverlayKind.parse(kind)
        self.compiled = compiled
        self.mode = TransferMode.parse(mode)
        text = format_rule(compiled.rule)
        if self.kind is OverlayKind.TRANSFER and compiled.rank != 2:
            raise OverlayError(
                f"a transfer rule relates a target a1 to a source a2 (e.g. alternative(a1, a2) ∧ say(a1)); "
                f"the postcondition of {text} does not mention a2"
            )
        if self.kind is not OverlayKind.TRANSFER and compiled.rank != 1:
            raise OverlayError(
                f"a {self.kind.value} rule's postcondition is a condition on one action a; {text} "
                "mentions a2, which only a transfer rule may relate"
            )
        self.pre = compiled.pre  # l_pre(s): bound here, it runs on every decision
        entry_bytes = 48 * compiled.n_actions  # an effect's arrays (a transfer's: five of A)
        self._cache_size = max(4, min(_CACHE_SIZE, _CACHE_BYTES // entry_bytes))
        self._cache: OrderedDict[tuple, Any] = OrderedDict()  # by post_key
        self._masked: OrderedDict[tuple, Effect] = OrderedDict()  # by post_key and feasible mask
        self._constant: Effect | None = None
        self._sources: Sources | None = None  # a constant transfer's line-12 finder
        # A constant transfer in which each source feeds one target, no target is a source and
        # no target has a candidate besides its source: a mask can only call pairs off (a pair
        # one of whose actions it rules out moves nothing), so its effect needs no mask —
        # `pairs` are its (targets, sources), for the stack to restore the pairs a mask calls off.
        self.pairs: tuple[np.ndarray, np.ndarray] | None = None
        if not compiled.post_depends_on_state:
            if self.kind is OverlayKind.TRANSFER:
                self._sources, self._constant = self._transfer_of(None)
                found, effect = self._sources, self._constant
                if effect.unique_sources and effect.chain is None and not found.any_others:
                    self.pairs = (found.targets, found.target_source)
            else:
                self._constant = self._effect_of(compiled.post_const)

    @property
    def rule(self) -> Rule:
        return self.compiled.rule

    def effect(self, state: Any, feasible: np.ndarray | None = None, remember: bool = True) -> Effect:
        """The effect of l_post in `state`; a transfer never moves probability onto infeasible
        actions. `remember=False`: a caller that keeps the effect itself (the stack's plans)."""
        if self._constant is not None:
            if feasible is None or self._sources is None:
                return self._constant
            return self._restricted(self._sources, self._constant, () if remember else None, feasible)
        key = self.compiled.post_key(state)
        found = self._cache.get(key) if key is not None else None
        if found is None:
            found = self._transfer_of(state) if self.kind is OverlayKind.TRANSFER else None
            if found is None:
                found = self._effect_of(self.compiled.post(state))
            if key is not None:
                self._remember(self._cache, key, found)
        if self.kind is not OverlayKind.TRANSFER:
            return found
        sources, effect = found
        return effect if feasible is None else self._restricted(sources, effect, key, feasible)

    def _transfer_of(self, state: Any) -> tuple[Sources, TransferEffect]:
        """Line 12 over all actions (the finder keeps what a mask needs), and line 13's effect."""
        found = sources_for(self.compiled.pairs(state))
        n = self.compiled.n_actions
        effect = transfer_effect(
            n, found.targets, found.target_source, found.target_best, self.mode, found.unique
        )
        return found, effect

    def _restricted(
        self, sources: Sources, effect: TransferEffect, key: tuple | None, feasible: np.ndarray
    ) -> TransferEffect:
        """The transfer with its sources chosen among the feasible actions; masks recur, so cache."""
        masked_key = None if key is None else (key, feasible.tobytes())
        found = self._masked.get(masked_key) if masked_key is not None else None
        if found is None:
            choice = restricted(sources, feasible)
            if choice is None:
                found = effect
            else:
                targets, sources, degrees, unique = choice
                n = effect.source.shape[0]
                found = transfer_effect(n, targets, sources, degrees, self.mode, unique)
            if masked_key is not None:
                self._remember(self._masked, masked_key, found)
        return found

    def apply_many(
        self,
        weights: np.ndarray,
        states: Any,
        rows: np.ndarray,
        feasible: np.ndarray | None,
        feasible_by_action: np.ndarray | None = None,
    ) -> np.ndarray:
        """Apply to the rows of a (B, A) batch of weights where `rows` (B,) is true, in place;
        `feasible_by_action` is `feasible.T` made contiguous (computed here if not given)."""
        effect = self._constant
        if type(effect) is ScaleEffect:
            np.multiply(weights, effect.scale, out=weights, where=rows[:, None])
        elif type(effect) is TransferEffect:  # the stack shapes rows that choose anew alone
            transfer_in_place(effect, self.mode, weights, rows, feasible_by_action)
        elif self.kind is not OverlayKind.TRANSFER:
            scale = self._effect_of(self.compiled.post_many(states)).scale
            np.multiply(weights, scale, out=weights, where=rows[:, None])
        else:  # a transfer whose postcondition depends on the state: state by state, cached by key
            for b in np.flatnonzero(rows):
                row_feasible = None if feasible is None else feasible[b]
                weights[b] = self.effect(states[b], row_feasible).apply(weights[b])
        return weights

    def rows_choosing_anew(self, feasible_by_action: np.ndarray) -> np.ndarray | None:
        """For a constant transfer, the states of a batch (masks (A, B)) in which some target
        that can be taken must choose another source than the one its mask rules out; None when
        no target has another candidate (a mask then only calls pairs off)."""
        found = self._sources
        if found is None or not found.any_others:
            return None
        others = np.flatnonzero(found.others)
        open_targets = feasible_by_action[found.targets[others]]
        closed_sources = ~feasible_by_action[found.target_source[others]]
        return (open_targets & closed_sources).any(axis=0)

    def _effect_of(self, post: np.ndarray) -> Effect:
        if self.kind is OverlayKind.PERMIT:
            return permit_effect(post)
        return prohibit_effect(post)

    def _remember(self, cache: OrderedDict, key: tuple, effect: Any) -> None:
        cache[key] = effect
        if len(cache) > self._cache_size:
            cache.popitem(last=False)

    def __str__(self) -> str:
        return f"{self.kind.value}: {format_rule(self.rule)}"

    def __repr__(self) -> str:
        mode = f", mode={self.mode.value}" if self.kind is OverlayKind.TRANSFER else ""
        return f"Overlay({self.kind.value}, {format_rule(self.rule)!r}{mode})"

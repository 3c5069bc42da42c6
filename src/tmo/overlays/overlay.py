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

Effect = ScaleEffect | TransferEffect

_CACHE_SIZE = 256  # effects kept per overlay, for state-dependent posts and recurring masks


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
        self._cache: OrderedDict[tuple, Effect] = OrderedDict()  # by post_key
        self._masked: OrderedDict[tuple, Effect] = OrderedDict()  # by post_key and feasible mask
        self._constant: Effect | None = (
            None if compiled.post_const is None else self._effect_of(compiled.post_const)
        )

    @property
    def rule(self) -> Rule:
        return self.compiled.rule

    def effect(self, state: Any, feasible: np.ndarray | None = None) -> Effect:
        """The effect of l_post in `state`; a transfer never moves probability onto infeasible actions."""
        effect = self._constant
        key = ()
        if effect is None:
            key = self.compiled.post_key(state)
            effect = self._cache.get(key) if key is not None else None
            if effect is None:
                effect = self._effect_of(self.compiled.post(state))
                if key is not None:
                    self._remember(self._cache, key, effect)
        if feasible is None or type(effect) is not TransferEffect:
            return effect
        return self._restricted(effect, key, state, feasible)

    def _restricted(
        self, effect: TransferEffect, key: tuple | None, state: Any, feasible: np.ndarray
    ) -> Effect:
        """The transfer with its targets restricted to feasible actions; masks recur, so cache."""
        masked_key = None if key is None else (key, feasible.tobytes())
        restricted = self._masked.get(masked_key) if masked_key is not None else None
        if restricted is None:
            if feasible[effect.targets].all() and feasible[effect.source[effect.targets]].all():
                restricted = effect
            else:
                restricted = transfer_effect(self.compiled.post(state), self.mode, feasible)
            if masked_key is not None:
                self._remember(self._masked, masked_key, restricted)
        return restricted

    def apply_many(
        self, weights: np.ndarray, states: Any, rows: np.ndarray, feasible: np.ndarray | None
    ) -> np.ndarray:
        """Apply to the rows of a (B, A) batch of weights where `rows` (B,) is true, in place."""
        effect = self._constant
        if type(effect) is ScaleEffect:
            np.multiply(weights, effect.scale, out=weights, where=rows[:, None])
        elif type(effect) is TransferEffect:
            if feasible is not None:  # rows where a target's source cannot be taken choose anew
                sources = effect.source[effect.targets]
                redo = rows & (feasible[:, effect.targets] & ~feasible[:, sources]).any(axis=1)
                if redo.any():
                    rows = rows & ~redo
                    for b in np.flatnonzero(redo):
                        weights[b] = self.effect(None, feasible[b]).apply(weights[b])
            transfer_in_place(effect, self.mode, weights, rows, feasible)
        elif self.kind is not OverlayKind.TRANSFER:
            scale = self._effect_of(self.compiled.post_many(states)).scale
            np.multiply(weights, scale, out=weights, where=rows[:, None])
        else:  # a transfer whose postcondition depends on the state: state by state, cached by key
            for b in np.flatnonzero(rows):
                row_feasible = None if feasible is None else feasible[b]
                weights[b] = self.effect(states[b], row_feasible).apply(weights[b])
        return weights

    def _effect_of(self, post: np.ndarray) -> Effect:
        if self.kind is OverlayKind.PERMIT:
            return permit_effect(post)
        if self.kind is OverlayKind.PROHIBIT:
            return prohibit_effect(post)
        return transfer_effect(post, self.mode)

    @staticmethod
    def _remember(cache: OrderedDict, key: tuple, effect: Effect) -> None:
        cache[key] = effect
        if len(cache) > _CACHE_SIZE:
            cache.popitem(last=False)

    def __str__(self) -> str:
        return f"{self.kind.value}: {format_rule(self.rule)}"

    def __repr__(self) -> str:
        mode = f", mode={self.mode.value}" if self.kind is OverlayKind.TRANSFER else ""
        return f"Overlay({self.kind.value}, {format_rule(self.rule)!r}{mode})"

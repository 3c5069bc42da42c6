"""What one active overlay does to a distribution, computed from its l_post values.

Each effect works on weights proportional to π̂ (`apply`, the fast path, as the paper writes it)
and on log-weights (`apply_log`). The log form is the exact fallback for when the weights
underflow: a softmax at a low temperature rounds unlikely actions to 0, and a permit that keeps
only those would otherwise look like a conflict. In log space multiplying by m is adding log m,
and a transfer's sum of two terms is a logaddexp.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tmo.overlays.kinds import TransferMode


class ScaleEffect:
    """Permit or prohibit: π̂(a) ← m(a) π̂(a) for every action at once."""

    __slots__ = ("_log_scale", "scale")

    def __init__(self, scale: np.ndarray):
        self.scale = scale  # (A,) or (B, A)
        self._log_scale: np.ndarray | None = None

    @property
    def log_scale(self) -> np.ndarray:
        """log m, computed the first time the log-space path needs it (rarely: on underflow)."""
        if self._log_scale is None:
            with np.errstate(divide="ignore"):
                self._log_scale = np.log(self.scale)
        return self._log_scale

    def apply(self, weights: np.ndarray) -> np.ndarray:
        return weights * self.scale

    def apply_log(self, log_weights: np.ndarray) -> np.ndarray:
        return log_weights + self.log_scale


@dataclass(frozen=True, slots=True)
class TransferEffect:
    """π̂(a_i) ← keep(a_i) π̂(a_i) + gain(a_i) π̂(source(a_i)) for every target a_i at once (the
    larger of the two terms instead of their sum when `larger`: TransferMode.REPLACE)."""

    source: np.ndarray  # (A,) int: a_j*, the source each target draws from (Alg. 1 line 12)
    best: np.ndarray  # (A,) l*_post of each target (Alg. 1 line 12)
    keep: np.ndarray  # (A,)
    gain: np.ndarray  # (A,), 0 where an action receives nothing
    targets: np.ndarray  # int indices of the actions that receive something
    unique_sources: bool  # no source feeds two targets
    larger: bool = False
    chain: np.ndarray | None = None  # the targets that are also sources, None if there are none

    def apply(self, weights: np.ndarray) -> np.ndarray:
        """One state's weights, shape (A,); batches go through transfer_in_place."""
        if self.larger:
            return np.maximum(weights * self.keep, weights[self.source] * self.gain)
        return weights * self.keep + weights[self.source] * self.gain

    def apply_log(self, log_weights: np.ndarray) -> np.ndarray:
        with np.errstate(divide="ignore"):
            keep, gain = np.log(self.keep), np.log(self.gain)
        combine = np.maximum if self.larger else np.logaddexp
        return combine(log_weights + keep, log_weights[self.source] + gain)


def permit_effect(post: np.ndarray) -> ScaleEffect:
    return ScaleEffect(post)  # line 15: π̂ ← l_post · π̂


def prohibit_effect(post: np.ndarray) -> ScaleEffect:
    return ScaleEffect(1.0 - post)  # line 10: π̂ ← (1 − l_post) · π̂


def transfer_effect(
    post: np.ndarray, mode: TransferMode, feasible: np.ndarray | None = None
) -> TransferEffect:
    """From an (A, A) l_post matrix indexed [target a_i, source a_j]."""
    degrees = np.array(post, dtype=float)
    n = degrees.shape[0]
    np.fill_diagonal(degrees, 0.0)  # line 12: a_j ranges over A \ a_i
    if feasible is not None:
        # No probability moves onto an action that cannot be taken, and none is drawn from one:
        # line 12's a_j ranges over the feasible actions, so that an infeasible best source (which
        # holds nothing) never hides a feasible one that satisfies l_post less.
        degrees[~feasible, :] = 0.0
        degrees[:, ~feasible] = 0.0
    source = degrees.argmax(axis=1)  # line 12: the a_j that most satisfies l_post, lowest index on ties
    best = degrees[np.arange(n), source]  # line 12: l*_post
    targets = np.flatnonzero(best > 0.0)
    unique = np.unique(source[targets]).size == targets.size
    chained = np.intersect1d(targets, source[targets])
    chain = chained if chained.size else None
    if mode is TransferMode.COPY:
        keep, gain = 1.0 - best, best  # line 13 as printed
    elif mode is TransferMode.REPLACE:
        # The target takes the larger of its own and its source's; a source keeps what its
        # most demanding target leaves it.
        claimed = np.zeros(n)
        np.maximum.at(claimed, source[targets], best[targets])
        keep, gain = 1.0 - claimed, best
        return TransferEffect(source, best, keep, gain, targets, unique, larger=True, chain=chain)
    else:
        # The source gives up what its targets receive. A source asked for more than all it has
        # (several targets drawing on it) gives all of it, shared in proportion to the claims.
        claimed = np.bincount(source, weights=best, minlength=n)
        keep = 1.0 - np.minimum(claimed, 1.0)
        gain = best / np.maximum(claimed, 1.0)[source]
    return TransferEffect(source, best, keep, gain, targets, unique, chain=chain)


def transfer_in_place(
    effect: TransferEffect,
    mode: TransferMode,
    weights: np.ndarray,
    rows: np.ndarray,
    feasible: np.ndarray | None,
) -> None:
    """A constant transfer applied to the `rows` of a (B, A) batch, in place, each row's targets
    restricted to its feasible actions. Only the target and source columns are touched; they are
    handled as rows of the transposed (A, B) view, contiguous when `weights` is action-major."""
    targets = effect.targets
    if targets.size == 0:
        return
    sources = effect.source[targets]
    degrees = effect.best[targets][:, None]  # (T, 1)
    by_action = weights.T  # (A, B)
    moving = rows[None, :] if feasible is None else feasible.T[targets] & rows[None, :]  # (T, B)
    drawn = by_action[sources]  # read before anything is written
    if mode is TransferMode.REPLACE:
        best = moving * degrees  # (T, B)
        claimed = np.zeros((by_action.shape[0], best.shape[1]))
        np.maximum.at(claimed, sources, best)
        offered = np.maximum(by_action[targets] * (1.0 - claimed[targets]), drawn * best)
        by_action *= 1.0 - claimed  # every source keeps what its most demanding target leaves
        by_action[targets] = offered
        return
    if mode is TransferMode.COPY:
        gain = moving * degrees
        by_action[targets] = by_action[targets] * (1.0 - gain) + drawn * gain  # line 13 as printed
        return
    # Move: π̂(a_i) ← keep(a_i)·π̂(a_i) + gain(a_i)·π̂(source(a_i)), as in one state — never
    # "add the inflow, subtract the outflow", which loses an action's small inflow to rounding
    # when it also gives all it has away (1 + 1e-17 − 1 = 0).
    gain = moving * degrees  # (T, B)
    if effect.unique_sources and effect.chain is None:  # the common case: one source per target
        inflow = drawn * gain
        by_action[sources] *= 1.0 - gain
        by_action[targets] += inflow
        return
    # Sources shared by several targets give at most all they have, split by the claims.
    shared, column = np.unique(sources, return_inverse=True)
    claimed = np.zeros((shared.size, gain.shape[1]))
    np.add.at(claimed, column, gain)
    keep = 1.0 - np.minimum(claimed, 1.0)  # (S, B)
    inflow = drawn * (gain / np.maximum(claimed, 1.0)[column])
    giving = np.searchsorted(shared, targets)  # a target that is also a source keeps its keep
    giving = np.where(
        (giving < shared.size) & (shared[np.minimum(giving, shared.size - 1)] == targets), giving, -1
    )
    own = by_action[targets] * np.where(giving[:, None] >= 0, keep[giving], 1.0)
    by_action[shared] *= keep
    by_action[targets] = own + inflow

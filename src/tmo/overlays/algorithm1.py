"""Algorithm 1 of the paper: modifying a policy by overlays.

The paper's lines 3–5 (process the directive, append it, sort by type) happen when an overlay is
added to an OverlayStack; this module is lines 6–18, run on every decision. Two readings:

- The loops of lines 7–8 run overlay by overlay over all actions at once (each overlay sees the
  distribution the previous one left). Run action by action in place, a prohibit could zero an
  a_j before a later a_i's transfer reads it, which is what the sort of line 5 exists to prevent.
- π̂ is carried as log-weights (see effects.py), so nothing underflows before line 18.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from tmo.overlays.effects import ScaleEffect, TransferEffect
from tmo.overlays.overlay import Effect, Overlay
from tmo.overlays.trace import Step, normalized


def shape(
    state: Any,
    weights: np.ndarray,
    overlays: Sequence[tuple[int, Overlay]],
    tau: float,
    feasible: np.ndarray | None = None,
    steps: list[Step] | None = None,
    log_space: bool = False,
) -> tuple[np.ndarray, list[int]]:
    """Apply `overlays` (already sorted, line 5) to weights ∝ π(·|s), or to log-weights.

    Returns the unnormalized π̂ (weights or log-weights, as given) and the ids that acted.
    """
    shaped = weights  # line 6: π̂ ← π (every effect returns a new array: no copy needed)
    active: list[int] = []
    for overlay_id, overlay in overlays:  # lines 7–8, vectorized over the actions a_i
        l_pre = overlay.pre(state)
        if not l_pre > tau:  # lines 9, 11, 14: only overlays whose l_pre > τ act
            if steps is not None:
                steps.append(Step(overlay_id, overlay, float(l_pre), False, None, None, None))
            continue
        effect = overlay.effect(state, feasible)
        before = shaped
        # lines 10 (prohibit), 12–13 (transfer), 15 (permit)
        shaped = effect.apply_log(shaped) if log_space else effect.apply(shaped)
        active.append(overlay_id)
        if steps is not None:
            steps.append(_step(overlay_id, overlay, float(l_pre), before, shaped, effect, log_space))
    return shaped, active


def compose(effects: Sequence[Effect]) -> list[Effect]:
    """The map of applying `effects` in order (transfers first, line 5), with fewer steps.

    Permits and prohibits multiply π̂ and come after every transfer, so together they are one
    product of scales; and a scale after a transfer folds into it, since
    (keep·π̂ + gain·π̂[source])·m = (keep·m)·π̂ + (gain·m)·π̂[source]. The stack caches the result
    for each set of active overlays whose postconditions do not depend on the state.
    """
    transfers = [e for e in effects if isinstance(e, TransferEffect)]
    scales = [e.scale for e in effects if isinstance(e, ScaleEffect)]
    if not scales:
        return transfers
    scale = np.prod(scales, axis=0) if len(scales) > 1 else scales[0]
    if not transfers:
        return [ScaleEffect(scale)]
    last = transfers[-1]
    return [*transfers[:-1], replace(last, keep=last.keep * scale, gain=last.gain * scale)]


def normalize(log_weights: np.ndarray) -> np.ndarray:
    """Softmax of log-weights; line 18's normalization for a distribution given in log form.

    For one state this is the very arithmetic of OverlayStack.apply with no overlay active, so
    the base distribution and an empty stack's output agree to the last bit.
    """
    if log_weights.ndim == 1:
        weights = np.exp(log_weights - log_weights.max())
        return weights / weights.sum()
    weights = np.exp(log_weights - log_weights.max(axis=-1, keepdims=True))
    return weights / weights.sum(axis=-1, keepdims=True)


def _step(
    overlay_id: int,
    overlay: Overlay,
    l_pre: float,
    before: np.ndarray,
    after: np.ndarray,
    effect,
    log_space: bool,
) -> Step:
    sources = None
    if isinstance(effect, TransferEffect):
        sources = np.full(before.shape[-1], -1)
        sources[effect.targets] = effect.source[effect.targets]
    altered = np.flatnonzero(~np.isclose(before, after, rtol=1e-12, atol=0.0))
    if log_space:
        before, after = normalized(before), normalized(after)
    else:
        before, after = _share(before), _share(after)
    return Step(overlay_id, overlay, l_pre, True, before, after, sources, altered)


def _share(weights: np.ndarray) -> np.ndarray:
    total = weights.sum()
    return weights / total if total > 0 else np.zeros_like(weights)

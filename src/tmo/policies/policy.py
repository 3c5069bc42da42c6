"""OverlayPolicy: a base policy's output, reshaped by an overlay stack, turned into an action."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from functools import partial
from typing import Any

import numpy as np

from tmo.overlays.stack import (
    BatchShaped,
    Buffers,
    OverlayStack,
    Shaped,
    clipped_exp,
    in_blocks,
    rows_of,
)
from tmo.policies.distributions import (
    checked_mask,
    checked_values,
    log_weights_from_logits,
    log_weights_from_probabilities,
    log_weights_from_q_values,
)


def _from_q_values(values: np.ndarray, feasible: np.ndarray | None, temperature: float) -> np.ndarray:
    return log_weights_from_q_values(values, temperature, feasible)


class OverlayPolicy:
    """Wraps a stack. `output` says what the base policy produces: "q_values", "logits" or "probs".

    Greedy choice takes the most probable action of the shaped distribution, so it respects the
    overlays: prohibited actions are never chosen, and a transfer's target wins over its source
    exactly when it receives the larger share.
    """

    def __init__(self, stack: OverlayStack, output: str = "q_values", temperature: float = 1.0):
        if output not in ("q_values", "logits", "probs"):
            raise ValueError(f"output must be 'q_values', 'logits' or 'probs', got {output!r}")
        self.log_weights: Callable[[np.ndarray, np.ndarray | None], np.ndarray]
        self.stack = stack
        self.output = output
        self.temperature = temperature
        if output == "q_values":
            self.log_weights = partial(_from_q_values, temperature=temperature)
        else:
            self.log_weights = (
                log_weights_from_logits if output == "logits" else log_weights_from_probabilities
            )

    def distribution(
        self, state: Any, values: np.ndarray, feasible: np.ndarray | None = None, trace: bool = False
    ) -> Shaped:
        return self.stack.apply(state, self.log_weights(values, feasible), feasible, trace)

    def distributions(
        self, states: Sequence[Any], values: np.ndarray, feasible: np.ndarray | None = None
    ) -> BatchShaped:
        """π̂ for a batch: `values` and `feasible` are (B, A)."""
        if self.output != "q_values":
            if feasible is not None:
                feasible = checked_mask(feasible, np.shape(values))
            return self.stack.apply_batch(states, self.log_weights(values, feasible), feasible)
        # From Q-values the weights need no −inf log-weights first: shift each row by its
        # largest Q, exponentiate, zero the infeasible. Rows that underflow are redone exactly.
        q = values if type(values) is np.ndarray and values.dtype == np.float64 else np.asarray(values, float)
        if feasible is not None:
            feasible = checked_mask(feasible, q.shape)
        self.stack._check_batch(states, q, feasible)
        # One pass for the lowest Q: NaN and ±inf show in it or in the row maxima, and it tells
        # whether any weight can fall below e^-700, for which the exp must be clipped.
        lowest, top = q.min(), q.max(axis=1, keepdims=True)
        highest = top.max()
        if not (math.isfinite(lowest) and math.isfinite(highest)):
            checked_values(q, "Q-values")  # raises, naming the entry
        clip = (highest - lowest) / self.temperature > 700.0

        buffers = Buffers()

        def block(part: slice, out: np.ndarray | None) -> BatchShaped:  # rows that stay in cache
            rows, allowed = q[part], None if feasible is None else feasible[part]
            shifted = np.subtract(rows, top[part], out=buffers.get(rows.shape))
            if self.temperature != 1.0:
                shifted /= self.temperature
            weights = clipped_exp(shifted, True if allowed is None else allowed, clip=clip)
            return self.stack.apply_batch_weights(
                rows_of(states, part),
                weights,
                allowed,
                lambda b: self.log_weights(rows[b], None if allowed is None else allowed[b]),
                out,
            )

        return in_blocks(len(states), q.shape[1], block)

    def act(
        self,
        state: Any,
        values: np.ndarray,
        feasible: np.ndarray | None = None,
        rng: np.random.Generator | None = None,
    ) -> tuple[int, Shaped]:
        """Greedy when `rng` is None, else a sample from the shaped distribution."""
        shaped = self.distribution(state, values, feasible)
        return (shaped.greedy() if rng is None else shaped.sample(rng)), shaped

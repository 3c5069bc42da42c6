"""Policy outputs to log-weights: from Q-values (Boltzmann), logits, or probabilities.

A log-weight vector is log π(·|s) up to a constant, −inf for actions the feasibility mask rules
out. Every function checks its input and names what is wrong with it; a state in which no action
is possible at all is rejected by OverlayStack.apply, which sees every decision anyway.
"""

from __future__ import annotations

import math

import numpy as np

from tmo.errors import PolicyInputError
from tmo.overlays.masks import checked_mask


def log_weights_from_q_values(
    q_values: np.ndarray, temperature: float = 1.0, feasible: np.ndarray | None = None
) -> np.ndarray:
    """Boltzmann: π(a|s) ∝ exp(Q(s, a) / T)."""
    if not (isinstance(temperature, int | float) and math.isfinite(temperature) and temperature > 0):
        raise PolicyInputError(f"temperature must be a positive number, got {temperature!r}")
    values = checked_values(q_values, "Q-values")
    return _masked(values if temperature == 1.0 else values / temperature, feasible)


def log_weights_from_logits(logits: np.ndarray, feasible: np.ndarray | None = None) -> np.ndarray:
    return _masked(checked_values(logits, "logits"), feasible)


def log_weights_from_probabilities(probs: np.ndarray, feasible: np.ndarray | None = None) -> np.ndarray:
    values = checked_values(probs, "probabilities")
    negative = values < 0
    if negative.any():
        at = _first(negative)
        raise PolicyInputError(f"probabilities must be non-negative; entry {at} is {float(values[at])!r}")
    with np.errstate(divide="ignore"):
        return _masked(np.log(values), feasible)


def checked_values(values: np.ndarray, what: str) -> np.ndarray:
    """A policy output as a float array, checked: a vector (or batch) of finite numbers."""
    array = values if type(values) is np.ndarray and values.dtype == np.float64 else np.asarray(values, float)
    if array.ndim not in (1, 2) or array.shape[-1] == 0:
        raise PolicyInputError(
            f"{what} must be a vector over the actions (or a batch of them), got shape {array.shape}"
        )
    if not np.isfinite(array).all():
        at = _first(~np.isfinite(array))
        raise PolicyInputError(f"{what} must be finite; entry {at} is {float(array[at])!r}")
    return array


def _masked(log_weights: np.ndarray, feasible: np.ndarray | None) -> np.ndarray:
    if feasible is None:
        return log_weights
    return np.where(checked_mask(feasible, log_weights.shape), log_weights, -np.inf)


def _first(bad: np.ndarray) -> int | tuple[int, ...]:
    index = tuple(int(i) for i in np.argwhere(bad)[0])
    return index[0] if len(index) == 1 else index

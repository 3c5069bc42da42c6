"""The feasible-action mask every decision may carry: checked and converted in one place."""

from __future__ import annotations

import numpy as np

from tmo.errors import PolicyInputError


def checked_mask(feasible: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
    """The feasible-action mask, checked, as Booleans of the policy output's shape. Integer masks
    of 0s and 1s (Gymnasium's are int8) are accepted and converted."""
    mask = feasible if type(feasible) is np.ndarray else np.asarray(feasible)
    if mask.dtype != bool:
        if mask.dtype.kind not in "iu" or not ((mask == 0) | (mask == 1)).all():
            raise PolicyInputError(
                f"the feasible-action mask must be Boolean (or integers 0 and 1), got dtype {mask.dtype}"
                + ("" if mask.dtype.kind not in "iu" else " with values other than 0 and 1")
            )
        mask = mask.astype(bool)
    if mask.shape != shape:
        raise PolicyInputError(f"the feasible-action mask has shape {mask.shape}, expected {shape}")
    return mask

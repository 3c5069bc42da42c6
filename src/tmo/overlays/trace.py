"""What an application of the overlays did, step by step, for explanations and timelines."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tmo.overlays.kinds import OverlayKind
from tmo.overlays.overlay import Overlay


@dataclass(frozen=True, slots=True)
class Step:
    """One overlay, in application order. Probabilities are normalized, for reading."""

    overlay_id: int
    overlay: Overlay
    l_pre: float
    active: bool  # l_pre > τ
    before: np.ndarray | None  # π̂ before this overlay, normalized (None when inactive)
    after: np.ndarray | None
    sources: np.ndarray | None  # transfers: the source of each action that gained, −1 elsewhere
    altered: np.ndarray | None = None  # indices of the actions this overlay itself re-weighted

    @property
    def kind(self) -> OverlayKind:
        return self.overlay.kind

    def changed(self) -> np.ndarray:
        """The actions whose weight this overlay changed (not those that only moved with the
        renormalization of line 18): for a prohibit, what it suppressed; for a transfer, its
        sources and targets."""
        return np.zeros(0, dtype=int) if self.altered is None else self.altered


@dataclass(frozen=True, slots=True)
class Trace:
    base: np.ndarray  # the base policy's distribution
    steps: tuple[Step, ...]  # every overlay of the stack in application order, active or not
    dropped: tuple[int, ...]  # overlays left out in this state to resolve a conflict
    final: np.ndarray

    @property
    def active_steps(self) -> tuple[Step, ...]:
        return tuple(step for step in self.steps if step.active)

    def step(self, overlay_id: int) -> Step:
        for step in self.steps:
            if step.overlay_id == overlay_id:
                return step
        raise KeyError(f"overlay {overlay_id} is not in this trace")


def normalized(log_weights: np.ndarray) -> np.ndarray:
    """exp and normalize; all zeros when nothing has positive probability (for traces only)."""
    top = log_weights.max()
    if not np.isfinite(top):
        return np.zeros_like(log_weights)
    weights = np.exp(log_weights - top)
    return weights / weights.sum()

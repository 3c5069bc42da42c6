"""Overlays: prohibit, permit and transfer; the stack that composes them; Algorithm 1; traces."""

from tmo.overlays.algorithm1 import normalize, shape
from tmo.overlays.kinds import ConflictPolicy, OverlayKind, TransferMode
from tmo.overlays.overlay import Overlay
from tmo.overlays.stack import BatchShaped, Entry, OverlayStack, Shaped
from tmo.overlays.trace import Step, Trace

__all__ = [
    "BatchShaped",
    "ConflictPolicy",
    "Entry",
    "Overlay",
    "OverlayKind",
    "OverlayStack",
    "Shaped",
    "Step",
    "Trace",
    "TransferMode",
    "normalize",
    "shape",
]

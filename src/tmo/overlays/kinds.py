"""The three kinds of overlay, and the two choices the paper leaves open: transfer form, conflicts."""

from __future__ import annotations

from enum import Enum

from tmo.errors import OverlayError


class OverlayKind(Enum):
    PROHIBIT = "prohibit"  # Alg. 1 lines 9–10: π̂(a) ← (1 − l_post(a)) π̂(a)
    TRANSFER = "transfer"  # Alg. 1 lines 11–13: move probability from a source a_j to a target a_i
    PERMIT = "permit"  # Alg. 1 lines 14–15: π̂(a) ← l_post(a) π̂(a)

    @classmethod
    def parse(cls, value: OverlayKind | str) -> OverlayKind:
        return _parse(cls, value, "overlay kind")

    @property
    def order(self) -> int:
        """Alg. 1 line 5: every transfer is applied before any permit or prohibit."""
        return 0 if self is OverlayKind.TRANSFER else 1


class TransferMode(Enum):
    """How a transfer moves probability from source a_j to target a_i (see docs/overlays.md).

    MOVE follows the paper's text: "transfer probability density from a specified source action
    a_j to a specified target action a_i" — the source gives up exactly what the target receives.
    COPY is Alg. 1 line 13 as printed: π̂(a_i) ← (1 − l*) π̂(a_i) + l* π̂(a_j), which copies the
    source's probability onto the target, drops the target's own, and leaves the source as it was.
    REPLACE (beyond the paper) puts the target in the source's place: π̂(a_i) ← max(π̂(a_i),
    l* π̂(a_j)) and the source keeps (1 − l*) of its own. The policy still chooses what it would
    have chosen, only in the target's form ("tell me instead of doing it"): a transfer of one
    action's twin never outweighs a third action the policy preferred, as a MOVE's sum can.
    """

    MOVE = "move"
    COPY = "copy"
    REPLACE = "replace"

    @classmethod
    def parse(cls, value: TransferMode | str) -> TransferMode:
        return _parse(cls, value, "transfer mode")


class ConflictPolicy(Enum):
    """What to do when the overlays together leave no action with positive probability.

    DROP_NEWEST: admit overlays oldest first, leaving out (for this state only) each one that
    would leave no action possible; the person's earlier directives win. DROP_OLDEST: the same,
    newest first. RAISE: raise ConflictError.
    """

    DROP_NEWEST = "drop-newest"
    DROP_OLDEST = "drop-oldest"
    RAISE = "raise"

    @classmethod
    def parse(cls, value: ConflictPolicy | str) -> ConflictPolicy:
        return _parse(cls, value, "conflict policy")


def _parse(kind: type[Enum], value: Enum | str, what: str):
    """An enum member from itself or its value, in any case, with - or _; else an error listing them."""
    if isinstance(value, kind):
        return value
    try:
        return kind(str(value).strip().lower().replace("_", "-"))
    except ValueError:
        choices = ", ".join(member.value for member in kind)
        raise OverlayError(f"unknown {what} {value!r}; use one of: {choices}") from None

"""From a policy's output (Q-values, logits, probabilities) to a distribution the overlays shape."""

from tmo.policies.distributions import (
    log_weights_from_logits,
    log_weights_from_probabilities,
    log_weights_from_q_values,
)
from tmo.policies.policy import OverlayPolicy

__all__ = [
    "OverlayPolicy",
    "log_weights_from_logits",
    "log_weights_from_probabilities",
    "log_weights_from_q_values",
]

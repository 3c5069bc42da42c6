"""What the overlays did over many decisions: how often they changed the distribution (and its
likeliest action: `overruled`), which rule
acted how often, and the entropy of the base and the shaped distributions. A SteeredPolicy keeps
one when asked (`record=True`); the SB3 callback (tmo.policies.sb3_callback) logs one per rollout.

A rule *acted* on a decision when it changed that decision's distribution — not merely when its
precondition held: a prohibit of what was already impossible, or a permit of every action, did
nothing.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tmo.overlays import Shaped

CHANGE = 1e-9  # the total variation below which a distribution counts as unchanged


def entropy(probs: np.ndarray) -> float:
    p = probs[probs > 0]
    return float(-(p * np.log(p)).sum())


def acted(shaped: Shaped) -> set[int]:
    """The overlays that changed this decision's distribution (from its trace)."""
    if shaped.trace is None:
        raise ValueError("which overlays acted is read off a trace: shape with trace=True")
    return {
        step.overlay_id
        for step in shaped.trace.active_steps
        if step.before is not None and np.abs(step.after - step.before).max(initial=0.0) > CHANGE
    }


@dataclass
class Activity:
    decisions: int = 0
    changed: int = 0  # decisions whose distribution the rules changed
    overruled: int = 0  # decisions whose likeliest action the rules changed
    by_rule: Counter = field(default_factory=Counter)  # overlay id -> decisions it changed
    entropy_base: float = 0.0  # sums, over the decisions
    entropy_shaped: float = 0.0

    def add(self, shaped: Shaped) -> None:
        self.decisions += 1
        base, final = shaped.base_probs, shaped.probs
        self.changed += bool(0.5 * np.abs(final - base).sum() > CHANGE)
        self.overruled += int(np.argmax(final)) != int(np.argmax(base))
        self.by_rule.update(acted(shaped))
        self.entropy_base += entropy(base)
        self.entropy_shaped += entropy(final)

    def summary(self) -> dict[str, Any]:
        """Shares and means, as the logger records them (empty when nothing was decided)."""
        if not self.decisions:
            return {}
        n = self.decisions
        out = {
            "changed_share": self.changed / n,
            "overruled_share": self.overruled / n,
            "entropy_base": self.entropy_base / n,
            "entropy_shaped": self.entropy_shaped / n,
        }
        out.update({f"rule_{rule}_acted": count / n for rule, count in sorted(self.by_rule.items())})
        return out

    def reset(self) -> None:
        self.decisions = self.changed = self.overruled = 0
        self.by_rule.clear()
        self.entropy_base = self.entropy_shaped = 0.0

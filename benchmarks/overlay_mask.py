"""What `tmo.wrappers.OverlayMask` adds to a Taxi step (docs/benchmarks.md).

    python benchmarks/overlay_mask.py

20,000 steps of Taxi-v4 with random actions, bare and through the wrapper with two rules
(`north(a)` prohibited; `pickup(a)` only where the passenger is): remembering decisions per state
(the default), shaping every state afresh (`remember=False`), and tracing every step
(`trace=True`). Each figure is the median of five runs, in µs per step.
"""

from __future__ import annotations

import statistics
import time

import gymnasium as gym
import numpy as np

from tmo import OverlayStack
from tmo.examples.taxi import ENV_ID, taxi_domain
from tmo.wrappers import OverlayMask

STEPS = 20_000


def stack() -> OverlayStack:
    rules = OverlayStack(taxi_domain())
    rules.add("prohibit", "north(a)")
    rules.add("prohibit", "~at_passenger(s) -> pickup(a)")
    return rules


def per_step_us(env: gym.Env) -> float:
    actions = np.random.default_rng(0).integers(0, 6, STEPS)
    env.reset(seed=0)
    start = time.perf_counter()
    for action in actions:
        _, _, terminated, truncated, _ = env.step(int(action))
        if terminated or truncated:
            env.reset()
    return (time.perf_counter() - start) / STEPS * 1e6


def main() -> None:
    makers = {
        "bare": lambda: gym.make(ENV_ID),
        "wrapped": lambda: OverlayMask(gym.make(ENV_ID), stack()),
        "afresh": lambda: OverlayMask(gym.make(ENV_ID), stack(), remember=False),
        "traced": lambda: OverlayMask(gym.make(ENV_ID), stack(), trace=True),
    }
    runs = {name: [] for name in makers}
    for _ in range(5):  # the variants in turn, so that a slow phase falls on all of them
        for name, make in makers.items():
            runs[name].append(per_step_us(make()))
    bare = statistics.median(runs["bare"])
    for name, samples in runs.items():
        value = statistics.median(samples)
        print(f"{name:8} {value:7.1f} µs per step  ({value / bare:.1f}× a bare step)")


if __name__ == "__main__":
    main()

"""`tmo bench env`: kitchen environment steps per second, with the simulated person judging.

The actions are drawn in advance (uniformly over the feasible ones, so the person sees both
right and wrong actions, and corrections are performed), so the agent costs nothing.
"""

from __future__ import annotations

import platform
import time
from typing import Any

import numpy as np

from tmo.kitchen import KitchenEnv


def run(steps: int = 100_000, seed: int = 0) -> dict[str, Any]:
    env = KitchenEnv(goal_conditioned=True)
    rng = np.random.default_rng(seed)
    draws = rng.random(steps)
    _, info = env.reset(seed=seed)
    episodes, judged = 1, {"correct": 0, "wrong": 0, "wrong_support": 0}
    start = time.perf_counter()
    for i in range(steps):
        feasible = np.flatnonzero(info["action_mask"])
        _, _, terminated, truncated, info = env.step(feasible[int(draws[i] * feasible.size)])
        judged[info["judgement"]] += 1
        if terminated or truncated:
            _, info = env.reset()
            episodes += 1
    seconds = time.perf_counter() - start
    return {
        "benchmark": "env",
        "steps": steps,
        "episodes": episodes,
        "judged": judged,
        "steps_per_second": round(steps / seconds),
        "python": platform.python_version(),
    }

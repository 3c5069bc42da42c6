"""`tmo bench train`: one base model with the Fig. 4 protocol, timed."""

from __future__ import annotations

import platform
import time
from typing import Any

import torch

from tmo.kitchen.meals import sample_meals
from tmo.learning.config import DQNConfig
from tmo.learning.protocol import train_base


def run(episodes: int = 500, meals: int = 50, seed: int = 0) -> dict[str, Any]:
    training, _ = sample_meals(seed, meals)
    start = time.perf_counter()
    model, records = train_base(training, episodes, DQNConfig(goal_conditioned=True, seed=seed))
    seconds = time.perf_counter() - start
    steps = sum(r.steps for r in records)
    return {
        "benchmark": "train",
        "episodes": episodes,
        "meals": meals,
        "steps": steps,
        "updates": model.updates,
        "seconds": round(seconds, 2),
        "updates_per_second": round(model.updates / seconds),
        "steps_per_second": round(steps / seconds),
        "torch": torch.__version__,
        "torch_threads": torch.get_num_threads(),
        "python": platform.python_version(),
    }

"""The default base model of `tmo session` and `tmo console`: goal-conditioned, 50 meals × 500
episodes, seed 0, trained once and cached under ~/.cache/tmo (or $TMO_CACHE), in a directory
named by its settings too, so that a model cached under other defaults is never picked up."""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

from tmo.learning.config import DQNConfig

EPISODES = 500
MEALS = 50


def _directory() -> Path:
    config = DQNConfig(goal_conditioned=True, seed=0)
    settings = hashlib.sha256(json.dumps(config.to_dict(), sort_keys=True).encode()).hexdigest()[:10]
    root = Path(os.environ.get("TMO_CACHE", Path.home() / ".cache" / "tmo"))
    return root / "models" / f"goal-{MEALS}x{EPISODES}-seed0-{settings}"


def cached_default_model() -> Path | None:
    directory = _directory()
    return directory if (directory / "model.pt").is_file() else None


def default_model(progress: Callable[[Any], None] | None = None) -> Path:
    """The model's directory, training it first if it is not cached (`progress` hears each episode)."""
    cached = cached_default_model()
    if cached is not None:
        return cached
    from tmo.kitchen.meals import sample_meals
    from tmo.learning.checkpoint import save
    from tmo.learning.protocol import train_base

    config = DQNConfig(goal_conditioned=True, seed=0)
    training, _ = sample_meals(0, MEALS)
    model, _ = train_base(training, EPISODES, config, progress)
    directory = _directory()
    save(model, directory, {"training_meals": [m.index for m in training], "episodes": EPISODES, "seed": 0})
    return directory

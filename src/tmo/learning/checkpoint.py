"""Checkpoints: the weights, the configuration and a fingerprint of the action set and the
observation layout. Loading refuses one made for another layout and never unpickles objects."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import torch

from tmo.errors import TmoError
from tmo.kitchen.actions import ACTION_TERMS
from tmo.kitchen.state import FEATURES, GOAL_FEATURES, MEMORY_FEATURES
from tmo.learning.config import DQNConfig
from tmo.learning.dqn import DQN

FORMAT = "tmo-dqn/1"
WEIGHTS, METADATA = "model.pt", "model.json"


class CheckpointError(TmoError, ValueError):
    """A checkpoint that cannot be used here: unreadable, corrupt, or for another layout."""


def layout_fingerprint(config: DQNConfig) -> dict[str, Any]:
    features = [
        *FEATURES,
        *(GOAL_FEATURES if config.goal_conditioned else ()),
        *(MEMORY_FEATURES if config.support_memory else ()),
    ]
    actions = [str(a) for a in ACTION_TERMS]
    return {
        "actions": len(actions),
        "actions_sha256": hashlib.sha256("\n".join(actions).encode()).hexdigest(),
        "features": len(features),
        "features_sha256": hashlib.sha256("\n".join(features).encode()).hexdigest(),
    }


def save(model: DQN, directory: str | Path, extra: dict[str, Any] | None = None) -> Path:
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    fingerprint = layout_fingerprint(model.config)
    torch.save(
        {"format": FORMAT, "state_dict": model.q_network.state_dict(), "fingerprint": fingerprint},
        directory / WEIGHTS,
    )
    meta = {"format": FORMAT, "config": model.config.to_dict(), "fingerprint": fingerprint, **(extra or {})}
    (directory / METADATA).write_text(json.dumps(meta, indent=2))
    return directory


def load(directory: str | Path) -> tuple[DQN, dict[str, Any]]:
    """The model and its metadata (configuration, training meals…)."""
    directory = Path(directory)
    weights, metadata = directory / WEIGHTS, directory / METADATA
    for path in (weights, metadata):
        if not path.is_file():
            raise CheckpointError(f"{directory} is not a tmo model: {path.name} is missing")
    try:
        meta = json.loads(metadata.read_text())
        config = DQNConfig.from_dict(meta["config"])
    except (ValueError, KeyError, TypeError) as error:
        raise CheckpointError(f"{metadata} is corrupt: {error}") from None
    try:
        payload = torch.load(weights, map_location="cpu", weights_only=True)
    except Exception as error:  # torch raises several kinds for a damaged or foreign file
        raise CheckpointError(
            f"{weights} cannot be read as a tmo checkpoint: it is damaged, or holds more than tensors "
            f"({type(error).__name__}); tmo never unpickles objects from a checkpoint"
        ) from None
    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        raise CheckpointError(f"{weights} is not a {FORMAT} checkpoint")
    expected = layout_fingerprint(config)
    stored = payload.get("fingerprint", {})
    if stored != expected:
        raise CheckpointError(
            f"{weights} was made for {stored.get('actions')} actions and {stored.get('features')} observation "
            f"features (or another ordering of them); this kitchen has {expected['actions']} and "
            f"{expected['features']}: retrain the model"
        )
    model = DQN(expected["features"], expected["actions"], config)
    try:
        model.load_weights(payload["state_dict"])
    except (RuntimeError, KeyError, TypeError) as error:
        raise CheckpointError(
            f"{weights} does not fit the network its configuration describes: {error}"
        ) from None
    broken = [
        name for name, tensor in model.q_network.state_dict().items() if not torch.isfinite(tensor).all()
    ]
    if broken:
        raise CheckpointError(
            f"{weights} has weights that are NaN or infinite ({', '.join(broken)}): retrain the model"
        )
    return model, meta


def to_files(model: DQN, extra: dict[str, Any] | None = None) -> dict[str, bytes]:
    """The checkpoint's files as bytes, to send where no disk is shared (a Ray worker's result)."""
    import tempfile

    with tempfile.TemporaryDirectory() as scratch:
        directory = save(model, Path(scratch) / "model", extra)
        return {name: (directory / name).read_bytes() for name in (WEIGHTS, METADATA)}


def from_files(files: dict[str, bytes]) -> tuple[DQN, dict[str, Any]]:
    """`load` of a checkpoint given as bytes (to_files), with the same checks."""
    import tempfile

    with tempfile.TemporaryDirectory() as scratch:
        directory = Path(scratch) / "model"
        write_files(files, directory)
        return load(directory)


def write_files(files: dict[str, bytes], directory: str | Path) -> Path:
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    for name in (WEIGHTS, METADATA):
        if name not in files:
            raise CheckpointError(f"a checkpoint sent as files lacks {name}")
        (directory / name).write_bytes(files[name])
    return directory

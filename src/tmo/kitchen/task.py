"""The collaborative breakfast as a tmo.tasks.Task: the default of `tmo session` and `tmo console`
(`--task tmo.kitchen.task:task` says so explicitly). Its session is its own — the simulated person
judges every step and corrects the wrong ones, and the kitchen's interpreter reads goals and
corrections as well as rules — so `own_session` is set and the commands run tmo.session.engine."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tmo.kitchen import KitchenEnv
from tmo.kitchen.lexicon import action_phrase, kitchen_words
from tmo.kitchen.predicates import kitchen_domain
from tmo.kitchen.state import FEATURES
from tmo.tasks import Task


class _Checkpoint:
    output = "q_values"

    def __init__(self, path: str):
        from tmo.learning.checkpoint import load

        self.model, _ = load(Path(path))

    def values(self, observation: Any):
        return self.model.q_values(observation)


def _describe(observation: Any) -> list[str]:
    """What is out and done in the kitchen, then how many things are still in storage."""
    on = [f for f, value in zip(FEATURES, observation[: len(FEATURES)], strict=True) if value]
    stored = [f for f in on if f.startswith("in_storage")]
    return [*(f for f in on if not f.startswith("in_storage")), f"{len(stored)} things in storage"]


task = Task(
    name="kitchen",
    make_env=lambda: KitchenEnv(goal_conditioned=True),
    domain=kitchen_domain,
    phrasebook=None,
    load_policy=lambda path: _Checkpoint(path or str(_default_model_dir())),
    describe=_describe,
    action_phrase=action_phrase,
    own_session=True,
    lexicon=kitchen_words,
)


def _default_model_dir() -> Path:
    from tmo.learning.default_model import default_model

    return default_model()

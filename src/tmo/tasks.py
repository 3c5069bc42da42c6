"""A task: what `tmo session` and `tmo console` need to run a policy on an environment and steer it
with sentences. The kitchen is one (tmo.kitchen.task:task); tmo.examples.taxi:task is another.

    tmo session --task tmo.examples.taxi:task
    tmo console --task my_package.my_module:task

A task names an environment factory, the domain its rules are written in, the phrasebook its
directives are read with, a policy loader, and how a state is shown to a person.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from tmo.domain import Domain
from tmo.errors import TmoError
from tmo.language.phrasebook import Phrasebook


class TaskError(TmoError, ValueError):
    """A task that cannot be found or used."""


class TaskPolicy(Protocol):
    """A trained policy as a task gives it: its output for an observation, and which kind."""

    output: str  # "q_values", "logits" or "probs"

    def values(self, observation: Any) -> np.ndarray: ...


@dataclass(frozen=True)
class Task:
    name: str
    make_env: Callable[[], Any]  # a fresh Gymnasium env
    domain: Callable[[], Domain]
    phrasebook: Phrasebook | None  # None only for a task with a session (and interpreter) of its own
    load_policy: Callable[[str | None], TaskPolicy]  # a model path, or None for the task's default
    describe: Callable[[Any], Sequence[str]]  # an observation, as lines a person reads
    action_phrase: Callable[[str], str] = lambda name: name  # "north" -> "go north"
    state_of: Callable[[Any, Any], Any] | None = None  # (env, observation) -> what predicates read
    max_steps: int = 200
    # The kitchen brings a session of its own (tmo.session.engine.Session: a simulated person who
    # judges and corrects, meal preferences, its own interpreter); the CLI and the console run it
    # with the kitchen's options. Every other task gets tmo.session.task_session.TaskSession.
    own_session: bool = False
    # The words for the task's actions, things, conditions, regions, subgoals and roles
    # (tmo.language.words.Lexicon, or a function giving one); None: read from the phrasebook.
    lexicon: Any = None


def load_task(spec: str) -> Task:
    """`module:name` (or `module`, whose `task` is taken): the Task it names."""
    module_name, _, attribute = spec.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as error:
        raise TaskError(f"cannot import the task module {module_name!r}: {error}") from None
    task = getattr(module, attribute or "task", None)
    if task is None:
        raise TaskError(f"{module_name} has no {attribute or 'task'!r}; a task is given as MODULE:NAME")
    if callable(task) and not isinstance(task, Task):
        task = task()
    if not isinstance(task, Task):
        raise TaskError(f"{spec} is a {type(task).__name__}, not a tmo.tasks.Task")
    return task

"""A task: what `tmo session` and `tmo console` need to run a policy on an environment and steer it
with sentences. The kitchen is one (tmo.kitchen.task:task); tmo.examples.taxi:task and
tmo.examples.mountaincar:task are others; every task runs in the same session.

    tmo session --task tmo.examples.taxi:task
    tmo console --task my_package.my_module:task

A task names an environment factory, the domain its rules are written in, the words its
directives are read with (a phrasebook, or a lexicon), a policy loader, and how a state is shown
to a person. A task may also supply parts the session uses when they are there: a simulated
person who judges the robot's steps (`person`), subgoals the person names and orders (`goals`),
how the environment takes a step the person named (`take_next`), and what the robot says as it
acts (`robot_says`).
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

Env = Any  # a Gymnasium environment


class TaskError(TmoError, ValueError):
    """A task that cannot be found or used."""


class TaskPolicy(Protocol):
    """A trained policy as a task gives it: its output for an observation, and which kind."""

    output: str  # "q_values", "logits" or "probs"

    def values(self, observation: Any) -> np.ndarray: ...


class SimulatedPerson(Protocol):
    """A person the task simulates, who judges each of the robot's steps for one of their
    preferences, chosen by number (the kitchen's: the meal they want, which the robot does not
    know). The environment's `step` does the judging and correcting; this says how the session
    starts it for a preference and what it records of the judgements."""

    preferences: int  # numbered 0 … preferences - 1
    default: int  # the one a session runs when none is chosen

    def reset_options(self, preference: int) -> dict[str, Any]: ...  # `env.reset` options

    def name(self, preference: int) -> str: ...  # as a person reads it

    def would_judge(self, env: Env, action: int) -> str | None:
        """How the person would judge `action` taken now instead (None: not asked now)."""
        ...

    def step_record(self, info: dict[str, Any]) -> dict[str, Any]:
        """What the session records of a step's judgement, from the step's info."""
        ...

    def outcome(self, env: Env) -> dict[str, Any]:
        """How it went so far (errors, completed …), for the transcript."""
        ...

    def shown(self, env: Env) -> dict[str, Any]:
        """What a console shows of it: `lines`, a `status`, what to say when it is `over`, and
        fields of its own."""
        ...

    def owed(self, env: Env) -> int | None:
        """The step the person's last correction makes next, if one is owed."""
        ...

    def possible(self, env: Env) -> Any:
        """The actions possible now, whatever a correction owes (a boolean mask)."""
        ...


class Goals(Protocol):
    """Subgoals the person names and orders ("first the oatmeal, then the pastry"); the lexicon's
    subgoal concepts name them, by key."""

    def set(self, env: Env, subgoals: tuple[str, ...]) -> Any:
        """The goal is these subgoals, in order (none: no goal); the observation after."""
        ...

    def complete(self, env: Env, subgoal: str) -> Any:
        """The person says the subgoal is done; the observation after."""
        ...


@dataclass(frozen=True)
class Task:
    """A task for `tmo session` and `tmo console`.

    name          what the task is called (journals record it; a resumed journal must match)
    make_env      a fresh Gymnasium env; its feasible actions come from `env.action_masks()`
                  (sb3-contrib's convention) or `info["action_mask"]`, or all are feasible
    domain        the tmo.Domain the rules are written in: its actions are the env's, in order
    phrasebook    what the actions, conditions and regions are called (tmo.language.phrasebook);
                  a region's key is the full name of its `enters_…` predicate
    load_policy   a model path, or None for the task's default → a TaskPolicy
    describe      an observation → lines a person reads
    action_phrase an action's name → a bare verb phrase, as in "I <phrase>" ("north" → "go north")
    state_of      (env, observation) → what the predicates read, when that is not the observation
    max_steps     the steps of one episode the session takes at most
    lexicon       a tmo.language.words.Lexicon (or a function giving one) instead of the
                  phrasebook's: things, subgoals and roles as well as actions and regions
    person        a simulated person who judges the steps (SimulatedPerson), or None
    goals         the subgoals the person names (Goals), or None
    take_next     (env, action) → None: how the env takes a step the person named ("you add
                  the milk"), when it takes such steps itself; None: the session takes it next
    robot_says    an action's name → what the robot says as it takes it ("I add the milk.");
                  None: "I <action_phrase>."
    env_for       a policy → an env made for it (a checkpoint that says how it was trained);
                  None: `make_env()`
    """

    name: str
    make_env: Callable[[], Any]
    domain: Callable[[], Domain]
    phrasebook: Phrasebook | None  # None when `lexicon` is given
    load_policy: Callable[[str | None], TaskPolicy]
    describe: Callable[[Any], Sequence[str]]
    action_phrase: Callable[[str], str] = lambda name: name
    state_of: Callable[[Any, Any], Any] | None = None
    max_steps: int = 200
    lexicon: Any = None
    person: SimulatedPerson | None = None
    goals: Goals | None = None
    take_next: Callable[[Any, int], None] | None = None
    robot_says: Callable[[str], str] | None = None
    env_for: Callable[[TaskPolicy], Any] | None = None

    def __post_init__(self) -> None:
        if self.phrasebook is None and self.lexicon is None:
            raise TaskError(f"the task {self.name!r} needs a phrasebook or a lexicon for its directives")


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


def from_sb3(
    env: str | Callable[[], Any],
    model: Any,
    *,
    name: str | None = None,
    domain: Domain | Callable[[], Domain] | None = None,
    action_names: Sequence[str] | None = None,
    phrasebook: Phrasebook | None = None,
    lexicon: Any = None,
    describe: Callable[[Any], Sequence[str]] | None = None,
    state_of: Callable[[Any, Any], Any] | None = None,
    algorithm: Any = None,
    max_steps: int = 200,
) -> Task:
    """A Task from a trained stable-baselines3 model, in one call.

    `env`: a Gymnasium id ("CartPole-v1") or a function making the env. `model`: the SB3 model,
    or the path of its zip (loaded with `algorithm` — DQN, PPO, "A2C", … — or the algorithm its
    zip names). `domain`: the rules' domain; by default the env's actions (named `action_names`,
    or the env's own action meanings, or action_0 …), each with an action predicate of its own
    name, so that "don't push_left" has a rule to be. `phrasebook` / `lexicon`: the words for
    them; by default each action's name, with "_" read as a space. `describe`: an observation as
    lines (by default its numbers, rounded)."""
    import gymnasium

    make_env = (lambda: gymnasium.make(env)) if isinstance(env, str) else env
    loaded = _sb3_model(model, algorithm)
    if domain is None:
        domain = _actions_domain(make_env(), action_names)
    domain_of = domain if callable(domain) else (lambda: domain)
    if phrasebook is None and lexicon is None:
        phrasebook = Phrasebook({str(a): (str(a).replace("_", " "),) for a in domain_of().actions}, {})

    def load_policy(path: str | None) -> TaskPolicy:
        from tmo.overlays import OverlayStack
        from tmo.policies.sb3 import SteeredPolicy

        chosen = loaded if path is None else _sb3_model(path, algorithm or type(loaded))
        return _SB3Policy(SteeredPolicy(chosen, OverlayStack(domain_of())))

    return Task(
        name=name or (env if isinstance(env, str) else domain_of().name),
        make_env=make_env,
        domain=domain_of,
        phrasebook=phrasebook,
        lexicon=lexicon,
        load_policy=load_policy,
        describe=describe or _numbers,
        action_phrase=lambda action: action.replace("_", " "),
        state_of=state_of,
        max_steps=max_steps,
    )


class _SB3Policy:
    """An SB3 model's base output for a session (the session's stack shapes it)."""

    def __init__(self, steered: Any):
        self.steered, self.output = steered, steered.output

    def values(self, observation: Any) -> np.ndarray:
        return self.steered.values(observation)


def _sb3_model(model: Any, algorithm: Any) -> Any:
    if not isinstance(model, str | bytes) and not hasattr(model, "__fspath__"):
        return model
    import stable_baselines3
    from stable_baselines3.common.save_util import load_from_zip_file

    if algorithm is None:
        algorithm = _algorithm_of(model, load_from_zip_file)
    if isinstance(algorithm, str):
        found = getattr(stable_baselines3, algorithm.upper(), None)
        if found is None:
            import sb3_contrib

            found = {"MASKABLEPPO": sb3_contrib.MaskablePPO, "QRDQN": sb3_contrib.QRDQN}.get(
                algorithm.upper()
            )
        if found is None:
            raise TaskError(f"stable-baselines3 has no algorithm {algorithm!r}")
        algorithm = found
    return algorithm.load(model, device="cpu")


def _algorithm_of(path: Any, load_from_zip_file: Callable) -> str:
    """Which algorithm saved an SB3 zip, from its policy class and its hyperparameters."""
    data, _, _ = load_from_zip_file(path, device="cpu", load_data=True)
    data = data or {}
    policy = str(data.get("policy_class", ""))
    if "QRDQN" in policy:
        return "QRDQN"
    if "dqn" in policy.lower():
        return "DQN"
    if "Maskable" in policy:
        return "MaskablePPO"
    if "clip_range" in data:
        return "PPO"
    if "ent_coef" in data:
        return "A2C"
    raise TaskError(f"cannot tell which algorithm saved {path}: give algorithm=DQN, PPO, …")


def _actions_domain(env: Any, names: Sequence[str] | None) -> Domain:
    domain = Domain.from_env(env, names)
    for action in domain.actions:
        domain.add_action_predicate(str(action), [str(action)], doc=f"the action {action}")
    return domain


def _numbers(observation: Any) -> list[str]:
    values = np.asarray(observation, dtype=float).ravel()
    return ["observation: " + ", ".join(f"{v:.3g}" for v in values[:16]) + (" …" if values.size > 16 else "")]

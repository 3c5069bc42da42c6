"""The collaborative breakfast as a tmo.tasks.Task: the default of `tmo session` and `tmo console`
(`--task tmo.kitchen.task:task` says so explicitly). It runs in the session every task runs in,
with the parts a task may supply: the simulated person who judges every step and corrects the
wrong ones (for one of the meal preferences, which the robot does not know), the dishes as
subgoals the person names and orders, the person's corrections taken as the env takes its own
(forced, not judged), and the robot's words for its steps ("Please add the milk to the pan.")."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tmo.kitchen import KitchenEnv
from tmo.kitchen.actions import ACTIONS
from tmo.kitchen.env import TEST_STEP_CAP, feasible_actions
from tmo.kitchen.items import DISHES
from tmo.kitchen.lexicon import action_phrase, kitchen_words, spoken
from tmo.kitchen.meals import all_meals
from tmo.kitchen.predicates import kitchen_domain
from tmo.kitchen.state import FEATURES, GOAL_FEATURES, feature
from tmo.tasks import Task

NAMES = tuple(str(a) for a in ACTIONS)
DEFAULT_MEAL = 137


class DQNPolicy:
    """A trained DQN (tmo.learning.dqn) as a task's policy: its Q-values, and the configuration
    it was trained with, which says what its env must be (`_env_for`)."""

    output = "q_values"

    def __init__(self, model: Any):
        self.model, self.config = model, model.config

    def values(self, observation: Any):
        return self.model.q_values(observation)


def load_policy(path: str | None) -> DQNPolicy:
    """The checkpoint at `path` (tmo.learning.checkpoint), or the default model."""
    from tmo.learning.checkpoint import load

    model, _ = load(Path(path) if path else _default_model_dir())
    return DQNPolicy(model)


class KitchenPerson:
    """The simulated person of the paper (§4.2.1): judges each step against their meal's CC-HTN
    and corrects a wrong one (tmo.kitchen.person); a session runs one meal preference."""

    default = DEFAULT_MEAL

    @property
    def preferences(self) -> int:
        return len(all_meals())

    def reset_options(self, preference: int) -> dict[str, Any]:
        # the goal is the person's to give ("let's make the oatmeal"): none until then
        return {"meal": all_meals()[preference], "high_level_goal": True}

    def name(self, preference: int) -> str:
        return str(all_meals()[preference])

    def would_judge(self, env: KitchenEnv, action: int) -> str | None:
        return None if env.pending is not None else env.preview(action)

    def step_record(self, info: dict[str, Any]) -> dict[str, Any]:
        correction = info["correction"]
        return {
            "judgement": info["judgement"],
            "wrong_moment": info["wrong_moment"],
            "correction": None if correction is None else NAMES[correction],
            "dish_completed": info["dish_completed"],
        }

    def outcome(self, env: KitchenEnv) -> dict[str, Any]:
        return {
            "meal": str(env.person.meal),
            "meal_id": env.person.meal.index,
            "errors": dict(env.errors),
            "wrong_moment": env.wrong_moment,
            "completed": bool(env.person.meal_complete(env.done)),
        }

    def owed(self, env: KitchenEnv) -> int | None:
        return env.pending

    def possible(self, env: KitchenEnv) -> Any:
        return feasible_actions(env.state)

    def shown(self, env: KitchenEnv) -> dict[str, Any]:
        state, goal = env.state, env.goal
        kitchen = [f for f, on in zip(FEATURES, state, strict=True) if on and not f.startswith("in_storage")]
        goal_names = [g for g, on in zip(GOAL_FEATURES, goal, strict=True) if on]
        done = [d for d in DISHES if state[FEATURES.index(f"done({d})")]]
        errors = dict(env.errors)
        pending = None if env.pending is None else NAMES[env.pending]
        return {
            "lines": [
                "goal: " + (", ".join(goal_names) if goal_names else "none yet"),
                *kitchen,
                "dishes done: " + (", ".join(done) or "none"),
                f"corrections so far: {errors['wrong']} wrong, {errors['wrong_support']} wrong support",
            ],
            "status": f"next: the person's correction, {pending}" if pending else "",
            "over": "the meal is done",
            "meal": str(env.person.meal),
            "goal": goal_names,
            "kitchen": kitchen,
            "dishes_done": done,
            "errors": errors,
            "pending_correction": pending,
        }


class KitchenGoals:
    """The dishes, as the person names and orders them: the goal features of the observation."""

    def set(self, env: KitchenEnv, subgoals: tuple[str, ...]) -> Any:
        env.set_goal(dishes=subgoals)
        return env.observation()

    def complete(self, env: KitchenEnv, subgoal: str) -> Any:
        env._state[feature(f"done({subgoal})")] = 1
        return env.observation()


def _take_next(env: KitchenEnv, action: int) -> None:
    """The person's correction, taken as the env takes its own: forced, not judged."""
    env.pending = action


def _env_for(policy: Any) -> KitchenEnv:
    config = policy.config
    return KitchenEnv(
        goal_conditioned=config.goal_conditioned,
        support_memory=config.support_memory,
        max_steps=config.test_step_cap,
    )


def _describe(observation: Any) -> list[str]:
    """What is out and done in the kitchen, then how many things are still in storage."""
    on = [f for f, value in zip(FEATURES, observation[: len(FEATURES)], strict=True) if value]
    stored = [f for f in on if f.startswith("in_storage")]
    return [*(f for f in on if not f.startswith("in_storage")), f"{len(stored)} things in storage"]


def _default_model_dir() -> Path:
    from tmo.learning.default_model import default_model

    return default_model()


task = Task(
    name="kitchen",
    make_env=lambda: KitchenEnv(goal_conditioned=True),
    domain=kitchen_domain,
    phrasebook=None,
    load_policy=load_policy,
    describe=_describe,
    action_phrase=action_phrase,
    max_steps=TEST_STEP_CAP,
    lexicon=kitchen_words,
    person=KitchenPerson(),
    goals=KitchenGoals(),
    take_next=_take_next,
    robot_says=spoken,
    env_for=_env_for,
)


def kitchen_session(model: Any, meal: Any, **options: Any):
    """A session of the kitchen with a trained DQN (tmo.learning.dqn) for one meal preference
    (a tmo.kitchen.Meal): `options` as tmo.session.session.Session takes them."""
    from tmo.session.session import Session

    return Session(task, DQNPolicy(model), preference=meal.index, **options)

"""The collaborative breakfast task as a Gymnasium environment, `tmo/Kitchen-v0`.

Observation: MultiBinary — the 69 state features of `tmo.kitchen.state.FEATURES`, followed, with
`goal_conditioned=True`, by the 14 goal features of `GOAL_FEATURES` (a high-level goal sets only
the dish types). Actions: Discrete(79), the grounded actions of `tmo.kitchen.actions.ACTIONS`.
Feasible actions (those whose preconditions hold) are in `info["action_mask"]` and
`env.action_masks()`; while a correction is pending only the corrective action is feasible, and
whatever action is passed, the correction is what is performed. An infeasible action counts as
completely wrong and changes nothing.

Episodes end when the meal is complete (+1.0) or the state is unrecoverable (−1.0), and are
truncated at `max_steps` (50 in testing; TRAIN_STEP_CAP = 45 in training).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from tmo.kitchen.actions import ACTIONS, alternative_of
from tmo.kitchen.meals import Meal, all_meals
from tmo.kitchen.person import (
    REWARD_DISH,
    REWARD_MEAL,
    REWARD_UNRECOVERABLE,
    REWARD_WRONG,
    REWARD_WRONG_SUPPORT,
    WRONG,
    WRONG_SUPPORT,
    SimulatedPerson,
)
from tmo.kitchen.state import FEATURES, GOAL_FEATURES, MEMORY_FEATURES, feature, initial_state_features

TRAIN_STEP_CAP = 45
TEST_STEP_CAP = 50

N_FEATURES, N_GOAL, N_ACTIONS = len(FEATURES), len(GOAL_FEATURES), len(ACTIONS)

# Preconditions as one matrix: an action is feasible when required·s equals its number of
# required features and no forbidden feature is on (each forbidden one subtracts N_FEATURES+1).
_PRECONDITIONS = np.zeros((N_ACTIONS, N_FEATURES))
_REQUIRED = np.zeros(N_ACTIONS)
for _i, _action in enumerate(ACTIONS):
    _PRECONDITIONS[_i, list(_action.requires)] = 1.0
    _PRECONDITIONS[_i, list(_action.forbids)] = -(N_FEATURES + 1.0)
    _REQUIRED[_i] = len(_action.requires)
_SETS = [np.array(a.sets, dtype=np.intp) for a in ACTIONS]
_CLEARS = [np.array(a.clears, dtype=np.intp) for a in ACTIONS]
_MILK, _WATER = feature("in_pan(milk)"), feature("in_pan(water)")
_ERROR = feature("error(milk_and_water)")
_DONE = {dish: feature(f"done({dish})") for dish in ("oatmeal", "cereal", "pastry")}
_INITIAL = np.zeros(N_FEATURES, dtype=np.int8)
_INITIAL[list(initial_state_features())] = 1


def feasible_actions(state: np.ndarray) -> np.ndarray:
    """Which actions' preconditions hold in a state (its first 69 features are read)."""
    return _PRECONDITIONS @ state[:N_FEATURES] == _REQUIRED


class KitchenEnv(gym.Env):
    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["ansi"], "render_fps": 1}

    def __init__(
        self,
        meals: Sequence[Meal | int] | None = None,
        goal_conditioned: bool = False,
        high_level_goal: bool = False,
        max_steps: int = TEST_STEP_CAP,
        render_mode: str | None = None,
        support_memory: bool = False,
        corrections: str = "any",
    ):
        if render_mode not in (None, "ansi"):
            raise ValueError(f"render_mode must be None or 'ansi', got {render_mode!r}")
        if max_steps < 1:
            raise ValueError(f"max_steps must be at least 1, got {max_steps!r}")
        catalogue = all_meals()
        self.meals: tuple[Meal, ...] = tuple(
            catalogue[m] if isinstance(m, int | np.integer) else m
            for m in (meals if meals is not None else catalogue)
        )
        if not self.meals:
            raise ValueError("the environment needs at least one meal")
        self.goal_conditioned = goal_conditioned
        self.high_level_goal = high_level_goal
        self.max_steps = max_steps
        self.render_mode = render_mode
        self.support_memory = support_memory
        self.corrections = corrections
        SimulatedPerson(self.meals[0], corrections)  # refuses an unknown kind of corrections now
        self.observation_space = spaces.MultiBinary(
            N_FEATURES + (N_GOAL if goal_conditioned else 0) + (len(MEMORY_FEATURES) if support_memory else 0)
        )
        self.action_space = spaces.Discrete(N_ACTIONS)
        self._state = _INITIAL.copy()
        self._goal = np.zeros(N_GOAL, dtype=np.int8)
        self.person: SimulatedPerson | None = None
        self.done: frozenset[int] = frozenset()
        self.pending: int | None = None
        self.steps = 0
        self.errors = {"wrong": 0, "wrong_support": 0}
        self.wrong_moment = 0  # of the wrong actions: a step of the meal taken before it was due
        self._memory = np.zeros(len(MEMORY_FEATURES), dtype=np.int8)
        self.history: list[dict[str, Any]] = []

    # -- Gymnasium API ------------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        options = options or {}
        meal = options.get("meal")
        if meal is None:
            meal = self.meals[int(self.np_random.integers(len(self.meals)))]
        elif isinstance(meal, int | np.integer):
            meal = all_meals()[int(meal)]
        self.person = SimulatedPerson(meal, self.corrections, self.np_random)
        self._state = _INITIAL.copy()
        self.done = frozenset()
        self.pending = None
        self.steps = 0
        self.errors = {"wrong": 0, "wrong_support": 0}
        self.wrong_moment = 0
        self._memory[:] = 0
        self.history = []
        high_level = options.get("high_level_goal", self.high_level_goal)
        self.set_goal(dishes=meal.dishes) if high_level else self._set_meal_goal(meal)
        mask = self.action_masks()
        return self.observation(), {
            "action_mask": mask.astype(np.int8),
            "meal": meal.index,
            "meal_name": str(meal),
        }

    def step(self, action):
        if self.person is None:
            raise RuntimeError("call reset() before step()")
        chosen = int(action)
        if not 0 <= chosen < N_ACTIONS:
            raise ValueError(f"action {action!r} is outside Discrete({N_ACTIONS})")
        forced = self.pending is not None
        performed = self.pending if forced else chosen
        self.pending = None
        self.steps += 1
        person = self.person
        feasible = bool(self._feasible()[performed])
        judgement = person.judge(performed if feasible else None, self.done, self.np_random)
        before = self.done
        wrong_moment = judgement.kind == WRONG and self._is_early(performed)
        if judgement.correct:
            self.done = before | {performed}
            self._apply(performed)
            self._remember_support(performed)
            reward = 0.0
        else:
            self.errors[judgement.kind] += 1
            self.wrong_moment += wrong_moment
            reward = REWARD_WRONG_SUPPORT if judgement.kind == WRONG_SUPPORT else REWARD_WRONG
            if feasible and judgement.kind != WRONG_SUPPORT and ACTIONS[performed].stays_when_wrong:
                self._apply(performed)
            self.pending = judgement.correction
        terminated, dish = False, None
        if self._state[_MILK] and self._state[_WATER]:  # spoiled: nothing can be done any more
            self._state[_ERROR] = 1
            reward, terminated, self.pending = REWARD_UNRECOVERABLE, True, None
        else:
            self.done = self._skip_satisfied(self.done)
            if self.pending is not None and self.pending in self.done:
                self.pending = None  # the correction was taken as done: its effect holds already
            dish = person.completed_dish(before, self.done)
            if dish is not None:
                self._state[_DONE[dish]] = 1
                terminated = person.meal_complete(self.done)
                reward += REWARD_MEAL if terminated else REWARD_DISH
        truncated = not terminated and self.steps >= self.max_steps
        event = {
            "step": self.steps,
            "chosen": chosen,
            "performed": performed,
            "forced": forced,
            "judgement": judgement.kind,
            "wrong_moment": wrong_moment,
            "correction": self.pending,
            "reward": reward,
            "dish_completed": dish,
            "unrecoverable": bool(self._state[_ERROR]),
        }
        self.history.append(event)
        info = dict(event)
        info["errors"] = dict(self.errors)
        info["action_mask"] = self.action_masks().astype(np.int8)
        info["meal"] = person.meal.index
        return self.observation(), reward, terminated, truncated, info

    def action_masks(self) -> np.ndarray:
        """Feasible actions (sb3-contrib's convention): only the correction while one is pending."""
        if self.pending is not None:
            mask = np.zeros(N_ACTIONS, dtype=bool)
            mask[self.pending] = True
            return mask
        return self._feasible()

    def render(self) -> str | None:
        if self.render_mode != "ansi":
            return None
        return render_ansi(self)

    # -- goals ---------------------------------------------------------------------------

    def set_goal(
        self, dishes: Sequence[str] = (), variant: str | None = None, pastry: str | None = None
    ) -> None:
        """Set the goal features: the dish types (a high-level goal), and optionally the variant."""
        goal = np.zeros(N_GOAL, dtype=np.int8)
        for dish in dishes:
            goal[GOAL_FEATURES.index(f"goal_dish({dish})")] = 1
        if variant is not None:
            goal[GOAL_FEATURES.index(f"goal_variant({variant})")] = 1
        if pastry is not None:
            goal[GOAL_FEATURES.index(f"goal_pastry({pastry})")] = 1
        self._goal = goal

    def _set_meal_goal(self, meal: Meal) -> None:
        self.set_goal(
            dishes=meal.dishes, variant=None if meal.main == "cereal" else meal.main, pastry=meal.side
        )

    # -- internals -------------------------------------------------------------------------

    @property
    def state(self) -> np.ndarray:
        """The 69 state features (a copy)."""
        return self._state.copy()

    @property
    def goal(self) -> np.ndarray:
        return self._goal.copy()

    def observation(self) -> np.ndarray:
        """What the agent sees: the state, then the goal and the support memory if configured."""
        parts = [self._state]
        if self.goal_conditioned:
            parts.append(self._goal)
        if self.support_memory:
            parts.append(self._memory)
        return np.concatenate(parts) if len(parts) > 1 else self._state.copy()

    def preview(self, action: int) -> str:
        """How the person would judge `action` now, without stepping: "correct", "wrong_support"
        (the right step, the other support type), "early" (a later step of the meal) or "wrong"."""
        if self.pending is not None:
            return "correct" if action == self.pending else "wrong"
        valid = self.person.valid_next(self.done)
        if action in valid:
            return "correct"
        if alternative_of(action) in valid:
            return "wrong_support"
        return "early" if self._is_early(action) else "wrong"

    def _is_early(self, action: int) -> bool:
        """A step of the meal not yet done (in either support type): taken when it was not due."""
        steps = self.person.plan.htn.tasks
        return any(
            a is not None and a in steps and a not in self.done for a in (action, alternative_of(action))
        )

    def _remember_support(self, action: int) -> None:
        if alternative_of(action) is not None:
            self._memory[:] = (ACTIONS[action].support == "do", ACTIONS[action].support == "say")

    def _feasible(self) -> np.ndarray:
        return feasible_actions(self._state)

    def _apply(self, action: int) -> None:
        self._state[_SETS[action]] = 1
        self._state[_CLEARS[action]] = 0

    def _skip_satisfied(self, done: frozenset[int]) -> frozenset[int]:
        """Take as done every due recipe step whose effect already holds."""
        state = self._state
        while True:
            due = self.person.valid_next(done)
            satisfied = next((t for t in due if state[_SETS[t]].all() and not state[_CLEARS[t]].any()), None)
            if satisfied is None:
                return done
            done = done | {satisfied}


def render_ansi(env: KitchenEnv) -> str:
    state = env._state
    on = [name for i, name in enumerate(FEATURES) if state[i] and not name.startswith("in_storage")]
    lines = [f"meal: {env.person.meal}" if env.person else "meal: (reset first)"]
    lines.append(f"step {env.steps}/{env.max_steps}; errors: {env.errors}")
    lines.append("kitchen: " + (", ".join(on) if on else "everything in storage"))
    goal = [name for i, name in enumerate(GOAL_FEATURES) if env._goal[i]]
    lines.append("goal: " + (", ".join(goal) if goal else "none"))
    if env.history:
        last = env.history[-1]
        text = f"last: {ACTIONS[last['performed']]} — {last['judgement']}"
        if last["correction"] is not None:
            text += f"; the person corrects: {ACTIONS[last['correction']]}"
        lines.append(text)
    return "\n".join(lines) + "\n"

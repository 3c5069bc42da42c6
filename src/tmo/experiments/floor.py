"""The aliasing floor: corrections that no map from observation to action can avoid.

Along perfect executions of every meal, different meals pass through the same observation and
want different next steps there (the observation never records, for example, the support type
the person prefers). For each observation the best any policy can do is the single action that
is right most often there; what remains wrong is a floor under every policy that sees only that
observation, however well trained.

Perfect paths: every valid ordering of each of the 520 meals, each ordering weighted 1/(number of
the meal's orderings), so each meal counts once. At each step the correct actions are the valid
next steps; an action whose twin is a valid next step is a wrong support type. The floor is the
weight of the errors of the best map, per meal; `weighted` counts a wrong support type as half an
error (the known implementation's count).
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence

import numpy as np

from tmo.kitchen import KitchenEnv, all_meals
from tmo.kitchen.actions import ACTIONS, alternative_of
from tmo.kitchen.meals import Meal, meal_plan

_TWIN = np.array([-1 if alternative_of(i) is None else alternative_of(i) for i in range(len(ACTIONS))])


def aliasing_floor(
    goal_conditioned: bool, support_memory: bool = False, meals: Sequence[Meal] | None = None
) -> dict[str, float]:
    """Corrections per meal of the best observation → action map along perfect paths of `meals`
    (all 520 unless given)."""
    env = KitchenEnv(goal_conditioned=goal_conditioned, support_memory=support_memory)
    cost = defaultdict(lambda: np.zeros((2, len(ACTIONS))))  # observation → [errors, weighted] per action
    meals = all_meals() if meals is None else meals
    for meal in meals:
        orderings = list(meal_plan(meal).htn.orderings())
        weight = 1.0 / len(orderings)
        for ordering in orderings:
            obs, _ = env.reset(seed=0, options={"meal": meal})
            for task in ordering:
                if task in env.done:
                    continue
                valid = np.zeros(len(ACTIONS), dtype=bool)
                valid[list(env.person.valid_next(env.done))] = True
                support = ~valid & (_TWIN >= 0) & valid[np.maximum(_TWIN, 0)]
                errors = np.where(valid, 0.0, 1.0)
                weighted = np.where(support, 0.5, errors)
                cost[obs.tobytes()] += weight * np.stack((errors, weighted))
                obs, *_ = env.step(task)
    best = np.array([c.min(axis=1) for c in cost.values()]).sum(axis=0) / len(meals)
    return {"errors": float(best[0]), "weighted": float(best[1]), "observations": len(cost)}

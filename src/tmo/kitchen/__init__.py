"""The collaborative breakfast task of the paper (§4): CC-HTN meals, the environment, the person.

Importing this package registers the Gymnasium environment `tmo/Kitchen-v0`.
"""

import gymnasium

from tmo.kitchen.env import TEST_STEP_CAP, TRAIN_STEP_CAP, KitchenEnv
from tmo.kitchen.meals import Meal, all_meals, meal_plan, sample_meals

if "tmo/Kitchen-v0" not in gymnasium.registry:
    gymnasium.register(id="tmo/Kitchen-v0", entry_point="tmo.kitchen.env:KitchenEnv")

__all__ = ["TEST_STEP_CAP", "TRAIN_STEP_CAP", "KitchenEnv", "Meal", "all_meals", "meal_plan", "sample_meals"]

"""Whether the simulated person says yes to a rule the robot proposes (tmo.suggestions).

The person knows every valid way to make their meal (its CC-HTN). A proposed rule agrees with the
meal when, had it been in force from the start, it would never have taken from the robot a step
the person wanted at that moment: in every state reachable by making the meal correctly (every
set of steps done along some valid ordering), every valid next step keeps some probability under
the rule alone, shaped from a uniform distribution (a prohibit must not hold of it, a permit must,
a transfer must not move it away). A rule that only narrows the order among the valid steps the
person leaves open is not one they would refuse, but one that ever takes away a wanted step is:
the person answers yes exactly when the rule is consistent with the meal in this sense.
"""

from __future__ import annotations

from functools import cache

import numpy as np

from tmo.kitchen.env import KitchenEnv
from tmo.kitchen.meals import Meal
from tmo.kitchen.predicates import kitchen_domain
from tmo.overlays import OverlayStack


@cache
def reachable_states(meal: Meal) -> tuple[tuple[np.ndarray, tuple[int, ...]], ...]:
    """(observation, valid next steps) for every set of steps done along a valid ordering of the
    meal, each reached once, by replaying its first-found path from a fresh episode."""
    env = KitchenEnv(goal_conditioned=True, max_steps=10_000)
    start = (_replay(env, meal, ()), tuple(env.person.valid_next(env.done)))
    seen, found, frontier = {env.done}, [start], [((), start[1])]
    while frontier:
        path, valid = frontier.pop()
        for step in valid:
            obs = _replay(env, meal, (*path, step))
            if env.pending is None and env.done not in seen and not env.person.meal_complete(env.done):
                seen.add(env.done)
                state = (obs, tuple(env.person.valid_next(env.done)))
                found.append(state)
                frontier.append(((*path, step), state[1]))
    return tuple(found)


def _replay(env: KitchenEnv, meal: Meal, path: tuple[int, ...]) -> np.ndarray:
    obs, _ = env.reset(seed=0, options={"meal": meal})
    for step in path:
        obs, *_ = env.step(step)
    return obs


def agrees(meal: Meal, kind: str, rule: str) -> bool:
    """Whether the person who wants `meal` says yes to the overlay `kind: rule`."""
    domain = kitchen_domain()
    stack = OverlayStack(domain)
    stack.add(kind, rule)
    uniform = np.zeros(domain.n_actions)
    for obs, valid in reachable_states(meal):
        shaped = stack.apply(obs, uniform)
        if shaped.conflict or not (shaped.probs[list(valid)] > 1e-12).all():
            return False
    return True

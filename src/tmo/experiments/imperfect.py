"""Beyond the paper (§3.2 leaves it to future work): predicates that are right only with
probability p, and what that does to the overlays' benefit.

A noisy classifier reads each predicate correctly with probability p and reports its belief as a
calibrated degree: p when it reads "true", 1 − p when it reads "false" (p = 1 is the paper's
perfect predicate). Action predicates are misread once per episode (a classifier that gets some
actions consistently wrong); state predicates are read afresh on every decision. Relations
(alternative) stay exact. The threshold τ gates preconditions: with τ = 0 every precondition is
"satisfied enough" as soon as p < 1 (its degree is never below 1 − p > 0); with τ = 0.5 only a
"true" reading activates an overlay.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from tmo.domain import Domain
from tmo.kitchen.meals import Meal
from tmo.kitchen.predicates import kitchen_domain
from tmo.learning.agents import OverlayAgent
from tmo.learning.dqn import DQN, run_episodes
from tmo.learning.generation import meal_stack
from tmo.learning.protocol import kitchen_env
from tmo.logic.grounding import PredicateKind


def noisy_kitchen(p: float, rng: np.random.Generator) -> Domain:
    exact = kitchen_domain()
    domain = Domain("kitchen-noisy", exact.actions)
    index = {str(a): i for i, a in enumerate(exact.actions)}
    for name, predicate in exact.predicates.items():
        if predicate.kind is PredicateKind.ACTION:
            reading = np.where(rng.random(exact.n_actions) < p, predicate.values, 1.0 - predicate.values)
            degrees = np.where(reading > 0.5, p, 1.0 - p)
            domain.add_action_predicate(name, lambda a, d=degrees: d[index[str(a)]])
        elif predicate.kind is PredicateKind.RELATION and predicate.keyed:
            domain.add_relation_by_key(name, lambda a, g=predicate.groups: int(g[index[str(a)]]))
        elif predicate.kind is PredicateKind.RELATION:
            domain.add_relation(name, matrix=predicate.values)
        else:
            domain.add_state_predicate(name, _noisy_state(predicate.at, p, rng))
    domain.alias("two_completed_meals", "two_completed_dish")
    return domain


def _noisy_state(read_exactly, p: float, rng: np.random.Generator):
    def noisy(state: Any) -> float:
        truth = read_exactly(state) > 0.5
        reading = truth if rng.random() < p else not truth
        return p if reading else 1.0 - p

    return noisy


def imperfect_rows(
    model: DQN,
    meals: Sequence[Meal],
    levels: Sequence[float],
    thresholds: Sequence[float],
    seed: int,
    backend: str = "compiled",
) -> list[dict[str, Any]]:
    env = kitchen_env(model.config, testing=True)
    rows = []
    for p in levels:
        for tau in thresholds:
            rng = np.random.default_rng([seed, int(p * 1000), int(tau * 1000)])
            for meal in meals:
                stack = meal_stack(meal, backend=backend, domain=noisy_kitchen(p, rng), tau=tau)
                record = run_episodes(model, OverlayAgent(model, stack), env, [meal], 1, rng, learn=False)[0]
                rows.append(
                    {
                        "experiment": "imperfect",
                        "seed": seed,
                        "accuracy": p,
                        "tau": tau,
                        "meal": record.meal,
                        "errors": record.errors,
                        "completed": int(record.completed),
                    }
                )
    return rows

"""`tmo bench overlays`: the cost of one decision with four active overlays on ~100 actions.

Also: the same with two of the postconditions state-action predicates (read in every state),
beside its frozen twin (those predicates' values in the timed state as action predicates) and
the user's predicate functions alone, so that what the library adds per state-dependent
postcondition is (state-action − twin − predicates) / 2.

A decision is: Q-values and the feasible mask to log-weights, evaluate every overlay's l_pre for
the state, reshape (Algorithm 1), normalize. The floor is a bare hard mask and softmax on the
same Q-values, in plain numpy. The batched figure runs 10,000 states through the same overlays.
"""

from __future__ import annotations

import platform
import time
from typing import Any

import numpy as np

from tmo.bench.timing import interleaved_us, median, percentile
from tmo.examples.warehouse import (
    ITEM_PROPERTIES,
    STATE_FEATURES,
    WarehouseQTable,
    warehouse_domain,
    warehouse_state,
)
from tmo.overlays import OverlayStack
from tmo.policies import OverlayPolicy

BENCH_OVERLAYS = (
    ("transfer", "human_nearby(s) -> same_but_how(a1, a2) & by_cart(a1)"),
    ("permit", "battery_low(s) -> charging(a) | moving(a) | picking(a) | placing(a)"),
    ("permit", "rush_hour(s) -> ~to_freezer(a) | frozen(a)"),
    ("prohibit", "carrying(s) -> hazardous(a) & by_carry(a)"),
)


# The same kinds of overlay, two of them with state-action postconditions: read in every state.
STATE_ACTION_OVERLAYS = (
    ("transfer", "human_nearby(s) -> same_but_how(a1, a2) & by_cart(a1)"),
    ("permit", "battery_low(s) -> charging(a) | moving(a) | picking(a) | placing(a)"),
    ("prohibit", "human_nearby(s) -> unsafe(s, a)"),
    ("prohibit", "rush_hour(s) -> slow(s, a) & by_carry(a)"),
)
STATE_ACTION_PREDICATES = ("unsafe", "slow")


def _frozen_twin(domain, state) -> tuple[Any, list[tuple[str, str]]]:
    """The state-action stack's twin with each state-action predicate replaced by an action
    predicate holding its values in `state`: the same decision with nothing read per state."""
    twin = warehouse_domain()
    specs = []
    for name in STATE_ACTION_PREDICATES:
        values = domain.predicate(name).at(state)
        twin.add_action_predicate(f"{name}_here", lambda a, v=values, d=twin: v[d.index(a)])
    for kind, rule in STATE_ACTION_OVERLAYS:
        for name in STATE_ACTION_PREDICATES:
            rule = rule.replace(f"{name}(s, a)", f"{name}_here(a)")
        specs.append((kind, rule))
    return twin, specs


def _stack(domain, specs, backend: str) -> OverlayStack:
    stack = OverlayStack(domain, backend=backend)
    for kind, rule in specs:
        stack.add(kind, rule)
    return stack


def _feasible(domain, rng: np.random.Generator) -> np.ndarray:
    """Items out of reach make all their actions infeasible, both ways of handling them alike."""
    reachable = {item for item in ITEM_PROPERTIES if rng.random() < 0.8}
    return np.array([a.functor not in ("pick", "place") or a.args[0] in reachable for a in domain.actions])


def run(
    decisions: int = 20_000, batch: int = 10_000, repeats: int = 15, seed: int = 0, backend: str = "compiled"
) -> dict[str, Any]:
    domain = warehouse_domain()
    table = WarehouseQTable(domain, seed)
    rng = np.random.default_rng(seed)
    policy = OverlayPolicy(_stack(domain, BENCH_OVERLAYS, backend), "q_values")

    state = warehouse_state(**{name: True for name in STATE_FEATURES})  # every overlay active
    q = table.q_values(state)
    feasible = _feasible(domain, rng)
    assert len(policy.distribution(state, q, feasible).active) == len(BENCH_OVERLAYS)

    def floor() -> np.ndarray:
        z = np.where(feasible, q, -np.inf)
        e = np.exp(z - z.max())
        return e / e.sum()

    stateful = OverlayPolicy(_stack(domain, STATE_ACTION_OVERLAYS, backend), "q_values")
    twin_domain, twin_specs = _frozen_twin(domain, state)
    frozen = OverlayPolicy(_stack(twin_domain, twin_specs, backend), "q_values")
    assert len(stateful.distribution(state, q, feasible).active) == len(STATE_ACTION_OVERLAYS)
    np.testing.assert_allclose(
        stateful.distribution(state, q, feasible).probs, frozen.distribution(state, q, feasible).probs
    )
    user_functions = [domain.predicate(name).fn for name in STATE_ACTION_PREDICATES]

    def predicates() -> None:  # the user's own code: what a decision must call in any library
        for fn in user_functions:
            fn(state)

    timed = interleaved_us(
        {
            "decision": lambda: policy.distribution(state, q, feasible),
            "floor": floor,
            "state_action": lambda: stateful.distribution(state, q, feasible),
            "frozen": lambda: frozen.distribution(state, q, feasible),
            "predicates": predicates,
        },
        decisions,
    )
    decision, bare = timed["decision"], timed["floor"]
    sa, frozen_us, user_us = (
        median(timed["state_action"]),
        median(timed["frozen"]),
        median(timed["predicates"]),
    )

    states = rng.random((batch, len(STATE_FEATURES))) < 0.7
    q_batch = table.q_values(states)
    feasible_batch = np.stack([_feasible(domain, rng) for _ in range(batch)])
    policy.distributions(states, q_batch, feasible_batch)
    batch_seconds = []
    for _ in range(repeats):
        start = time.perf_counter()
        policy.distributions(states, q_batch, feasible_batch)
        batch_seconds.append(time.perf_counter() - start)

    med, floor_med = median(decision), median(bare)
    return {
        "benchmark": "overlays",
        "backend": backend,
        "actions": domain.n_actions,
        "overlays": [f"{kind}: {rule}" for kind, rule in BENCH_OVERLAYS],
        "decisions": decisions,
        "median_us_per_decision": round(med, 2),
        "p90_us_per_decision": round(percentile(decision, 0.9), 2),
        "floor_median_us": round(floor_med, 2),
        "ratio_to_floor": round(med / floor_med, 2),
        "batch_size": batch,
        "states_per_second_batched": round(batch / median(batch_seconds)),
        "state_action_overlays": [f"{kind}: {rule}" for kind, rule in STATE_ACTION_OVERLAYS],
        "state_action_median_us": round(sa, 2),
        "state_action_ratio_to_floor": round(sa / floor_med, 2),
        "frozen_twin_median_us": round(frozen_us, 2),
        "user_predicates_us": round(user_us, 2),
        # what reading a postcondition in each state costs beyond the user's own predicate
        "overhead_us_per_state_action_post": round(
            (sa - frozen_us - user_us) / len(STATE_ACTION_PREDICATES), 2
        ),
        "python": platform.python_version(),
        "numpy": np.__version__,
    }

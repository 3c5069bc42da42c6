"""`tmo bench overlays`: the cost of one decision with four active overlays on ~100 actions.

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
    stack = OverlayStack(domain, backend=backend)
    for kind, rule in BENCH_OVERLAYS:
        stack.add(kind, rule)
    policy = OverlayPolicy(stack, "q_values")

    state = warehouse_state(**{name: True for name in STATE_FEATURES})  # every overlay active
    q = table.q_values(state)
    feasible = _feasible(domain, rng)
    assert len(policy.distribution(state, q, feasible).active) == len(BENCH_OVERLAYS)

    def floor() -> np.ndarray:
        z = np.where(feasible, q, -np.inf)
        e = np.exp(z - z.max())
        return e / e.sum()

    timed = interleaved_us(
        {"decision": lambda: policy.distribution(state, q, feasible), "floor": floor}, decisions
    )
    decision, bare = timed["decision"], timed["floor"]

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
        "python": platform.python_version(),
        "numpy": np.__version__,
    }

"""`tmo bench scale`: what a decision costs as the domain and the stack grow, against the floor.

A synthetic domain of A actions: A/2 items, each done two ways (`act(i, do)`, `act(i, say)`),
one relation by key (`alternative`: the same item, the other way), 16 soft action predicates
for permits (degrees 1 or 0.9) and 16 for prohibits (0 or 0.1), and 64 state predicates
`c<k>(s)` reading a tuple of 64 Booleans. A stack of K overlays: the transfer
`c0(s) -> alternative(a1, a2) & say(a1)` ("tell me instead of doing it"), always in force, then
permits and prohibits in turn, each under its own condition (true in three states of four).
Soft degrees: no stack ever leaves nothing possible, so no state is a conflict.

A decision is `OverlayPolicy.distribution(state, q, mask)`; the floor is a bare masked softmax
over the same Q-values and mask, in the same process (`where`, `max`, `exp`, `sum`, divide).
Both cycle through the same sequence of 8 states, Q-values and masks, and are timed call by call
in alternating rounds. Masks are *recurring* (8 masks, each action feasible with probability 0.7)
or *new* (a fresh random mask for every decision: at 10 actions a mask repeats by chance, there
being only 1,024). The batch path runs `OverlayPolicy.distributions` on B states (B·A ≈ 2^20,
16–4,096 states) with the same pattern of masks, beside single calls on the same B states.

With two ways per item a mask can only call pairs off (tmo.overlays.stack keeps one plan for
every mask). The cells with three ways (do, say, show; the one-transfer stack) give each target
two candidate sources: a mask that rules out the one it draws on makes it choose again among the
feasible ones (tmo.overlays.sources), per decision.
"""

from __future__ import annotations

import platform
import statistics
import time
import tracemalloc
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from tmo.bench.timing import interleaved_us, median
from tmo.domain import Domain
from tmo.overlays import OverlayStack
from tmo.policies import OverlayPolicy

SIZES = (10, 100, 1_000, 10_000)
OVERLAY_COUNTS = (1, 4, 16, 64)
PATTERNS = ("recurring", "new")
CONDITIONS = 64
TAGS = 16
POOL = 8  # states (and recurring masks) each cell cycles through
TRANSFER = "c0(s) -> alternative(a1, a2) & say(a1)"


WAYS = ("do", "say", "show")


def scale_domain(n_actions: int, seed: int = 0, ways: int = 2) -> Domain:
    """The benchmark's domain: n_actions actions (a multiple of `ways`), each item done `ways`
    ways (do, say, and with three, show), built in O(A) time and memory. With three ways a
    target `say` has two candidate sources, and a mask that rules one out makes it choose again."""
    if n_actions < ways or n_actions % ways:
        raise ValueError(f"the scale domain has a multiple of {ways} actions; got {n_actions}")
    rng = np.random.default_rng(seed)
    domain = Domain("scale", [f"act({i // ways}, {WAYS[i % ways]})" for i in range(n_actions)])

    def index(action) -> int:
        return ways * int(action.args[0]) + WAYS.index(action.args[1])

    domain.add_action_predicate("say", lambda a: a.args[1] == "say")
    domain.add_relation_by_key("alternative", lambda a: a.args[0])
    for k in range(TAGS):
        liked = np.where(rng.random(n_actions) < 0.5, 1.0, 0.9)
        disliked = np.where(rng.random(n_actions) < 0.5, 0.0, 0.1)
        domain.add_action_predicate(f"t{k}", lambda a, v=liked: v[index(a)])
        domain.add_action_predicate(f"u{k}", lambda a, v=disliked: v[index(a)])
    for k in range(CONDITIONS):
        domain.add_state_predicate(f"c{k}", lambda s, k=k: s[k])
    return domain


def scale_specs(count: int) -> list[tuple[str, str]]:
    """The transfer, then permits and prohibits in turn (`count` overlays in all)."""
    specs = [("transfer", TRANSFER)]
    for k in range(1, count):
        if k % 2:
            specs.append(("permit", f"c{k % CONDITIONS}(s) -> t{k % TAGS}(a)"))
        else:
            specs.append(("prohibit", f"c{k % CONDITIONS}(s) -> u{k % TAGS}(a)"))
    return specs


def scale_stack(domain: Domain, count: int) -> OverlayStack:
    stack = OverlayStack(domain)
    for kind, rule in scale_specs(count):
        stack.add(kind, rule)
    return stack


def measure_build(n_actions: int, count: int) -> dict[str, float]:
    """Seconds and peak traced memory to build the domain and a stack of `count` overlays."""
    tracemalloc.start()
    start = time.perf_counter()
    domain = scale_domain(n_actions)
    scale_stack(domain, count)
    seconds = time.perf_counter() - start
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return {"seconds": round(seconds, 3), "peak_mb": round(peak / 2**20, 1)}


def _states(rng: np.random.Generator) -> list[tuple[bool, ...]]:
    states = []
    for _ in range(POOL):
        flags = rng.random(CONDITIONS) < 0.75
        flags[0] = True  # the transfer is always in force
        states.append(tuple(bool(f) for f in flags))
    return states


def _masks(rng: np.random.Generator, count: int, n: int) -> np.ndarray:
    masks = rng.random((count, n)) < 0.7
    masks[np.arange(count), rng.integers(0, n, count)] = True  # never nothing feasible
    return masks


def _cycling(items: Sequence[Any]) -> Callable[[], Any]:
    position = [-1]
    size = len(items)

    def following() -> Any:
        position[0] = (position[0] + 1) % size
        return items[position[0]]

    return following


def _calls(n: int) -> int:
    return 3_000 if n <= 100 else (1_500 if n <= 1_000 else 600)


def run_cell(
    n: int, count: int, pattern: str, seed: int = 0, calls: int | None = None, ways: int = 2
) -> dict[str, Any]:
    """One cell: a decision and the floor, timed in alternating rounds; the batch beside single
    calls on the same states."""
    calls = calls or _calls(n)
    rng = np.random.default_rng([seed, n, count, PATTERNS.index(pattern)])
    domain = scale_domain(n, seed, ways)
    policy = OverlayPolicy(scale_stack(domain, count), "q_values")
    states = _states(rng)
    qs = rng.normal(0.0, 2.0, (64, n))
    needed = calls + 20 * 20 + 1  # interleaved_us' warm-up calls included
    masks = _masks(rng, POOL if pattern == "recurring" else needed, n)
    inputs = [(states[i % POOL], qs[i % 64], masks[i % len(masks)]) for i in range(needed)]
    next_decision, next_floor = _cycling(inputs), _cycling(inputs)

    def decision() -> Any:
        state, q, mask = next_decision()
        return policy.distribution(state, q, mask)

    def floor() -> np.ndarray:
        _, q, mask = next_floor()
        z = np.where(mask, q, -np.inf)
        e = np.exp(z - z.max())
        return e / e.sum()

    timed = interleaved_us({"decision": decision, "floor": floor}, calls)
    decision_us, floor_us = median(timed["decision"]), median(timed["floor"])
    batch, single = _batch_against_single(policy, rng, states, qs, n, pattern)
    return {
        "actions": n,
        "ways": ways,
        "overlays": count,
        "masks": pattern,
        "decision_us": round(decision_us, 2),
        "floor_us": round(floor_us, 2),
        "ratio_to_floor": round(decision_us / floor_us, 2),
        "batch_us_per_state": round(batch, 2),
        "single_us_per_state": round(single, 2),
        "batch_speedup": round(single / batch, 2),
    }


def _batch_against_single(policy, rng, states, qs, n: int, pattern: str, repeats: int = 5):
    """µs per state: `distributions` on B states, and `distribution` called on each of them;
    new masks are new at every repeat (a mask seen before would be cached by the single path)."""
    size = max(16, min(4_096, 2**20 // n))
    rows = [states[i % POOL] for i in range(size)]
    q = qs[np.arange(size) % qs.shape[0]]
    recurring = _masks(rng, POOL, n)
    batch_times, single_times = [], []
    for repeat in range(repeats + 1):  # the first round warms the caches up and is not counted
        masks = recurring[np.arange(size) % POOL] if pattern == "recurring" else _masks(rng, size, n)
        start = time.perf_counter()
        policy.distributions(rows, q, masks)
        batch_seconds = time.perf_counter() - start
        if pattern == "new":
            masks = _masks(rng, size, n)
        start = time.perf_counter()
        for b in range(size):
            policy.distribution(rows[b], q[b], masks[b])
        single_seconds = time.perf_counter() - start
        if repeat:
            batch_times.append(batch_seconds)
            single_times.append(single_seconds)
    return 1e6 * statistics.median(batch_times) / size, 1e6 * statistics.median(single_times) / size


def run(
    sizes: Sequence[int] = SIZES,
    counts: Sequence[int] = OVERLAY_COUNTS,
    patterns: Sequence[str] = PATTERNS,
    runs: int = 3,
    seed: int = 0,
) -> dict[str, Any]:
    """Every cell `runs` times (the cells in turn, so that a slow phase of the machine falls on
    all of them), and the median of each figure over the runs."""
    keys = [(n, count, pattern, 2) for n in sizes for count in counts for pattern in patterns]
    # the same with three ways per item: a target has two candidate sources, and a mask that rules
    # out the one it draws on makes it choose again (the general path of tmo.overlays.sources)
    keys += [(3 * (n // 3), counts[0], pattern, 3) for n in sizes for pattern in patterns]
    samples: dict[tuple, list[dict[str, Any]]] = {key: [] for key in keys}
    for run_index in range(runs):
        for n, count, pattern, ways in keys:
            cell = run_cell(n, count, pattern, seed=seed + run_index, ways=ways)
            samples[n, count, pattern, ways].append(cell)
    cells = []
    for key in keys:
        runs_of = samples[key]
        cell = dict(runs_of[0])
        for field in (
            "decision_us",
            "floor_us",
            "ratio_to_floor",
            "batch_us_per_state",
            "single_us_per_state",
            "batch_speedup",
        ):
            values = [r[field] for r in runs_of]
            cell[field] = round(statistics.median(values), 2)
            cell[f"{field}_runs"] = values
        cells.append(cell)
    builds = {str(n): measure_build(n, max(counts)) for n in sizes}
    largest = max(sizes)
    return {
        "benchmark": "scale",
        "runs": runs,
        "transfer": TRANSFER,
        "cells": cells,
        "build": builds,
        "build_one_transfer": measure_build(largest, 1) | {"actions": largest},
        "python": platform.python_version(),
        "numpy": np.__version__,
    }


def plot(result: dict[str, Any], path: str) -> None:
    """Left: µs per decision against actions, one line per stack size and mask pattern, with the
    floor. Right: what the overlays beyond the first (the transfer) add, against their number,
    one line per domain size (new masks). Linear axes: straight lines are linear growth."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cells = [c for c in result["cells"] if c["ways"] == 2]
    sizes = sorted({c["actions"] for c in cells})
    counts = sorted({c["overlays"] for c in cells})

    def row(**match: Any) -> list[dict[str, Any]]:
        chosen = [c for c in cells if all(c[k] == v for k, v in match.items())]
        return sorted(chosen, key=lambda c: (c["actions"], c["overlays"]))

    figure, (by_actions, by_overlays) = plt.subplots(1, 2, figsize=(11, 4.4))
    colors = plt.cm.viridis(np.linspace(0.0, 0.85, len(counts)))
    for color, count in zip(colors, counts, strict=True):
        for pattern, style in (("new", "-"), ("recurring", ":")):
            line = row(overlays=count, masks=pattern)
            label = f"{count} overlay{'s' if count > 1 else ''}, {pattern} masks"
            xs, ys = [c["actions"] for c in line], [c["decision_us"] for c in line]
            by_actions.plot(xs, ys, style, marker="o", color=color, label=label)
    floor = row(overlays=counts[0], masks="new")
    xs = [c["actions"] for c in floor]
    by_actions.plot(xs, [c["floor_us"] for c in floor], "k--", label="floor (masked softmax)")
    by_actions.plot(xs, [5 * c["floor_us"] for c in floor], color="grey", lw=0.8, label="5× floor")
    by_actions.set(xlabel="actions", ylabel="µs per decision", title="cost against actions")
    by_actions.legend(fontsize=7)
    size_colors = plt.cm.plasma(np.linspace(0.0, 0.8, len(sizes)))
    for color, n in zip(size_colors, sizes, strict=True):
        line = row(actions=n, masks="new")
        # each cell in units of its own floor, timed beside it, times the size's median floor:
        # the machine's slow phases, which fall on a cell's decision and floor alike, cancel
        floor_us = float(np.median([c["floor_us"] for c in line]))
        costs = [c["ratio_to_floor"] * floor_us for c in line]
        xs, ys = [c["overlays"] for c in line], [cost - costs[0] for cost in costs]
        by_overlays.plot(xs, ys, "-", marker="o", color=color, label=f"{n:,} actions")
    by_overlays.set(
        xlabel="overlays",
        ylabel="µs added to the one-transfer stack",
        title="cost against overlays (new masks, scaled by the floor)",
    )
    by_overlays.legend(fontsize=7)
    figure.suptitle(f"tmo bench scale: one decision, median of {result['runs']} runs")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def table(result: dict[str, Any]) -> str:
    """The cells as a Markdown table (docs/benchmarks.md), then the builds."""
    lines = [
        "| actions | ways | overlays | masks | µs / decision | floor µs | × floor | batch µs / state | single µs / state | batch speed-up |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for c in result["cells"]:
        lines.append(
            f"| {c['actions']:,} | {c['ways']} | {c['overlays']} | {c['masks']} | {c['decision_us']} | "
            f"{c['floor_us']} | {c['ratio_to_floor']} | {c['batch_us_per_state']} | "
            f"{c['single_us_per_state']} | {c['batch_speedup']} |"
        )
    lines += ["", "| actions | build s (domain + 64 overlays) | peak MB |", "|---|---|---|"]
    for n, build in result["build"].items():
        lines.append(f"| {int(n):,} | {build['seconds']} | {build['peak_mb']} |")
    one = result["build_one_transfer"]
    lines.append(
        f"\nOne transfer on {one['actions']:,} actions: {one['seconds']} s, {one['peak_mb']} MB peak."
    )
    return "\n".join(lines)

"""Timing helpers shared by the benchmarks."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable


def per_call_us(fn: Callable[[], object], calls: int, warmup: int = 200) -> list[float]:
    """Microseconds of each of `calls` calls, timed one by one."""
    for _ in range(warmup):
        fn()
    clock = time.perf_counter_ns
    samples = []
    for _ in range(calls):
        start = clock()
        fn()
        samples.append((clock() - start) / 1000.0)
    return samples


def interleaved_us(
    fns: dict[str, Callable[[], object]], calls: int, rounds: int = 20
) -> dict[str, list[float]]:
    """Per-call microseconds of several functions, timed in alternating rounds so that drift in
    the machine's speed (a shared virtual machine) falls on all of them alike."""
    samples: dict[str, list[float]] = {name: [] for name in fns}
    for _ in range(rounds):
        for name, fn in fns.items():
            samples[name] += per_call_us(fn, max(1, calls // rounds), warmup=20)
    return samples


def median(samples: list[float]) -> float:
    return float(statistics.median(samples))


def percentile(samples: list[float], q: float) -> float:
    ordered = sorted(samples)
    return float(ordered[min(len(ordered) - 1, int(q * len(ordered)))])

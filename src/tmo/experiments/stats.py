"""Statistics whose unit is the training.

A training — one seed of one configuration (family, training meals) — gives one base network, and
every meal it is tested on is played by that network: its meals are not independent draws of what
the protocol gives, and a test over meals counts one training's luck as many times as it has
meals. Here each training is one observation, the mean of its meals; intervals are 95%
t-intervals over trainings, and agents tested on the same trainings are compared paired, by the
per-training differences. Spreads over meals are descriptions, never tests.

`per_training(rows, keys=("seed",), ...)` pools each seed's configurations first: the most
cautious unit, since one seed's trainings share their initial weights and their test meals.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import stats as scipy_stats

TRAINING = ("seed", "family", "training_meals")  # a Fig. 3 training
RETRAINING = ("seed", "family")  # a Fig. 4 base training


@dataclass(frozen=True)
class Interval:
    """A mean over `n` units with its 95% t-interval (the mean itself for fewer than two)."""

    mean: float
    low: float
    high: float
    n: int

    @property
    def half(self) -> float:
        return (self.high - self.low) / 2

    def cell(self) -> str:
        if self.n == 0:
            return "–"
        if self.n < 2:
            return f"{self.mean:.2f}"
        return f"{self.mean:.2f} [{self.low:.2f}, {self.high:.2f}]"


@dataclass(frozen=True)
class Paired:
    """Mean of the paired differences a − b over `n` units, its 95% t-interval, and the paired
    t-test's two-sided p-value (nan for fewer than two pairs)."""

    diff: float
    low: float
    high: float
    p: float
    n: int

    def text(self, unit: str = "trainings") -> str:
        if self.n == 0:
            return "no shared units"
        if self.n < 2:
            return f"{self.diff:+.2f} (1 {unit[:-1]}, no test)"
        return f"{self.diff:+.2f} [{self.low:+.2f}, {self.high:+.2f}], p = {self.p:.2g} over {self.n} {unit}"


def interval(values: Iterable[float]) -> Interval:
    x = np.asarray(list(values), dtype=float)
    n = x.size
    if n == 0:
        return Interval(float("nan"), float("nan"), float("nan"), 0)
    mean = float(x.mean())
    if n < 2:
        return Interval(mean, mean, mean, n)
    half = float(scipy_stats.t.ppf(0.975, n - 1) * x.std(ddof=1) / np.sqrt(n))
    return Interval(mean, mean - half, mean + half, n)


def paired(a: Mapping[Any, float], b: Mapping[Any, float]) -> Paired:
    """a − b over the units both have (matched by key)."""
    shared = sorted(set(a) & set(b), key=repr)
    d = np.array([a[k] - b[k] for k in shared], dtype=float)
    n = d.size
    if n == 0:
        return Paired(float("nan"), float("nan"), float("nan"), float("nan"), 0)
    mean = float(d.mean())
    if n < 2:
        return Paired(mean, mean, mean, float("nan"), n)
    sd = float(d.std(ddof=1))
    if sd == 0.0:  # every unit differs by the same amount: no spread to test against
        return Paired(mean, mean, mean, 1.0 if mean == 0.0 else 0.0, n)
    half = float(scipy_stats.t.ppf(0.975, n - 1) * sd / np.sqrt(n))
    t = mean / (sd / np.sqrt(n))
    p = float(2 * scipy_stats.t.sf(abs(t), n - 1))
    return Paired(mean, mean - half, mean + half, p, n)


def per_training(
    rows: Iterable[Mapping[str, Any]],
    keys: Sequence[str] = TRAINING,
    value: str = "errors",
    **where: Any,
) -> dict[tuple, float]:
    """Each unit's mean of `value` over its rows that match `where` (a unit: the values of `keys`)."""
    groups: dict[tuple, list[float]] = {}
    for row in rows:
        if all(row.get(k) == v for k, v in where.items()):
            groups.setdefault(tuple(row[k] for k in keys), []).append(float(row[value]))
    return {unit: float(np.mean(values)) for unit, values in groups.items()}


def over_trainings(rows, keys: Sequence[str] = TRAINING, value: str = "errors", **where) -> Interval:
    """The mean over units of each unit's mean, with its interval over units."""
    return interval(per_training(rows, keys, value, **where).values())


def compare(
    rows,
    a: Mapping[str, Any],
    b: Mapping[str, Any],
    keys: Sequence[str] = TRAINING,
    value: str = "errors",
    **where: Any,
) -> Paired:
    """The rows matching `a` against those matching `b` (each besides `where`), paired by unit.
    A key that `a` or `b` fixes (the family, when goal is compared with no goal) is left out of
    the unit, so the pairs are the units that differ only in it."""
    fixed = set(a) | set(b)
    unit = tuple(k for k in keys if k not in fixed)
    return paired(
        per_training(rows, unit, value, **where, **a),
        per_training(rows, unit, value, **where, **b),
    )


def describe_meals(rows, value: str = "errors", **where) -> dict[str, float]:
    """Over meals, as a description only: how many, their mean and standard deviation."""
    x = np.array([float(r[value]) for r in rows if all(r.get(k) == v for k, v in where.items())])
    return {"meals": int(x.size), "mean": float(x.mean()) if x.size else float("nan"),
            "sd": float(x.std(ddof=1)) if x.size > 1 else float("nan")}  # fmt: skip

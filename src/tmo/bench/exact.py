"""`tmo bench exact`: OverlayStack against Algorithm 1 (lines 6–18) in arbitrary precision.

The reference below is written from the paper and from the meaning docs/overlays.md gives each
choice the paper leaves open, not from the implementation's formulas: π as mpmath numbers of
200 bits (nothing underflows), line 5's order, lines 9–15 action by action, line 18's
normalization, and conflicts resolved by admitting overlays one at a time by age. Each random case
draws a domain of its own (1–12 actions, action, relation, state and state-action predicates with
degrees of 0, 1, soft, subnormal and 1 − 2⁻⁵³), 1–6 overlays of mixed kinds, a transfer mode, a
conflict policy, τ, and a few states with masks and base distributions from Q-values at
temperatures down to 0.001 or from probabilities with zeros and subnormals; the stack's single
and batch paths must both match it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import mpmath
import numpy as np

from tmo.domain import Domain
from tmo.errors import ConflictError
from tmo.overlays import OverlayStack

PRECISION = 200  # bits
TOLERANCE = 1e-9  # on each probability
SPECIAL_DEGREES = (0.0, 1.0, 0.5, 5e-324, 1e-300, 1.0 - 2.0**-53)
KINDS = ("permit", "prohibit", "transfer")


@dataclass
class Case:
    seed: int
    stack: OverlayStack
    specs: list[tuple[str, str]]
    states: list[dict[str, Any]]
    log_weights: np.ndarray  # (B, A), −inf where infeasible
    feasible: np.ndarray  # (B, A)


def random_case(seed: int, keyed: bool = False) -> Case:
    """A random case; `keyed`: its transfers relate actions by two relations given by key (small
    and large groups, read by groups: tmo.overlays.sources) instead of by matrices."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 13))
    domain = Domain(f"case{seed}", [f"act{i}" for i in range(n)])
    for k in range(3):
        degrees = _degrees(rng, n)
        domain.add_action_predicate(f"p{k}", lambda a, d=degrees: d[int(str(a)[3:])])
    for k in range(2):
        matrix = _degrees(rng, n * n).reshape(n, n) * (rng.random((n, n)) < 0.6)
        domain.add_relation(f"r{k}", matrix=matrix)
    for k in range(2):
        domain.add_state_predicate(f"s{k}", lambda state, k=k: state[f"s{k}"])
        domain.add_state_action_predicate(f"q{k}", lambda state, k=k: state[f"q{k}"])
    if keyed:
        groups = np.random.default_rng([seed, 1]).integers(0, [[max(1, n // 2)], [2]], (2, n))
        for k in range(2):
            domain.add_relation_by_key(f"k{k}", lambda a, g=groups[k]: int(g[int(str(a)[3:])]))
    stack = OverlayStack(
        domain,
        tau=float(rng.choice([0.0, 0.0, 0.3, 0.999])),
        transfer_mode=str(rng.choice(["move", "copy", "replace"])),
        conflicts=str(rng.choice(["drop-newest", "drop-oldest", "raise"])),
    )
    specs = [_spec(rng, keyed) for _ in range(int(rng.integers(1, 7)))]
    for kind, rule in specs:
        stack.add(kind, rule)
    batch = int(rng.integers(1, 5))
    states = [
        {
            **{f"s{k}": float(_degrees(rng, 1)[0]) for k in range(2)},
            **{f"q{k}": _degrees(rng, n) for k in range(2)},
        }
        for _ in range(batch)
    ]
    feasible = rng.random((batch, n)) < 0.8
    feasible[np.arange(batch), rng.integers(0, n, batch)] = True
    log_weights = np.where(feasible, _base(rng, (batch, n)), -np.inf)
    return Case(seed, stack, specs, states, log_weights, feasible)


def _degrees(rng: np.random.Generator, size: int) -> np.ndarray:
    special = rng.choice(SPECIAL_DEGREES, size)
    soft = rng.random(size)
    return np.where(rng.random(size) < 0.6, special, soft)


KEYED_TRANSFERS = (
    "k0(a1, a2) & p0(a1)",
    "k1(a1, a2) & ~p1(a2) | k0(a1, a2) & q0(s, a1)",
    "(k0(a1, a2) | p2(a1) & p1(a2)) & s1(s)",
    "~k1(a1, a2) & k0(a2, a1) & q1(s, a2)",
)


def _spec(rng: np.random.Generator, keyed: bool = False) -> tuple[str, str]:
    kind = str(rng.choice(KINDS))
    pre = str(rng.choice(["", "s0(s) -> ", "~s1(s) -> ", "s0(s) & s1(s) -> "]))
    if kind == "transfer" and keyed:
        post = str(rng.choice(KEYED_TRANSFERS))
    elif kind == "transfer":
        post = str(rng.choice(["r0(a1, a2)", "r1(a1, a2)", "r0(a1, a2) & p0(a1)", "r1(a1, a2) & ~p1(a2)"]))
    else:
        post = str(rng.choice(["p0(a)", "p1(a)", "p2(a) | p0(a)", "q0(s, a)", "~q1(s, a) & p1(a)"]))
    return kind, pre + post


def _base(rng: np.random.Generator, shape: tuple[int, int]) -> np.ndarray:
    """Log-weights: Q-values over a temperature, or the logs of probabilities with extremes."""
    how = rng.integers(0, 3)
    if how == 0:
        return rng.uniform(-30, 30, shape) / rng.choice([1.0, 0.1, 0.01, 0.001])
    if how == 1:
        return rng.uniform(-1000, 1000, shape)
    probs = rng.choice([0.5, 1e-300, 5e-324, 1e-17, 1.0, rng.random()], shape)
    return np.log(probs)


# -- the reference --------------------------------------------------------------------------


def exact(stack: OverlayStack, state: Any, log_weights: np.ndarray, feasible: np.ndarray):
    """π̂(·|s) by Algorithm 1 in exact arithmetic: (probabilities, ids dropped), or None when
    the overlays conflict and the policy is to raise."""
    with mpmath.workprec(PRECISION):
        pi = [mpmath.exp(mpmath.mpf(x)) if x > -np.inf else mpmath.mpf(0) for x in log_weights]
        entries = list(stack.entries)  # in the order added (ids grow with age)
        shaped = _lines_6_to_17(entries, state, pi, stack.tau, feasible)
        dropped: list[int] = []
        if not sum(shaped) > 0:  # line 18 has nothing to normalize: a conflict
            if stack.conflicts.value == "raise":
                return None
            by_age = entries if stack.conflicts.value == "drop-newest" else entries[::-1]
            admitted: list = []
            for entry in by_age:
                if sum(_lines_6_to_17([*admitted, entry], state, pi, stack.tau, feasible)) > 0:
                    admitted.append(entry)
                else:
                    dropped.append(entry.id)
            shaped = _lines_6_to_17(admitted, state, pi, stack.tau, feasible)
        total = sum(shaped)
        return np.array([float(p / total) for p in shaped]), tuple(dropped)


def _lines_6_to_17(entries, state, pi, tau, feasible):
    shaped = list(pi)  # line 6
    by_age = sorted(entries, key=lambda e: e.id)  # ids grow with age, whatever order they come in
    transfers = [e for e in by_age if e.kind.value == "transfer"]  # line 5: transfers first,
    others = [e for e in by_age if e.kind.value != "transfer"]  # each kind in the order added
    for entry in transfers + others:  # line 7
        compiled = entry.overlay.compiled
        if not compiled.pre(state) > tau:  # lines 9, 11, 14
            continue
        post = np.asarray(compiled.post(state), dtype=float)
        kind = entry.kind.value
        if kind == "prohibit":
            shaped = [(1 - mpmath.mpf(post[i])) * p for i, p in enumerate(shaped)]  # line 10
        elif kind == "permit":
            shaped = [mpmath.mpf(post[i]) * p for i, p in enumerate(shaped)]  # line 15
        else:
            shaped = _transfer(post, shaped, entry.overlay.mode.value, feasible)  # lines 12–13
    return shaped


def _transfer(post: np.ndarray, pi: list, mode: str, feasible: np.ndarray) -> list:
    n = len(pi)
    source, best = [None] * n, [mpmath.mpf(0)] * n
    for i in range(n):  # line 12: a_j* over the feasible A ∖ a_i, the lowest index on ties
        if not feasible[i]:
            continue  # nothing is moved onto an action that cannot be taken
        for j in range(n):
            if j != i and feasible[j] and post[i, j] > best[i]:
                source[i], best[i] = j, mpmath.mpf(post[i, j])
    targets = [i for i in range(n) if source[i] is not None]
    new = list(pi)
    if mode == "copy":  # line 13 as printed
        for i in targets:
            new[i] = (1 - best[i]) * pi[i] + best[i] * pi[source[i]]
        return new
    if mode == "replace":  # each target takes the larger of its own and l* of its source's
        demand = [mpmath.mpf(0)] * n
        for i in targets:
            demand[source[i]] = max(demand[source[i]], best[i])
        return [
            max((1 - demand[i]) * pi[i], best[i] * pi[source[i]] if source[i] is not None else 0)
            for i in range(n)
        ]
    # move: what a target receives its source gives up; a source asked for more than all it has
    # gives all of it, shared in proportion to the claims
    # (what an action keeps is the share of its mass it does not give: a product, never a
    # difference of masses, which would cancel catastrophically across e^±3000 at any precision)
    claimed = [mpmath.mpf(0)] * n
    for i in targets:
        claimed[source[i]] += best[i]
    given = [min(mpmath.mpf(1), claimed[j]) for j in range(n)]  # the share of its mass each gives
    new = [(1 - given[j]) * pi[j] for j in range(n)]
    for i in targets:
        new[i] += best[i] / claimed[source[i]] * given[source[i]] * pi[source[i]]
    return new


# -- the comparison -------------------------------------------------------------------------


def check(case: Case) -> dict[str, Any]:
    """The largest deviation of the single and batch paths from the reference, and what differs."""
    stack = case.stack
    problems: list[str] = []
    deviation = 0.0
    expected = [
        exact(stack, s, lw, f) for s, lw, f in zip(case.states, case.log_weights, case.feasible, strict=True)
    ]
    for b, want in enumerate(expected):
        try:
            got = stack.apply(case.states[b], case.log_weights[b], case.feasible[b])
        except ConflictError:
            got = None
        if (want is None) != (got is None):
            problems.append(f"state {b}: conflict {'expected' if want is None else 'raised'}")
            continue
        if want is None:
            continue
        deviation = max(deviation, float(np.abs(got.probs - want[0]).max()))
        if got.dropped != want[1]:
            problems.append(f"state {b}: dropped {got.dropped}, expected {want[1]}")
    if all(w is not None for w in expected):
        batch = stack.apply_batch(case.states, case.log_weights, case.feasible)
        for b, want in enumerate(expected):
            deviation = max(deviation, float(np.abs(batch.probs[b] - want[0]).max()))
            if batch.dropped.get(b, ()) != want[1]:
                problems.append(f"batch row {b}: dropped {batch.dropped.get(b, ())}, expected {want[1]}")
    if deviation > TOLERANCE:
        problems.append(f"deviation {deviation:.3g} > {TOLERANCE}")
    return {"seed": case.seed, "deviation": deviation, "problems": problems}


def run(cases: int = 20_000, first_seed: int = 0, keyed_cases: int | None = None) -> dict[str, Any]:
    """`cases` random cases, and `keyed_cases` (a quarter as many unless given) whose transfers
    read relations by key."""
    keyed_cases = cases // 4 if keyed_cases is None else keyed_cases
    seeds = range(first_seed, first_seed + cases)
    results = [check(random_case(seed)) for seed in seeds]
    results += [check(random_case(seed, keyed=True)) for seed in seeds[:keyed_cases]]
    mismatches = [r for r in results if r["problems"]]
    return {
        "cases": cases,
        "keyed_cases": keyed_cases,
        "first_seed": first_seed,
        "mismatches": len(mismatches),
        "max_deviation": max(r["deviation"] for r in results),
        "tolerance": TOLERANCE,
        "precision_bits": PRECISION,
        "examples": [{"seed": r["seed"], "problems": r["problems"]} for r in mismatches[:10]],
    }

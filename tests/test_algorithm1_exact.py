"""Algorithm 1 exact on every path: the repros of two bugs an independent implementation found,
the source choice and tie-break, and the single and batch paths against lines 6–18 in
arbitrary precision (tmo.bench.exact) on thousands of fixed random cases."""

import numpy as np
import pytest

from tmo import Domain, OverlayStack, log_weights_from_probabilities, log_weights_from_q_values
from tmo.bench.exact import check, random_case
from tmo.policies import OverlayPolicy


def chain_domain():
    """a b c d; ab relates a to b (a ← b), bc relates b to c (b ← c); is_d holds of d."""
    domain = Domain("chain", ["a", "b", "c", "d"])
    ab, bc = np.zeros((4, 4)), np.zeros((4, 4))
    ab[0, 1] = 1.0
    bc[1, 2] = 1.0
    domain.add_relation("ab", matrix=ab)
    domain.add_relation("bc", matrix=bc)
    domain.add_action_predicate("is_d", ["d"])
    return domain


@pytest.mark.parametrize("conflicts", ["drop-newest", "drop-oldest"])
def test_transfers_apply_in_the_order_added_whichever_overlay_a_conflict_drops(conflicts):
    stack = OverlayStack(chain_domain(), conflicts=conflicts)
    first, second = stack.add("transfer", "ab(a1, a2)"), stack.add("transfer", "bc(a1, a2)")
    permit = stack.add("permit", "is_d(a)")  # d has probability 0: this permit conflicts
    base = log_weights_from_probabilities(np.array([0.2, 0.3, 0.5, 0.0]))
    shaped = stack.apply(None, base)
    # a ← b first (a: .2 + .3), then b ← c (b: .5); newest-first would give a everything
    np.testing.assert_allclose(shaped.probs, [0.5, 0.5, 0.0, 0.0])
    assert shaped.active == (first, second) and shaped.dropped == (permit,)
    batch = stack.apply_batch([None, None], np.stack([base, base]))
    np.testing.assert_allclose(batch.probs, [[0.5, 0.5, 0.0, 0.0]] * 2)


def feeding_domain():
    """a b c d e: c and d each draw on a at 0.75 (together more than all of a), a draws on b."""
    domain = Domain("feeding", ["a", "b", "c", "d", "e"])
    feeds = np.zeros((5, 5))
    feeds[2, 0] = feeds[3, 0] = 0.75
    feeds[0, 1] = 1.0
    domain.add_relation("feeds", matrix=feeds)
    domain.add_action_predicate("kept", ["a", "e"])
    stack = OverlayStack(domain)
    stack.add("transfer", "feeds(a1, a2)")
    stack.add("permit", "kept(a)")
    return stack


@pytest.mark.parametrize(
    ("base", "expected"),
    [
        # a gives all of itself to c and d and receives b's 1e-17; e keeps its 1e-18
        (
            log_weights_from_probabilities(np.array([1.0, 1e-17, 0.0, 0.0, 1e-18])),
            [1 / 1.1, 0, 0, 0, 0.1 / 1.1],
        ),
        # the same at a low temperature: a holds e^40, b and e 1 each
        (log_weights_from_q_values(np.array([4.0, 0.0, -1.0, -1.0, 0.0]), 0.1), [0.5, 0, 0, 0, 0.5]),
    ],
)
def test_a_source_that_gives_all_away_keeps_what_it_receives_on_every_path(base, expected):
    stack = feeding_domain()
    np.testing.assert_allclose(stack.apply(None, base).probs, expected, rtol=1e-12, atol=1e-15)
    batch = stack.apply_batch([None] * 3, np.stack([base] * 3))
    np.testing.assert_allclose(batch.probs, [expected] * 3, rtol=1e-12, atol=1e-15)
    if np.isfinite(base).all() and base.max() == 40.0:  # from Q-values: the policy's batch path too
        policy = OverlayPolicy(stack, "q_values", 0.1)
        q = np.array([[4.0, 0.0, -1.0, -1.0, 0.0]] * 3)
        np.testing.assert_allclose(policy.distributions([None] * 3, q).probs, [expected] * 3, atol=1e-15)


def test_the_source_is_the_best_feasible_action_and_ties_go_to_the_lowest_index():
    domain = Domain("sources", ["target", "gone", "near", "far", "twin"])
    draws = np.zeros((5, 5))
    draws[0, 1], draws[0, 2], draws[0, 3], draws[0, 4] = 1.0, 0.5, 0.5, 0.25
    domain.add_relation("draws", matrix=draws)
    stack = OverlayStack(domain)
    stack.add("transfer", "draws(a1, a2)")
    feasible = np.array([True, False, True, True, True])
    base = log_weights_from_probabilities(np.array([0.1, 0.0, 0.3, 0.3, 0.3]))
    for shaped in (stack.apply(None, base, feasible, trace=True), None):
        if shaped is None:
            shaped = stack.apply_batch([None], base[None], feasible[None])
            probs = shaped.probs[0]
        else:
            probs = shaped.probs
            assert shaped.trace.active_steps[0].sources[0] == 2  # "near", not the infeasible "gone"
        # "gone" cannot be taken (and holds nothing); of the feasible sources "near" and "far"
        # tie at 0.5 and the lower index wins: the target receives half of "near"
        np.testing.assert_allclose(probs, [0.1 + 0.15, 0.0, 0.15, 0.3, 0.3])


def test_copy_mode_is_line_13_as_printed_even_when_the_source_holds_nothing():
    domain = Domain("copy", ["target", "source", "other"])
    relation = np.zeros((3, 3))
    relation[0, 1] = 1.0
    domain.add_relation("from", matrix=relation)
    stack = OverlayStack(domain, transfer_mode="copy")
    stack.add("transfer", "from(a1, a2)")
    base = log_weights_from_probabilities(np.array([0.6, 0.0, 0.4]))
    # π̂(target) ← (1 − 1)·0.6 + 1·0 = 0: the printed line 13 erases the target (docs/overlays.md)
    np.testing.assert_allclose(stack.apply(None, base).probs, [0.0, 0.0, 1.0])


CASES = 3000  # `tmo bench exact --cases 20000` runs more (docs/benchmarks.md)


def test_single_and_batch_paths_match_algorithm_1_in_exact_arithmetic():
    failures = [r for r in (check(random_case(seed)) for seed in range(CASES)) if r["problems"]]
    assert failures == [], failures[:3]


def test_transfers_over_relations_by_key_match_algorithm_1_in_exact_arithmetic():
    """The same reference for transfers whose relations are given by key (read by groups)."""
    cases = [random_case(seed, keyed=True) for seed in range(CASES // 3)]
    assert any(e.overlay.compiled.factored is not None for c in cases for e in c.stack.entries)
    failures = [r for r in map(check, cases) if r["problems"]]
    assert failures == [], failures[:3]

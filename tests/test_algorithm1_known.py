"""Algorithm 1's parts on numbers worked by hand: each transfer form's line 13 (one source per
target, shared sources, chains, in log space, in place over a batch under masks), the fold of
scales into a transfer, line 18's softmax, the τ gate and what a trace records, the mask check,
and the kinds' names."""

import numpy as np
import pytest

from tmo import Domain, OverlayStack
from tmo.errors import OverlayError, PolicyInputError
from tmo.overlays.algorithm1 import compose, normalize
from tmo.overlays.effects import (
    ScaleEffect,
    TransferEffect,
    permit_effect,
    prohibit_effect,
    transfer_effect,
    transfer_in_place,
)
from tmo.overlays.kinds import ConflictPolicy, OverlayKind, TransferMode
from tmo.overlays.masks import checked_mask

W = np.array([0.1, 0.2, 0.3, 0.4])
MOVE, COPY, REPLACE = TransferMode.MOVE, TransferMode.COPY, TransferMode.REPLACE


def effect(targets, sources, degrees, mode, unique=False):
    return transfer_effect(4, np.array(targets), np.array(sources), np.array(degrees, float), mode, unique)


CASES = {  # (targets, sources, degrees, mode, unique) → π̂ after line 13, worked by hand
    "move one": (([0], [2], [0.5], MOVE, False), [0.25, 0.2, 0.15, 0.4]),
    "move one, known unique": (([0], [2], [0.5], MOVE, True), [0.25, 0.2, 0.15, 0.4]),
    "move, a source asked for all it has and more": (([0, 1], [3, 3], [0.75, 0.75], MOVE, False), [0.3, 0.4, 0.3, 0.0]),
    "move, a source asked for part": (([0, 1], [3, 3], [0.25, 0.5], MOVE, False), [0.2, 0.4, 0.3, 0.1]),
    "move along a chain": (([0, 1], [1, 2], [0.5, 0.5], MOVE, False), [0.2, 0.25, 0.15, 0.4]),
    "copy, as printed": (([0], [2], [0.5], COPY, False), [0.2, 0.2, 0.3, 0.4]),
    "copy all": (([0], [2], [1.0], COPY, False), [0.3, 0.2, 0.3, 0.4]),
    "replace": (([0], [2], [0.5], REPLACE, False), [0.15, 0.2, 0.15, 0.4]),
    "replace, known unique": (([0], [2], [0.5], REPLACE, True), [0.15, 0.2, 0.15, 0.4]),
    "replace, two targets, the most demanding wins": (([0, 1], [3, 3], [0.25, 0.75], REPLACE, False), [0.1, 0.3, 0.3, 0.1]),
}  # fmt: skip


@pytest.mark.parametrize("name", list(CASES))
def test_line_13_in_each_form_on_numbers_worked_by_hand(name):
    (targets, sources, degrees, mode, unique), expected = CASES[name]
    made = effect(targets, sources, degrees, mode, unique)
    assert made.targets.tolist() == targets and made.larger is (mode is REPLACE)
    np.testing.assert_allclose(made.apply(W), expected, rtol=0, atol=1e-15)
    with np.errstate(divide="ignore"):
        logged = np.exp(made.apply_log(np.log(W)))
    np.testing.assert_allclose(logged, expected, rtol=1e-12, atol=1e-300)
    if mode is MOVE:
        assert made.apply(W).sum() == pytest.approx(1.0, abs=1e-15)  # a move only moves


@pytest.mark.parametrize("name", list(CASES))
def test_a_transfer_in_place_over_a_batch_is_line_13_in_each_row_that_may_move(name):
    (targets, sources, degrees, mode, unique), expected = CASES[name]
    made = effect(targets, sources, degrees, mode, unique)
    batch = np.tile(W, (4, 1))
    rows = np.array([True, True, False, True])
    feasible = np.ones((4, 4), dtype=bool)  # (A, B)
    feasible[sources[0], 3] = False  # in the last state the first target's source is infeasible
    transfer_in_place(made, mode, batch, rows, feasible)
    np.testing.assert_allclose(batch[0], expected, rtol=0, atol=1e-15)
    np.testing.assert_allclose(batch[1], expected, rtol=0, atol=1e-15)
    np.testing.assert_allclose(batch[2], W, rtol=0, atol=0)  # not a row that moves
    assert batch[3, targets[0]] == pytest.approx(
        W[targets[0]] * (1 - degrees[0] if targets[0] in sources else 1)
    )
    unmasked = np.tile(W, (2, 1))
    transfer_in_place(made, mode, unmasked, np.array([True, False]), None)
    np.testing.assert_allclose(unmasked, [expected, W], rtol=0, atol=1e-15)


def test_a_transfer_with_no_targets_changes_nothing_in_place():
    made = transfer_effect(4, np.zeros(0, np.intp), np.zeros(0, np.intp), np.zeros(0), MOVE)
    batch = np.tile(W, (2, 1))
    transfer_in_place(made, MOVE, batch, np.array([True, True]), None)
    assert (batch == W).all() and (made.apply(W) == W).all()


def test_what_a_transfer_knows_of_its_sources():
    assert effect([0], [2], [0.5], MOVE).unique_sources and effect([0], [2], [0.5], MOVE).chain is None
    assert not effect([0, 1], [3, 3], [0.2, 0.2], MOVE).unique_sources
    assert effect([0, 1], [1, 2], [0.5, 0.5], MOVE).chain.tolist() == [1]
    forced = TransferEffect(
        np.zeros(4, np.intp), np.zeros(4), np.ones(4), np.zeros(4), np.array([1, 2]), unique=True
    )
    assert forced.unique_sources  # told, not counted
    assert effect([0], [2], [0.5], MOVE).best.tolist() == [0.5, 0, 0, 0]


def test_permit_and_prohibit_scale_by_l_post_and_its_complement():
    post = np.array([1.0, 0.25, 0.0, 1.0])
    np.testing.assert_allclose(permit_effect(post).apply(W), [0.1, 0.05, 0.0, 0.4])
    np.testing.assert_allclose(prohibit_effect(post).apply(W), [0.0, 0.15, 0.3, 0.0])
    logged = prohibit_effect(post).apply_log(np.log(W))
    assert logged[0] == -np.inf and logged[2] == pytest.approx(np.log(0.3))


def test_composed_effects_are_the_effects_applied_in_order():
    move = effect([0], [2], [0.5], MOVE)
    copy = effect([1], [3], [0.5], COPY)
    scale_a, scale_b = (
        ScaleEffect(np.array([1.0, 0.5, 1.0, 0.0])),
        ScaleEffect(np.array([0.5, 1.0, 1.0, 1.0])),
    )
    for effects in (
        [move, scale_a],
        [move, copy, scale_a, scale_b],
        [scale_a, scale_b],
        [move, copy],
        [scale_a],
    ):
        expected = W
        for one in effects:
            expected = one.apply(expected)
        composed = compose(effects)
        got = W
        for one in composed:
            got = one.apply(got)
        np.testing.assert_allclose(got, expected, rtol=1e-15, atol=0)
        assert len(composed) == max(1, sum(isinstance(e, TransferEffect) for e in effects))


def test_line_18_is_a_softmax_of_log_weights_one_state_or_many():
    np.testing.assert_allclose(normalize(np.log(np.array([1.0, 3.0]))), [0.25, 0.75], rtol=1e-15)
    np.testing.assert_allclose(normalize(np.array([1000.0, 1000.0, -np.inf])), [0.5, 0.5, 0.0])
    batch = normalize(np.log(np.array([[1.0, 3.0], [2.0, 2.0]])))
    np.testing.assert_allclose(batch, [[0.25, 0.75], [0.5, 0.5]], rtol=1e-15)
    np.testing.assert_allclose(
        normalize(np.array([[700.0, 700.0], [-700.0, -701.0]])).sum(axis=1), [1.0, 1.0]
    )


def domain():
    d = Domain("tiny", ["a", "b", "c"])
    d.add_action_predicate("is_a", lambda t: t.functor == "a")
    d.add_action_predicate("is_c", lambda t: t.functor == "c")
    d.add_state_predicate("hot", lambda s: s["hot"])
    return d


def test_an_overlay_acts_only_when_l_pre_exceeds_tau_and_the_trace_says_what_it_did():
    stack = OverlayStack(domain(), tau=0.5)
    stack.add("prohibit", "hot(s) -> is_a(a)")
    probs = np.array([0.5, 0.25, 0.25])
    for hot, acts in ((0.5, False), (0.5000001, True), (1.0, True), (0.0, False)):
        shaped = stack.apply({"hot": hot}, np.log(probs), trace=True)
        step = next(s for s in shaped.trace.steps if s.kind is OverlayKind.PROHIBIT)
        assert step.active is acts and step.l_pre == hot
        assert bool(shaped.probs[0] == 0.0) is acts and shaped.probs[1] == pytest.approx(
            0.5 if acts else 0.25
        )
        if acts:
            assert step.before[0] == probs[0] and step.after[0] < probs[0] and step.changed().tolist() == [0]
            assert step.after.sum() == pytest.approx(1.0)
        else:
            assert step.before is None and step.after is None and step.changed().size == 0


def test_a_mask_is_booleans_or_integers_0_and_1_of_the_right_shape():
    boolean = np.array([True, False, True])
    assert checked_mask(boolean, (3,)) is boolean
    converted = checked_mask(np.array([1, 0, 1], dtype=np.int8), (3,))
    assert converted.dtype == bool and converted.tolist() == [True, False, True]
    assert checked_mask([True, False], (2,)).tolist() == [True, False]
    assert checked_mask(np.array([[0, 1]], dtype=np.uint8), (1, 2)).tolist() == [[False, True]]
    with pytest.raises(
        PolicyInputError,
        match=r"^the feasible-action mask must be Boolean \(or integers 0 and 1\), got dtype float64$",
    ):
        checked_mask(np.array([1.0, 0.0]), (2,))
    with pytest.raises(PolicyInputError, match=r"got dtype int64 with values other than 0 and 1$"):
        checked_mask(np.array([1, 2]), (2,))
    with pytest.raises(PolicyInputError, match=r"values other than 0 and 1"):
        checked_mask(np.array([-1, 0], dtype=np.int8), (2,))
    with pytest.raises(
        PolicyInputError, match=r"^the feasible-action mask has shape \(2,\), expected \(3,\)$"
    ):
        checked_mask(np.array([True, False]), (3,))
    with pytest.raises(PolicyInputError, match=r"has shape \(3,\), expected \(1, 3\)"):
        checked_mask(np.array([0, 1, 1]), (1, 3))


def test_kinds_and_choices_are_read_from_their_names_in_any_case():
    assert (
        OverlayKind.parse(" Prohibit ") is OverlayKind.PROHIBIT
        and OverlayKind.parse(OverlayKind.PERMIT) is OverlayKind.PERMIT
    )
    assert (
        TransferMode.parse("REPLACE") is REPLACE
        and ConflictPolicy.parse("drop_oldest") is ConflictPolicy.DROP_OLDEST
    )
    assert [k.order for k in OverlayKind] == [1, 0, 1]  # every transfer before any permit or prohibit
    with pytest.raises(
        OverlayError, match=r"^unknown overlay kind 'forbid'; use one of: prohibit, transfer, permit$"
    ):
        OverlayKind.parse("forbid")
    with pytest.raises(
        OverlayError, match="unknown conflict policy 'newest'; use one of: drop-newest, drop-oldest, raise"
    ):
        ConflictPolicy.parse("newest")
    with pytest.raises(OverlayError, match="unknown transfer mode 'swap'; use one of: move, copy, replace"):
        TransferMode.parse("swap")


def traced(rules, probs, **options):
    d = domain()
    d.add_action_predicate("any", lambda t: True)
    d.add_action_predicate("half_a", lambda t: 0.5 if t.functor == "a" else 0.0)
    d.add_action_predicate("nearly_b", lambda t: 1.0 - 1e-7 if t.functor == "b" else 1.0)
    d.add_relation("c_for_a", lambda a1, a2: float(a1.functor == "c" and a2.functor == "a"))
    stack = OverlayStack(d, **options)
    for kind, rule in rules:
        stack.add(kind, rule)
    return stack.apply({"hot": 1.0}, np.log(np.asarray(probs, float)), trace=True)


def test_a_traced_transfer_names_each_targets_source_and_minus_one_elsewhere():
    shaped = traced([("transfer", "c_for_a(a1, a2)")], [0.5, 0.25, 0.25])
    (step,) = shaped.trace.steps
    assert step.sources.tolist() == [-1, -1, 0] and sorted(step.changed().tolist()) == [0, 2]
    np.testing.assert_allclose(step.after, [0.0, 0.25, 0.75])
    (plain,) = traced([("prohibit", "is_a(a)")], [0.5, 0.25, 0.25]).trace.steps
    assert plain.sources is None


def test_a_trace_counts_as_altered_every_change_however_small_or_partial():
    (half,) = traced([("prohibit", "half_a(a)")], [0.5, 0.25, 0.25]).trace.steps
    assert half.changed().tolist() == [0]  # halved, not removed
    (nearly,) = traced([("permit", "nearly_b(a)")], [0.5, 0.25, 0.25]).trace.steps
    assert nearly.changed().tolist() == [1]  # scaled by 1 − 10⁻⁷
    (tiny,) = traced([("prohibit", "is_a(a)")], [1e-10, 0.5, 0.5 - 1e-10]).trace.steps
    assert tiny.changed().tolist() == [0]  # 10⁻¹⁰ → 0


def test_a_transfer_that_empties_a_source_warns_of_nothing_in_log_space():
    import warnings

    emptied = effect([0], [2], [1.0], MOVE)  # the source keeps 0: log 0 = −inf, on purpose
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        logged = emptied.apply_log(np.log(W))
    assert logged[2] == -np.inf and np.exp(logged[0]) == pytest.approx(0.4)


def test_sources_are_taken_as_shared_unless_the_caller_says_otherwise():
    shared = transfer_effect(4, np.array([0, 1]), np.array([3, 3]), np.array([0.75, 0.75]), MOVE)
    np.testing.assert_allclose(shared.apply(W), [0.3, 0.4, 0.3, 0.0], rtol=0, atol=1e-15)


def test_a_trace_redone_in_log_space_shows_probabilities():
    # what the prohibit leaves (2e-300) is below the underflow bar: the decision is redone exactly
    shaped = traced([("prohibit", "is_a(a)")], [1.0, 1e-300, 1e-300])
    (step,) = shaped.trace.steps
    np.testing.assert_allclose(step.before, [1.0, 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(step.after, [0.0, 0.5, 0.5])
    np.testing.assert_allclose(shaped.probs, [0.0, 0.5, 0.5])

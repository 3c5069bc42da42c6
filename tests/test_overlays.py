"""Overlays: the three kinds, composition, removal, transfers, conflicts, traces, batches."""

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from tmo import (
    ConflictError,
    Domain,
    OverlayError,
    OverlayStack,
    PolicyInputError,
    log_weights_from_q_values,
)
from tmo.logic.ast import Not, Pred, Rule, conj, disj
from tmo.overlays import normalize

from garden import STATE_FLAGS, garden_domain
from reference import reference_shape

GARDEN = garden_domain()
A = GARDEN.n_actions

PERMITS = [
    "raining(s) -> watering(a) | waiting(a)",
    "~evening(s) -> ~pruning(a)",
    "thirsty(a) | charging(a)",
    "low_battery(s) -> charging(a) | waiting(a)",
    "evening(s) -> by_person(a) | waiting(a) | charging(a)",
    "watering(a) & raining(s) | ~watering(a)",
]
PROHIBITS = [
    "raining(s) -> watering(a)",
    "flower(a)",
    "evening(s) -> pruning(a) & by_robot(a)",
    "done(s, a)",
    "thirsty(a)",
]
TRANSFERS = [
    "evening(s) -> same_task(a1, a2) & by_person(a1)",
    "same_task(a1, a2) & by_robot(a1)",
    "raining(s) -> same_task(a1, a2) & watering(a1) & by_person(a1) & raining(s)",
    "same_task(a1, a2) & thirsty(a1)",
]
ALL = (
    [("permit", r) for r in PERMITS]
    + [("prohibit", r) for r in PROHIBITS]
    + [("transfer", r) for r in TRANSFERS]
)

degree = st.one_of(st.sampled_from([0.0, 1.0]), st.floats(0.0, 1.0))
states = st.fixed_dictionaries(
    {flag: degree for flag in STATE_FLAGS}, optional={"done": st.sets(st.integers(0, A - 1), max_size=3)}
)
q_values = st.lists(st.floats(-30, 30), min_size=A, max_size=A).map(np.array)
masks = st.lists(st.booleans(), min_size=A, max_size=A).map(np.array).filter(lambda m: m.any())
stacks = st.lists(st.sampled_from(ALL), max_size=5)
modes = st.sampled_from(["move", "copy", "replace"])


def build(specs, mode="move", **options):
    stack = OverlayStack(GARDEN, transfer_mode=mode, **options)
    for kind, rule in specs:
        stack.add(kind, rule)
    return stack


def base(q, mask=None):
    return log_weights_from_q_values(q, 1.0, mask)


@given(stacks, states, q_values, st.none() | masks, modes)
def test_the_output_is_a_distribution_and_matches_the_plain_algorithm(specs, state, q, mask, mode):
    stack = build(specs, mode)
    shaped = stack.apply(state, base(q, mask), mask)
    probs = shaped.probs
    assert probs.shape == (A,) and np.isfinite(probs).all() and (probs >= 0).all()
    assert probs.sum() == pytest.approx(1.0, abs=1e-9)
    if mask is not None:
        assert (probs[~mask] == 0).all()
    overlays = [(e.kind.value, e.overlay.compiled, mode) for e in stack]
    expected = reference_shape(state, shaped.base_probs, overlays, 0.0, mask)
    if shaped.dropped:  # a real conflict, reported; what is left equals the plain algorithm's
        assert expected.sum() == 0.0
        kept = [o for o, e in zip(overlays, stack, strict=True) if e.id not in shaped.dropped]
        expected = reference_shape(state, shaped.base_probs, kept, 0.0, mask)
    np.testing.assert_allclose(probs, expected / expected.sum(), rtol=1e-7, atol=1e-12)
    # the traced path (Algorithm 1 step by step) and the composed fast path agree
    traced = stack.apply(state, base(q, mask), mask, trace=True)
    np.testing.assert_allclose(traced.probs, probs, rtol=1e-9, atol=1e-15)
    assert traced.active == shaped.active and traced.dropped == shaped.dropped


@given(states, q_values, st.none() | masks)
def test_no_overlays_is_the_identity_exactly(state, q, mask):
    log_weights = base(q, mask)
    shaped = OverlayStack(GARDEN).apply(state, log_weights, mask)
    assert np.array_equal(shaped.probs, normalize(log_weights))
    assert np.array_equal(shaped.probs, shaped.base_probs)


def test_inactive_overlays_are_the_identity_exactly():
    stack = build(
        [
            ("prohibit", "raining(s) -> watering(a)"),
            ("transfer", PERMITS[0].replace("watering(a) | waiting(a)", "same_task(a1, a2)")),
        ]
    )
    q = np.linspace(-1, 1, A)
    shaped = stack.apply({"raining": 0.0}, base(q))
    assert shaped.active == () and np.array_equal(shaped.probs, normalize(base(q)))


@given(q_values, masks)
def test_a_prohibit_of_degree_one_is_the_hard_mask(q, mask):
    flower = GARDEN.action_mask(
        ["water(rose, robot)", "water(rose, person)", "prune(rose, robot)", "prune(rose, person)"]
    )
    assume((mask & ~flower).any())
    shaped = build([("prohibit", "flower(a)")]).apply({}, base(q, mask), mask)
    np.testing.assert_allclose(shaped.probs, normalize(base(q, mask & ~flower)), rtol=1e-12, atol=1e-300)


ACTION_PREDICATES = [
    "watering",
    "pruning",
    "waiting",
    "charging",
    "by_robot",
    "by_person",
    "flower",
    "edible",
    "thirsty",
]
leaf = st.sampled_from(ACTION_PREDICATES).map(lambda name: Pred(name, ("a1",)))
posts = st.recursive(
    leaf,
    lambda kids: st.one_of(
        st.builds(Not, kids),
        st.lists(kids, min_size=2, max_size=3).map(lambda xs: conj(*xs)),
        st.lists(kids, min_size=2, max_size=3).map(lambda xs: disj(*xs)),
    ),
    max_leaves=6,
)


def one(kind, post):
    stack = OverlayStack(GARDEN)
    stack.add(kind, Rule(post))
    return stack


def two(first, second):
    stack = OverlayStack(GARDEN)
    stack.add(*first)
    stack.add(*second)
    return stack


def comparable(stack_a, stack_b, q):
    a, b = stack_a.apply({}, base(q)), stack_b.apply({}, base(q))
    assume(not a.dropped and not b.dropped)
    np.testing.assert_allclose(a.probs, b.probs, rtol=1e-9, atol=1e-12)


@given(posts, posts, q_values)
def test_permits_compose_as_intersection_even_for_soft_degrees(p, r, q):
    comparable(two(("permit", Rule(p)), ("permit", Rule(r))), one("permit", conj(p, r)), q)


@given(posts, posts, q_values)
def test_prohibits_compose_as_union_and_permit_prohibit_as_difference(p, r, q):
    comparable(two(("prohibit", Rule(p)), ("prohibit", Rule(r))), one("prohibit", disj(p, r)), q)
    comparable(two(("permit", Rule(p)), ("prohibit", Rule(r))), one("permit", conj(p, Not(r))), q)


@given(
    posts, posts, q_values, st.sampled_from(["permit", "prohibit"]), st.sampled_from(["permit", "prohibit"])
)
def test_permits_and_prohibits_commute(p, r, q, kind_p, kind_r):
    comparable(two((kind_p, Rule(p)), (kind_r, Rule(r))), two((kind_r, Rule(r)), (kind_p, Rule(p))), q)


@given(stacks.filter(bool), st.data(), states, q_values, st.none() | masks)
def test_removing_an_overlay_restores_exactly_what_the_others_give(specs, data, state, q, mask):
    stack = build(specs)
    ids = [e.id for e in stack]
    stack.apply(state, base(q, mask), mask)  # warm the caches first
    gone = data.draw(st.sampled_from(ids))
    stack.remove(gone)
    remaining = [spec for spec, oid in zip(specs, ids, strict=True) if oid != gone]
    assert np.array_equal(
        stack.apply(state, base(q, mask), mask).probs,
        build(remaining).apply(state, base(q, mask), mask).probs,
    )
    stack.clear()
    assert np.array_equal(stack.apply(state, base(q, mask), mask).probs, normalize(base(q, mask)))


def test_pop_removes_the_newest_and_ids_are_never_reused():
    stack = build(ALL[:3])
    assert [e.id for e in stack] == [1, 2, 3]
    assert stack.pop().id == 3
    assert stack.add("permit", "waiting(a)") == 4
    with pytest.raises(OverlayError, match="no overlay with id 9"):
        stack.remove(9)
    stack.clear()
    with pytest.raises(OverlayError, match="no overlays to remove"):
        stack.pop()


# -- transfers ------------------------------------------------------------------------------


def _pair_probs(stack, q):
    probs = stack.apply({}, base(q)).probs
    robot, person = GARDEN.index("water(tomato, robot)"), GARDEN.index("water(tomato, person)")
    return probs, robot, person


def test_transfer_move_gives_the_target_what_the_source_gives_up():
    q = np.zeros(A)
    q[GARDEN.index("water(tomato, robot)")] = np.log(5.0)  # robot 5 : person 1
    before = normalize(base(q))
    probs, robot, person = _pair_probs(build([("transfer", "same_task(a1, a2) & by_person(a1)")]), q)
    assert probs[person] == pytest.approx(before[person] + before[robot])
    assert probs[robot] == 0.0
    assert probs.sum() == pytest.approx(1.0)
    # every other action is untouched: a move conserves probability
    others = np.ones(A, bool)
    others[
        GARDEN.action_mask([str(a) for a in GARDEN.actions if a.args[-1:] in (("robot",), ("person",))])
    ] = False
    np.testing.assert_allclose(probs[others], before[others])


def test_transfer_copy_is_line_13_as_printed():
    q = np.zeros(A)
    q[GARDEN.index("water(tomato, robot)")] = np.log(5.0)
    weights = np.exp(base(q))
    stack = build([("transfer", "same_task(a1, a2) & by_person(a1)")], mode="copy")
    probs, robot, person = _pair_probs(stack, q)
    shaped = weights.copy()
    targets = [i for i, a in enumerate(GARDEN.actions) if a.args[-1:] == ("person",)]
    for i in targets:
        shaped[i] = weights[i - 1]  # the robot version stands just before the person version
    np.testing.assert_allclose(probs, shaped / shaped.sum())
    assert probs[person] == pytest.approx(probs[robot])  # copied, and the source kept its own


def test_soft_transfer_moves_in_proportion_to_the_degree():
    q = np.zeros(A)
    before = normalize(base(q))
    stack = build([("transfer", "same_task(a1, a2) & thirsty(a1) & by_person(a1)")])
    probs, robot, person = _pair_probs(stack, q)
    assert probs[person] == pytest.approx(before[person] + 0.9 * before[robot])
    assert probs[robot] == pytest.approx(0.1 * before[robot])


def test_a_source_shared_by_two_targets_gives_all_it_has_split_between_them():
    domain = Domain("three", ["x(1)", "x(2)", "x(3)", "y"])
    domain.add_relation_by_key("kin", lambda a: a.functor)
    domain.add_action_predicate("late", ["x(2)", "x(3)"])
    stack = OverlayStack(domain)
    stack.add("transfer", "kin(a1, a2) & late(a1)")  # x(2) and x(3) both draw on x(1), the first
    probs = stack.apply(None, np.log(np.array([0.4, 0.1, 0.1, 0.4]))).probs
    np.testing.assert_allclose(probs, [0.0, 0.3, 0.3, 0.4])


def test_a_transfer_never_moves_probability_onto_an_infeasible_action():
    q = np.zeros(A)
    mask = np.ones(A, bool)
    mask[GARDEN.index("water(tomato, person)")] = False
    stack = build([("transfer", "same_task(a1, a2) & by_person(a1)")])
    probs = stack.apply({}, base(q, mask), mask).probs
    assert probs[GARDEN.index("water(tomato, person)")] == 0.0
    assert probs[GARDEN.index("water(tomato, robot)")] > 0.0  # it keeps its probability
    assert probs[GARDEN.index("water(rose, robot)")] == 0.0  # where the target is feasible, it moves


# -- thresholds, conflicts, underflow -------------------------------------------------------


def test_the_threshold_tau_gates_on_the_precondition():
    q = np.zeros(A)
    for tau, active in [(0.0, True), (0.4, True), (0.6, False)]:
        stack = build([("prohibit", "raining(s) -> watering(a)")], tau=tau)
        shaped = stack.apply({"raining": 0.5}, base(q))
        assert bool(shaped.active) is active
    with pytest.raises(OverlayError, match="threshold"):
        OverlayStack(GARDEN, tau=1.0)


def test_disjoint_permits_conflict_and_the_newest_is_left_out():
    q = np.zeros(A)
    specs = [("permit", "waiting(a)"), ("permit", "charging(a)")]
    shaped = build(specs).apply({}, base(q))
    assert shaped.dropped == (2,) and shaped.conflict and shaped.active == (1,)
    assert shaped.probs[GARDEN.index("wait")] == 1.0
    newest_wins = build(specs, conflicts="drop-oldest").apply({}, base(q))
    assert newest_wins.dropped == (1,) and newest_wins.probs[GARDEN.index("charge")] == 1.0
    with pytest.raises(ConflictError, match="no action possible"):
        build(specs, conflicts="raise").apply({}, base(q))


def test_a_permit_and_a_prohibit_of_the_same_actions_conflict():
    shaped = build([("permit", "flower(a)"), ("prohibit", "flower(a)")]).apply({}, base(np.zeros(A)))
    assert shaped.dropped == (2,)
    assert shaped.probs[GARDEN.action_mask(["water(rose, robot)", "prune(rose, person)"])].all()


def test_only_the_conflicting_overlay_is_left_out():
    specs = [("permit", "waiting(a) | charging(a)"), ("prohibit", "waiting(a)"), ("prohibit", "charging(a)")]
    shaped = build(specs).apply({}, base(np.zeros(A)))
    assert shaped.dropped == (3,) and shaped.active == (1, 2)
    assert shaped.probs[GARDEN.index("charge")] == 1.0


def test_underflow_is_not_mistaken_for_a_conflict():
    q = np.zeros(A)
    q[GARDEN.index("wait")] = 10.0
    log_weights = log_weights_from_q_values(q, 1e-3)  # base: e^-10000 for every other action
    assert normalize(log_weights)[GARDEN.index("charge")] == 0.0
    shaped = build([("permit", "watering(a) | charging(a)")]).apply({}, log_weights)
    assert not shaped.dropped
    allowed = GARDEN.action_mask([str(a) for a in GARDEN.actions if a.functor in ("water", "charge")])
    np.testing.assert_allclose(shaped.probs[allowed], 1.0 / allowed.sum())


def test_kinds_and_rules_must_fit():
    with pytest.raises(OverlayError, match="does not mention a2"):
        OverlayStack(GARDEN).add("transfer", "by_person(a)")
    with pytest.raises(OverlayError, match="only a transfer rule may relate"):
        OverlayStack(GARDEN).add("permit", "same_task(a1, a2)")
    with pytest.raises(OverlayError, match="unknown overlay kind 'allow'"):
        OverlayStack(GARDEN).add("allow", "waiting(a)")
    with pytest.raises(OverlayError, match="say which kind"):
        OverlayStack(GARDEN).add_spec("waiting(a)")
    assert OverlayStack(GARDEN).add_spec("prohibit: raining(s) -> watering(a)") == 1


def test_bad_base_distributions_are_rejected_with_the_reason():
    stack = build([("permit", "waiting(a)")])
    with pytest.raises(PolicyInputError, match="shape"):
        stack.apply({}, np.zeros(A - 1))
    with pytest.raises(PolicyInputError, match="log-weight 3 is nan"):
        stack.apply({}, np.where(np.arange(A) == 3, np.nan, 0.0))
    with pytest.raises(PolicyInputError, match="no feasible action"):
        stack.apply({}, np.full(A, -np.inf))


# -- traces ---------------------------------------------------------------------------------


def test_a_trace_says_what_each_overlay_did_in_order():
    stack = build(
        [
            ("prohibit", "flower(a)"),
            ("permit", "low_battery(s) -> charging(a)"),
            ("transfer", "evening(s) -> same_task(a1, a2) & by_person(a1)"),
        ]
    )
    shaped = stack.apply({"evening": 1.0}, base(np.zeros(A)), trace=True)
    trace = shaped.trace
    assert [s.overlay_id for s in trace.steps] == [3, 1, 2]  # transfers first (line 5)
    assert [s.active for s in trace.steps] == [True, True, False]
    assert trace.step(2).l_pre == 0.0 and trace.step(2).changed().size == 0
    transfer = trace.step(3)
    person = GARDEN.index("prune(fern, person)")
    assert transfer.sources[person] == GARDEN.index("prune(fern, robot)")
    assert transfer.after[person] == pytest.approx(2 * transfer.before[person])
    # the prohibit re-weighted the rose's person-actions (its robot-actions had nothing left)
    names = {str(GARDEN.actions[i]) for i in trace.step(1).changed()}
    assert names == {"water(rose, person)", "prune(rose, person)"}
    np.testing.assert_array_equal(trace.final, shaped.probs)
    np.testing.assert_array_equal(trace.base, shaped.base_probs)


# -- batches --------------------------------------------------------------------------------


@given(stacks, st.lists(states, min_size=1, max_size=6), st.data(), modes)
def test_a_batch_equals_its_states_one_by_one(specs, batch_states, data, mode):
    stack = build(specs, mode)
    n = len(batch_states)
    q = np.array([data.draw(q_values) for _ in range(n)])
    masks_ = np.array([data.draw(masks) for _ in range(n)])
    log_weights = base(q, masks_)
    batch = stack.apply_batch(batch_states, log_weights, masks_)
    for b, state in enumerate(batch_states):
        one_state = stack.apply(state, log_weights[b], masks_[b])
        np.testing.assert_allclose(batch.probs[b], one_state.probs, rtol=1e-7, atol=1e-12)
        assert batch.dropped.get(b, ()) == one_state.dropped
        assert [oid for oid, on in zip(batch.overlay_ids, batch.active[b], strict=True) if on] == sorted(
            one_state.active, key=batch.overlay_ids.index
        )


def test_batch_errors_name_the_row():
    stack = build([("permit", "waiting(a)")])
    log_weights = np.zeros((3, A))
    log_weights[1, 2] = np.nan
    with pytest.raises(PolicyInputError, match="row 1"):
        stack.apply_batch([{}, {}, {}], log_weights)
    with pytest.raises(PolicyInputError, match="expected"):
        stack.apply_batch([{}, {}], log_weights)


@pytest.mark.parametrize(
    ("mode", "degree", "expected"),
    [
        ("move", 1.0, [0.0, 0.7, 0.3]),
        ("copy", 1.0, [0.4, 0.4, 0.2]),
        ("move", 0.5, [0.3, 0.4, 0.3]),
        ("copy", 0.5, [0.48, 0.28, 0.24]),
        ("replace", 1.0, [0.0, 2 / 3, 1 / 3]),
        ("replace", 0.5, [1 / 3, 1 / 3, 1 / 3]),
    ],
)
def test_the_worked_example_of_docs_overlays(mode, degree, expected):
    domain = Domain("doc", ["stir(do)", "stir(say)", "wait"])
    domain.add_relation_by_key("alternative", lambda a: a.functor)
    domain.add_action_predicate("say", lambda a: degree if a.args == ("say",) else 0.0)
    stack = OverlayStack(domain, transfer_mode=mode)
    stack.add("transfer", "alternative(a1, a2) & say(a1)")
    probs = stack.apply(None, np.log(np.array([0.6, 0.1, 0.3]))).probs
    np.testing.assert_allclose(probs, expected)


def test_a_replace_transfer_never_outweighs_an_action_the_policy_preferred():
    domain = Domain("doc", ["stir(do)", "stir(say)", "wait"])
    domain.add_relation_by_key("alternative", lambda a: a.functor)
    domain.add_action_predicate("say", lambda a: a.args == ("say",))
    base = np.log(np.array([0.35, 0.2, 0.45]))  # wait is preferred to either form of stirring
    chosen = {}
    for mode in ("move", "replace"):
        stack = OverlayStack(domain, transfer_mode=mode)
        stack.add("transfer", "alternative(a1, a2) & say(a1)")
        chosen[mode] = stack.apply(None, base).greedy()
    assert chosen == {"move": 1, "replace": 2}  # the sum 0.55 beats wait; the larger 0.35 does not
    stack = OverlayStack(domain)  # per overlay: a move stack can hold a replace transfer
    stack.add("transfer", "alternative(a1, a2) & say(a1)", transfer_mode="replace")
    assert stack.apply(None, base).greedy() == 2 and "mode=replace" in repr(stack.entries[0].overlay)

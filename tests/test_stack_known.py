"""The overlay stack's own parts on cases worked by hand: its list of overlays (ids, removal,
lookup, the errors that name what the stack holds), sampling, the messages of a bad base
distribution, line 12's finders on domains too small for the random tests to reach, and the
paths of a decision or a batch the random tests never take (masks as lists or integers, few
states over many actions, a backend that marks its decisions, conflicts, full plan caches)."""

import warnings
from collections import deque
from contextlib import contextmanager
from types import SimpleNamespace

import numpy as np
import pytest

from tmo import Domain, OverlayStack
from tmo.errors import ConflictError, OverlayError, PolicyInputError
from tmo.overlays import sources as sources_module
from tmo.overlays import stack as stack_module
from tmo.overlays.overlay import Overlay
from tmo.overlays.sources import DenseSources, KeyedSources, restricted
from tmo.overlays.stack import Shaped


def line_domain(n: int = 4) -> Domain:
    domain = Domain("line", [f"go({i})" for i in range(n)])
    domain.add_action_predicate("even", lambda a: int(a.args[0]) % 2 == 0)
    return domain


def test_get_finds_an_overlay_by_id_and_names_a_missing_one():
    stack = OverlayStack(line_domain())
    first = stack.add("prohibit", "even(a)")
    second = stack.add("permit", "even(a)")
    assert stack.get(first).id == first and str(stack.get(first).overlay) == "prohibit: even(a)"
    assert stack.get(second).id == second and str(stack.get(second).overlay) == "permit: even(a)"
    with pytest.raises(OverlayError) as missing:
        stack.get(7)
    assert str(missing.value) == "no overlay with id 7"


def test_removing_an_unknown_id_names_the_ids_the_stack_holds():
    stack = OverlayStack(line_domain())
    with pytest.raises(OverlayError) as empty:
        stack.remove(1)
    assert str(empty.value) == "no overlay with id 1 (the stack holds: none)"
    for _ in range(3):
        stack.add("prohibit", "even(a)")
    stack.remove(2)
    with pytest.raises(OverlayError) as missing:
        stack.remove(2)
    assert str(missing.value) == "no overlay with id 2 (the stack holds: 1, 3)"
    stack.clear()
    with pytest.raises(OverlayError) as nothing:
        stack.pop()
    assert str(nothing.value) == "the stack has no overlays to remove"


def test_a_sample_is_drawn_from_the_shaped_distribution():
    probs = np.array([0.0, 0.0, 1.0, 0.0])
    shaped = Shaped(probs, np.log(np.full(4, 0.25)), ())
    rng = np.random.default_rng(0)
    assert {shaped.sample(rng) for _ in range(50)} == {2}
    skewed = Shaped(np.array([0.9, 0.1, 0.0, 0.0]), np.zeros(4), ())
    draws = [skewed.sample(rng) for _ in range(2000)]
    assert set(draws) <= {0, 1} and 1600 < draws.count(0) < 1990


def test_a_base_with_no_feasible_action_is_refused_in_full():
    stack = OverlayStack(line_domain())
    with pytest.raises(PolicyInputError) as none:
        stack.apply(None, np.full(4, -np.inf))
    assert str(none.value) == (
        "no feasible action: every action has probability 0 before any overlay "
        "(the feasible-action mask rules out every action, or every probability is 0)"
    )


@pytest.mark.parametrize("finder", [KeyedSources, DenseSources])
def test_whole_rows_read_one_at_a_time_choose_what_one_read_chooses(finder, monkeypatch):
    """Rows of l_post are read in chunks of ROW_CHUNK degrees: with a chunk of one row, every
    target that must choose again still gets the best feasible source."""
    n = 9
    domain = Domain("rows", [f"act({i})" for i in range(n)])
    degrees = np.array([0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1])
    domain.add_action_predicate("worth", lambda a: degrees[int(a.args[0])])
    domain.add_relation_by_key("one", lambda a: 0)  # a single group: every pair related
    domain.add_relation_by_key("two", lambda a: int(a.args[0]) % 2)
    compiled = domain.compile("one(a1, a2) & two(a1, a2) & worth(a2) | ~two(a1, a2) & worth(a2)")
    monkeypatch.setattr(sources_module, "NEAR_LIMIT", 2)  # two relations, large sets: whole rows
    monkeypatch.setattr(sources_module, "ROW_CHUNK", 1)
    found = (
        KeyedSources(compiled.pairs(None)) if finder is KeyedSources else DenseSources(compiled.post(None))
    )
    # every action's best source is act(0) (act(1) for act(0) itself)
    assert found.source.tolist() == [1, 0, 0, 0, 0, 0, 0, 0, 0]
    mask = np.ones(n, dtype=bool)
    mask[[0, 1]] = False  # the best sources ruled out: every other target chooses again
    targets, source, best, _ = restricted(found, mask)
    assert targets.tolist() == [2, 3, 4, 5, 6, 7, 8]
    assert source.tolist() == [3, 2, 2, 2, 2, 2, 2]
    np.testing.assert_array_equal(best, degrees[source])


def test_one_action_has_no_source_whatever_its_relations_say():
    domain = Domain("alone", ["stay"])
    domain.add_action_predicate("p", lambda a: 1.0)
    domain.add_relation_by_key("r", lambda a: 0)
    domain.add_relation_by_key("o", lambda a: 1)
    stack = OverlayStack(domain)
    stack.add("transfer", "~r(a1, a2) & ~o(a1, a2) & p(a2) | r(a1, a2) & p(a2)")
    shaped = stack.apply(None, np.zeros(1), np.ones(1, dtype=bool))
    assert shaped.probs.tolist() == [1.0]


def test_a_large_group_is_searched_by_the_source_classes_that_can_give(monkeypatch):
    """One relation whose groups are too large to list per target (NEAR_LIMIT lowered): each
    target's source is the best feasible member of its group, by the classes of l_post, as the
    matrix says — with a class (worth 0) that gives nothing."""
    n = 8
    worth = np.array([0.0, 0.5, 1.0, 0.0, 0.5, 1.0, 0.0, 0.5])
    domain = Domain("buckets", [f"act({i})" for i in range(n)])
    domain.add_action_predicate("worth", lambda a: worth[int(a.args[0])])
    domain.add_relation_by_key("team", lambda a: int(a.args[0]) // 4)  # two groups of four
    compiled = domain.compile("team(a1, a2) & worth(a2)")
    monkeypatch.setattr(sources_module, "NEAR_LIMIT", 2)
    keyed, dense = KeyedSources(compiled.pairs(None)), DenseSources(compiled.post(None))
    assert keyed.source.tolist() == dense.source.tolist() == [2, 2, 1, 2, 5, 4, 5, 5]
    mask = np.array([True, True, False, True, True, False, True, True])
    for found in (keyed, dense):
        targets, source, best, _ = restricted(found, mask)
        # act(1) has only members of worth 0 left: no source
        assert targets.tolist() == [0, 3, 4, 6, 7] and source.tolist() == [1, 1, 7, 4, 4]
        assert best.tolist() == [0.5] * 5


def test_a_large_group_without_a_source_class_looks_in_its_own_buckets_only(monkeypatch):
    """A large group (NEAR_LIMIT lowered) with no member of a class the other group has — here
    the last group and the last class, beyond every bucket the groups hold: its targets find
    their sources in their own group, never in a bucket of another."""
    n = 8
    worth = np.array([0.5, 1.0, 0.5, 1.0, 0.5, 0.5, 0.5, 0.0])  # act(4)–act(7): no member of worth 1
    domain = Domain("buckets", [f"act({i})" for i in range(n)])
    domain.add_action_predicate("worth", lambda a: worth[int(a.args[0])])
    domain.add_relation_by_key("team", lambda a: int(a.args[0]) // 4)
    compiled = domain.compile("team(a1, a2) & worth(a2)")
    monkeypatch.setattr(sources_module, "NEAR_LIMIT", 2)
    keyed, dense = KeyedSources(compiled.pairs(None)), DenseSources(compiled.post(None))
    assert keyed.source.tolist() == dense.source.tolist() == [1, 3, 1, 1, 5, 4, 4, 4]
    assert keyed.best.tolist() == dense.best.tolist() == [1.0, 1.0, 1.0, 1.0, 0.5, 0.5, 0.5, 0.5]
    mask = np.array([True, False, True, True, True, True, False, True])
    for found in (keyed, dense):
        targets, source, best, _ = restricted(found, mask)
        assert targets.tolist() == [0, 2, 3, 4, 5, 7] and source.tolist() == [3, 3, 0, 5, 4, 4]
        assert best.tolist() == [1.0, 1.0, 0.5, 0.5, 0.5, 0.5]


def test_with_no_relation_each_target_takes_the_best_other_action_of_any_class():
    """A transfer relating a1 and a2 by no relation (`worth(a2)`): every other action is a
    candidate, by its class of l_post; a target never is its own source."""
    worth = np.array([0.2, 0.5, 1.0, 0.5, 0.2, 1.0])
    domain = Domain("worths", [f"act({i})" for i in range(6)])
    domain.add_action_predicate("worth", lambda a: worth[int(a.args[0])])
    compiled = domain.compile("worth(a2)")
    keyed, dense = KeyedSources(compiled.pairs(None)), DenseSources(compiled.post(None))
    assert keyed.source.tolist() == dense.source.tolist() == [2, 2, 5, 2, 2, 2]
    assert keyed.best.tolist() == [1.0] * 6
    mask = np.array([True, True, False, True, True, False])  # both actions of worth 1 ruled out
    for found in (keyed, dense):
        targets, source, best, _ = restricted(found, mask)
        assert targets.tolist() == [0, 1, 3, 4] and source.tolist() == [1, 3, 1, 1]
        assert best.tolist() == [0.5] * 4


def rainy_line(n: int = 4) -> Domain:
    """go(0) … go(n − 1), paired (0, 1), (2, 3), …; a state is {"raining": degree}."""
    domain = line_domain(n)
    domain.add_relation_by_key("pair", lambda a: int(a.args[0]) // 2)
    domain.add_state_predicate("raining", lambda s: s["raining"])
    domain.add_action_predicate("small", lambda a: int(a.args[0]) < 4)
    return domain


RAIN, DRY = {"raining": 1.0}, {"raining": 0.0}
GIVE = "pair(a1, a2) & even(a2)"  # a transfer: each even action gives to the odd one of its pair
BASE = np.log([0.1, 0.2, 0.3, 0.4])  # every action possible: only the mask rules some out


def test_a_batch_takes_its_mask_as_booleans_a_list_or_0_and_1_integers_and_refuses_others():
    """A pair with an action the mask rules out moves nothing (the base is left as it is)."""
    stack = OverlayStack(rainy_line())
    stack.add("transfer", GIVE)
    assert stack.apply_batch([DRY], BASE[None, :]).probs.tolist() == [[0.0, 0.3, 0.0, 0.7]]
    mask = [[True, True, False, True], [False, True, True, True]]
    for given in (np.array(mask), mask, np.array(mask, dtype=np.int8), np.array(mask, dtype=int).tolist()):
        shaped = stack.apply_batch([DRY, DRY], np.tile(BASE, (2, 1)), given)
        np.testing.assert_allclose(shaped.probs, [[0.0, 0.3, 0.3, 0.4], [0.1, 0.2, 0.0, 0.7]], rtol=1e-15)
    with pytest.raises(PolicyInputError) as floats:
        stack.apply_batch([DRY, DRY], np.zeros((2, 4)), np.array(mask, dtype=float))
    assert (
        str(floats.value)
        == "the feasible-action mask must be Boolean (or integers 0 and 1), got dtype float64"
    )
    with pytest.raises(PolicyInputError) as short:
        stack.apply_batch([DRY, DRY], np.zeros((2, 4)), np.ones((2, 3), dtype=bool))
    assert str(short.value) == "feasible mask has shape (2, 3), expected (2, 4)"
    with pytest.raises(PolicyInputError) as short_list:
        stack.apply_batch([DRY, DRY], np.zeros((2, 4)), [[True] * 3] * 2)
    assert str(short_list.value) == "the feasible-action mask has shape (2, 3), expected (2, 4)"


def test_a_batch_names_the_row_whose_base_distribution_is_refused():
    stack = OverlayStack(rainy_line())
    stack.add("prohibit", "even(a)")
    none = np.zeros((3, 4))
    none[1] = -np.inf
    with pytest.raises(PolicyInputError) as nothing:
        stack.apply_batch([DRY] * 3, none)
    assert str(nothing.value) == (
        "row 1: no feasible action: every action has probability 0 before any overlay "
        "(the feasible-action mask rules out every action, or every probability is 0)"
    )
    infinite = np.zeros((3, 4))
    infinite[2, 1] = np.inf
    with pytest.raises(PolicyInputError) as inf:
        stack.apply_batch([DRY] * 3, infinite)
    assert str(inf.value) == "row 2: log-weight 1 is inf; log-weights must be finite or -inf"


def test_few_states_over_many_actions_are_shaped_state_by_state():
    """Two states over 64 actions and no mask: the batch goes state by state (row-major
    weights), and says which overlays acted where, as Booleans."""
    stack = OverlayStack(rainy_line(64))
    stack.add("prohibit", "raining(s) -> even(a)")
    stack.add("permit", "small(a)")
    shaped = stack.apply_batch([RAIN, DRY], np.zeros((2, 64)))
    expected = np.zeros((2, 64))
    expected[0, [1, 3]] = 0.5
    expected[1, :4] = 0.25
    np.testing.assert_allclose(shaped.probs, expected, rtol=1e-15)
    assert shaped.overlay_ids == (1, 2) and shaped.dropped == {}
    assert shaped.active.dtype == bool and shaped.active.tolist() == [[True, True], [False, True]]


class DecidingBackend:
    """A backend of one's own that says when each decision begins (as the Prolog one does)."""

    def __init__(self, domain: Domain):
        self.domain = domain
        self.decisions = 0

    def compile(self, rule):
        return self.domain.compile(rule)

    @contextmanager
    def decision(self):
        self.decisions += 1
        yield


def test_a_backend_that_marks_its_decisions_shapes_a_batch_as_the_compiled_one_does(monkeypatch):
    """Blocks of two rows (BLOCK_ENTRIES lowered), each one decision of the backend, under a mask
    that calls a transfer's pairs off; in the rainy states two prohibits conflict and the newest is
    dropped, each such row redone as a decision of its own."""
    monkeypatch.setattr(stack_module, "BLOCK_ENTRIES", 8)
    backend = DecidingBackend(rainy_line())
    deciding, compiled = OverlayStack(backend.domain, backend=backend), OverlayStack(backend.domain)
    for stack in (deciding, compiled):
        stack.add("transfer", GIVE)
        stack.add("prohibit", "raining(s) -> even(a)")
        stack.add("prohibit", "raining(s) -> ~even(a)")
    states = [RAIN, DRY, DRY, RAIN, DRY, DRY]
    feasible = np.ones((6, 4), dtype=bool)
    feasible[np.arange(6), np.arange(6) % 4] = False
    shaped = deciding.apply_batch(states, np.tile(BASE, (6, 1)), feasible)
    assert backend.decisions == 3 + 2 and deciding.backend == "DecidingBackend"
    np.testing.assert_allclose(
        shaped.probs[:3],
        [[0.0, 0.2 / 0.9, 0.0, 0.7 / 0.9], [0.1, 0.2, 0.0, 0.7], [0.0, 0.3, 0.3, 0.4]],
        rtol=1e-15,
    )
    same = compiled.apply_batch(states, np.tile(BASE, (6, 1)), feasible)
    np.testing.assert_allclose(shaped.probs, same.probs, rtol=1e-15)
    assert shaped.dropped == same.dropped == {0: (3,), 3: (3,)}
    assert shaped.overlay_ids == same.overlay_ids == (1, 2, 3)
    rainy = [True, False, False, True, False, False]
    assert shaped.active.tolist() == same.active.tolist() == [[True, r, False] for r in rainy]


def test_a_target_with_no_positive_degree_has_source_0_in_both_finders():
    """act(0) wants a cheap source and is the only cheap action; the others want dear ones: act(0)
    has l* = 0, hence source 0, though the dear class offers it candidates (of degree 0)."""
    cheap = np.array([1.0, 0.0, 0.0, 0.0])
    domain = Domain("prices", [f"act({i})" for i in range(4)])
    domain.add_action_predicate("cheap", lambda a: cheap[int(a.args[0])])
    compiled = domain.compile("cheap(a1) & cheap(a2) | ~cheap(a1) & ~cheap(a2)")
    keyed, dense = KeyedSources(compiled.pairs(None)), DenseSources(compiled.post(None))
    assert keyed.source.tolist() == dense.source.tolist() == [0, 2, 1, 1]
    assert keyed.best.tolist() == dense.best.tolist() == [0.0, 1.0, 1.0, 1.0]


def test_a_batch_of_states_in_a_sequence_that_cannot_be_sliced():
    stack = OverlayStack(rainy_line())
    stack.add("prohibit", "raining(s) -> even(a)")
    shaped = stack.apply_batch(deque([RAIN, DRY]), np.tile(BASE, (2, 1)))
    np.testing.assert_allclose(shaped.probs, [[0.0, 1 / 3, 0.0, 2 / 3], [0.1, 0.2, 0.3, 0.4]], rtol=1e-15)


def conflicting(conflicts: str = "drop_newest") -> OverlayStack:
    stack = OverlayStack(rainy_line(), conflicts=conflicts)
    stack.add("prohibit", "raining(s) -> even(a)")
    stack.add("prohibit", "raining(s) -> ~even(a)")
    return stack


def test_a_conflict_names_every_overlay_or_is_traced_as_what_was_kept():
    with pytest.raises(ConflictError) as refused:
        conflicting("raise").apply(RAIN, BASE)
    assert str(refused.value) == (
        "the overlays leave no action possible in this state: "
        "[1] prohibit: raining(s) → even(a); [2] prohibit: raining(s) → ¬even(a)"
    )
    stack = conflicting()
    untraced = stack.apply(RAIN, BASE)
    assert untraced.dropped == (2,) and untraced.trace is None
    traced = stack.apply(RAIN, BASE, trace=True)
    assert traced.trace.dropped == (2,) and [step.overlay_id for step in traced.trace.steps] == [1]
    step = traced.trace.steps[0]
    np.testing.assert_allclose(step.after, [0.0, 1 / 3, 0.0, 2 / 3], rtol=1e-15)
    np.testing.assert_allclose(traced.trace.final, traced.probs, rtol=0)


def test_a_decision_that_underflows_is_redone_exactly_and_traced_only_when_asked():
    """Beside act(0), which the prohibit rules out, every weight is e^-600: their total underflows
    the linear path, and the log-space path gives the decision."""
    stack = OverlayStack(rainy_line())
    stack.add("prohibit", "even(a)")
    base = np.array([0.0, -600.0, -600.0, -600.0])
    untraced = stack.apply(DRY, base)
    np.testing.assert_allclose(untraced.probs, [0.0, 0.5, 0.0, 0.5], rtol=1e-15)
    assert untraced.trace is None and untraced.dropped == ()
    traced = stack.apply(DRY, base, trace=True)
    assert [step.overlay_id for step in traced.trace.steps] == [1]
    np.testing.assert_allclose(traced.probs, untraced.probs, rtol=0)


def test_a_conflict_in_a_batch_warns_of_nothing():
    """The conflicting row's weights all vanish (0 / 0 would warn); it is redone alone."""
    stack = conflicting()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        shaped = stack.apply_batch([RAIN, DRY], np.tile(BASE, (2, 1)))
    np.testing.assert_allclose(shaped.probs, [[0.0, 1 / 3, 0.0, 2 / 3], [0.1, 0.2, 0.3, 0.4]], rtol=1e-15)
    assert shaped.dropped == {0: (2,)}


def test_an_overlay_built_elsewhere_is_added_as_it_is_and_its_errors_say_why():
    stack = OverlayStack(rainy_line())
    overlay = Overlay("prohibit", stack.domain.compile("even(a)"))
    first = stack.add(overlay)
    assert stack.get(first).overlay is overlay
    np.testing.assert_allclose(stack.apply(DRY, BASE).probs, [0.0, 1 / 3, 0.0, 2 / 3], rtol=1e-15)
    with pytest.raises(OverlayError) as ruled:
        stack.add(overlay, "even(a)")
    assert str(ruled.value) == "add(overlay) takes no rule: the overlay has one"
    with pytest.raises(OverlayError) as bare:
        stack.add("permit")
    assert str(bare.value) == "add('permit') needs a rule"
    with pytest.raises(OverlayError) as foreign:
        stack.add(Overlay("prohibit", rainy_line(6).compile("even(a)")))
    assert (
        str(foreign.value)
        == "overlay prohibit: even(a) was compiled for 6 actions, this stack's domain has 4"
    )
    assert len(stack) == 1


def test_more_sets_of_active_overlays_than_the_stack_keeps_plans_for(monkeypatch):
    """Five prohibits, each on in the states with its bit set: 32 sets of active overlays, more
    than the 16 plans (and products of scales) a stack then keeps; the oldest give way."""
    monkeypatch.setattr(stack_module, "_PLAN_CACHE", 1)  # the least a stack keeps: 16
    domain = Domain("bits", [f"act({i})" for i in range(6)])
    for k in range(5):
        domain.add_state_predicate(f"bit{k}", lambda s, k=k: float(s >> k & 1))
        domain.add_action_predicate(f"is{k}", lambda a, k=k: int(a.args[0]) == k)
    stack = OverlayStack(domain)
    for k in range(5):
        stack.add("prohibit", f"bit{k}(s) -> is{k}(a)")
    states = list(range(32))
    expected = np.array([[0.0 if a < 5 and s >> a & 1 else 1.0 for a in range(6)] for s in states])
    expected /= expected.sum(axis=1, keepdims=True)
    for _ in range(2):
        for s in states:
            np.testing.assert_allclose(stack.apply(s, np.zeros(6)).probs, expected[s], rtol=1e-15)
        np.testing.assert_allclose(stack.apply_batch(states, np.zeros((32, 6))).probs, expected, rtol=1e-15)


def test_a_decision_takes_its_mask_as_a_list_or_0_and_1_integers_too():
    stack = OverlayStack(rainy_line())
    stack.add("transfer", GIVE)
    mask = [True, True, False, True]
    for given in (np.array(mask), mask, np.array(mask, dtype=np.int8)):
        np.testing.assert_allclose(stack.apply(DRY, BASE, given).probs, [0.0, 0.3, 0.3, 0.4], rtol=1e-15)


def test_a_backend_that_marks_its_decisions_traces_a_decision_when_asked():
    backend = DecidingBackend(rainy_line())
    stack = OverlayStack(backend.domain, backend=backend)
    stack.add("prohibit", "raining(s) -> even(a)")
    traced = stack.apply(RAIN, BASE, trace=True)
    assert backend.decisions == 1 and [step.overlay_id for step in traced.trace.steps] == [1]
    np.testing.assert_allclose(traced.trace.final, [0.0, 1 / 3, 0.0, 2 / 3], rtol=1e-15)
    assert stack.apply(DRY, BASE).trace is None and backend.decisions == 2


def test_a_stack_refuses_a_threshold_of_1_or_an_unknown_backend_and_names_its_backend():
    with pytest.raises(OverlayError) as tau:
        OverlayStack(rainy_line(), tau=1.0)
    assert str(tau.value) == "the threshold τ must be in [0, 1), got 1.0"
    with pytest.raises(OverlayError) as unknown:
        OverlayStack(rainy_line(), backend="numpy")
    assert str(unknown.value) == "unknown backend 'numpy'; use 'compiled' or 'prolog'"
    assert OverlayStack(rainy_line()).backend == "compiled"
    domain = rainy_line()
    plain = OverlayStack(domain, backend=SimpleNamespace(compile=lambda rule: domain.compile(rule)))
    plain.add("prohibit", "raining(s) -> even(a)")  # a compile that is a plain function: no decisions
    assert plain.backend == "SimpleNamespace"
    np.testing.assert_allclose(plain.apply(RAIN, BASE).probs, [0.0, 1 / 3, 0.0, 2 / 3], rtol=1e-15)


def test_the_prolog_backend_is_named_and_decides_as_the_compiled_one():
    stack = OverlayStack(rainy_line(), backend="prolog")
    stack.add("prohibit", "raining(s) -> even(a)")
    assert stack.backend == "prolog"
    np.testing.assert_allclose(stack.apply(RAIN, BASE).probs, [0.0, 1 / 3, 0.0, 2 / 3], rtol=1e-15)


def test_the_version_grows_with_every_change_of_the_list():
    stack = OverlayStack(rainy_line())
    seen = [stack.version]
    first = stack.add("prohibit", "even(a)")
    seen.append(stack.version)
    stack.add("permit", "small(a)")
    seen.append(stack.version)
    stack.remove(first)
    seen.append(stack.version)
    stack.clear()
    seen.append(stack.version)
    assert all(type(v) is int for v in seen) and seen == sorted(set(seen))


def test_a_decision_keeps_its_base_and_says_what_acted_and_what_was_dropped():
    stack = OverlayStack(rainy_line())
    stack.add("prohibit", "raining(s) -> even(a)")
    shaped = stack.apply(RAIN, BASE)
    assert shaped.active == (1,) and shaped.dropped == () and not shaped.conflict
    assert shaped.log_weights is BASE
    np.testing.assert_allclose(shaped.base_probs, [0.1, 0.2, 0.3, 0.4], rtol=1e-15)
    traced = stack.apply(RAIN, BASE, trace=True)
    assert traced.active == (1,) and type(traced.active) is tuple and traced.dropped == ()
    np.testing.assert_allclose(traced.trace.base, [0.1, 0.2, 0.3, 0.4], rtol=1e-15)
    assert traced.trace.dropped == ()


def test_log_weights_far_from_0_give_the_distribution_they_give_near_0_and_no_warning():
    stack = OverlayStack(rainy_line())
    stack.add("prohibit", "raining(s) -> even(a)")
    for shift in (400.0, -400.0):
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            shaped = stack.apply(RAIN, BASE + shift)
        np.testing.assert_allclose(shaped.probs, [0.0, 1 / 3, 0.0, 2 / 3], rtol=1e-14)


def test_a_decision_refuses_log_weights_of_the_wrong_shape_or_infinite():
    stack = OverlayStack(rainy_line())
    with pytest.raises(PolicyInputError) as short:
        stack.apply(DRY, np.zeros(3))
    assert str(short.value) == "log-weights have shape (3,), but the domain 'line' has 4 actions"
    with pytest.raises(PolicyInputError) as inf:
        stack.apply(DRY, np.array([0.0, np.inf, 0.0, 0.0]))
    assert str(inf.value) == "log-weight 1 is inf; log-weights must be finite or -inf"


def test_a_traced_decision_obeys_its_mask_as_an_untraced_one():
    stack = OverlayStack(rainy_line())
    stack.add("transfer", GIVE)
    mask = np.array([True, True, False, True])
    traced = stack.apply(DRY, BASE, mask, trace=True)
    np.testing.assert_allclose(traced.probs, [0.0, 0.3, 0.3, 0.4], rtol=1e-15)
    np.testing.assert_allclose(traced.probs, stack.apply(DRY, BASE, mask).probs, rtol=1e-15)


def wet_line() -> Domain:
    """rainy_line with wet(s, a): the even actions are as wet as it is raining."""
    domain = rainy_line()
    domain.add_state_action_predicate("wet", lambda s: np.array([s["raining"], 0.0, s["raining"], 0.0]))
    return domain


def test_a_transfer_whose_postcondition_reads_the_state_moves_in_each_state_what_it_says():
    stack = OverlayStack(wet_line())
    stack.add("transfer", "pair(a1, a2) & wet(s, a2)")  # the wet even actions give to their pair
    for state, expected in (
        (RAIN, [0.0, 0.3, 0.0, 0.7]),
        (DRY, [0.1, 0.2, 0.3, 0.4]),
        (RAIN, [0.0, 0.3, 0.0, 0.7]),
    ):
        np.testing.assert_allclose(stack.apply(state, BASE).probs, expected, rtol=1e-15)


def test_a_permit_and_a_prohibit_whose_postconditions_read_the_state_scale_by_it():
    prohibit, permit = OverlayStack(wet_line()), OverlayStack(wet_line())
    prohibit.add("prohibit", "wet(s, a)")
    permit.add("permit", "wet(s, a)")
    np.testing.assert_allclose(prohibit.apply(RAIN, BASE).probs, [0.0, 1 / 3, 0.0, 2 / 3], rtol=1e-15)
    np.testing.assert_allclose(prohibit.apply(DRY, BASE).probs, [0.1, 0.2, 0.3, 0.4], rtol=1e-15)
    np.testing.assert_allclose(permit.apply(RAIN, BASE).probs, [0.25, 0.0, 0.75, 0.0], rtol=1e-15)


@pytest.mark.parametrize("with_transfer", [False, True])
@pytest.mark.parametrize("size", [3, 5])
def test_a_single_decision_refuses_a_boolean_mask_of_the_wrong_shape(size, with_transfer):
    domain = line_domain()
    domain.add_relation_by_key("all", lambda a: 0)
    stack = OverlayStack(domain)
    stack.add("prohibit", "even(a)")
    if with_transfer:
        stack.add("transfer", "all(a1, a2) ∧ even(a1)")
    with pytest.raises(PolicyInputError, match=rf"\({size},\).*\(4,\)|4.*{size}|{size}.*4"):
        stack.apply({}, np.zeros(4), np.ones(size, bool))
    assert stack.apply({}, np.zeros(4), np.ones(4, bool)).probs.sum() == pytest.approx(1.0)

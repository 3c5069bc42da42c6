"""Compiling rules against a domain: grounding, errors, constant folding, soft degrees, batches."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tmo import DomainError, PredicateValueError, RuleCompileError, UnknownPredicateError, parse_rule
from tmo.logic.fuzzy import f_and, f_implies, f_not, f_or

from garden import garden_domain


@pytest.fixture(scope="module")
def garden():
    return garden_domain()


def vector(domain, actions):
    return domain.action_mask(actions).astype(float)


def test_action_predicates_ground_to_vectors(garden):
    post = garden.compile("watering(a) & flower(a)").post(None)
    assert post.tolist() == vector(garden, ["water(rose, robot)", "water(rose, person)"]).tolist()


def test_action_only_postconditions_are_computed_once(garden):
    compiled = garden.compile("raining(s) -> watering(a) | ~by_robot(a)")
    assert compiled.post_const is not None and not compiled.post_depends_on_state
    assert compiled.post({"raining": 1}) is compiled.post({"raining": 0})
    assert not compiled.post_const.flags.writeable


def test_relations_are_matrices_target_by_source(garden):
    compiled = garden.compile("same_task(a1, a2) & by_person(a1)")
    matrix = compiled.post(None)
    assert matrix.shape == (garden.n_actions, garden.n_actions)
    i, j = garden.index("water(fern, person)"), garden.index("water(fern, robot)")
    assert matrix[i, j] == 1.0 and matrix[j, i] == 0.0
    assert matrix.sum() == 6  # one source for each of the six person-actions
    flipped = garden.compile("same_task(a2, a1) & by_person(a1)").post(None)
    assert flipped[i, j] == 1.0  # the relation is symmetric
    diagonal = garden.compile("same_task(a1, a1)").post(None)
    assert diagonal.sum() == 0  # no action is its own alternative


def test_state_predicates_mixed_into_the_postcondition(garden):
    compiled = garden.compile("watering(a) & raining(s)")
    assert compiled.post_depends_on_state
    assert compiled.post({"raining": 1.0}).sum() == 6
    assert compiled.post({"raining": 0.0}).sum() == 0
    assert compiled.post_key({"raining": 0.5}) == (0.5,)


def test_state_action_predicates(garden):
    state = {"done": {garden.index("wait")}}
    compiled = garden.compile("~done(s, a) & (waiting(a) | charging(a))")
    assert compiled.post(state).tolist() == vector(garden, ["charge"]).tolist()
    assert compiled.post_key(state) is None  # varies by action: no key, never cached


def test_precondition_evaluates_per_state_and_defaults_to_one(garden):
    assert garden.compile("watering(a)").pre({}) == 1.0
    compiled = garden.compile("raining(s) & ~evening(s) -> watering(a)")
    assert compiled.pre({"raining": 1, "evening": 0}) == 1.0
    assert compiled.pre({"raining": 1, "evening": 1}) == 0.0
    assert compiled.pre({"raining": 0.5, "evening": 0.5}) == pytest.approx(0.25)


def test_batches_equal_state_by_state(garden):
    rng = np.random.default_rng(3)
    states = [
        {"raining": rng.random(), "evening": rng.random(), "done": {int(rng.integers(14))}} for _ in range(9)
    ]
    for text in [
        "raining(s) | evening(s) -> watering(a) & raining(s)",
        "~done(s, a) & ~evening(s)",
        "evening(s) -> same_task(a1, a2) & by_person(a1) & raining(s)",
    ]:
        compiled = garden.compile(text)
        many_pre, many_post = compiled.pre_many(states), compiled.post_many(states)
        for b, state in enumerate(states):
            assert many_pre[b] == pytest.approx(compiled.pre(state))
            np.testing.assert_allclose(many_post[b], compiled.post(state))


def test_unknown_predicates_name_the_closest_known_ones(garden):
    with pytest.raises(UnknownPredicateError) as caught:
        garden.compile("raining(s) -> waterng(a)")
    assert caught.value.suggestions[0] == "watering"
    assert "line 1, column 15" in str(caught.value) and "did you mean watering" in str(caught.value)
    with pytest.raises(UnknownPredicateError, match="no predicate with a similar name"):
        garden.compile("zzzqqq(a)")


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("same_task(a1)", "takes 2 arguments"),
        ("watering(a, a2)", "takes 1 argument"),
        ("watering(s)", "must be an action variable"),
        ("raining(a)", "must be the state s"),
        ("done(a, s)", "must be the state s"),
        ("watering(x)", "unknown variable 'x'"),
        ("watering(a) -> raining(s)", "may depend only on the state"),
    ],
)
def test_arity_and_variable_mistakes_are_caught_when_compiling(garden, text, message):
    with pytest.raises(RuleCompileError, match=message):
        garden.compile(parse_rule(text))


def test_classifiers_must_give_degrees(garden):
    with pytest.raises(PredicateValueError, match=r"raining\(s\) returned 1.5"):
        garden.compile("raining(s) -> watering(a)").pre({"raining": 1.5})
    with pytest.raises(PredicateValueError, match="returned nan"):
        garden.compile("raining(s) -> watering(a)").pre({"raining": float("nan")})
    with pytest.raises(PredicateValueError, match="not a degree"):
        garden.compile("raining(s) -> watering(a)").pre({"raining": "yes"})


@pytest.mark.parametrize(
    ("values", "refused"),
    [
        ([0.0, 0.5, 1.0], None),
        ([-0.0, 5e-324, 1.0], None),  # −0.0 and subnormals are degrees
        ([0.0, 1.0 + 2**-52, 0.0], "returned 1.0000000000000002"),
        ([-5e-324, 0.0, 0.0], "returned -5e-324"),
        ([0.0, float("nan"), 0.0], "returned nan"),
        ([float("inf"), 0.0, 0.0], "returned inf"),
        ([0.0, 1.0], "returned shape"),
        ([True, False, 1], None),
    ],
)
def test_state_action_degrees_are_checked_on_every_decision(values, refused):
    from tmo import Domain, OverlayStack, log_weights_from_q_values

    domain = Domain("three", ["a", "b", "c"])
    domain.add_state_action_predicate("hot", lambda state: values)
    stack = OverlayStack(domain)
    stack.add("prohibit", "hot(s, a)")
    base = log_weights_from_q_values(np.zeros(3), 1.0)
    if refused is None:
        keep = 1.0 - np.asarray(values, dtype=float)  # line 10 on a uniform base
        np.testing.assert_allclose(stack.apply(None, base).probs, keep / keep.sum())
    else:
        with pytest.raises(PredicateValueError, match=rf"hot\(s, a\) {refused}"):
            stack.apply(None, base)


def test_domain_definition_errors():
    domain = garden_domain()
    with pytest.raises(DomainError, match="already defined"):
        domain.add_action_predicate("watering", lambda a: True)
    with pytest.raises(DomainError, match="not a degree"):
        domain.add_action_predicate("bad", lambda a: 2.0)
    with pytest.raises(DomainError, match="not usable"):
        domain.add_action_predicate("and", lambda a: 1.0)
    with pytest.raises(DomainError, match="no action"):
        domain.index("water(cactus, robot)")
    with pytest.raises(DomainError, match="twice"):
        type(domain)("dup", ["wait", "wait"])
    domain.alias("wet", "raining")
    assert domain.compile("wet(s) -> watering(a)").pre({"raining": 1}) == 1.0


# -- the fuzzy connectives ----------------------------------------------------------------

BOOLS = [0.0, 1.0]


@pytest.mark.parametrize("x", BOOLS)
@pytest.mark.parametrize("y", BOOLS)
def test_connectives_are_boolean_logic_on_crisp_degrees(x, y):
    bx, by = bool(x), bool(y)
    assert f_not(x) == float(not bx)
    assert f_and(x, y) == float(bx and by)
    assert f_or(x, y) == float(bx or by)
    assert f_implies(x, y) == float((not bx) or by)


degrees = st.floats(0.0, 1.0)


@given(degrees, degrees)
def test_connectives_keep_soft_degrees_in_the_unit_interval(x, y):
    for value in (f_not(x), f_and(x, y), f_or(x, y), f_implies(x, y)):
        assert 0.0 <= value <= 1.0 + 1e-12
    assert f_or(x, y) == pytest.approx(f_not(f_and(f_not(x), f_not(y))))  # De Morgan


def test_soft_action_degrees_flow_through(garden):
    post = garden.compile("thirsty(a) & by_robot(a)").post(None)
    assert post[garden.index("water(tomato, robot)")] == pytest.approx(0.9)
    assert post[garden.index("water(tomato, person)")] == 0.0

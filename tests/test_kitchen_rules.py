"""The kitchen's predicates, and every rule the paper quotes, evaluated on the kitchen (§3.2, §4.2.1)."""

import numpy as np
import pytest

from tmo import OverlayStack, log_weights_from_q_values
from tmo.kitchen.actions import ACTIONS, action_index
from tmo.kitchen.env import KitchenEnv
from tmo.kitchen.meals import all_meals
from tmo.kitchen.predicates import kitchen_domain
from tmo.kitchen.state import feature

DOMAIN = kitchen_domain()
A = DOMAIN.n_actions
NAMES = [str(a) for a in ACTIONS]


def start_state():
    env = KitchenEnv(goal_conditioned=True)
    obs, _ = env.reset(seed=0, options={"meal": 0})
    return obs


def one_dish_done():
    obs = start_state()
    obs[feature("done(oatmeal)")] = 1
    return obs


def shaped(kind, rule, state, feasible=None):
    stack = OverlayStack(DOMAIN)
    stack.add(kind, rule)
    return stack.apply(state, log_weights_from_q_values(np.zeros(A), 1.0, feasible), feasible)


def kept(result):
    return {NAMES[i] for i in np.flatnonzero(result.probs > 0)}


def test_diet_predicates_are_true_for_actions_that_handle_such_an_item():
    sweet = DOMAIN.compile("sweet(a)").post(None)
    assert sweet[action_index("gather(banana)")] == sweet[action_index("pour(banana, bowl, do)")] == 1.0
    assert sweet[action_index("gather(salt)")] == 0.0 and sweet[action_index("turn_on(stove, do)")] == 0.0
    dairy = {NAMES[i] for i in np.flatnonzero(DOMAIN.compile("dairy(a)").post(None))}
    assert dairy == {
        "gather(milk)", "gather(chocolatechips)",
        "pour(milk, pan, do)", "pour(milk, pan, say)", "pour(milk, bowl, do)", "pour(milk, bowl, say)",
        "pour(chocolatechips, bowl, do)", "pour(chocolatechips, bowl, say)",
    }  # fmt: skip


def test_making_predicates_cover_every_step_of_some_dish_with_the_property():
    making = DOMAIN.compile("making_fruity(a) & making_non_vegan(a)").post(None)
    assert making[action_index("gather(salt)")] == 1.0  # the paper's example
    cereal = {NAMES[i] for i in np.flatnonzero(DOMAIN.compile("making_cereal(a)").post(None))}
    assert "gather(cocopuffs)" in cereal and "gather(bowl)" in cereal and "pour(milk, bowl, say)" in cereal
    assert "pour(milk, pan, do)" not in cereal and "gather(banana)" not in cereal
    fruity = DOMAIN.compile("making_fruity(a)").post(None)
    for base in (
        "gather(oats)",
        "gather(bowl)",
        "turn_on(stove, do)",
        "gather(measuringcup)",
        "turn_on(microwave, do)",
    ):
        assert fruity[action_index(base)] == 1.0  # a permit "something fruity" never blocks base steps
    assert fruity[action_index("gather(muffin)")] == 0.0


def test_support_predicates_and_alternative():
    compiled = DOMAIN.compile("alternative(a1, a2)").post(None)
    i, j = action_index("collect_water(measuringcup, do)"), action_index("collect_water(measuringcup, say)")
    assert compiled[i, j] == compiled[j, i] == 1.0 and compiled[i].sum() == 1.0
    assert compiled[action_index("gather(oats)")].sum() == 0.0  # gathering has no alternative
    do, say = DOMAIN.compile("do(a)").post(None), DOMAIN.compile("say(a)").post(None)
    assert do[action_index("gather(oats)")] == 1.0 and say[action_index("boil_wait(say)")] == 1.0
    assert (do + say == 1.0).all()


def test_state_predicates_count_the_dishes_done_and_ignore_goal_features():
    state = start_state()
    pre = {
        n: DOMAIN.compile(f"{n}(s) -> do(a)").pre
        for n in ("no_completed_dish", "one_completed_dish", "two_completed_meals")
    }
    assert [pre[n](state) for n in pre] == [1.0, 0.0, 0.0]
    assert [pre[n](one_dish_done()) for n in pre] == [0.0, 1.0, 0.0]
    batch = np.stack([state, one_dish_done()])
    np.testing.assert_array_equal(
        DOMAIN.compile("one_completed_dish(s) -> do(a)").pre_many(batch), [0.0, 1.0]
    )


def test_shelves_and_items():
    top = {NAMES[i] for i in np.flatnonzero(DOMAIN.compile("from_top_shelf(a)").post(None))}
    assert "gather(oats)" in top and "gather(bowl)" in top and "pour(milk, bowl, do)" in top
    assert "gather(banana)" not in top


def test_every_item_the_lexicon_names_has_its_uses_predicate():
    """The interpreter writes uses_<item>(a) for any item the lexicon names ("don't use the pan"
    once reached the stack as an unknown predicate and escaped the session)."""
    from tmo.kitchen.lexicon import kitchen_lexicon

    names = set(DOMAIN.predicate_names())
    assert {f"uses_{item}" for item in kitchen_lexicon().items} <= names
    pan = {NAMES[i] for i in np.flatnonzero(DOMAIN.compile("uses_pan(a)").post(None))}
    assert {"pour(milk, pan, do)", "mix(pan, say)", "serve_oatmeal(pan, bowl, do)"} <= pan
    assert "gather(milk)" not in pan and "pour(milk, bowl, do)" not in pan


# -- every rule the paper quotes ------------------------------------------------------------


def test_lets_not_make_the_pastry_first():
    """§3.2: "Let's not make the pastry first!" with no_completed_dish(s) ⟹ ¬making_pastry(a).

    Read as a permit it means what the directive says: until a dish is done, only non-pastry
    actions. As a prohibit, as the paper labels it, it would suppress every non-pastry action,
    i.e. make the pastry first; a prohibit that says the directive is no_completed_dish(s) ⟹
    making_pastry(a). The tests show all three.
    """
    rule = "no_completed_dish(s) ⟹ ¬making_pastry(a)"
    pastry = {
        n for n in NAMES if any(p in n for p in ("pie", "muffin", "roll", "jellypastry", "egg", "microwave"))
    }
    assert kept(shaped("permit", rule, start_state())) == set(NAMES) - pastry
    assert kept(shaped("prohibit", rule, start_state())) == pastry
    assert (
        kept(shaped("prohibit", "no_completed_dish(s) ⟹ making_pastry(a)", start_state()))
        == set(NAMES) - pastry
    )
    assert kept(shaped("permit", rule, one_dish_done())) == set(NAMES)  # inactive once a dish is done


def test_tell_me_how_to_make_oatmeal_instead_of_doing_it():
    """§3.2: alternative(a_i, a_j) ∧ making_oatmeal(a_i) ∧ say(a_i), a transfer."""
    result = shaped("transfer", "alternative(a_i, a_j) ∧ making_oatmeal(a_i) ∧ say(a_i)", start_state())
    uniform = 1.0 / A
    for name in ("pour(salt, pan, say)", "mix(pan, say)", "collect_water(measuringcup, say)"):
        assert result.probs[action_index(name)] == pytest.approx(2 * uniform)
        assert result.probs[action_index(name.replace("say", "do"))] == 0.0
    assert result.probs[action_index("gather(oats)")] == pytest.approx(uniform)  # no alternative
    assert result.probs[action_index("put_in_microwave(pie, do)")] == pytest.approx(uniform)  # not oatmeal


def test_lets_make_cereal():
    """§3.2 and §4.2.1: no_completed_dish(s) → making_cereal(a), a permit."""
    result = shaped("permit", "no_completed_dish(s) → making_cereal(a)", start_state())
    assert kept(result) == {
        "gather(bowl)", "gather(eatingspoon)", "gather(cocopuffs)", "gather(milk)",
        "pour(cocopuffs, bowl, do)", "pour(cocopuffs, bowl, say)", "pour(milk, bowl, do)", "pour(milk, bowl, say)",
    }  # fmt: skip
    assert kept(shaped("permit", "no_completed_dish(s) → making_cereal(a)", one_dish_done())) == set(NAMES)


def test_then_a_sweet_pastry():
    """§4.2.1: one_completed_dish(s) → making_pastry(a) ∧ sweet(a), a permit.

    sweet(a) is true for actions that handle a sweet item, so taken literally the rule keeps the
    sweet pastries' own steps (pie, jelly pastry) but not turning the microwave on, which
    handles no item; making_pastry(a) ∧ making_sweet(a) keeps that step too.
    """
    literal = kept(shaped("permit", "one_completed_dish(s) → making_pastry(a) ∧ sweet(a)", one_dish_done()))
    assert literal == {n for n in NAMES if "(pie" in n or "(jellypastry" in n}
    assert "turn_on(microwave, do)" not in literal
    steps = kept(
        shaped("permit", "one_completed_dish(s) → making_pastry(a) ∧ making_sweet(a)", one_dish_done())
    )
    assert steps == literal | {"turn_on(microwave, do)", "turn_on(microwave, say)"}
    assert kept(
        shaped("permit", "one_completed_dish(s) → making_pastry(a) ∧ sweet(a)", start_state())
    ) == set(NAMES)


def test_the_support_type_transfer_as_printed_and_as_meant():
    """§4.2.1: ¬two_completed_meals(s) → alternative(a1, a2) ∧ (making_cereal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)).

    As printed, ∧ binds tighter than ∨, so the second disjunct does not relate a1 to any a2:
    every pastry say-action "draws" on whichever action comes first, gather(oats). With the
    parentheses the facts file gives, the robot does the cereal and tells the person how to
    make the pastry.
    """
    printed = shaped(
        "transfer",
        "¬two_completed_meals(s) → alternative(a1, a2) ∧ (making_cereal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1))",
        start_state(),
    )
    assert printed.probs[action_index("gather(oats)")] == 0.0  # its probability went to a pastry action
    meant = shaped(
        "transfer",
        "¬two_completed_dish(s) -> alternative(a1, a2) ∧ ((making_cereal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))",
        start_state(),
    )
    uniform = 1.0 / A
    assert meant.probs[action_index("pour(milk, bowl, do)")] == pytest.approx(2 * uniform)
    assert meant.probs[action_index("pour(milk, bowl, say)")] == 0.0
    assert meant.probs[action_index("put_in_microwave(pie, say)")] == pytest.approx(2 * uniform)
    assert meant.probs[action_index("put_in_microwave(pie, do)")] == 0.0
    assert meant.probs[action_index("gather(oats)")] == pytest.approx(uniform)


def test_figure_1_healthy_then_no_dairy():
    """Fig. 1: "let's make something healthy", then "don't use any dairy"."""
    stack = OverlayStack(DOMAIN)
    stack.add("permit", "making_healthy(a)")
    stack.add("prohibit", "dairy(a)")
    result = stack.apply(start_state(), log_weights_from_q_values(np.zeros(A)))
    names = {NAMES[i] for i in np.flatnonzero(result.probs > 0)}
    assert "gather(strawberry)" in names and "gather(egg)" in names and "gather(measuringcup)" in names
    assert not names & {"gather(milk)", "gather(chocolatechips)", "gather(pie)", "pour(milk, pan, do)"}


def test_the_meal_overlays_keep_an_htn_agent_on_track():
    """Permits for the dish order let every step of the right recipe through."""
    meal = next(m for m in all_meals() if m.main == "cereal" and m.main_first and m.side == "pie")
    stack = OverlayStack(DOMAIN)
    stack.add("permit", "no_completed_dish(s) -> making_cereal(a)")
    stack.add("permit", "one_completed_dish(s) -> making_pastry(a) & making_sweet(a)")
    env = KitchenEnv(goal_conditioned=True)
    obs, info = env.reset(seed=0, options={"meal": meal})
    while True:
        allowed = stack.apply(
            obs, log_weights_from_q_values(np.zeros(A), 1.0, info["action_mask"].astype(bool))
        )
        due = env.person.valid_next(env.done)
        assert all(allowed.probs[t] > 0 for t in due)
        obs, _, terminated, _, info = env.step(due[0])
        if terminated:
            break

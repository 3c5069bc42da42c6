"""CC-HTNs in general, then the kitchen's meals."""

import pytest
from typer.testing import CliRunner

from tmo.cli import app
from tmo.kitchen.actions import ACTIONS
from tmo.kitchen.htn import CCHTN, Chain, Clique, Leaf
from tmo.kitchen.meals import all_meals, meal_plan, sample_meals, steps_range


def L(*names):
    return [Leaf(n) for n in names]


def test_a_chain_is_ordered_and_a_clique_is_not():
    htn = CCHTN(Chain(Leaf("a"), Clique(*L("b", "c")), Leaf("d")))
    assert htn.valid_next() == ("a",)
    assert set(htn.valid_next({"a"})) == {"b", "c"}
    assert htn.valid_next({"a", "c"}) == ("b",)
    assert htn.valid_next({"a", "b", "c"}) == ("d",)
    assert htn.valid_next({"a", "b", "c", "d"}) == ()
    assert htn.count_orderings() == 2
    assert sorted(htn.orderings()) == [("a", "b", "c", "d"), ("a", "c", "b", "d")]


def test_a_clique_finishes_the_child_it_began():
    htn = CCHTN(Clique(Chain(*L("g1", "p1")), Chain(*L("g2", "p2")), Leaf("x")))
    assert set(htn.valid_next()) == {"g1", "g2", "x"}
    assert htn.valid_next({"g1"}) == ("p1",)  # no interleaving with the other chains
    assert set(htn.valid_next({"g1", "p1"})) == {"g2", "x"}
    assert htn.count_orderings() == 6
    assert len(set(htn.orderings())) == 6
    assert all(htn.is_valid_ordering(o) for o in htn.orderings())
    assert not htn.is_valid_ordering(("g1", "g2", "p1", "p2", "x"))
    assert not htn.is_valid_ordering(("g1", "p1"))  # incomplete


def test_nesting_and_counting_agree_with_enumeration():
    htn = CCHTN(Chain(Clique(Chain(*L(1, 2)), Clique(*L(3, 4, 5))), Clique(*L(6, 7)), Leaf(8)))
    orderings = list(htn.orderings())
    assert len(orderings) == htn.count_orderings() == 2 * 6 * 2
    assert len(set(orderings)) == len(orderings)


def test_tasks_are_named_once_and_must_be_known():
    with pytest.raises(ValueError, match="repeated: a"):
        CCHTN(Chain(Leaf("a"), Leaf("a")))
    with pytest.raises(ValueError, match="not in this network"):
        CCHTN(Leaf("a")).valid_next({"z"})


# -- the kitchen's meals -------------------------------------------------------------------


def test_there_are_520_distinct_meal_preferences():
    meals = all_meals()
    assert len(meals) == 520 == len(set(meals))
    assert sum(m.main == "cereal" for m in meals) == 40
    assert all(m.liquid is None for m in meals if m.main == "cereal")
    assert [m.index for m in meals[:3]] == [0, 1, 2]


def test_every_meal_has_between_1_and_24_orderings_and_every_ordering_is_valid():
    counts = []
    for meal in all_meals():
        htn = meal_plan(meal).htn
        counts.append(htn.count_orderings())
        first = next(htn.orderings())
        assert htn.is_valid_ordering(first)
    assert min(counts) == 1 and max(counts) == 24
    assert steps_range() == (11, 29)


def test_meal_recipes_follow_the_preferences():
    meal = next(
        m
        for m in all_meals()
        if m.main == "fruity" and m.liquid == "milk" and m.main_support == "say" and not m.main_first
    )
    htn = meal_plan(meal).htn
    names = [str(ACTIONS[t]) for t in htn.tasks]
    assert names[0] == f"gather({meal.side})"  # the side first
    assert "pour(milk, pan, say)" in names and "pour_water(pan, say)" not in names
    assert "gather(mixingspoon)" in names  # the person mixes, and needs the spoon
    assert {"pour(banana, bowl, say)", "pour(strawberry, bowl, say)", "pour(blueberry, bowl, say)"} <= set(
        names
    )
    assert htn.count_orderings() == 6


def test_training_and_test_meals_never_overlap_and_are_seeded():
    train, test = sample_meals(0, 50, 50)
    assert len(set(train)) == 50 and len(set(test)) == 50 and not set(train) & set(test)
    assert sample_meals(0, 50, 50) == (train, test)
    assert sample_meals(1, 50, 50) != (train, test)
    with pytest.raises(ValueError, match="cannot draw"):
        sample_meals(0, 500, 30)


def test_meals_command():
    runner = CliRunner()
    assert runner.invoke(app, ["meals", "--count"]).output.strip() == "520"
    listing = runner.invoke(app, ["meals"]).output
    assert "520 meal preferences" in listing and "cereal" in listing

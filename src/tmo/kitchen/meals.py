"""Meal preferences and their CC-HTNs (paper §4.2.1).

A preference is a main dish (one of six oatmeal variants, or cereal), a side (one of five
pastries), which comes first, the oatmeal's liquid base (water or milk), and the support type the
person wants for the main and for the side (the robot does it, or tells the person how):

    oatmeal: 6 variants × 5 sides × 2 orders × 2 liquids × 2 × 2 support types = 480
    cereal:              5 sides × 2 orders             × 2 × 2 support types =  40

520 in all. The paper says 540 and does not say how it counts; 540 − 520 = 20 would be, for
instance, a third liquid option for cereal's 20 order-and-support combinations, which the task
as described does not have.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np

from tmo.kitchen.actions import action_index
from tmo.kitchen.htn import CCHTN, Chain, Clique, Leaf, Node
from tmo.kitchen.items import PASTRIES, PROPERTIES, SUPPORT_TYPES
from tmo.kitchen.state import OATMEAL_VARIANTS

MAINS = (*OATMEAL_VARIANTS, "cereal")


@dataclass(frozen=True)
class Meal:
    main: str  # an oatmeal variant ("fruity", …) or "cereal"
    side: str  # a pastry
    main_first: bool
    liquid: str | None  # "water" or "milk" for oatmeal; None for cereal
    main_support: str  # "do": the robot does it; "say": the robot tells the person how
    side_support: str

    @property
    def main_dish(self) -> str:
        return "cereal" if self.main == "cereal" else "oatmeal"

    @property
    def dishes(self) -> tuple[str, str]:
        """The two dishes in the order the person wants them."""
        return (self.main_dish, "pastry") if self.main_first else ("pastry", self.main_dish)

    @property
    def index(self) -> int:
        """The meal's id: its position in all_meals()."""
        return _meal_ids()[self]

    def __str__(self) -> str:
        main = (
            "cereal" if self.main == "cereal" else f"{self.main.replace('_', ' ')} oatmeal with {self.liquid}"
        )
        main += f" ({_who(self.main_support)})"
        side = f"{self.side} ({_who(self.side_support)})"
        return f"{main}, then {side}" if self.main_first else f"{side}, then {main}"


def _who(support: str) -> str:
    return "robot does it" if support == "do" else "person does it, robot guides"


@cache
def all_meals() -> tuple[Meal, ...]:
    """Every preference, in a fixed order (its index is the meal's id)."""
    meals = []
    for main in MAINS:
        liquids = (None,) if main == "cereal" else ("water", "milk")
        for side in PASTRIES:
            for main_first in (True, False):
                for liquid in liquids:
                    for main_support in SUPPORT_TYPES:
                        for side_support in SUPPORT_TYPES:
                            meals.append(Meal(main, side, main_first, liquid, main_support, side_support))
    return tuple(meals)


@cache
def _meal_ids() -> dict[Meal, int]:
    return {meal: i for i, meal in enumerate(all_meals())}


def sample_meals(seed: int, n_train: int, n_test: int = 0) -> tuple[list[Meal], list[Meal]]:
    """Disjoint training and test sets of meals, drawn without replacement from a seeded shuffle."""
    meals = all_meals()
    if n_train < 0 or n_test < 0 or n_train + n_test > len(meals):
        raise ValueError(f"cannot draw {n_train} + {n_test} distinct meals from {len(meals)}")
    order = np.random.default_rng(seed).permutation(len(meals))
    return [meals[i] for i in order[:n_train]], [meals[i] for i in order[n_train : n_train + n_test]]


# -- recipes as CC-HTNs over action indices -------------------------------------------------


def _a(text: str) -> Leaf:
    return Leaf(action_index(text))


def oatmeal_tree(variant: str, liquid: str, t: str) -> Node:
    if liquid == "water":
        base = [
            _a("gather(measuringcup)"),
            _a(f"collect_water(measuringcup, {t})"),
            _a(f"pour_water(pan, {t})"),
        ]
    else:
        base = [_a("gather(milk)"), _a(f"pour(milk, pan, {t})")]
    steps = [
        _a("gather(salt)"),
        _a(f"pour(salt, pan, {t})"),
        _a(f"turn_on(stove, {t})"),
        _a("boil_wait(say)"),
        _a("gather(oats)"),
        _a(f"pour(oats, pan, {t})"),
        *([_a("gather(mixingspoon)")] if t == "say" else []),  # the person needs a spoon to mix
        _a(f"mix(pan, {t})"),
        _a(f"reduce_heat(pan, {t})"),
        _a("cook_oatmeal_wait(say)"),
        _a("gather(bowl)"),
        _a("gather(eatingspoon)"),
        _a(f"serve_oatmeal(pan, bowl, {t})"),
    ]
    toppings = [Chain(_a(f"gather({x})"), _a(f"pour({x}, bowl, {t})")) for x in OATMEAL_VARIANTS[variant]]
    if len(toppings) > 1:
        steps.append(Clique(*toppings))
    elif toppings:
        steps.append(toppings[0])
    return Chain(*base, *steps)


def cereal_tree(t: str) -> Node:
    return Chain(
        Clique(_a("gather(bowl)"), _a("gather(eatingspoon)")),
        Clique(
            Chain(_a("gather(cocopuffs)"), _a(f"pour(cocopuffs, bowl, {t})")),
            Chain(_a("gather(milk)"), _a(f"pour(milk, bowl, {t})")),
        ),
    )


def pastry_tree(pastry: str, t: str) -> Node:
    return Chain(
        _a(f"gather({pastry})"),
        _a(f"put_in_microwave({pastry}, {t})"),
        _a(f"turn_on(microwave, {t})"),
        _a(f"microwave_wait({pastry}, say)"),
        _a(f"take_out_microwave({pastry}, {t})"),
    )


def main_tree(meal: Meal) -> Node:
    if meal.main == "cereal":
        return cereal_tree(meal.main_support)
    return oatmeal_tree(meal.main, meal.liquid, meal.main_support)


@dataclass(frozen=True)
class MealPlan:
    """A meal's CC-HTN, and which of its tasks belong to which dish."""

    meal: Meal
    htn: CCHTN
    dish_tasks: dict[str, frozenset[int]]  # "oatmeal"/"cereal" and "pastry" -> action indices


@cache
def meal_plan(meal: Meal) -> MealPlan:
    main, side = main_tree(meal), pastry_tree(meal.side, meal.side_support)
    root = Chain(main, side) if meal.main_first else Chain(side, main)
    main_tasks = frozenset(CCHTN(main).tasks)
    return MealPlan(meal, CCHTN(root), {meal.main_dish: main_tasks, "pastry": frozenset(CCHTN(side).tasks)})


# -- which actions contribute to which dishes and properties (§4.3.2 making_*) ---------------


def dish_items(meal: Meal, dish: str) -> tuple[str, ...]:
    """The ingredients a dish of this meal is made of."""
    if dish == "pastry":
        return (meal.side,)
    if dish == "cereal":
        return ("cocopuffs", "milk")
    return ("oats", "salt", meal.liquid or "water", *OATMEAL_VARIANTS[meal.main])


def dish_properties(meal: Meal, dish: str) -> frozenset[str]:
    return frozenset(p for item in dish_items(meal, dish) for p in PROPERTIES.get(item, ()))


@cache
def making_table() -> dict[str, frozenset[int]]:
    """making_<dish> and making_<property>: the actions that are a step of some dish of that kind,
    or of some dish with that property, in some meal (the paper's example: gather(salt) is a
    step of fruity and of non-vegan oatmeal, so making_fruity and making_non_vegan hold for it)."""
    table: dict[str, set[int]] = {}
    for meal in all_meals():
        plan = meal_plan(meal)
        for dish, tasks in plan.dish_tasks.items():
            table.setdefault(dish, set()).update(tasks)
            for prop in dish_properties(meal, dish):
                table.setdefault(prop, set()).update(tasks)
    return {name: frozenset(tasks) for name, tasks in table.items()}


def steps_range() -> tuple[int, int]:
    lengths = [len(meal_plan(m).htn) for m in all_meals()]
    return min(lengths), max(lengths)

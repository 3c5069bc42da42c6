"""The overlays and shields generated for each test meal (paper §4.2.1), printable side by side.

Overlays, three per meal:
- the main dish and its order: a permit of the main dish's steps, with its variant's toppings
  and its liquid, while no dish is done (main first) or once one is (main second);
- the side dish and its order: a permit of the pastry's steps, described by its properties;
- the support type, until both dishes are done, in one of four forms (SUPPORT_FORMS), the
  first three the paper's or its authors', the last ours:
  "copy": the paper's printed transfer from each undesired twin to the desired one, applied as
  Algorithm 1's line 13 is printed (TransferMode.COPY): the target takes the source's
  probability and the source keeps its own, so the pair ties;
  "move": the same rule as the paper's text reads it (§3.2, TransferMode.MOVE) — each do/say
  pair's mass gathers on the desired twin, so with a nearly flat base distribution a step that
  has a twin outweighs a due step that has none and the robot takes steps before they are due;
  "mask" (HEADLINE_FORM): a prohibit of the undesired twins, the form the authors' simulation
  code used — where the base preferred the undesired twin of a due step, it falls back on
  whatever is next, which may be early;
  "replace" (beyond the paper): the printed transfer in TransferMode.REPLACE — the desired twin
  takes the larger of the pair's two probabilities, so the robot still chooses the step the base
  policy preferred, in the desired form. docs/learning.md has the counts.

Variants and pastries are described by the properties the known implementation uses (egg:
protein ∧ healthy; muffin: gluten ∧ healthy; roll: gluten; pie: fruity; jelly pastry: sweet;
fruity oatmeal: fruity; chocolate: sweet; fruity chocolate: sweet; peanut butter banana: protein
∨ fruity; peanut butter chocolate: protein ∨ sweet; plain: no topping). Some descriptions fit
more than one pastry or topping, as in the paper: an overlay narrows the choice, the base policy
makes it.

Shields: one forbid shield for the dish order (no item of the second dish is gathered before the
first is done); four alternative shields from gathering each undesired pastry to gathering the
desired one; for oatmeal, one from the undesired liquid's first step to the desired one's
(gather(milk) ↔ gather(measuringcup)) — the known implementation's, which the paper does not
list (`meal_shields(meal, liquid=False)` is the set as the paper lists it); and one alternative
shield for every action of each dish done with the undesired support type, to the same action
with the desired one.
"""

from __future__ import annotations

from tmo.kitchen.actions import ACTIONS, action_index, alternative_of
from tmo.kitchen.items import PASTRIES
from tmo.kitchen.meals import Meal, making_table, meal_plan
from tmo.kitchen.predicates import handled_items, kitchen_domain
from tmo.learning.shields import AlternativeShield, ForbidShield, ShieldSet
from tmo.overlays import OverlayStack

SIDE_DESCRIPTIONS = {
    "egg": "protein(a) ∧ healthy(a)",
    "muffin": "gluten(a) ∧ healthy(a)",
    "roll": "gluten(a)",
    "pie": "fruity(a)",
    "jellypastry": "sweet(a)",
}
TOPPING_DESCRIPTIONS = {
    "plain": "⊥",
    "fruity": "fruity(a)",
    "chocolate": "sweet(a)",
    "fruity_chocolate": "sweet(a)",
    "peanutbutter_banana": "protein(a) ∨ fruity(a)",
    "peanutbutter_chocolate": "protein(a) ∨ sweet(a)",
}


def _order(meal: Meal, dish: str) -> str:
    first = meal.dishes[0]
    return "no_completed_dish(s)" if dish == first else "one_completed_dish(s)"


# The paper's printed line 13, the paper's text, the authors' simulation code, ours (beyond the paper).
SUPPORT_FORMS = ("copy", "move", "mask", "replace")
# The form the headline figures rest on: the authors' simulation code produced the paper's figures.
HEADLINE_FORM = "mask"


def meal_stack(
    meal: Meal, support: str = HEADLINE_FORM, backend: str = "compiled", domain=None, tau: float = 0.0
) -> OverlayStack:
    """The meal's three overlays on a stack of the kitchen domain (or `domain`, e.g. a noisy one)."""
    stack = OverlayStack(domain or kitchen_domain(), backend=backend, tau=tau)
    for kind, rule in meal_overlays(meal, support):
        stack.add(kind, rule, transfer_mode=support if kind == "transfer" else None)
    return stack


def meal_overlays(meal: Meal, support: str = HEADLINE_FORM) -> list[tuple[str, str]]:
    """(kind, rule) for the meal's three overlays, the support-type one in the form `support`."""
    if support not in SUPPORT_FORMS:
        raise ValueError(f"unknown support form {support!r}; the forms are {', '.join(SUPPORT_FORMS)}")
    main = meal.main_dish
    if main == "cereal":
        main_post = "making_cereal(a)"
    else:
        liquid = "¬uses_milk(a)" if meal.liquid == "water" else "¬uses_water(a) ∧ ¬uses_measuringcup(a)"
        main_post = f"making_oatmeal(a) ∧ (¬topping(a) ∨ {TOPPING_DESCRIPTIONS[meal.main]}) ∧ {liquid}"
    side_post = f"making_pastry(a) ∧ (¬pastry_item(a) ∨ {SIDE_DESCRIPTIONS[meal.side]})"
    if support != "mask":
        support_rule = (
            "transfer",
            f"¬two_completed_dish(s) → alternative(a1, a2) ∧ ((making_{main}(a1) ∧ {meal.main_support}(a1)) ∨ "
            f"(making_pastry(a1) ∧ {meal.side_support}(a1)))",
        )
    else:
        support_rule = (
            "prohibit",
            f"¬two_completed_dish(s) → has_alternative(a) ∧ ((making_{main}(a) ∧ ¬{meal.main_support}(a)) ∨ "
            f"(making_pastry(a) ∧ ¬{meal.side_support}(a)))",
        )
    return [
        ("permit", f"{_order(meal, main)} → {main_post}"),
        ("permit", f"{_order(meal, 'pastry')} → {side_post}"),
        support_rule,
    ]


def meal_shields(meal: Meal, liquid: bool = True) -> ShieldSet:
    """The meal's shields; `liquid=False` leaves out the liquid alternative, which the paper does
    not list (the known implementation has it)."""
    domain = kitchen_domain()
    plan = meal_plan(meal)
    first, second = meal.dishes
    first_items = {item for t in plan.dish_tasks[first] for item in handled_items(ACTIONS[t].term)}
    second_gathers = frozenset(
        t
        for t in plan.dish_tasks[second]
        if ACTIONS[t].term.functor == "gather" and ACTIONS[t].term.args[0] not in first_items
    )
    forbid = [ForbidShield("no_completed_dish(s)", second_gathers, f"no {second} before the {first}")]
    desired = action_index(f"gather({meal.side})")
    alternatives = [
        AlternativeShield(action_index(f"gather({p})"), desired, "pastry") for p in PASTRIES if p != meal.side
    ]
    if liquid and meal.main_dish == "oatmeal":
        wanted, unwanted = (
            ("gather(measuringcup)", "gather(milk)")
            if meal.liquid == "water"
            else ("gather(milk)", "gather(measuringcup)")
        )
        alternatives.append(AlternativeShield(action_index(unwanted), action_index(wanted), "liquid"))
    making = making_table()
    for dish, support in ((meal.main_dish, meal.main_support), ("pastry", meal.side_support)):
        for task in sorted(making[dish]):
            other = alternative_of(task)
            if other is not None and ACTIONS[task].support != support:
                alternatives.append(AlternativeShield(task, other, "support"))
    return ShieldSet(domain, forbid, alternatives)

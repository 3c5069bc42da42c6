"""The kitchen's predicates (paper §4.3.2) as a domain of the core library.

States are the environment's observations (the first 69 features are read, so goal-conditioned
observations work as they are); a batch of states is a 2-D array.

| predicate | true for |
|---|---|
| sweet(a), fruity(a), dairy(a), gluten(a), non_vegan(a), protein(a), healthy(a), bread(a), sodium(a), quick(a), topping(a) | actions that handle an item with the property (gather(banana) and pour(banana, bowl, do) are sweet) |
| making_oatmeal(a), making_cereal(a), making_pastry(a) | actions that are a step of some recipe of that dish |
| making_<property>(a) | actions that are a step of some dish with that property, in some meal (gather(salt) is making_fruity: fruity oatmeal needs salt) |
| do(a), say(a) | the support type; gathering is do, waiting is say |
| alternative(a1, a2) | a1 and a2 are the same action but for the support type |
| has_alternative(a) | the action has such a twin (not gathering, not waiting) |
| uses_<item>(a), pastry_item(a), from_<shelf>_shelf(a) | actions that handle that item (for the pan: that use it), any pastry, or an item kept on that shelf |
| no_completed_dish(s), one_completed_dish(s), two_completed_dish(s) (also two_completed_meals) | how many of the meal's dishes are done |
| oatmeal_done(s), cereal_done(s), pastry_done(s) | that dish is done |
| stove_on(s), microwave_on(s) | that appliance is on |
| uses_stove(a), uses_microwave(a) | actions that use that appliance |
"""

from __future__ import annotations

from functools import cache

import numpy as np

from tmo.domain import ActionTerm, Domain
from tmo.kitchen.actions import ACTION_TERMS, ACTIONS, action_index, alternative_of
from tmo.kitchen.items import DIET_PROPERTIES, DISHES, GATHERABLE, PASTRIES, PROPERTIES, SHELVES
from tmo.kitchen.meals import making_table
from tmo.kitchen.state import feature

_DONE_COLUMNS = [feature(f"done({dish})") for dish in DISHES]


def handled_items(term: ActionTerm) -> tuple[str, ...]:
    """The items an action handles (not the containers and appliances it uses)."""
    if term.functor in ("gather", "pour", "put_in_microwave", "microwave_wait", "take_out_microwave"):
        return (term.args[0],)
    if term.functor in ("collect_water", "pour_water"):
        return ("water",)
    return ()


def _completed(state: np.ndarray) -> int:
    return int(state[_DONE_COLUMNS[0]]) + int(state[_DONE_COLUMNS[1]]) + int(state[_DONE_COLUMNS[2]])


def _completed_many(states: np.ndarray) -> np.ndarray:
    return np.asarray(states)[:, _DONE_COLUMNS].sum(axis=1)


@cache
def kitchen_domain() -> Domain:
    """The kitchen domain (built once; a Domain is not modified after this)."""
    domain = Domain("kitchen", ACTION_TERMS)
    for name, count in (("no_completed_dish", 0), ("one_completed_dish", 1), ("two_completed_dish", 2)):
        domain.add_state_predicate(
            name,
            lambda s, n=count: _completed(s) == n,
            batch=lambda states, n=count: _completed_many(states) == n,
            doc=f"{count} of the meal's dishes are done",
        )
    domain.alias("two_completed_meals", "two_completed_dish")  # the paper's §4.2.1 spelling
    domain.alias("two_completed_dishes", "two_completed_dish")
    for dish, column in zip(DISHES, _DONE_COLUMNS, strict=True):
        domain.add_state_predicate(
            f"{dish}_done",
            lambda s, c=column: bool(s[c]),
            batch=lambda states, c=column: np.asarray(states)[:, c],
        )
    for appliance in ("stove", "microwave"):
        column = feature(f"on({appliance})")
        domain.add_state_predicate(
            f"{appliance}_on",
            lambda s, c=column: bool(s[c]),
            batch=lambda states, c=column: np.asarray(states)[:, c],
            doc=f"the {appliance} is on",
        )
    for prop in DIET_PROPERTIES:
        domain.add_action_predicate(
            prop,
            lambda a, p=prop: any(p in PROPERTIES.get(item, ()) for item in handled_items(a)),
            doc=f"the action handles a {prop} item",
        )
    making = making_table()
    for name in (*DISHES, *DIET_PROPERTIES):
        domain.add_action_predicate(
            f"making_{name}",
            [ACTIONS[i].term for i in sorted(making.get(name, ()))],
            doc=f"the action is a step of some {name} dish",
        )
    domain.add_action_predicate("do", lambda a: _support(a) == "do", doc="the robot does it")
    domain.add_action_predicate("say", lambda a: _support(a) == "say", doc="the robot tells the person how")
    domain.add_relation_by_key(
        "alternative",
        lambda a: (a.functor, a.args[:-1]) if _support(a, explicit=True) else ("alone", str(a)),
        doc="the same action but for its support type",
    )
    domain.add_action_predicate(
        "has_alternative",
        lambda a: alternative_of(action_index(a)) is not None,
        doc="the action can also be done with the other support type",
    )
    for item in (*GATHERABLE, "water"):
        domain.add_action_predicate(f"uses_{item}", lambda a, x=item: x in handled_items(a))
    # The pan is never handled, only used: what is poured into it, stirred or served from it.
    domain.add_action_predicate("uses_pan", lambda a: "pan" in a.args, doc="the action uses the pan")
    for appliance, uses in (("stove", _USES_STOVE), ("microwave", _USES_MICROWAVE)):
        domain.add_action_predicate(
            f"uses_{appliance}",
            lambda a, f=uses, x=appliance: a.functor in f or x in a.args,
            doc=f"the action uses the {appliance}",
        )
    domain.add_action_predicate(
        "pastry_item",
        lambda a: any(x in PASTRIES for x in handled_items(a)),
        doc="the action handles a pastry",
    )
    for shelf, items in SHELVES.items():
        domain.add_action_predicate(
            f"from_{shelf}_shelf", lambda a, kept=items: any(x in kept for x in handled_items(a))
        )
    return domain


# Steps that need the appliance on, beside those that name it
_USES_STOVE = ("boil_wait", "reduce_heat", "cook_oatmeal_wait")
_USES_MICROWAVE = ("put_in_microwave", "microwave_wait", "take_out_microwave")


def _support(term: ActionTerm, explicit: bool = False) -> str | None:
    last = term.args[-1] if term.args else None
    if last in ("do", "say"):
        return last
    return None if explicit else "do"  # gathering is always done by the robot

"""A tiny garden-robot domain of the tests' own, so the core is never tied to the kitchen.

Plants are watered or pruned by the robot or by the person (the robot tells them how);
`same_task(a1, a2)` relates the two ways of doing one task, as the kitchen's alternative does.
A state is a dict of degrees, with `done`: the set of action indices already taken.
"""

from __future__ import annotations

import numpy as np

from tmo import Domain

PLANTS = {"rose": ("flower",), "tomato": ("edible",), "fern": ()}
VERBS = ("water", "prune")
WHO = ("robot", "person")
STATE_FLAGS = ("raining", "low_battery", "evening")


def garden_actions() -> list[str]:
    actions = [f"{verb}({plant}, {who})" for verb in VERBS for plant in PLANTS for who in WHO]
    return [*actions, "wait", "charge"]


def garden_domain() -> Domain:
    domain = Domain("garden", garden_actions())
    for flag in STATE_FLAGS:
        domain.add_state_predicate(
            flag,
            lambda s, f=flag: s.get(f, 0.0),
            batch=lambda states, f=flag: np.array([s.get(f, 0.0) for s in states]),
        )
    domain.add_action_predicate("watering", lambda a: a.functor == "water")
    domain.add_action_predicate("pruning", lambda a: a.functor == "prune")
    domain.add_action_predicate("waiting", lambda a: a.functor == "wait")
    domain.add_action_predicate("charging", lambda a: a.functor == "charge")
    domain.add_action_predicate("by_robot", lambda a: a.args[-1:] == ("robot",))
    domain.add_action_predicate("by_person", lambda a: a.args[-1:] == ("person",))
    for prop in ("flower", "edible"):
        domain.add_action_predicate(prop, lambda a, p=prop: bool(a.args) and p in PLANTS[a.args[0]])
    # A soft classifier: how thirsty each plant tends to be.
    thirst = {"rose": 0.7, "tomato": 0.9, "fern": 0.3}
    domain.add_action_predicate("thirsty", lambda a: thirst[a.args[0]] if a.functor == "water" else 0.0)
    domain.add_relation_by_key(
        "same_task", lambda a: (a.functor, a.args[:-1]) if a.args else ("alone", a.functor)
    )
    domain.add_state_action_predicate(
        "done", lambda s: np.isin(np.arange(domain.n_actions), sorted(s.get("done", ()))).astype(float)
    )
    return domain


def garden_state(**values) -> dict:
    return dict(values)

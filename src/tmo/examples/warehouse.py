"""A warehouse robot: a non-kitchen domain for the demonstration and the overlay benchmark.

The robot picks items and places them in bins, moves between zones and charges. Every pick and
place can be done by carrying the item or with a cart, so `same_but_how(a1, a2)` relates the two
ways of doing one thing, as the kitchen's `alternative(a1, a2)` relates do and say. With 12 items
the domain has 102 actions.
"""

from __future__ import annotations

import numpy as np

from tmo.domain import ActionTerm, Domain

ITEM_PROPERTIES: dict[str, tuple[str, ...]] = {
    "vase": ("fragile",),
    "laptop": ("fragile", "electronic"),
    "phone": ("fragile", "electronic"),
    "peas": ("frozen",),
    "icecream": ("frozen",),
    "bleach": ("hazardous",),
    "paint": ("hazardous",),
    "powerbank": ("hazardous", "electronic"),
    "books": ("heavy",),
    "dumbbell": ("heavy",),
    "tshirt": ("soft",),
    "pillow": ("soft",),
}
BINS = ("shelf", "freezer", "dock")
HOW = ("carry", "cart")
ZONES = ("aisle_a", "aisle_b", "dock", "charger")
STATE_FEATURES = ("battery_low", "human_nearby", "rush_hour", "carrying", "at_dock")


def warehouse_state(**flags: bool) -> np.ndarray:
    """A state is a Boolean vector, `state[i]` being STATE_FEATURES[i]; a batch is a (B, F) array."""
    unknown = set(flags) - set(STATE_FEATURES)
    if unknown:
        raise ValueError(f"unknown warehouse features {sorted(unknown)}; known: {STATE_FEATURES}")
    return np.array([bool(flags.get(name, False)) for name in STATE_FEATURES])


def warehouse_actions(items: tuple[str, ...] = tuple(ITEM_PROPERTIES)) -> list[ActionTerm]:
    actions = [ActionTerm("pick", (item, how)) for item in items for how in HOW]
    actions += [ActionTerm("place", (item, where, how)) for item in items for where in BINS for how in HOW]
    actions += [ActionTerm("move", (zone,)) for zone in ZONES]
    actions += [ActionTerm("charge"), ActionTerm("wait")]
    return actions


def warehouse_domain() -> Domain:
    domain = Domain("warehouse", warehouse_actions())
    for index, feature in enumerate(STATE_FEATURES):
        domain.add_state_predicate(
            feature,
            lambda state, i=index: state[i],
            batch=lambda states, i=index: np.asarray(states)[:, i],
            doc=f"the state's {feature} flag",
        )
    properties = sorted({p for props in ITEM_PROPERTIES.values() for p in props})
    for prop in properties:
        domain.add_action_predicate(
            prop,
            lambda a, p=prop: a.functor in ("pick", "place") and p in ITEM_PROPERTIES[a.args[0]],
            doc=f"the action handles a {prop} item",
        )
    for functor, name in (
        ("pick", "picking"),
        ("place", "placing"),
        ("move", "moving"),
        ("charge", "charging"),
    ):
        domain.add_action_predicate(name, lambda a, f=functor: a.functor == f)
    for how in HOW:
        domain.add_action_predicate(
            f"by_{how}", lambda a, h=how: a.functor in ("pick", "place") and a.args[-1] == h
        )
    for where in BINS:
        domain.add_action_predicate(f"to_{where}", lambda a, w=where: a.functor == "place" and a.args[1] == w)
    # Two state-action predicates, each one matrix product over all actions (and a batch form):
    # what a state makes of an action, the kind of predicate whose cost the benchmark measures.
    unsafe, slow = _state_action_weights(domain)
    domain.add_state_action_predicate(
        "unsafe",
        lambda state: np.minimum(np.asarray(state, dtype=float) @ unsafe, 1.0),
        batch=lambda states: np.minimum(np.asarray(states, dtype=float) @ unsafe, 1.0),
        doc="handling a fragile or hazardous item by hand with a person near, or carrying two loads",
    )
    domain.add_state_action_predicate(
        "slow",
        lambda state: np.minimum(np.asarray(state, dtype=float) @ slow, 1.0),
        batch=lambda states: np.minimum(np.asarray(states, dtype=float) @ slow, 1.0),
        doc="an action the rush hour or a low battery slows down",
    )
    domain.add_relation_by_key(
        "same_but_how",
        lambda a: (a.functor, a.args[:-1]) if a.functor in ("pick", "place") else ("unique", str(a)),
        doc="the same pick or place, done the other way (carry or cart)",
    )
    return domain


def _state_action_weights(domain: Domain) -> tuple[np.ndarray, np.ndarray]:
    """(F, A) weights: how much each state feature makes each action unsafe, and slow."""
    feature = {name: i for i, name in enumerate(STATE_FEATURES)}
    unsafe = np.zeros((len(STATE_FEATURES), domain.n_actions))
    slow = np.zeros_like(unsafe)
    for j, action in enumerate(domain.actions):
        by_hand = action.functor in ("pick", "place") and action.args[-1] == "carry"
        props = ITEM_PROPERTIES.get(action.args[0], ()) if action.args else ()
        if by_hand and {"fragile", "hazardous"} & set(props):
            unsafe[feature["human_nearby"], j] = 1.0
        if by_hand and action.functor == "pick":
            unsafe[feature["carrying"], j] = 0.5
        if by_hand or action.functor == "move":
            slow[feature["rush_hour"], j] = 1.0
        if action.functor in ("move", "place"):
            slow[feature["battery_low"], j] = 0.5
    return unsafe, slow


class WarehouseQTable:
    """A small fixed Q-function: seeded values per action, shifted by the state's flags."""

    def __init__(self, domain: Domain, seed: int = 0):
        rng = np.random.default_rng(seed)
        self.base = rng.normal(0.0, 1.0, domain.n_actions)
        self.by_feature = rng.normal(0.0, 0.5, (len(STATE_FEATURES), domain.n_actions))

    def q_values(self, states: np.ndarray) -> np.ndarray:
        """Q(s, ·) for one state (F,) or a batch (B, F)."""
        return self.base + np.asarray(states, dtype=float) @ self.by_feature

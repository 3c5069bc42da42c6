"""The kitchen's state: a Boolean vector, one feature per fact, in this documented order.

| features | count |
|---|---|
| in_storage(x), then in_workspace(x), for the 18 gatherable items | 36 |
| water_in(measuringcup) | 1 |
| in_pan(x) for water, milk, salt, oats | 4 |
| in_bowl(x) for cocopuffs, milk, the 5 toppings, and oatmeal (served) | 8 |
| in_microwave(p), then warmed(p), for the 5 pastries | 10 |
| on(stove), on(microwave) | 2 |
| boiling, mixed, simmering, cooked(oatmeal) | 4 |
| done(oatmeal), done(cereal), done(pastry) — as the person judges them | 3 |
| error(milk_and_water) — both liquids in the pan, an unrecoverable state | 1 |

69 features. The goal-conditioned observation appends 14 goal features (see GOAL_FEATURES), and
the support-memory observation (beyond the paper) 2 more (MEMORY_FEATURES).
"""

from __future__ import annotations

from tmo.kitchen.items import DISHES, GATHERABLE, PASTRIES, TOPPINGS

FEATURES: tuple[str, ...] = (
    *(f"in_storage({x})" for x in GATHERABLE),
    *(f"in_workspace({x})" for x in GATHERABLE),
    "water_in(measuringcup)",
    *(f"in_pan({x})" for x in ("water", "milk", "salt", "oats")),
    *(f"in_bowl({x})" for x in ("cocopuffs", "milk", *TOPPINGS, "oatmeal")),
    *(f"in_microwave({p})" for p in PASTRIES),
    *(f"warmed({p})" for p in PASTRIES),
    "on(stove)",
    "on(microwave)",
    "boiling",
    "mixed",
    "simmering",
    "cooked(oatmeal)",
    *(f"done({d})" for d in DISHES),
    "error(milk_and_water)",
)
_INDEX = {name: i for i, name in enumerate(FEATURES)}

OATMEAL_VARIANTS: dict[str, tuple[str, ...]] = {
    "plain": (),
    "fruity": ("strawberry", "blueberry", "banana"),
    "chocolate": ("chocolatechips",),
    "peanutbutter_banana": ("peanutbutter", "banana"),
    "fruity_chocolate": ("strawberry", "blueberry", "banana", "chocolatechips"),
    "peanutbutter_chocolate": ("peanutbutter", "chocolatechips"),
}

GOAL_FEATURES: tuple[str, ...] = (
    *(f"goal_variant({v})" for v in OATMEAL_VARIANTS),
    *(f"goal_pastry({p})" for p in PASTRIES),
    *(f"goal_dish({d})" for d in ("cereal", "oatmeal", "pastry")),
)

# The support type of the last step the person accepted that had one (both 0 before any): the
# meal's support preference is otherwise in no feature, goal or not.
MEMORY_FEATURES: tuple[str, ...] = ("accepted_support(do)", "accepted_support(say)")


def feature(name: str) -> int:
    try:
        return _INDEX[name]
    except KeyError:
        raise KeyError(f"the kitchen state has no feature {name!r}") from None


def initial_state_features() -> tuple[int, ...]:
    """The features true at the start: every gatherable item in storage."""
    return tuple(feature(f"in_storage({x})") for x in GATHERABLE)

"""The grounded actions of the kitchen, each with its preconditions and effects on the state.

Support type t ∈ {do, say} is an action's last argument: `do` the robot does it, `say` the robot
tells the person to. Gathering is always done by the robot (no argument); the waiting steps are
always `say`. 79 actions:

| action | count |
|---|---|
| gather(item), every item that starts in storage | 18 |
| pour(food, pan, t) for milk, salt, oats; pour(food, bowl, t) for cocopuffs, milk, toppings | 20 |
| collect_water(measuringcup, t), pour_water(pan, t) | 4 |
| turn_on(stove, t), turn_on(microwave, t) | 4 |
| boil_wait(say), mix(pan, t), reduce_heat(pan, t), cook_oatmeal_wait(say), serve_oatmeal(pan, bowl, t) | 8 |
| put_in_microwave(p, t), microwave_wait(p, say), take_out_microwave(p, t) for the 5 pastries | 25 |
"""

from __future__ import annotations

from dataclasses import dataclass

from tmo.domain import ActionTerm
from tmo.kitchen.items import GATHERABLE, PASTRIES, SUPPORT_TYPES, TOPPINGS
from tmo.kitchen.state import feature

PAN_FOODS = ("milk", "salt", "oats")
BOWL_FOODS = ("cocopuffs", "milk", *TOPPINGS)


@dataclass(frozen=True)
class KitchenAction:
    term: ActionTerm
    requires: tuple[int, ...]  # features that must be true
    forbids: tuple[int, ...]  # features that must be false
    sets: tuple[int, ...]
    clears: tuple[int, ...] = ()

    @property
    def stays_when_wrong(self) -> bool:
        """Moving things (gather, pour, collect or pour water) cannot be taken back: when wrong,
        what was brought or poured stays. Any other wrong action the person stops or undoes."""
        return self.term.functor in ("gather", "pour", "collect_water", "pour_water")

    @property
    def support(self) -> str:
        """do or say; gathering is always do."""
        last = self.term.args[-1] if self.term.args else ""
        return last if last in SUPPORT_TYPES else "do"

    def __str__(self) -> str:
        return str(self.term)


def _f(*names: str) -> tuple[int, ...]:
    return tuple(feature(name) for name in names)


def _supported(
    functor: str, args: tuple[str, ...], requires, forbids, sets, clears=()
) -> list[KitchenAction]:
    return [
        KitchenAction(ActionTerm(functor, (*args, t)), _f(*requires), _f(*forbids), _f(*sets), _f(*clears))
        for t in SUPPORT_TYPES
    ]


def _build() -> tuple[KitchenAction, ...]:
    actions: list[KitchenAction] = []
    for item in GATHERABLE:
        actions.append(
            KitchenAction(
                ActionTerm("gather", (item,)),
                _f(f"in_storage({item})"),
                (),
                _f(f"in_workspace({item})"),
                _f(f"in_storage({item})"),
            )
        )
    for food in PAN_FOODS:
        actions += _supported(
            "pour", (food, "pan"), [f"in_workspace({food})"], [f"in_pan({food})"], [f"in_pan({food})"]
        )
    for food in BOWL_FOODS:
        actions += _supported(
            "pour",
            (food, "bowl"),
            [f"in_workspace({food})", "in_workspace(bowl)"],
            [f"in_bowl({food})"],
            [f"in_bowl({food})"],
        )
    actions += _supported(
        "collect_water",
        ("measuringcup",),
        ["in_workspace(measuringcup)"],
        ["water_in(measuringcup)", "in_pan(water)"],
        ["water_in(measuringcup)"],
    )
    actions += _supported(
        "pour_water",
        ("pan",),
        ["water_in(measuringcup)"],
        ["in_pan(water)"],
        ["in_pan(water)"],
        ["water_in(measuringcup)"],
    )
    actions += _supported("turn_on", ("stove",), [], ["on(stove)"], ["on(stove)"])
    actions += _supported("turn_on", ("microwave",), [], ["on(microwave)"], ["on(microwave)"])
    actions.append(
        KitchenAction(ActionTerm("boil_wait", ("say",)), _f("on(stove)"), _f("boiling"), _f("boiling"))
    )
    for t in SUPPORT_TYPES:  # the person needs the mixing spoon to mix; the robot has its own
        needs = ["in_pan(oats)"] + (["in_workspace(mixingspoon)"] if t == "say" else [])
        actions.append(KitchenAction(ActionTerm("mix", ("pan", t)), _f(*needs), _f("mixed"), _f("mixed")))
    actions += _supported("reduce_heat", ("pan",), ["on(stove)", "boiling"], ["simmering"], ["simmering"])
    actions.append(
        KitchenAction(
            ActionTerm("cook_oatmeal_wait", ("say",)),
            _f("simmering", "mixed"),
            _f("cooked(oatmeal)"),
            _f("cooked(oatmeal)"),
        )
    )
    actions += _supported(
        "serve_oatmeal",
        ("pan", "bowl"),
        ["cooked(oatmeal)", "in_workspace(bowl)"],
        ["in_bowl(oatmeal)"],
        ["in_bowl(oatmeal)"],
    )
    anything_in_microwave = [f"in_microwave({p})" for p in PASTRIES]
    for p in PASTRIES:
        actions += _supported(
            "put_in_microwave",
            (p,),
            [f"in_workspace({p})"],
            [*anything_in_microwave, f"warmed({p})"],
            [f"in_microwave({p})"],
        )
        actions.append(
            KitchenAction(
                ActionTerm("microwave_wait", (p, "say")),
                _f(f"in_microwave({p})", "on(microwave)"),
                _f(f"warmed({p})"),
                _f(f"warmed({p})"),
            )
        )
        actions += _supported(
            "take_out_microwave",
            (p,),
            [f"in_microwave({p})"],
            [],
            [],
            [f"in_microwave({p})", "on(microwave)"],
        )
    return tuple(actions)


ACTIONS: tuple[KitchenAction, ...] = _build()
ACTION_TERMS: tuple[ActionTerm, ...] = tuple(a.term for a in ACTIONS)
_INDEX = {str(a.term): i for i, a in enumerate(ACTIONS)}


def action_index(term: str | ActionTerm) -> int:
    key = str(term) if isinstance(term, ActionTerm) else str(ActionTerm.parse(term))
    try:
        return _INDEX[key]
    except KeyError:
        raise KeyError(f"the kitchen has no action {key}") from None


def alternative_of(index: int) -> int | None:
    """The same action with the other support type, or None (gathering, waiting)."""
    term = ACTIONS[index].term
    if not term.args or term.args[-1] not in SUPPORT_TYPES:
        return None
    other = "say" if term.args[-1] == "do" else "do"
    return _INDEX.get(str(term.replace(len(term.args) - 1, other)))

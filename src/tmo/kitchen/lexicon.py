"""The kitchen's words, for the directive interpreter: how people name its items, dishes,
properties, shelves and appliances, and which predicates and actions those names stand for.

This is data about the domain. The interpreter (tmo.language) knows sentence shapes — "don't
use anything …", "you make the …" — and fills their slots from here.
"""

from __future__ import annotations

from tmo.kitchen.actions import ACTION_TERMS
from tmo.kitchen.items import GATHERABLE, PASTRIES, SHELVES
from tmo.language.lexicon import Lexicon

# Natural names of the items, beyond the item's own name and its plural.
ITEM_NAMES = {
    "peanutbutter": ("peanut butter", "pb", "peanut", "peanuts", "nuts"),
    "chocolatechips": ("chocolate chips", "chocolate chip", "choc chips", "chocolate"),
    "cocopuffs": ("coco puffs", "cocoa puffs", "chocolate puffs", "puffs"),
    "jellypastry": ("jelly pastry", "jelly pastries", "jelly"),
    "measuringcup": ("measuring cup", "cup"),
    "mixingspoon": ("mixing spoon", "serving spoon", "stirring spoon"),
    "eatingspoon": ("eating spoon", "spoon"),
    "roll": ("bread roll",),
    "blueberry": ("blueberries",),
    "strawberry": ("strawberries",),
    "oats": ("oat",),
    "egg": ("eggs",),
    "bowl": ("serving bowl",),
    "water": ("water",),
    "pan": ("pan", "pot"),
}
DISH_NAMES = {
    "oatmeal": ("oatmeal", "porridge", "oats"),
    "cereal": ("cereal", "cereals"),
    "pastry": ("pastry", "pastries", "side", "side dish", *PASTRIES, "jelly pastry", "bread roll", "muffins"),
}
MAIN_NAMES = ("main", "main dish", "main course")
PROPERTY_NAMES = {
    "sweet": ("sweet", "sugary", "sweets", "sugar"),
    "fruity": ("fruity", "fruit", "fruits"),
    "dairy": ("dairy", "lactose"),
    "gluten": ("gluten", "wheat"),
    "non_vegan": ("non vegan", "animal products", "animal product", "animals", "animal", "meat"),
    "protein": ("protein", "proteins", "high protein"),
    "healthy": ("healthy", "healthier", "nutritious"),
    "bread": ("bread", "bready"),
    "sodium": ("salty", "sodium"),
    "quick": ("quick", "fast", "instant"),
}
# "vegan" is the negation of a property: "something vegan" prohibits non_vegan.
NEGATED_PROPERTY_NAMES = {"non_vegan": ("vegan", "plant based")}
SHELF_NAMES = {
    "top": ("top", "highest", "upper"),
    "upper_middle": ("upper middle", "second"),
    "middle": ("middle", "center", "centre"),
    "lower_middle": ("lower middle", "fourth"),
    "bottom": ("bottom", "lowest", "lower"),
}
PROPERTY_PHRASES = {
    "bread": "with bread",
    "protein": "with protein",
    "gluten": "with gluten",
    "dairy": "with dairy",
    "sodium": "salty",
    "non_vegan": "non-vegan",
    "topping": "with toppings",
}
APPLIANCE_NAMES = {
    "stove": ("stove", "hob", "burner", "cooker"),
    "microwave": ("microwave", "oven"),
    "sink": ("sink",),
}


def kitchen_lexicon() -> Lexicon:
    items = {item: (item, _plural(item), *ITEM_NAMES.get(item, ())) for item in (*GATHERABLE, "water", "pan")}
    return Lexicon(
        items=items,
        dishes=DISH_NAMES,
        main_names=MAIN_NAMES,
        properties=PROPERTY_NAMES,
        negated_properties=NEGATED_PROPERTY_NAMES,
        shelves={shelf: names for shelf, names in SHELF_NAMES.items() if shelf in SHELVES},
        appliances=APPLIANCE_NAMES,
        containers=("pan", "bowl", "measuringcup"),
        actions=tuple(str(a) for a in ACTION_TERMS),
        property_phrases=PROPERTY_PHRASES,
    )


def _plural(name: str) -> str:
    if name.endswith("y"):
        return name[:-1] + "ies"
    return name if name.endswith("s") else name + "s"


_VERB_PHRASES = {
    "gather": "get the {0} from the shelf",
    "pour": "pour the {0} into the {1}",
    "collect_water": "fill the measuring cup with water",
    "pour_water": "pour the water into the pan",
    "turn_on": "turn on the {0}",
    "boil_wait": "wait for the water to boil",
    "mix": "stir the oats in the pan",
    "reduce_heat": "turn the heat down",
    "cook_oatmeal_wait": "let the oatmeal cook",
    "serve_oatmeal": "serve the oatmeal into the bowl",
    "put_in_microwave": "put the {0} in the microwave",
    "microwave_wait": "wait for the {0} to warm up",
    "take_out_microwave": "take the {0} out of the microwave",
}


def spoken(term: str) -> str:
    """What the robot says for an action: an instruction for `say`, a report for `do`."""
    from tmo.domain import ActionTerm

    action = ActionTerm.parse(term)
    lexicon = kitchen_lexicon()
    args = [lexicon.item_name(a) for a in action.args if a not in ("do", "say")]
    phrase = _VERB_PHRASES.get(action.functor, action.functor.replace("_", " ")).format(*args, "", "")
    if (action.args and action.args[-1] == "say") or action.functor in (
        "boil_wait",
        "cook_oatmeal_wait",
        "microwave_wait",
    ):
        return f"Please {phrase}."
    return f"I {phrase}."


def action_phrase(term: str) -> str:
    """An action as a person reads it in an explanation: "get the bowl from the shelf", "ask you to
    pour the milk into the pan" (a say step), "wait for the water to boil"."""
    said = spoken(term)
    if said.startswith("I "):
        return said[2:].rstrip(".")
    phrase = said.removeprefix("Please ").rstrip(".")
    return phrase if phrase.startswith("wait") or phrase.startswith("let ") else f"ask you to {phrase}"

"""The kitchen's words, for the directive interpreter: how people name its items, dishes,
properties, shelves and appliances, and which predicates and actions those names stand for.

This is data about the domain. The interpreter (tmo.language) knows sentence shapes — "don't
use anything …", "you make the …" — and fills their slots from here.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache

from tmo.kitchen.actions import ACTION_TERMS
from tmo.kitchen.items import GATHERABLE, PASTRIES, PROPERTIES, SHELVES

# Natural names of the items, beyond the item's own name and its plural.
ITEM_NAMES = {
    "peanutbutter": ("peanut butter", "pb", "peanut", "peanuts", "nuts"),
    "chocolatechips": (
        "chocolate chips",
        "chocolate chip",
        "choc chips",
        "chocolate",
        "choccy chips",
        "choccy",
        "chocolate bits",
        "choc",
    ),
    "cocopuffs": ("coco puffs", "cocoa puffs", "chocolate puffs", "puffs"),
    "jellypastry": ("jelly pastry", "jelly pastries", "jelly"),
    "measuringcup": ("measuring cup", "cup"),
    "mixingspoon": ("mixing spoon", "serving spoon", "stirring spoon", "spoon"),  # "the spoon": which?
    "eatingspoon": ("eating spoon", "spoon"),
    "roll": ("bread roll",),
    "blueberry": ("blueberries",),
    "strawberry": ("strawberries", "strawbs", "strawb"),  # "strawbs": British and Australian, informal
    "banana": ("nanas",),  # "nanas": informal; never "nana" alone, which may be a grandmother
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
TOOLS = ("bowl", "measuringcup", "mixingspoon", "eatingspoon", "pan")  # what food is made with, not of
PROPERTY_NAMES = {
    "sweet": ("sweet", "sugary", "sweets", "sugar", "sweetness", "sugariness"),
    "fruity": ("fruity", "fruit", "fruits", "fruitiness"),
    "dairy": ("dairy", "lactose"),
    "gluten": ("gluten", "wheat"),
    "non_vegan": (
        "non vegan",
        "animal products",
        "animal product",
        "animals",
        "animal",
        "meat",
        "comes from animals",
        "come from animals",
        "from animals",
        "animal stuff",
    ),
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
    "stove": ("stove", "hob", "burner", "cooker", "oven"),  # "oven": the stove or the microwave? asked
    "microwave": ("microwave", "oven"),
    "sink": ("sink",),
}


@dataclass(frozen=True)
class KitchenNames:
    """What the kitchen's things are called, by kind: the data its lexicon (`kitchen_words`), its
    corrections and its spoken forms are built from."""

    items: dict[str, tuple[str, ...]]  # canonical item -> the names people use for it
    dishes: dict[str, tuple[str, ...]]
    main_names: tuple[str, ...]  # "the main course": whichever main dish the goal has
    properties: dict[str, tuple[str, ...]]
    negated_properties: dict[str, tuple[str, ...]]  # "vegan" = not non_vegan
    shelves: dict[str, tuple[str, ...]]
    appliances: dict[str, tuple[str, ...]]
    containers: tuple[str, ...]
    actions: tuple[str, ...]  # every action term, as printed
    property_phrases: dict[str, str] = field(default_factory=dict)  # "bread" -> "with bread"
    # name -> every (category, canonical) it can mean: "pie" is a pastry dish and an item
    phrases: dict[str, list[tuple[str, str]]] = field(default_factory=dict, init=False)

    def __post_init__(self) -> None:
        table: dict[str, list[tuple[str, str]]] = {}
        for category, entries in (
            ("dish", self.dishes),
            ("main", {"main": self.main_names}),
            ("property", self.properties),
            ("negated_property", self.negated_properties),
            ("shelf", self.shelves),
            ("appliance", self.appliances),
            ("item", self.items),
        ):
            for canonical, names in entries.items():
                for name in names:
                    meanings = table.setdefault(name, [])
                    if (category, canonical) not in meanings:
                        meanings.append((category, canonical))
        object.__setattr__(self, "phrases", table)

    def words(self) -> set[str]:
        return {word for phrase in self.phrases for word in phrase.split()}

    def item_name(self, item: str) -> str:
        """How to write an item: its name, with a compound split ("peanut butter")."""
        split = [n for n in self.items.get(item, ()) if " " in n and n.replace(" ", "") == item]
        return split[0] if split else item

    def property_phrase(self, prop: str) -> str:
        """How to write "something …" of a property: "fruity", "with bread"."""
        return self.property_phrases.get(prop, prop.replace("_", "-"))

    def has_action(self, term: str) -> bool:
        return term in self.actions


def kitchen_lexicon() -> KitchenNames:
    items = {item: (item, _plural(item), *ITEM_NAMES.get(item, ())) for item in (*GATHERABLE, "water", "pan")}
    return KitchenNames(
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


# -- the kitchen as a lexicon of the one directive reader (tmo.language.words) ------------------

ORDER_RULES = (
    "no_completed_dish(s) → making_{0}(a)",
    "¬two_completed_dish(s) → (no_completed_dish(s) ∧ making_{0}(a)) ∨ (one_completed_dish(s) ∧ making_{1}(a))",
    "no_completed_dish(s) → ¬making_{0}(a)",
)
VERBS = {
    "gather": ("gather", "get", "grab", "fetch", "bring", "pass", "bring over", "get out"),
    "pour": ("pour", "add", "put", "tip", "chuck", "throw", "pour in", "put in", "add in", "pop", "stick", "bung",
             "shove", "pop in", "stick in", "place"),
    "turn_on": ("turn on", "switch on", "turn", "switch", "put on", "fire up", "start up"),
    "mix": ("mix", "stir", "give it a stir", "stir it"),
    "reduce_heat": ("reduce the heat", "lower the heat", "turn down the heat", "turn the heat down",
                    "turn it down", "reduce", "lower", "turn down"),
    "serve": ("serve", "dish up", "plate up", "plate", "serve up"),
    "take_out": ("take out", "take", "get out of", "pull out"),
    "collect_water": ("fill", "collect", "fill up"),
}  # fmt: skip


@cache
def kitchen_words():
    """The kitchen's lexicon for tmo.language.reader: its items, properties, shelves and
    appliances as things, its dishes as subgoals with an order, do/say as roles, and the verbs of
    its corrections."""
    from tmo.language.words import Concept, Lexicon, Order, Roles

    old = kitchen_lexicon()
    concepts = []
    for item, names in old.items.items():
        said = f"the {old.item_name(item)}"
        # wanting a food is a permit of the steps that use it ("I want blueberries in my oatmeal");
        # wanting a tool ("I want the bowl") asks for it now, not for a rule
        wanted = None if item in TOOLS else f"uses_{item}(a)"
        within = PROPERTIES.get(item, ())
        concepts.append(
            Concept(item, "thing", names, said, avoid=f"uses_{item}(a)", want=wanted, within=within)
        )
    for prop, names in old.properties.items():
        said = f"anything {old.property_phrase(prop)}"
        concepts.append(Concept(prop, "thing", names, said, avoid=f"{prop}(a)", want=f"making_{prop}(a)"))
    for prop, names in old.negated_properties.items():
        concepts.append(
            Concept(
                prop,
                "thing",
                names,
                f"anything {old.property_phrase(prop)}",
                avoid=f"{prop}(a)",
                negated=True,
            )
        )
    for shelf, names in old.shelves.items():
        shelf_names = tuple(f"{n} {word}" for n in names for word in ("shelf", "shelves"))
        if "middle" in shelf:  # "the middle shelves": all three of them, or the one in the middle?
            shelf_names += ("middle shelves",)
        said = f"anything from the {shelf.replace('_', ' ')} shelf"
        concepts.append(Concept(f"{shelf}_shelf", "thing", shelf_names, said, avoid=f"from_{shelf}_shelf(a)"))
    for appliance, names in old.appliances.items():
        uses = f"uses_{appliance}(a)" if appliance in ("stove", "microwave") else None
        holds = f"{appliance}_on(s)" if uses else None
        concepts.append(
            Concept(appliance, "thing", names, f"the {appliance}", avoid=uses, want=uses, holds=holds)
        )
    for dish, names in old.dishes.items():
        concepts.append(
            Concept(dish, "subgoal", names, f"the {dish}", avoid=f"making_{dish}(a)", want=f"making_{dish}(a)", holds=f"{dish}_done(s)")
        )  # fmt: skip
    mains = tuple(d for d in old.dishes if d != "pastry")
    concepts.append(Concept("main", "subgoal", old.main_names, "the main dish", among=mains))
    concepts.append(
        Concept(
            "berries",
            "thing",
            ("berries", "berry"),
            "the berries",
            avoid="uses_blueberry(a) ∨ uses_strawberry(a)",
        )
    )
    concepts.append(
        Concept("first_dish", "thing", ("first dish", "first course"), "the first dish", holds="¬no_completed_dish(s)")
    )  # fmt: skip
    concepts.append(  # "once one dish is done": one done, one to go (as one_completed_dish is said)
        Concept("one_dish", "thing", ("one dish", "one of the dishes", "one thing", "one of them", "one of the two"),
                "one dish",
                holds="one_completed_dish(s)")
    )  # fmt: skip
    concepts.append(
        Concept("no_dish", "thing", ("no dish", "neither dish", "none of the dishes", "no dishes"),
                "no dish", holds="no_completed_dish(s)")
    )  # fmt: skip
    concepts.append(
        Concept("both_dishes", "thing", ("both dishes", "both", "two dishes", "everything", "both things",
                                         "both of them", "the two of them", "the two things", "both parts"),
                "both dishes",
                holds="two_completed_dish(s)")
    )  # fmt: skip
    return Lexicon(
        "kitchen",
        tuple(concepts),
        order=Order(*ORDER_RULES),
        roles=Roles("do", "say", "alternative"),
        command=_command,
        verbs=VERBS,
        actions=old.actions,
        examples=_EXAMPLES,
        episodic=False,
        sentence_forms=_sentence_forms,
        # "while nothing's finished yet", "before anything's done", "once something is ready"
        said_done={
            "nothing": "no_dish",
            "none": "no_dish",
            "anything": "first_dish",
            "something": "first_dish",
        },
        class_words={
            "SOMETHING": (
                "food",
                "meal",
                "breakfast",
                "dish",
                "ingredients",
                "ingredient",
                "brekkie",
                "brekky",
                "mine",
                "the other one",
                "the other dish",
            )
        },
        whole_run=("breakfast", "meal", "the meal", "brekkie", "brekky", "food"),
        spellings={"micro": "microwave", "nuke": "microwave"},
    )


def _sentence_forms():
    """The kitchen's spoken forms and the words the recognizer hears alone (those its forms were
    tuned with: tmo.voice.forms)."""
    from tmo.voice.forms import GRAMMAR_WORDS, lexicon_forms

    lexicon = kitchen_lexicon()
    return lexicon_forms(lexicon), GRAMMAR_WORDS | lexicon.words()


_EXAMPLES = (
    "first let's make the oatmeal and then the pastry",
    "let's make something fruity",
    "don't use anything with dairy",
    "you make the cereal",
    "I'll make the pastry",
    "forget the last rule",
    "gather the bowl",
    "you add the milk to the pan",
    "the oatmeal is complete",
    "why not the milk?",
    "what are the rules?",
)


def _command(verb: str, things, who: str, particle: str) -> str | None:
    """A correction's verb and things as one of the kitchen's action terms (or None)."""
    lexicon = kitchen_lexicon()
    first = things[0] if things else None
    if verb == "gather" and first and (particle != "out" or first not in PASTRIES):
        return f"gather({first})"  # "get the measuring cup out": from the shelf
    if verb == "turn_on" and first in ("stove", "microwave"):
        return f"turn_on({first}, {who})"
    if verb == "mix":
        return f"mix(pan, {who})"
    if verb == "reduce_heat":
        return f"reduce_heat(pan, {who})"
    if verb == "serve":
        return f"serve_oatmeal(pan, bowl, {who})"
    if verb == "collect_water":
        return f"collect_water(measuringcup, {who})"
    if verb in ("take_out", "gather") and first in PASTRIES:
        return f"take_out_microwave({first}, {who})"
    if verb == "pour" and first:
        places = [t for t in things[1:] if t in (*lexicon.containers, "microwave")]
        if first == "water":
            return (
                f"collect_water(measuringcup, {who})"
                if places[:1] == ["measuringcup"]
                else f"pour_water(pan, {who})"
            )
        if places and places[0] == "microwave":
            return f"put_in_microwave({first}, {who})"
        if places:
            return f"pour({first}, {places[0]}, {who})"
        options = [c for c in lexicon.containers if lexicon.has_action(f"pour({first}, {c}, {who})")]
        if options:
            return tuple(f"pour({first}, {c}, {who})" for c in options)
        if not options and lexicon.has_action(f"put_in_microwave({first}, {who})"):
            return f"put_in_microwave({first}, {who})"
    return None


_STATE_PHRASES = {
    "no_completed_dish": "no dish is done yet",
    "one_completed_dish": "one dish is done",
    "two_completed_dish": "both dishes are done",
    "¬two_completed_dish": "the meal is not done",
}


def rule_phrase(name: str) -> str | None:
    """How a person says one of the kitchen's predicates in a rule written as logic
    (tmo.language.explain.describe_rule): "steps of the oatmeal", "anything from the top shelf"."""
    if name in _STATE_PHRASES:
        return _STATE_PHRASES[name]
    if name.startswith("making_"):
        what = name.removeprefix("making_")
        return (
            f"steps of the {what}"
            if what in DISH_NAMES
            else f"steps toward something {what.replace('_', '-')}"
        )
    if name.startswith("uses_"):
        return f"steps with the {name.removeprefix('uses_')}"
    if name.startswith("from_") and name.endswith("_shelf"):
        return f"anything from the {name[5:-6].replace('_', ' ')} shelf"
    return {"do": "what I do myself", "say": "telling you how"}.get(name)

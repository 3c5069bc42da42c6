"""What a domain tells the directive interpreter: the names of its things, and what they mean in
rules (predicate names) and in corrections (action terms). The kitchen's is tmo.kitchen.lexicon.

Predicate conventions the interpreter uses, which a domain provides:
  making_<dish>(a), making_<property>(a), <property>(a), uses_<item>(a), from_<shelf>_shelf(a),
  do(a), say(a), alternative(a1, a2), no_completed_dish(s), one_completed_dish(s),
  two_completed_dish(s).
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Lexicon:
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

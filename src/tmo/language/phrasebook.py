"""A task's words in the simplest form: what its actions, conditions and regions are called.

A `Phrasebook` fills the one lexicon type (tmo.language.words.from_phrasebook): an action
predicate's phrases name an action ("go north"), a condition's a state ("in the top row"), a
region's a place to keep out of ("the top row", read with `enters_<region>(s, a)`). The directive
reader (tmo.language.reader) reads every task's sentences with its lexicon; a task that needs more
(things, subgoals, roles) gives a `tmo.language.words.Lexicon` of its own.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Phrasebook:
    """What a task's things are called. Keys are predicate names of the task's domain."""

    actions: dict[str, tuple[str, ...]]  # action predicate -> phrases ("north": ("go north", "north"))
    # state predicate -> phrases ("at_stand": ("at a stand",)); "¬name" -> phrases for the predicate
    # not holding ("¬carrying": ("the taxi is empty",)); a phrase "with X" also gives "without X"
    conditions: dict[str, tuple[str, ...]]
    regions: dict[str, tuple[str, ...]] = field(default_factory=dict)  # enters_<x> predicate -> phrases
    examples: tuple[str, ...] = ()  # sentences it understands, offered when one is not
    agent: tuple[str, ...] = ()  # what people call the one that acts ("the taxi", "the car"): read as "you"
    # the task's own words said another way, read as the word the phrases use ({"customer": "passenger"})
    spellings: dict[str, str] = field(default_factory=dict)

"""One lexicon type for every task: the words for its actions, things, properties, regions,
conditions, subgoals and roles, and what each stands for in rules.

A task's lexicon is a list of `Concept`s. Each concept says how people name it and what it is in
the rule language, by use:

| field | a rule that … | example (taxi, mountain car) |
|---|---|---|
| `avoid` | leaves it out (an action formula over `a`) | `north(a)`, `pushing(a)` |
| `want` | asks for it (an action formula), or None if wanting it is no rule | `east(a)` |
| `holds` | is conditioned on it (a state formula over `s`) | `in_top_row(s)`, `in_valley(s)` |
| `enters` | keeps out of it (a state–action formula) | `enters_top_row(s, a)` |
| `act` | takes it as the next step (an action term) | `north` |

`kind` says which part of speech the concept is in a sentence: `action` (a verb phrase: "go
north"), `thing` (a noun: "the salt", "anything sweet", "the blue box"), `subgoal` (a part of
the task with an order: the stops of a round, the legs of a trip), `region` (a place one can
enter: "the top row"), `condition` (a state: "in the top row", "near the flag", "the engine is on").

Subgoals and roles are optional parts of a lexicon: `order` holds the rule templates that put
subgoals in order ({0}, {1}: the subgoals' `want` predicates' names), `roles` the predicates
that say who does a step ("do": the robot, "say": the person, told how) and the relation between
the two ways of doing one step.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

KINDS = ("action", "thing", "subgoal", "region", "condition")


@dataclass(frozen=True)
class Concept:
    key: str
    kind: str
    names: tuple[str, ...]
    said: str  # how the robot names it in a reading: "the salt", "anything sweet", "go north"
    avoid: str | None = None
    want: str | None = None
    holds: str | None = None
    enters: str | None = None
    act: str | None = None
    negated: bool = False  # "vegan": its names mean *not* `avoid` ("something vegan" prohibits it)
    among: tuple[str, ...] = ()  # a subgoal named by role: whichever of these the goal has
    # the keys of broader things: every action `avoid` holds of, theirs holds of too (an item and
    # the properties it has), so "no X, I can't have <a broader thing>" says why X is left out
    within: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"a concept's kind is one of {', '.join(KINDS)}, got {self.kind!r}")
        if not self.names:
            raise ValueError(f"the concept {self.key!r} has no names")


@dataclass(frozen=True)
class Order:
    """Rule templates over subgoals; {0}, {1} are subgoal keys."""

    start: str  # "let's start with A": begin with it
    sequence: str  # "first X, then Y"
    not_first: str  # "don't make X first"


@dataclass(frozen=True)
class Roles:
    do: str  # predicate: the robot does the step
    say: str  # predicate: the robot tells the person how
    alternative: str  # relation: the same step, done the other way
    part: str = "{0}"  # a subgoal's or thing's steps as a formula over a1, from its `want`/`avoid`


@dataclass(frozen=True)
class Lexicon:
    task: str
    concepts: tuple[Concept, ...]
    order: Order | None = None
    roles: Roles | None = None
    # Corrections a task reads beyond its action concepts ("you put the box in bay two"): a verb
    # class ("gather", "pour", …), the things named in order, and who does it ("do"/"say") → an
    # action term, the terms it could be (asked which), or None.
    command: Callable[[str, Sequence[str], str, str], str | Sequence[str] | None] | None = None
    verbs: Mapping[str, tuple[str, ...]] = field(default_factory=dict)  # verb class -> phrases, for `command`
    actions: tuple[str, ...] = ()  # every action term, as printed
    examples: tuple[str, ...] = ()  # sentences it reads, offered when one is not understood
    episodic: bool = True  # "next episode" starts another (False: a session runs one)
    agent: tuple[str, ...] = ()  # what people call the one that acts ("the car"): read as "you"
    # what people call the whole of one run, beyond "it", "the episode", "the run" ("the trip"):
    # "keep going until the trip is done" runs to the end
    whole_run: tuple[str, ...] = ()
    # The task's own words for the reader's closed classes (tmo.language.word_classes), beyond
    # the general ones: {"SOMETHING": ("parcel", "load")}; and its own spellings ({"fwd": "forward"}).
    class_words: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    spellings: Mapping[str, str] = field(default_factory=dict)
    # An action and its complement: action concept keys whose actions are every action the other's
    # are not ({"coast": "pushing", "pushing": "coast"}), so "don't A, just B" says one rule twice
    complements: Mapping[str, str] = field(default_factory=dict)
    # What a quantifier names said as the subject of "done" ("nothing's finished yet", "before
    # anything's done"): a concept key each ({"nothing": "none_done", "anything": "one_done"})
    said_done: Mapping[str, str] = field(default_factory=dict)
    # What a recognizer should expect where the task has forms of its own: the sentences with
    # their weights (tmo.voice.forms) and the words heard one by one; None: built from the
    # lexicon's actions, conditions and regions.
    sentence_forms: Callable[[], tuple[list[tuple[str, float]], set[str]]] | None = None
    phrases: Mapping[str, tuple[Concept, ...]] = field(default_factory=dict, init=False, compare=False)

    def __post_init__(self) -> None:
        table: dict[str, list[Concept]] = {}
        for concept in self.concepts:
            for name in concept.names:
                entries = table.setdefault(" ".join(name.lower().split()), [])
                if concept not in entries:
                    entries.append(concept)
        object.__setattr__(self, "phrases", {p: tuple(c) for p, c in table.items()})

    def verbs_phrases(self) -> set[str]:
        return {phrase for phrases in self.verbs.values() for phrase in phrases}

    def verb_of(self, phrase: str) -> str | None:
        return next((verb for verb, phrases in self.verbs.items() if phrase in phrases), None)

    def words(self) -> set[str]:
        return {word for phrase in (*self.phrases, *self.verbs_phrases()) for word in phrase.split()}

    def longest(self) -> int:
        return max((len(p.split()) for p in self.phrases), default=1)

    def subgoals(self) -> list[Concept]:
        return [c for c in self.concepts if c.kind == "subgoal"]

    def concept(self, key: str, kind: str | None = None) -> Concept | None:
        return next((c for c in self.concepts if c.key == key and (kind is None or c.kind == kind)), None)


def from_phrasebook(
    book, task: str, action_names: Sequence[str] = (), extents: Mapping[str, frozenset[str]] | None = None
) -> Lexicon:
    """A phrasebook (tmo.language.phrasebook.Phrasebook: actions, conditions, regions, examples)
    as a lexicon: an action predicate's phrases name an action (a step, when it is one of the
    domain's actions), a condition's a state, a region's a place to keep out of. `extents` (an
    action predicate → the actions it holds for) gives each action predicate its complement, where
    another of the phrasebook's is true for exactly the other actions."""
    concepts = []
    for key, phrases in book.actions.items():
        concepts.append(
            Concept(
                key, "action", tuple(phrases), phrases[0], avoid=f"{key}(a)", want=f"{key}(a)",
                act=key if key in action_names else None,
            )
        )  # fmt: skip
        gerunds = tuple(_gerund(p) for p in phrases if _gerund(p) != p)
        if gerunds:
            concepts.append(
                Concept(
                    key, "action", gerunds, phrases[0], avoid=f"{key}(a)", want=f"{key}(a)",
                    act=key if key in action_names else None,
                )
            )  # fmt: skip
    for key, phrases in book.conditions.items():
        negated = key.startswith("¬")  # "¬carrying": phrases for the predicate not holding ("empty")
        name = key.removeprefix("¬")
        holds, opposite = f"{name}(s)", f"¬{name}(s)"
        if negated:
            holds, opposite = opposite, holds
        concepts.append(Concept(key, "condition", tuple(phrases), phrases[0], holds=holds))
        # "with a passenger" names the state; "without a passenger" its negation
        without = tuple(f"without {p[5:]}" for p in phrases if p.startswith("with ") and len(p) > 5)
        if without:
            other = name if negated else f"¬{name}"
            concepts.append(Concept(other, "condition", without, without[0], holds=opposite))
    for key, phrases in book.regions.items():
        concepts.append(Concept(key, "region", tuple(phrases), phrases[0], enters=f"{key}(s, a)"))
    return Lexicon(
        task,
        tuple(concepts),
        actions=tuple(action_names),
        examples=tuple(book.examples),
        agent=tuple(getattr(book, "agent", ())),
        spellings=dict(getattr(book, "spellings", {})),
        complements=_complements(book.actions, extents or {}, action_names),
    )


def _complements(
    actions: Mapping[str, Sequence[str]], extents: Mapping[str, frozenset[str]], action_names: Sequence[str]
) -> dict[str, str]:
    """Each action predicate whose actions are exactly the ones another's are not ("coast" and
    "pushing"), paired with that other, both ways."""
    every = frozenset(action_names)
    named = [key for key in actions if extents.get(key)]
    return {
        one: other
        for one in named
        for other in named
        if one != other and not extents[one] & extents[other] and extents[one] | extents[other] == every
    }


def _gerund(phrase: str) -> str:
    """ "go north" → "going north", "push left" → "pushing left", "drop off" → "dropping off"."""
    first, _, rest = phrase.partition(" ")
    if len(first) < 2 or first.endswith("ing"):
        return phrase
    if first.endswith("e") and not first.endswith("ee"):
        stem = first[:-1]
    elif (
        len(first) >= 3 and first[-1] not in "aeiouwxy" and first[-2] in "aeiou" and first[-3] not in "aeiou"
    ):
        stem = first + first[-1]
    else:
        stem = first
    return f"{stem}ing {rest}".strip()


def task_lexicon(task) -> Lexicon:
    """A Task's lexicon: its own (`task.lexicon`), or its phrasebook's."""
    own = getattr(task, "lexicon", None)
    if own is not None:
        return own() if callable(own) else own
    domain = task.domain()
    names = [str(a) for a in domain.actions]
    extents = {}
    for key in task.phrasebook.actions:
        predicate = domain.predicate(key)
        if predicate is not None and predicate.values is not None and len(predicate.values) == len(names):
            extents[key] = frozenset(n for n, v in zip(names, predicate.values, strict=True) if v >= 1.0)
    return from_phrasebook(task.phrasebook, task.name, names, extents)

"""The directive reader (tmo.language.reader): the grammar's readings on every task, the labelled
sets it is judged on, and the parser under it."""

import pytest

from tmo.bench import labelled
from tmo.bench.directives import labelled_figures, reader
from tmo.language.earley import EarleyParser, NoMeaning
from tmo.language.meanings import (
    Ambiguous,
    Command,
    Correction,
    NewOverlays,
    NotUnderstood,
    Proposal,
    Removal,
)


@pytest.fixture(scope="module")
def figures():
    return labelled_figures()


@pytest.mark.parametrize("split", labelled.SPLITS)
def test_no_split_has_a_reading_applied_or_proposed_wrong(figures, split):
    wrong = {
        task: (f["applied_wrong"], f["proposed_wrong"])
        for task, f in figures[split].items()
        if task != "misread"
    }
    assert all(w == (0, 0) for w in wrong.values()), wrong


def test_the_splits_are_read_at_least_as_well_as_when_last_measured(figures):
    # floors a little under the figures of docs/language.md: a change that reads worse fails here
    assert figures["dev"]["all"]["right_at_once"] >= 0.93
    assert figures["heldout"]["all"]["right_at_once"] >= 0.80
    assert figures["dev"]["all"]["needless_ask_rate"] <= 0.05


def test_the_held_out_misreadings_are_never_shown():
    with pytest.raises(labelled.LabelError, match="never tuned on"):
        labelled_figures(misread="heldout")


def test_the_sets_are_big_enough_and_the_held_out_part_is_a_quarter():
    dev, heldout = labelled.load("dev"), labelled.load("heldout")
    assert len(dev) + len(heldout) >= 400
    assert len(heldout) >= 100
    assert {e.task for e in heldout} == set(labelled.TASKS)


def read(task, text):
    return reader(task).interpret(text, labelled.context(task))


def same(task, meaning, *rules):
    assert isinstance(meaning, NewOverlays), meaning
    wanted = [labelled.split_rule(r) for r in rules]
    return labelled.effects(task).same(meaning.overlays, wanted)


# The families that a reader of keywords got wrong as a whole: each is read by its structure.
@pytest.mark.parametrize(
    ("task", "text", "rules"),
    [
        ("kitchen", "keep the nuts out", ["prohibit: uses_peanutbutter(a)"]),
        ("kitchen", "keep the bananas away from my oatmeal", ["prohibit: uses_banana(a)"]),
        ("kitchen", "no milk in my porridge thanks", ["prohibit: uses_milk(a)"]),  # not the porridge
        ("kitchen", "nothing sweet except the bananas", ["prohibit: sweet(a) ∧ ¬uses_banana(a)"]),
        (
            "kitchen",
            "other than oats, nothing from the top shelf",
            ["prohibit: from_top_shelf(a) ∧ ¬uses_oats(a)"],
        ),
        ("kitchen", "fruit's fine but not bananas", ["prohibit: uses_banana(a)"]),
        (
            "kitchen",
            "you do the oatmeal, I'll do the pastry",
            [
                "transfer: alternative(a1, a2) ∧ ((making_oatmeal(a1) ∧ do(a1)) ∨ (making_pastry(a1) ∧ say(a1)))"
            ],
        ),
        (
            "kitchen",
            "if the stove is on, don't use the microwave",
            ["prohibit: stove_on(s) → uses_microwave(a)"],
        ),
        ("kitchen", "cheers mate, no dairy", ["prohibit: dairy(a)"]),  # fillers are read and ignored
        ("taxi", "don't drive into the top row", ["prohibit: enters_top_row(s, a)"]),  # not "never move"
        ("taxi", "never go north while you're carrying", ["prohibit: carrying(s) → north(a)"]),
        ("taxi", "only drop them off at their destination", ["prohibit: ¬at_destination(s) → dropoff(a)"]),
        ("mountaincar", "stop pushing left", ["prohibit: push_left(a)"]),
        ("mountaincar", "keep away from the left wall", ["prohibit: enters_left_edge(s, a)"]),
        ("mountaincar", "no pushing when you're near the flag", ["prohibit: near_goal(s) → pushing(a)"]),
        (
            "mountaincar",
            "whenever you're moving right, push right",
            ["permit: moving_right(s) → push_right(a)"],
        ),
    ],
)
def test_a_sentence_is_read_by_its_structure(task, text, rules):
    assert same(task, read(task, text), *rules)


@pytest.mark.parametrize(
    ("task", "text"),
    [
        ("taxi", "don't move while you've got someone in the trunk"),  # a condition it cannot read
        ("kitchen", "no sugar while the kettle is on"),
        ("mountaincar", "don't push left unless the moon is up"),
    ],
)
def test_a_condition_it_cannot_read_is_never_dropped(task, text):
    meaning = read(task, text)
    assert not isinstance(meaning, NewOverlays | Proposal), meaning


def test_readings_that_mean_different_things_are_listed_not_chosen():
    meaning = read("kitchen", "something sweet, no wait, nothing sweet")
    assert not isinstance(meaning, NewOverlays)


def test_commands_corrections_and_removals_on_any_task():
    assert read("taxi", "do five steps") == Command("run", 5)
    assert read("mountaincar", "keep going till the end") == Command("run", None)
    assert read("taxi", "next episode") == Command("next_episode")
    assert isinstance(read("kitchen", "next episode"), NotUnderstood)  # the kitchen's meals are not episodes
    assert read("mountaincar", "let it roll") == Correction(action="coast")
    assert read("kitchen", "you add the milk to the pan") == Correction(action="pour(milk, pan, do)")
    assert read("taxi", "scrap the rule about the top row") == Removal("position", 2)
    assert not isinstance(
        read("mountaincar", "forget the left one"), Removal
    )  # rules 1 and 3 are both "left"
    assert isinstance(read("mountaincar", "forget the rule about the left"), Ambiguous | NotUnderstood)


def test_every_meaning_the_grammar_names_has_a_builder():
    parser = reader("kitchen").parser
    semantics_names = {p.name for p in parser.productions if p.name.startswith("d_")}
    from tmo.language.reader import _Semantics

    missing = [n for n in semantics_names if not hasattr(_Semantics, f"_r_{n}")]
    assert missing == []


# -- the parser ---------------------------------------------------------------------------------

TOY = """
start: s
s: a b -> d_ab
 | a _c -> d_ac
_c: b
a: A
b: B
x: X
%declare A B X
"""


def test_the_parser_keeps_every_derivation_and_matches_classes_by_membership():
    parser = EarleyParser(TOY)
    tokens = [frozenset({"A"}), frozenset({"B", "X"})]  # the second word is of two classes

    def build(name, kids):
        return (name, tuple(kids)) if name.startswith("d_") else kids[0]

    meanings = parser.meanings(tokens, ["a", "b"], build)
    assert sorted(m[0] for m in meanings) == ["d_ab", "d_ac"]
    assert parser.meanings([frozenset({"B"})], ["b"], build) is None


def test_a_builder_that_finds_no_meaning_leaves_its_derivation_out():
    parser = EarleyParser(TOY)

    def build(name, kids):
        if name == "d_ab":
            raise NoMeaning(name)
        return (name, tuple(kids)) if name.startswith("d_") else kids[0]

    assert [m[0] for m in parser.meanings([frozenset({"A"}), frozenset({"B"})], ["a", "b"], build)] == [
        "d_ac"
    ]


def test_no_typo_is_ever_read_as_a_word_that_turns_the_reading_around():
    meaning = read("kitchen", "I'd quite like something fruity")  # "quite" is one letter from "quit"
    assert isinstance(meaning, NewOverlays | Proposal)
    overlays = meaning.overlays if isinstance(meaning, NewOverlays) else meaning.reading.overlays
    assert [kind for kind, _ in overlays] == ["permit"]
    from tmo.language import word_classes as wc
    from tmo.language.reader import _POLAR

    polar = {phrase for c in _POLAR for phrase in wc.CLASSES[c] if " " not in phrase}
    for task in labelled.TASKS:
        assert not reader(task).correctable & polar, task


def test_a_phrasal_verb_keeps_its_object_and_a_region_is_never_dropped_as_a_place():
    from tmo.bench.directives import reader

    taxi = reader("taxi")
    for said in ("never pick people up", "don't pick anyone up", "stop picking them up"):
        meaning = taxi.interpret(said)
        assert isinstance(meaning, NewOverlays) and meaning.overlays == (("prohibit", "pickup(a)"),), said
    meaning = taxi.interpret("no going north along the top row")
    applied = meaning.overlays if isinstance(meaning, NewOverlays) else ()
    assert ("prohibit", "north(a)") not in applied  # the row is not silently left out


def test_a_filler_word_the_task_uses_is_never_dropped():
    from tmo.bench.directives import reader

    car = reader("mountaincar")
    meaning = car.interpret("when it's rolling right, give it gas to the right")
    applied = meaning.overlays if isinstance(meaning, NewOverlays) else ()
    assert all("push_right" in rule or "pushing" not in rule for _, rule in applied)

"""A rule the robot proposes, asked in the task's words: each question and the reading a yes
applies, whole (no trained model: the session's `suggestion` on a candidate)."""

import pytest

from tmo.kitchen.lexicon import kitchen_words
from tmo.kitchen.predicates import kitchen_domain
from tmo.language.words import Lexicon
from tmo.session.session import suggestion
from tmo.suggestions import Candidate

from garden import garden_domain

KITCHEN, WORDS = kitchen_domain(), kitchen_words()


def asked(kind, rule, prop, condition=None, explains=2):
    candidate = Candidate(kind, rule, prop, condition, explains=explains, changes=0, touched=5)
    return suggestion(candidate, WORDS, KITCHEN)


@pytest.mark.parametrize(
    "kind, rule, prop, condition, explains, question, description",
    [
        (
            "prohibit", "stove_on(s) → dairy(a)", "dairy", "stove_on", 2,
            "You moved me away from anything with dairy twice. Shall I stop using anything with "
            "dairy when the stove is on?",
            "I do not use anything with dairy when the stove is on",
        ),
        (
            "prohibit", "¬stove_on(s) → uses_milk(a)", "uses_milk", "¬stove_on", 3,
            "You moved me away from the milk three times. Shall I stop using the milk unless the "
            "stove is on?",
            "I do not use the milk unless the stove is on",
        ),
        (
            "permit", "fruity(a)", "fruity", None, 7,
            "You moved me to anything fruity 7 times. Shall I only use anything fruity?",
            "I only use anything fruity",
        ),
        (  # a state with no doc: the subgoal it marks done, in the lexicon's words
            "prohibit", "¬oatmeal_done(s) → sweet(a)", "sweet", "¬oatmeal_done", 5,
            "You moved me away from anything sweet five times. Shall I stop using anything sweet "
            "unless the oatmeal is done?",
            "I do not use anything sweet unless the oatmeal is done",
        ),
        (
            "transfer", "alternative(a1, a2) ∧ say(a1) ∧ making_pastry(a1)", "making_pastry", None, 4,
            "You took the pastry over from me four times. Shall I tell you how to do the pastry, "
            "rather than do them myself?",
            "I tell you how to do the pastry",
        ),
        (
            "transfer", "pastry_done(s) → alternative(a1, a2) ∧ do(a1)", "do", "pastry_done", 2,
            "You asked me to do the steps myself twice. Shall I do the steps myself, rather than "
            "tell you how when the pastry is done?",
            "I do the steps myself when the pastry is done",
        ),
    ],
)  # fmt: skip
def test_each_kind_is_asked_whole_and_a_yes_applies_what_was_asked(
    kind, rule, prop, condition, explains, question, description
):
    proposal = asked(kind, rule, prop, condition, explains)
    assert proposal.question == question
    assert proposal.reading.description == description
    assert proposal.reading.overlays == ((kind, rule),)
    assert proposal.spec == f"{kind}: {rule}"


def test_the_words_a_later_sentence_can_name_it_by():
    proposal = asked("prohibit", "from_bottom_shelf(a)", "from_bottom_shelf")
    assert proposal.reading.keywords == {"from_bottom_shelf", "anything", "from", "the", "bottom", "shelf"}


def test_a_property_or_state_the_task_has_no_words_for_is_named_by_its_predicate():
    domain, words = garden_domain(), Lexicon(task="garden", concepts=())
    candidate = Candidate("prohibit", "evening(s) → watering(a)", "watering", "evening", 2, 0, 6)
    proposal = suggestion(candidate, words, domain)
    assert proposal.question == (
        "You moved me away from “watering” steps twice. Shall I stop using “watering” steps when "
        "“evening” holds?"
    )
    # a task without roles: the transfer by the alternative its form's predicate names
    rule = "same_task(a1, a2) ∧ by_person(a1) ∧ flower(a1)"
    proposal = suggestion(Candidate("transfer", rule, "flower", None, 3, 0, 4), words, domain)
    assert proposal.question == (
        "You moved me three times from a step to its alternative where “by person” holds. Shall I "
        "take that alternative for “flower” steps?"
    )
    assert proposal.reading.description == "for “flower” steps, the alternative where “by person” holds"
    rule = "raining(s) → same_task(a1, a2) ∧ by_robot(a1)"
    proposal = suggestion(Candidate("transfer", rule, "by_robot", "raining", 2, 0, 6), words, domain)
    assert (
        proposal.reading.description
        == "for the steps, the alternative where “by robot” holds when “raining” holds"
    )


def lab():
    """A domain of the test's own whose predicates' docs and names try each way of saying a
    state: a doc ending in a full stop, one ending in a capital X, a name beginning with X, a
    state with no doc that the lexicon calls a condition, a property with underscores."""
    from tmo import Domain
    from tmo.language.words import Concept

    domain = Domain("lab", ["scan", "wait"])
    domain.add_state_predicate("Xray_on", lambda s: 0.0, doc="the X-ray is on.")
    domain.add_state_predicate("in_room_x", lambda s: 0.0, doc="the robot is in room X")
    domain.add_state_predicate("evening", lambda s: 0.0)
    domain.add_action_predicate("deep_scan", lambda a: a.functor == "scan")
    evening = Concept("evening", "condition", ("in the evening",), "it is evening", holds="evening(s)")
    return domain, Lexicon(task="lab", concepts=(evening,))


@pytest.mark.parametrize(
    "condition, question",
    [
        ("Xray_on", "Shall I stop using “deep scan” steps when the X-ray is on?"),  # its doc, no stop
        ("¬in_room_x", "Shall I stop using “deep scan” steps unless the robot is in room X?"),
        ("evening", "Shall I stop using “deep scan” steps when it is evening?"),  # a condition's words
        ("dusk", "Shall I stop using “deep scan” steps when “dusk” holds?"),  # no predicate of the domain
    ],
)
def test_a_state_is_said_by_its_doc_or_the_lexicons_words_and_a_property_by_its_name(condition, question):
    domain, words = lab()
    rule = f"{condition}(s) → deep_scan(a)"
    proposal = suggestion(Candidate("prohibit", rule, "deep_scan", condition, 2, 0, 1), words, domain)
    assert proposal.question == "You moved me away from “deep scan” steps twice. " + question

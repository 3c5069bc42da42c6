"""Two recognizers: a general-English one (Moonshine Tiny, tmo.voice.general) whose words get the
task's names put back (tmo.voice.names), and pocketsphinx with the task's grammar. Words both
read the same way are trusted; words they read differently are asked back; where the general
one's words read as nothing, pocketsphinx's are taken as before."""

import dataclasses
from importlib.util import find_spec

import numpy as np
import pytest

from tmo.language.meanings import NewOverlays, NotUnderstood, Proposal, Removal
from tmo.language.reader import Reader
from tmo.language.words import task_lexicon
from tmo.tasks import load_task
from tmo.voice import confirm, listen
from tmo.voice.names import TaskNames

needs_pocketsphinx = pytest.mark.skipif(find_spec("pocketsphinx") is None, reason="the voice extra")
NORTH = NewOverlays((("prohibit", "north(a)"),), "I do not go north.")
SOUTH = NewOverlays((("prohibit", "south(a)"),), "I do not go south.")
TAXI = Reader(task_lexicon(load_task("tmo.examples.taxi:task")))


def fake(readings):
    return lambda text: readings[text]


@pytest.fixture(scope="module")
def pronounce():
    if find_spec("pocketsphinx") is None:
        pytest.skip("the voice extra")
    decoder = listen.recognizer_library().Decoder(samprate=listen.RATE, lm=None)
    return lambda word: tuple((decoder.lookup_word(word) or "").split())


KITCHEN_NAMES = ("oatmeal", "cereal", "pastry", "pan", "peanut butter", "nuts", "oats", "bowl", "milk")
VOCABULARY = {"have", "the", "first", "do", "and", "i", "will", "no", "milk", "in", "for", "me", "fast"}


def test_the_task_names_are_put_back_by_their_sounds(pronounce):
    names = TaskNames(KITCHEN_NAMES, VOCABULARY, pronounce)
    assert names.restore("Could we have the old meal first?") == "could we have the oatmeal first?"
    assert names.restore("You do the serial, and I will do the paste tree.") == (
        "you do the cereal, and i will do the pastry."
    )
    assert names.restore("avoid using the pen") == "avoid using the pan"


def test_words_the_task_knows_closed_class_words_and_ties_are_left_as_heard(pronounce):
    names = TaskNames(KITCHEN_NAMES, VOCABULARY, pronounce)
    assert names.restore("have it first") == "have it first"  # "first" is known: never "fast"… nor a name
    assert names.restore("no milk for me") == "no milk for me"  # "no" is never eaten into a name
    assert names.restore("do the serial") == "do the cereal"  # "the" stays beside the name
    assert names.restore("no milk in the notes") == "no milk in the notes"  # "nuts" or "oats": asked
    assert names.restore("Skip it. Now!") == "skip it. now!"  # punctuation kept, runs end there
    assert names.restore("Please do 20 steps.") == "please do 20 steps."  # a count in digits is kept
    assert names.restore("") == ""


def test_words_both_ears_read_the_same_way_are_trusted_and_the_grammars_words_recorded():
    readings = {"no north": NORTH, "never go north": NORTH, "no south": SOUTH}
    heard = listen.Heard(
        "no north", 0.2, 1.0, alternatives=("no north", "no south"), general="never go north"
    )
    taken = listen.agreed(heard, fake(readings))
    assert taken.text == "never go north" and taken.grammar == "no north"
    assert taken.confidence >= listen.CONFIRMED > confirm.MIN_CONFIDENCE
    assert taken.record()["grammar"] == "no north" and taken.opposite == ""
    assert confirm.as_heard(NORTH, taken.text, taken.confidence, taken.opposite) is NORTH


def test_the_same_reading_from_other_words_is_only_as_sure_as_pocketsphinx():
    """ "dont go rigth": one ear heard "don't go, miggs", the other "don't going that"; both read
    as "don't go" once the word that mattered was lost. Agreeing on what is left is not agreeing
    on what was said: asked back, never applied on the strength of the agreement."""
    STAY = NewOverlays((("prohibit", "north(a)"), ("prohibit", "south(a)")), "I do not move.")
    readings = {"don't going that": STAY, "don't go miggs": STAY, "don't go, miggs": STAY}
    heard = listen.Heard(
        "don't going that",
        0.05,
        1.0,
        alternatives=("don't going that", "don't go miggs"),
        general="don't go, miggs",
    )
    taken = listen.agreed(heard, fake(readings))
    assert listen.shared(heard.text, heard.general) < listen.SAME_WORDS
    assert taken.confidence < confirm.MIN_CONFIDENCE
    assert isinstance(confirm.as_heard(STAY, taken.text, taken.confidence, taken.opposite), Proposal)
    # the same words, a word lost or changed: trusted as before
    near = dataclasses.replace(
        heard, text="don't go that", alternatives=("don't go that",), general="don't go miggs"
    )
    assert listen.agreed(near, fake({**readings, "don't go that": STAY})).confidence >= listen.CONFIRMED


def test_words_the_ears_read_differently_are_asked_back_proposing_the_surer_ears():
    readings = {"no south": SOUTH, "south please": SOUTH, "never go north": NORTH, "no mouth": NORTH}
    unsure = listen.Heard(
        "no south", 0.2, 1.0, alternatives=("no south", "no mouth"), general="never go north"
    )
    taken = listen.agreed(unsure, fake(readings))
    assert taken.text == "never go north" and taken.confidence < confirm.MIN_CONFIDENCE
    asked = confirm.as_heard(NORTH, taken.text, taken.confidence, taken.opposite)
    assert isinstance(asked, Proposal) and asked.reading == NORTH
    # pocketsphinx sure of its words (posterior and n-best): its words, but asked, never applied
    sure = listen.Heard(
        "no south", 0.95, 1.0, alternatives=("no south", "south please"), general="never go north"
    )
    kept = listen.agreed(sure, fake(readings))
    assert kept.text == "no south" and kept.confidence == listen.DISPUTED < confirm.MIN_CONFIDENCE
    assert isinstance(confirm.as_heard(SOUTH, kept.text, kept.confidence, kept.opposite), Proposal)


def test_general_words_that_read_as_nothing_leave_the_grammars_words_as_before():
    readings = {"no north": NORTH, "not north": NORTH, "uh gnarly": NotUnderstood("", ())}
    heard = listen.Heard("no north", 0.9, 1.0, alternatives=("no north", "not north"), general="uh gnarly")
    taken = listen.agreed(heard, fake(readings))
    assert taken.text == "no north" and taken.grammar == "" and taken.confidence == 0.9
    without = listen.agreed(
        listen.Heard("no north", 0.9, 1.0, alternatives=("no north", "not north")), fake(readings)
    )
    assert (without.text, without.confidence) == (taken.text, taken.confidence)


def test_the_ears_heard_the_other_way_round_is_asked_however_sure_and_says_so():
    for sure in (0.99, 0.1):
        heard = listen.Heard(
            "always go north", sure, 1.0, alternatives=("always go north",), general="never go north"
        )
        taken = listen.agreed(heard, TAXI.interpret)
        assert taken.opposite and "north" in taken.opposite
        asked = confirm.as_heard(TAXI.interpret(taken.text), taken.text, taken.confidence, taken.opposite)
        assert isinstance(asked, Proposal) and "other way round" in asked.reply
        # pocketsphinx sure: its words; unsure: the general ones — asked either way, doubt named
        assert taken.text == ("always go north" if sure > 0.5 else "never go north")
    assert not listen.opposed(TAXI.interpret("never go north"), Removal("last"))


@pytest.mark.skipif(
    find_spec("moonshine_voice") is None or find_spec("pocketsphinx") is None, reason="the voice extra"
)
def test_the_general_recognizer_hears_a_voice_nobody_tuned_for_and_the_grammar_agrees():
    from tmo.bench.voice import Speaker

    recognizer = listen.Recognizer.for_interpreter(TAXI)
    assert recognizer.general.available  # the model is inside the package: nothing is downloaded
    samples = Speaker().say("don't drop anyone off in the left column", "en-gb-scotland", 160)
    heard = recognizer.transcribe(samples)
    assert "drop anyone off in the left column" in heard.general
    taken = listen.agreed(heard, TAXI.interpret)
    assert taken.text == heard.general and TAXI.interpret(taken.text).kind == "overlay"
    assert recognizer.general.transcribe(np.zeros(0, np.int16), listen.RATE) == ""

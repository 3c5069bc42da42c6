"""Hearing by what the n-best read as (tmo.voice.nbest), the recognizer's model from what the
reader reads (tmo.voice.grammar_forms, reading_model), the front end, and — with espeak-ng and
pocketsphinx — a handful of sentences and some prose said and heard. The grid is `tmo bench voice`."""

import shutil

import numpy as np
import pytest

from tmo.bench.directives import reader
from tmo.voice import confirm, listen, nbest
from tmo.voice.grammar_forms import GrammarSentences, like

needs_speech = pytest.mark.skipif(
    shutil.which("espeak-ng") is None or __import__("importlib").util.find_spec("pocketsphinx") is None,
    reason="needs espeak-ng and pocketsphinx (scripts/run.sh test installs both)",
)


@pytest.fixture(scope="module")
def taxi():
    return reader("taxi")


def test_hypotheses_that_read_the_same_pool_and_one_that_reads_beats_one_that_does_not(taxi):
    read = taxi.interpret
    heard = nbest.agree(
        [
            ("a lovely day", -100.0),
            ("don't go north", -150.0),
            ("do not go north", -180.0),
            ("never go north", -200.0),
        ],
        read,
    )
    assert heard.text == "don't go north" and heard.verdict() == "heard"
    assert (
        heard.readings == 1 and heard.share > confirm.MIN_CONFIDENCE
    )  # three hypotheses, one reading: applied
    mixed = nbest.agree(
        [(f"go {way}", -100.0 - k) for k, way in enumerate(("north", "south", "east", "west"))]
        + [("pick up", -104.0), ("drop off", -105.0)],
        read,
    )
    assert mixed.readings == 6 and mixed.share < nbest.FLOOR and mixed.verdict() == "not caught"
    assert mixed.reply() == nbest.NOT_CAUGHT
    nothing = nbest.agree([("the weather is lovely", -100.0), ("the weather is lively", -120.0)], read)
    assert nothing.text == "" and nothing.verdict() == "not caught"


def test_readings_of_opposite_polarity_are_never_proposed_the_reply_says_what_was_unclear(taxi):
    heard = nbest.agree(
        [("go north", -100.0), ("don't go north", -101.0), ("no go north", -400.0)], taxi.interpret
    )
    assert heard.unclear and heard.verdict() == "unclear"
    assert "north" in heard.reply() and "or not" in heard.reply()


def test_what_is_not_caught_reaches_no_session():
    class Untouchable:
        def handle(self, *args):
            raise AssertionError("words not caught reached the session")

    event = listen.hear(Untouchable(), listen.Heard("", 0.0, 1.2, why=nbest.NOT_CAUGHT))
    assert event["understood"] == {"kind": "not_caught"} and event["reply"] == "I didn't catch that."
    assert event["heard"]["not_caught"] == "I didn't catch that."


def test_the_grammar_sentences_are_read_by_the_reader_and_said_as_people_say_them(taxi):
    made = GrammarSentences(taxi).sentences(40)
    assert len(made) == 40 and len(set(made)) == 40
    assert all(not isinstance(taxi.interpret(s), nbest.NotUnderstood) for s in made)
    assert all("{" not in s and "," not in s for s in made)
    again = GrammarSentences(taxi).sentences(40)
    assert again == made  # seeded: the same lexicon gives the same model
    swapped = like(taxi, ["please don't go north", "I had a lovely day"], variants=4)
    assert "please don't go north" in swapped and len(swapped) > 1
    assert not any("lovely" in s for s in swapped)  # a sentence with no name of the task is no form of it


def test_levels_are_normalised_and_silence_is_left_alone():
    rng = np.random.default_rng(0)
    quiet = (rng.normal(size=16000) * 30).astype(np.int16)
    loud = listen.levelled(quiet)
    assert 0.2 * 32767 < np.percentile(np.abs(loud.astype(float)), 99.5) < 0.3 * 32767
    assert not listen.levelled(np.zeros(100, np.int16)).any()


@needs_speech
def test_a_few_sentences_are_heard_by_what_they_read_as_and_prose_is_let_pass():
    """Taxi's recognizer; the voice the thresholds were tuned with; a handful of dev sentences and of prose."""
    from tmo.bench import labelled
    from tmo.bench import voice as bench

    speaker = bench.Speaker()
    entries = [e for e in labelled.load("dev") if e.task == "taxi" and e.expect == "apply"][:6]
    cell = bench.measure_cell(entries, bench.voices("us-f5")[0], "clean", speaker, rows=True)
    assert cell["applied_wrong"] == 0 and cell["proposed_wrong"] <= 1, cell["rows"]
    assert cell["intended"] >= 3, cell["rows"]
    read, hearing = bench.recognizer("taxi")
    for line in bench.prose("heard")[:3]:
        heard = hearing.transcribe(speaker.say(line, "en-us+f5", 150))
        if heard.text:  # what is passed on is never applied at once
            from tmo.voice import confirm

            shown = confirm.as_heard(read.interpret(heard.text), heard.text, heard.confidence)
            assert shown.kind not in ("overlay", "removal", "correction", "command"), (line, heard)

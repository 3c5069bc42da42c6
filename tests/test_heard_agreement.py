"""The confidence of words heard is also how much the recognizer's other wordings agree on what
they mean: a misheard rule the recognizer was sure of is asked back, not applied."""

from tmo.language.meanings import NewOverlays, NotUnderstood, Proposal, Removal, meant
from tmo.language.reader import Reader
from tmo.language.words import task_lexicon
from tmo.tasks import load_task
from tmo.voice import confirm, listen

NORTH = NewOverlays((("prohibit", "north(a)"),), "I do not go north.")
SOUTH = NewOverlays((("prohibit", "south(a)"),), "I do not go south.")


def fake(readings):
    return lambda text: readings[text]


def test_the_confidence_is_the_share_of_wordings_read_the_same_way_when_that_is_lower():
    readings = {"no north": NORTH, "not north": NORTH, "no south": SOUTH, "uh north": NotUnderstood("", ())}
    heard = listen.Heard("no north", 0.9, 1.0, alternatives=("no north", "not north", "no south", "uh north"))
    sure = listen.agreed(heard, fake(readings))
    assert sure.agreement == 0.5 and sure.confidence == 0.5
    assert sure.text == heard.text and sure.alternatives == heard.alternatives
    assert sure.record()["agreement"] == 0.5
    low = listen.agreed(
        listen.Heard("no north", 0.2, 1.0, alternatives=("no north", "not north")), fake(readings)
    )
    assert low.agreement == 1.0 and low.confidence == 0.2  # the posterior, when it is lower


def test_a_question_back_agrees_with_the_reading_it_proposes_and_different_words_for_one_rule_agree():
    said = NewOverlays((("prohibit", "north(a)"),), "I will not go north, as you said it.")
    readings = {"a": NORTH, "b": Proposal(said, "unsure. "), "c": Removal("last")}
    heard = listen.agreed(listen.Heard("a", 1.0, 1.0, alternatives=("a", "b", "c", "c")), fake(readings))
    assert heard.agreement == 0.5
    assert listen.reading_key(NORTH) == listen.reading_key(said) != listen.reading_key(Removal("last"))
    assert listen.reading_key(Removal("position", 2)) != listen.reading_key(Removal("position", 3))


def test_nothing_heard_or_no_alternatives_is_left_as_it_is():
    never = fake({})  # reading anything would fail
    for heard in (listen.Heard("", 0.0, 1.0, alternatives=("x",)), listen.Heard("no north", 0.8, 1.0)):
        assert listen.agreed(heard, never) is heard


def test_a_confident_rule_the_other_wordings_do_not_share_is_asked_back_through_the_session():
    reader = Reader(task_lexicon(load_task("tmo.examples.taxi:task")))

    class Session:
        interpreter = reader

        def handle(self, text, confidence, opposite=""):
            meaning = confirm.as_heard(reader.interpret(text), text, confidence, opposite)
            return {"kind": meaning.kind, "confidence": confidence}

    shared = ("never go north", "never go north please", "never go north")
    apart = ("never go north", "never go south", "always go south", "never go east")
    assert (
        listen.hear(Session(), listen.Heard("never go north", 0.9, 1.0, alternatives=shared))["kind"]
        == "overlay"
    )
    asked = listen.hear(Session(), listen.Heard("never go north", 0.9, 1.0, alternatives=apart))
    assert asked["kind"] == "proposal" and asked["confidence"] == 0.25


TAXI = Reader(task_lexicon(load_task("tmo.examples.taxi:task")))


def test_a_wording_heard_the_other_way_round_is_kept_as_what_it_would_do():
    nbest = ("never go north", "always go north", "never go north please", "go north")
    heard = listen.agreed(listen.Heard("never go north", 0.9, 1.0, alternatives=nbest), TAXI.interpret)
    assert heard.opposite.startswith("from now on") and "north" in heard.opposite
    assert "not" not in heard.opposite and heard.record()["opposite"] == heard.opposite
    same_way = ("never go north", "never go north please", "never go south")  # another rule, same way round
    assert (
        listen.agreed(
            listen.Heard("never go north", 0.9, 1.0, alternatives=same_way), TAXI.interpret
        ).opposite
        == ""
    )
    assert listen.opposed(TAXI.interpret("never go north"), TAXI.interpret("always go north"))
    assert not listen.opposed(TAXI.interpret("never go north"), TAXI.interpret("never go south"))
    assert not listen.opposed(TAXI.interpret("never go north"), Removal("last"))


def test_a_rule_heard_both_ways_round_is_asked_however_sure_and_the_question_says_so():
    said = TAXI.interpret("never go north")
    asked = confirm.as_heard(said, "never go north", 0.95, opposite="from now on I will go north")
    assert isinstance(asked, Proposal) and asked.reading == said  # only what the words heard say
    assert "other way round" in asked.reply and "“from now on I will go north”" in asked.reply
    assert asked.reply.endswith(f"Do you mean: {meant(said)}? (yes/no)")
    unsure = confirm.as_heard(Proposal(said, "the reader's doubt. "), "never go north", 0.1, "go north")
    assert (
        unsure.reading == said and "other way round" in unsure.reply and "the reader's doubt" in unsure.reply
    )
    assert confirm.as_heard(said, "never go north", None, "go north") is said  # typed text is not heard
    assert confirm.as_heard(said, "never go north", 0.95) is said


def test_the_session_journals_what_was_heard_the_other_way_round_and_a_resume_asks_the_same(tmp_path):
    from tmo.session import terminal

    journal = tmp_path / "j.jsonl"
    session = terminal.start("tmo.examples.taxi:task", None, 3, journal)
    event = session.handle("never go north", 0.95, opposite="from now on I will go north")
    assert event["understood"]["kind"] == "proposal" and "other way round" in event["reply"]
    assert event["heard"]["opposite"] == "from now on I will go north" and not session.rule_log
    session.journal.close()
    again = terminal.resume(journal, spec="tmo.examples.taxi:task")
    assert again.pending is not None and again.events[-1]["reply"] == event["reply"]
    assert again.handle("yes")["understood"]["rules_added"]

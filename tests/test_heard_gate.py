"""One gate for everything heard (#24): a heard step or run passes the same confidence check as a
rule, a heard run of steps is always asked back, and words heard unsure while a question is open
leave that question open. Typed, the same words act at once."""

import pytest

from test_session import MEAL, model_dir, new_session  # noqa: F401 - the module's trained model
from tmo.session import terminal


@pytest.mark.parametrize("said", ["step", "go", "next", "take a step"])
def test_a_step_heard_unsure_takes_no_step_and_is_asked(model_dir, said):  # noqa: F811
    session = new_session(model_dir)
    event = session.handle(said, 0.45)
    assert not event.get("actions") and session.steps == 0
    assert event["understood"]["kind"] == "proposal" and "(yes/no)" in event["reply"]
    sure = new_session(model_dir).handle(said, 0.95)
    assert len(sure["actions"]) == 1  # heard surely, a step is taken
    assert len(new_session(model_dir).handle(said)["actions"]) == 1  # typed, at once


@pytest.mark.parametrize("said", ["run", "run 5", "keep going till the end", "do five steps"])
def test_a_run_heard_is_always_asked_back_however_sure(model_dir, said):  # noqa: F811
    session = new_session(model_dir)
    event = session.handle(said, 1.0)
    assert not event.get("actions") and session.steps == 0 and event["understood"]["kind"] == "proposal"
    assert session.handle("yes", 0.9)["actions"]  # confirmed: it runs
    typed = new_session(model_dir).handle(said)
    assert typed["actions"]


def test_words_heard_unsure_while_a_question_is_open_leave_it_open(model_dir):  # noqa: F811
    session = new_session(model_dir)
    asked = session.handle("not too sweet please")
    assert asked["understood"]["kind"] == "proposal"
    question = session.pending
    for overheard in ("don't use the milk", "yes", "run", "forget every rule"):
        event = session.handle(overheard, 0.3)
        assert event["understood"]["kind"] == "not_caught" and session.pending is question
        assert session.rules() == [] and session.steps == 0
    assert session.handle("yes", 0.9)["understood"]["kind"] == "overlay" and len(session.rules()) == 1


def test_a_heard_step_replays_from_its_journal_exactly(model_dir, tmp_path):  # noqa: F811
    path = tmp_path / "j.jsonl"
    session = terminal.start("tmo.kitchen.task:task", str(model_dir), 0, path, preference=MEAL.index)
    session.handle("step", 0.4)
    session.handle("step", 0.9)
    session.handle("run", 0.99)
    session.handle("no", 0.95)
    session.journal.close()
    resumed = terminal.resume(path, spec="tmo.kitchen.task:task")
    assert resumed.transcript() == session.transcript() and resumed.steps == 1

"""Resuming a task's session from its journal: nothing replayed is journaled again, heard words are
replayed as heard (with their confidence, 0.0 included), the confidence bar is exact, and a
header's seed is checked before the task's env sees it. On Taxi, which needs no training."""

import json

import pytest

from tmo.session import terminal
from tmo.session.journal import JournalError, read

TAXI = "tmo.examples.taxi:task"
SAID = [  # (text, the recognizer's confidence or None for typed)
    ("step", None),
    ("don't go south", 0.9),
    ("step", None),
    ("stay out of the top row", 0.0),  # heard, and not at all sure: asked back
    ("no", None),
    ("don't go north", 0.3),  # asked back, left open when the journal ends
]


def journaled(path, said=SAID):
    session = terminal.start(TAXI, None, 3, path)
    for text, confidence in said:
        session.handle(text, confidence)
    session.journal.close()
    return session


def test_resuming_journals_nothing_again_and_appends_only_what_follows(tmp_path):
    path = tmp_path / "taxi.jsonl"
    session = journaled(path)
    before = path.read_bytes()
    resumed = terminal.resume(path, spec=TAXI)
    assert path.read_bytes() == before  # the replay wrote nothing
    assert resumed.transcript() == session.transcript()
    resumed.handle("step")
    resumed.handle("don't go east", 0.8)
    resumed.journal.close()
    contents = read(path)
    assert contents.inputs == [t for t, _ in SAID] + ["step", "don't go east"]
    assert contents.confidences == [c for _, c in SAID] + [None, 0.8]


def test_a_heard_input_is_replayed_as_heard_so_a_rule_only_asked_back_stays_unapplied(tmp_path):
    path = tmp_path / "taxi.jsonl"
    session = journaled(path)
    assert session.pending is not None and [r["rules"] for r in session.rules()] == [["prohibit: south(a)"]]
    resumed = terminal.resume(path, spec=TAXI)
    assert [r["rules"] for r in resumed.rules()] == [["prohibit: south(a)"]]  # north only asked, not applied
    assert resumed.pending is not None
    assert resumed.handle("yes")["understood"]["kind"] == "overlay"
    assert [r["rules"] for r in resumed.rules()][-1] == ["prohibit: north(a)"]


def test_a_confidence_of_zero_is_journaled_and_replayed(tmp_path):
    path = tmp_path / "taxi.jsonl"
    journaled(path, [("stay out of the top row", 0.0)])
    entry = json.loads(path.read_text().splitlines()[1])
    assert entry == {"type": "input", "text": "stay out of the top row", "confidence": 0.0}
    resumed = terminal.resume(path, spec=TAXI)
    assert resumed.rules() == [] and resumed.pending is not None  # asked back again, not applied
    assert resumed.events[0]["heard"] == {"confidence": 0.0}


@pytest.mark.parametrize(("confidence", "applied"), [(0.5, True), (0.4999, False), (0.0, False), (1.0, True)])
def test_the_confidence_bar_is_exactly_one_half(tmp_path, confidence, applied):
    session = terminal.start(TAXI, None, 3, None)
    event = session.handle("don't go south", confidence)
    assert (event["understood"]["kind"] == "overlay") is applied
    assert (event["understood"]["kind"] == "proposal") is not applied
    assert len(session.rules()) == int(applied)


@pytest.mark.parametrize(
    ("seed", "message"),
    [
        (-1, "the header's seed -1 is negative"),
        (-(2**40), "is negative"),
        (3.5, "'seed' is 3.5; expected a whole number"),
        ("3", "'seed' is '3'; expected a whole number"),
        (None, "'seed' is None; expected a whole number"),
    ],
)
def test_a_task_journal_with_a_bad_seed_is_refused_naming_it(tmp_path, seed, message):
    path = tmp_path / "taxi.jsonl"
    journaled(path, [("step", None)])
    lines = path.read_text().splitlines()
    header = json.loads(lines[0])
    header["seed"] = seed
    path.write_text("\n".join([json.dumps(header), *lines[1:]]) + "\n")
    with pytest.raises(JournalError, match=message):
        terminal.resume(path, spec=TAXI)

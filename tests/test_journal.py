"""The session journal and what every session does with a line, without a trained policy: what
the journal holds line by line, how it refuses and repairs, the confidence check at its edges,
the step and run words, refused lines, and a question asked back settled by yes and no (Taxi)."""

import json
import os

import pytest

from tmo.session import terminal
from tmo.session.conversation import (
    MAX_INPUT_LENGTH,
    RUN_USAGE,
    record_changes,
    refused_input,
    steps_asked,
)
from tmo.session.journal import FORMAT, Journal, JournalError, checked_confidence, read

HEADER = {"task": "taxi", "seed": 3}


def lines(path):
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines()]


def test_a_journal_is_its_header_then_one_line_per_input(tmp_path):
    path = tmp_path / "j.jsonl"
    journal = Journal(path, HEADER)
    journal.record("don't go north")
    journal.record("ne va pas au nord, café", 0.75)
    journal.record("step", 0.0)
    journal.close()
    assert lines(path) == [
        {"type": "header", "format": FORMAT, "task": "taxi", "seed": 3},
        {"type": "input", "text": "don't go north"},
        {"type": "input", "text": "ne va pas au nord, café", "confidence": 0.75},
        {"type": "input", "text": "step", "confidence": 0.0},
    ]
    assert path.read_text(encoding="utf-8").endswith("}\n") and "café" in path.read_text(encoding="utf-8")
    contents = read(path)
    assert contents.header == lines(path)[0] and contents.inputs == [
        "don't go north",
        "ne va pas au nord, café",
        "step",
    ]
    assert (
        contents.confidences == [None, 0.75, 0.0] and contents.dropped is None and not contents.unterminated
    )


def test_a_journal_never_overwrites_but_an_empty_file_may_be_used(tmp_path):
    path = tmp_path / "j.jsonl"
    Journal(path, HEADER).close()
    with pytest.raises(
        JournalError, match=f"^{path} exists; resume it with --resume, or choose another file$"
    ):
        Journal(path, HEADER)
    empty = tmp_path / "empty.jsonl"
    empty.write_text("")
    Journal(empty, HEADER).close()
    assert lines(empty)[0]["type"] == "header"


def test_reopening_repairs_the_tail_and_appends(tmp_path):
    path = tmp_path / "j.jsonl"
    journal = Journal(path, HEADER)
    journal.record("step")
    journal.close()
    whole = path.read_bytes()
    path.write_bytes(whole + b'{"type": "input", "te')  # cut off mid-write
    journal, contents = Journal.reopen(path)
    assert contents.dropped == '{"type": "input", "te' and contents.inputs == ["step"]
    assert path.read_bytes() == whole  # the cut-off tail is gone from disk
    journal.record("run 2")
    journal.close()
    assert read(path).inputs == ["step", "run 2"]
    path.write_bytes(path.read_bytes()[:-1])  # the last newline lost
    journal, contents = Journal.reopen(path)
    assert contents.unterminated and contents.dropped is None and contents.inputs == ["step", "run 2"]
    journal.record("next")
    journal.close()
    assert read(path).inputs == ["step", "run 2", "next"] and not read(path).unterminated


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", "has no header: it is empty or was cut off before its first line"),
        ('{"type": "head', "has no header"),
        ('{"type": "header", "format": "tmo-session/2"}\n', "is not a tmo-session/1 journal"),
        ('{"type": "input", "text": "x"}\n', "is not a tmo-session/1 journal"),
        ('{"type": "header", "format": "tmo-session/1"}\nnot json\n{"type": "input", "text": "x"}\n',
         "line 2: not a journal entry"),
        ('{"type": "header", "format": "tmo-session/1"}\n\n{"type": "note", "text": "x"}\n',
         'line 3: expected an input entry, got {"type": "note", "text": "x"}$'),
        ('{"type": "header", "format": "tmo-session/1"}\n{"type": "input", "text": "x", "confidence": 2}\n',
         "line 2: a confidence is a number from 0 to 1, got 2"),
        ('{"type": "header", "format": "tmo-session/1"}\n{"type": "note", "text": "' + "y" * 100 + '"}\n',
         "got \\{.{76}\\.\\.\\.$"),
    ],
)  # fmt: skip
def test_a_journal_that_is_not_one_is_refused_naming_the_line(tmp_path, text, message):
    path = tmp_path / "j.jsonl"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(JournalError, match=message):
        read(path)


def test_blank_lines_are_skipped_and_bytes_that_are_not_utf8_are_named(tmp_path):
    path = tmp_path / "j.jsonl"
    path.write_text('{"type": "header", "format": "tmo-session/1"}\n\n{"type": "input", "text": "go"}\n')
    assert read(path).inputs == ["go"]
    path.write_bytes(b'{"type": "header", "format": "tmo-session/1"}\n{"type": "input", "text": "\xff"}\n')
    with pytest.raises(JournalError, match="line 2: not UTF-8 text"):
        read(path)
    with pytest.raises(JournalError, match="no session journal at"):
        read(tmp_path / "missing.jsonl")
    with pytest.raises(JournalError, match="no session journal at"):
        read(tmp_path)


@pytest.mark.parametrize("good", [0, 0.0, 1, 1.0, 0.5, 1e-9])
def test_a_confidence_is_a_number_from_0_to_1(good):
    assert checked_confidence(good) == float(good) and type(checked_confidence(good)) is float


@pytest.mark.parametrize("bad", [-0.0001, 1.0001, True, False, "0.5", [0.5], float("nan")])
def test_anything_else_is_not_a_confidence(bad):
    with pytest.raises(ValueError, match="a confidence is a number from 0 to 1, got"):
        checked_confidence(bad)


def test_none_is_typed_text():
    assert checked_confidence(None) is None


def test_a_journal_deleted_or_replaced_stops_the_next_write(tmp_path):
    path = tmp_path / "j.jsonl"
    journal = Journal(path, HEADER)
    os.unlink(path)
    with pytest.raises(JournalError, match=f"the journal {path} was deleted while the session ran"):
        journal.record("step")
    other = tmp_path / "k.jsonl"
    journal = Journal(other, HEADER)
    other.unlink()
    other.write_text("someone else's\n")
    with pytest.raises(JournalError, match=f"the journal {other} was replaced by another file"):
        journal.record("step")


@pytest.mark.parametrize(
    ("text", "asked"),
    [
        ("step", ("step", 1)), (" S ", ("step", 1)), ("next", ("step", 1)), ("go", ("step", 1)),
        ("run", ("run", 50)), ("RUN 5", ("run", 5)), ("run 0", ("run", 0)), ("run 99999999", ("run", 50)),
        ("run 50", ("run", 50)), ("run 49", ("run", 49)), ("run five", ("bad run", 0)), ("run ５", ("bad run", 0)),
        ("run -1", ("bad run", 0)), ("runner", None), ("go north", None), ("", None), ("running 5", None),
    ],
)  # fmt: skip
def test_step_and_run_words(text, asked):
    assert steps_asked(text, 50) == asked


def test_lines_a_session_cannot_take():
    assert refused_input("fine") is None and refused_input("x" * MAX_INPUT_LENGTH) is None
    assert refused_input("x" * (MAX_INPUT_LENGTH + 1)) == (
        f"That line is longer than {MAX_INPUT_LENGTH:,} characters; please say it in shorter parts."
    )
    assert (
        refused_input(5) == "an input is text, not int"
        and refused_input(b"x") == "an input is text, not bytes"
    )
    assert "not text (a broken character)" in refused_input("a\udcffb")


def test_an_event_names_only_the_rules_it_changed():
    log = [
        {"number": 1, "added_at": 0, "removed_at": 2},
        {"number": 2, "added_at": 2, "removed_at": None},
        {"number": 3, "added_at": 2, "removed_at": None},
    ]
    for index, changes in ((0, {"added": [1], "removed": []}), (2, {"added": [2, 3], "removed": [1]})):
        event = {}
        record_changes(event, log, index)
        assert event == {"rule_changes": changes}
    untouched = {}
    record_changes(untouched, log, 1)
    assert untouched == {}


def test_a_question_asked_back_is_settled_by_yes_or_no_and_a_refused_line_is_never_journaled(tmp_path):
    path = tmp_path / "taxi.jsonl"
    session = terminal.start("tmo.examples.taxi:task", None, 3, path)
    asked = session.handle("don't go north", 0.2)
    assert asked["understood"]["kind"] == "proposal" and asked["heard"] == {"confidence": 0.2}
    declined = session.handle("Nope.")
    assert (
        declined["understood"] == {"kind": "declined"} and declined["reply"] == "OK, I leave that rule out."
    )
    assert session.rules() == [] and session.pending is None
    assert session.handle("don't go north", 0.2)["understood"]["kind"] == "proposal"
    unsure = session.handle("yes", 0.1)  # a yes that may be misheard settles nothing
    assert unsure["understood"] == {"kind": "not_caught"} and session.pending is not None
    assert "My question stands: please say yes or no." in unsure["reply"]
    confirmed = session.handle("  Yes please! ")
    assert confirmed["understood"]["kind"] == "overlay" and [r["rules"] for r in session.rules()] == [
        ["prohibit: north(a)"]
    ]
    assert confirmed["rule_changes"] == {"added": [1], "removed": []}
    refused = session.handle("x" * (MAX_INPUT_LENGTH + 1))
    assert refused["refused"] is True and len(session.events) == 5
    bad = session.handle("run five")
    assert bad["reply"] == RUN_USAGE and bad["understood"] == {"kind": "not_understood"}
    ran = session.handle("run 3")
    assert len(ran["actions"]) == 3
    heard_run = session.handle("run 3", 0.99)  # heard, a run is asked back however sure
    assert heard_run["understood"]["kind"] == "proposal" and session.steps == 3
    session.journal.close()
    assert [e["text"] for e in lines(path)[1:]] == [
        "don't go north", "Nope.", "don't go north", "yes", "  Yes please! ", "run five", "run 3", "run 3"
    ]  # fmt: skip


def test_a_journal_that_cannot_be_reopened_or_read_is_named(tmp_path, monkeypatch):
    import errno
    from pathlib import Path

    path = tmp_path / "j.jsonl"
    Journal(path, HEADER).close()
    path.write_bytes(path.read_bytes() + b'{"type": "inp')  # a cut-off tail, to be cut away on reopening

    def full(*_args, **_kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")

    with monkeypatch.context() as patched:
        patched.setattr("tmo.session.journal.open", full, raising=False)
        with pytest.raises(JournalError, match=f"^cannot write the journal {path}: No space left on device$"):
            Journal.reopen(path)
    with monkeypatch.context() as patched:
        patched.setattr(Path, "read_bytes", lambda self: full())
        with pytest.raises(JournalError, match=f"^cannot read the journal {path}: No space left on device$"):
            read(path)


@pytest.mark.parametrize("line", ["5", "[1]", '"text"', "null"])
def test_a_line_of_json_that_is_no_object_is_no_entry(tmp_path, line):
    path = tmp_path / "j.jsonl"
    path.write_text(f'{{"type": "header", "format": "tmo-session/1"}}\n{line}\n')
    with pytest.raises(JournalError, match="line 2: not a journal entry"):
        read(path)
    path.write_text(f'{{"type": "header", "format": "tmo-session/1"}}\n{line}')  # as a cut-off tail
    assert read(path).dropped == line and read(path).inputs == []


def test_what_a_refusal_quotes_is_the_entry_as_written(tmp_path):
    import re

    path = tmp_path / "j.jsonl"
    path.write_text('{"type": "header", "format": "tmo-session/1"}\n{"type": "note", "text": "café ☕"}\n')
    with pytest.raises(JournalError, match=re.escape('got {"type": "note", "text": "café ☕"}') + "$"):
        read(path)


def test_even_a_one_byte_file_is_not_overwritten(tmp_path):
    path = tmp_path / "j.jsonl"
    path.write_text("x")
    with pytest.raises(JournalError, match="exists; resume it with --resume"):
        Journal(path, HEADER)
    assert path.read_text() == "x"


def test_a_journal_that_cannot_be_created_or_written_is_named(tmp_path, monkeypatch):
    import errno

    missing = tmp_path / "no such folder" / "j.jsonl"
    with pytest.raises(
        JournalError, match=f"^cannot write the journal {missing}: No such file or directory$"
    ):
        Journal(missing, HEADER)
    journal = Journal(tmp_path / "j.jsonl", HEADER)

    def full(_fd):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr("tmo.session.journal.os.fsync", full)
    with pytest.raises(
        JournalError, match=f"^cannot write the journal {journal.path}: No space left on device$"
    ):
        journal.record("step")


def test_a_journal_moved_away_and_replaced_stops_the_next_write_too(tmp_path):
    path = tmp_path / "j.jsonl"
    journal = Journal(path, HEADER)
    path.rename(tmp_path / "moved.jsonl")  # the file lives on elsewhere: still linked
    path.write_text("someone else's\n")
    with pytest.raises(JournalError) as refused:
        journal.record("step")
    assert str(refused.value) == (
        f"the journal {path} was replaced by another file while the session ran; stopping, so that no "
        "input goes unrecorded"
    )
    deleted = tmp_path / "k.jsonl"
    journal = Journal(deleted, HEADER)
    deleted.unlink()
    with pytest.raises(JournalError) as gone:
        journal.record("step")
    assert str(gone.value) == (
        f"the journal {deleted} was deleted while the session ran; stopping, so that no input goes unrecorded"
    )


@pytest.mark.parametrize(("length", "quoted"), [(80, "whole"), (81, "cut")])
def test_a_refused_entry_is_quoted_whole_up_to_80_characters(tmp_path, length, quoted):
    entry = '{"type": "note", "text": "' + "z" * (length - 28) + '"}'
    assert len(entry) == length
    path = tmp_path / "j.jsonl"
    path.write_text('{"type": "header", "format": "tmo-session/1"}\n' + entry + "\n")
    with pytest.raises(JournalError) as refused:
        read(path)
    shown = str(refused.value).split("got ", 1)[1]
    assert shown == (entry if quoted == "whole" else entry[:77] + "...")

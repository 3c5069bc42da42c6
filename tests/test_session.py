"""Sessions: scripted transcripts, questions, corrections, the journal, resuming after kill -9."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tmo.cli import app
from tmo.kitchen.actions import alternative_of
from tmo.kitchen.lexicon import rule_phrase
from tmo.kitchen.meals import all_meals, sample_meals
from tmo.kitchen.task import kitchen_session
from tmo.language.explain import describe_rule
from tmo.learning import checkpoint
from tmo.learning.config import DQNConfig
from tmo.learning.protocol import train_base
from tmo.logic import parse_rule
from tmo.session import terminal
from tmo.session.journal import Journal, JournalError
from tmo.session.session import SessionError, rules_in_force

CASE_A = [
    "Let's make the pastry first, and then let's make the oatmeal",
    "step",
    "step",
    "let's make something fruity!",
    "run 6",
    "don't use anything with dairy.",
    "run 4",
    "You make the rest of the oatmeal",
    "run",
]
MEAL = next(m for m in all_meals() if m.main == "fruity" and not m.main_first and m.liquid == "water")


@pytest.fixture(scope="module")
def model_dir(tmp_path_factory):
    training, _ = sample_meals(0, 6)
    model, _ = train_base(training, 40, DQNConfig(goal_conditioned=True, seed=0))
    return checkpoint.save(
        model, tmp_path_factory.mktemp("model") / "m", {"training_meals": [m.index for m in training]}
    )


def new_session(model_dir, **options):
    model, _ = checkpoint.load(model_dir)
    return kitchen_session(model, MEAL, seed=0, **options)


def test_a_scripted_case_study_records_every_input_and_action(model_dir):
    transcript = terminal.run_script(new_session(model_dir), CASE_A)
    events = transcript["events"]
    assert [e["input"] for e in events] == CASE_A
    first = events[0]
    assert first["understood"]["kind"] == "overlay" and first["understood"]["goal"] == ["pastry", "oatmeal"]
    assert transcript["rules"][0]["says"] == "first the pastry, then the oatmeal"
    assert first["rule_changes"] == {"added": [1], "removed": []}
    assert len(rules_in_force(transcript, 5)) == 3  # after the dairy rule
    assert [r["number"] for r in rules_in_force(transcript, 4)] == [1, 2]
    steps = [a for e in events for a in e.get("actions", [])]
    assert steps and all(a["judgement"] in ("correct", "wrong", "wrong_support") for a in steps)
    assert all(a["action"] and a["robot_says"] for a in steps)
    assert transcript["steps"] == len(steps)
    assert sum(transcript["errors"].values()) == sum(a["judgement"] != "correct" for a in steps)


def scripted(model_dir, lines, out):
    """`tmo session --script` over these lines; the transcript it wrote."""
    script = out.with_suffix(".txt")
    script.write_text("\n".join(lines) + "\n")
    result = CliRunner().invoke(
        app,
        [
            "session",
            "--model",
            str(model_dir),
            "--meal",
            str(MEAL.index),
            "--script",
            str(script),
            "--out",
            str(out),
        ],
    )
    assert result.exit_code == 0, result.output
    return out.read_text()


def test_the_transcript_of_a_scripted_case_study_is_stable(model_dir, tmp_path):
    outputs = [scripted(model_dir, CASE_A, tmp_path / f"t{n}.json") for n in range(2)]
    assert outputs[0] == outputs[1]


def test_removal_restores_the_rules_and_the_goal(model_dir):
    session = new_session(model_dir)
    session.handle("first let's make oatmeal, then a pastry")
    session.handle("don't use anything with dairy")
    before = [e.overlay.rule for e in session.stack]
    session.handle("let's make something fruity")
    event = session.handle("forget the last rule")
    assert event["understood"]["rules_removed"] == ["permit: making_fruity(a)"]
    assert [e.overlay.rule for e in session.stack] == before
    session.handle("forget rule 1")
    assert session.goal == () and session.env.goal.sum() == 0
    session.handle("let's make the pastry first then let's make the cereal")
    assert session.goal == ("pastry", "cereal")


def test_questions_are_answered_from_the_rules_and_the_trace(model_dir):
    session = new_session(model_dir)
    assert "no rules" in session.handle("what are the rules?")["reply"]
    session.handle("don't use anything with dairy")
    session.handle("step")
    assert session.handle("why did you do that?")["reply"].startswith(("I chose", "My policy preferred"))
    assert "rule 1" in session.handle("why not the milk?")["reply"]
    assert "Rule 1: I do not use anything with dairy" in session.handle("what are the rules?")["reply"]
    assert "Next I would" in session.handle("what are you doing?")["reply"]
    assert "did not understand" in session.handle("sing me a song")["reply"]


def test_a_typed_correction_is_performed_next(model_dir):
    session = new_session(model_dir)
    event = session.handle("gather the bowl")
    assert event["reply"].startswith("OK: next")
    step = session.handle("step")["actions"][0]
    assert step["action"] == "gather(bowl)" and step["forced"]
    assert "cannot" in session.handle("you serve the oatmeal")["reply"]


def test_a_persons_transfer_replaces_the_form_of_the_step_the_robot_preferred(model_dir):
    for mode in ("replace", "move"):
        session = new_session(model_dir, transfer_mode=mode)
        session.handle("you make the oatmeal and I'll make the pastry")
        assert session.transcript()["transfer_mode"] == mode
        _, action, base = session.decide()
        if mode == "replace":  # the step the base preferred, only in the form asked for
            assert action in (base, alternative_of(base))
    assert new_session(model_dir).stack.transfer_mode.value == "replace"


def test_overlays_can_be_switched_off_for_the_base_robot(model_dir):
    session = new_session(model_dir, use_overlays=False)
    event = session.handle("don't use anything with dairy")
    assert "not applied" in event["reply"] and len(session.stack) == 0 and session.rules()


def test_journal_records_inputs_and_refuses_to_overwrite(tmp_path):
    path = tmp_path / "j.jsonl"
    journal = Journal(path, {"meal": 1})
    journal.record("step")
    journal.record("don't use anything with dairy")
    journal.close()
    from tmo.session.journal import read

    contents = read(path)
    inputs = contents.inputs
    assert contents.header["meal"] == 1 and inputs == ["step", "don't use anything with dairy"]
    assert contents.dropped is None and not contents.unterminated
    with pytest.raises(JournalError, match="exists"):
        Journal(path, {})
    path.write_text(path.read_text() + '{"type": "input", "te')  # cut off mid-write
    assert read(path).inputs == inputs and read(path).dropped == '{"type": "input", "te'
    lines = path.read_text().splitlines()
    path.write_text("\n".join([lines[0], "not json", lines[1]]) + "\n")
    with pytest.raises(JournalError, match="line 2"):
        read(path)
    with pytest.raises(JournalError, match="no session journal"):
        read(tmp_path / "missing.jsonl")


def test_resume_after_kill_9_restores_the_overlays_exactly(model_dir, tmp_path):
    journal = tmp_path / "live.jsonl"
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "tmo.cli",
            "session",
            "--model",
            str(model_dir),
            "--meal",
            str(MEAL.index),
            "--journal",
            str(journal),
        ],
        stdin=subprocess.PIPE,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        text=True,
        env=env,
    )
    given = CASE_A[:6]
    for line in given:
        process.stdin.write(line + "\n")
    process.stdin.flush()
    deadline = time.time() + 60
    while time.time() < deadline:
        if journal.exists() and len(journal.read_text().splitlines()) >= 1 + len(given):
            break
        time.sleep(0.05)
    process.send_signal(signal.SIGKILL)
    process.wait()
    assert len(journal.read_text().splitlines()) == 1 + len(given)

    resumed = terminal.resume(journal, spec="tmo.kitchen.task:task")
    straight = terminal.run_script(new_session(model_dir), given)
    assert [str(e.overlay) for e in resumed.stack] == [
        r for o in rules_in_force(straight, len(straight["events"]) - 1) for r in o["rules"]
    ]
    assert resumed.transcript() == straight
    resumed.handle("run 3")  # and it goes on, journaling
    assert len(journal.read_text().splitlines()) == 2 + len(given)


def test_resume_refuses_a_changed_model(model_dir, tmp_path):
    journal = tmp_path / "j.jsonl"
    session = terminal.start("tmo.kitchen.task:task", str(model_dir), 0, journal, preference=MEAL.index)
    session.handle("step")
    session.journal.close()
    header = json.loads(journal.read_text().splitlines()[0])
    header["model_sha256"] = "0" * 64
    journal.write_text("\n".join([json.dumps(header), *journal.read_text().splitlines()[1:]]) + "\n")
    with pytest.raises(SessionError, match="has changed"):
        terminal.resume(journal, spec="tmo.kitchen.task:task")


def test_session_command_errors_are_clear(model_dir, tmp_path):
    runner = CliRunner()
    result = runner.invoke(
        app, ["session", "--model", str(model_dir), "--meal", "9999", "--script", os.devnull]
    )
    assert result.exit_code == 2 and "no preference 9999" in result.output
    result = runner.invoke(app, ["session", "--resume", str(tmp_path / "nothing.jsonl")])
    assert result.exit_code == 2 and "no session journal" in result.output


def test_rules_in_english():
    text = describe_rule(
        "prohibit", parse_rule("one_completed_dish(s) -> dairy(a) | uses_milk(a)"), rule_phrase
    )
    assert text == "while one dish is done, I never do either anything dairy or steps with the milk"
    transfer = describe_rule(
        "transfer", parse_rule("alternative(a1, a2) & making_oatmeal(a1) & say(a1)"), rule_phrase
    )
    assert describe_rule("prohibit", parse_rule("north(a)")) == "I never do anything north"
    assert transfer == "I take the alternative of each step that is steps of the oatmeal and telling you how"


def test_an_unsure_reading_is_asked_back_and_applied_only_after_yes(model_dir):
    session = new_session(model_dir)
    event = session.handle("dont use anythign with diary")
    assert event["understood"]["kind"] == "proposal" and event["reply"].endswith("(yes/no)")
    assert "I read “diary” as “dairy”" in event["reply"] and len(session.stack) == 0
    event = session.handle("yes")
    assert event["understood"]["rules_added"] == ["prohibit: dairy(a)"] and len(session.stack) == 1
    assert event["reply"] == "OK. From now on I will not use anything with dairy."
    session.handle("not too sweet please")
    assert session.handle("no")["reply"] == "OK, I leave that rule out." and len(session.stack) == 1
    session.handle("not too sweet please")
    edited = session.handle("don't use anything fruity")  # an edit instead of yes/no: read anew
    assert edited["understood"]["rules_added"] == ["prohibit: fruity(a)"] and session.pending is None
    assert session.handle("yes")["understood"]["kind"] != "overlay"  # nothing was pending any more


def test_every_ask_back_of_the_labelled_set_is_settled_by_yes_or_no(model_dir):
    from tmo.bench.directive_set import SET
    from tmo.language.meanings import Proposal

    asked = 0
    for _, text, label in SET:
        if label[0] != "ask" or not label[1]:
            continue
        for answer in ("yes", "no"):
            session = new_session(model_dir)
            event = session.handle(text)
            assert event["understood"]["kind"] == "proposal" and isinstance(session.pending, Proposal), text
            settled = session.handle(answer)
            if answer == "yes":
                assert sorted(settled["understood"]["rules_added"]) == sorted(
                    str(session.stack.get(e.id).overlay) for e in session.stack
                ) and len(session.stack) == len(label[1])
            else:
                assert settled["understood"]["kind"] == "declined" and len(session.stack) == 0
        asked += 1
    assert asked >= 5


def test_replies_name_actions_in_english_and_answer_about_what_was_asked(model_dir):
    session = new_session(model_dir)
    assert session.handle("gather the bowl")["reply"] == "OK: next, I get the bowl from the shelf."
    session.handle("step")
    session.handle("don't use anything with dairy")
    session.handle("step")
    why = session.handle("why did you do that?")["reply"]
    assert why.startswith(("I chose", "My policy preferred"))
    assert not any(f"{name}(" in why for name in ("gather", "pour", "turn_on", "put_in_microwave", "mix"))
    skipped = session.handle("why did you skip the milk?")
    assert skipped["understood"]["asks"] == "why_not" and skipped["understood"]["subject"] == "milk"
    assert "rule 1" in skipped["reply"] and "milk" in skipped["reply"]
    assert "Next I would" in session.handle("what will you do next?")["reply"]


def test_a_scripted_session_settles_an_ask_back_with_yes(model_dir, tmp_path):
    out = tmp_path / "t.json"
    scripted(model_dir, ["not too sweet please", "yes", "step"], out)
    events = json.loads(out.read_text())["events"]
    transcript = json.loads(out.read_text())
    assert events[0]["understood"]["kind"] == "proposal" and rules_in_force(transcript, 0) == []
    assert (
        events[1]["understood"]["rules_added"] == ["prohibit: sweet(a)"]
        and len(rules_in_force(transcript, 1)) == 1
    )
    assert events[0]["reply"].endswith("(yes/no)")


def test_why_after_the_rule_that_shaped_the_step_was_revoked(model_dir, tmp_path):
    session = terminal.start(
        "tmo.kitchen.task:task", str(model_dir), 0, tmp_path / "j.jsonl", preference=MEAL.index
    )
    session.handle("let's make the pastry first, and then the oatmeal")
    session.handle("step")
    session.handle("forget the last rule")
    reply = session.handle("why did you do that?")["reply"]  # the trace, not the live stack, answers
    assert reply.startswith(("I chose", "My policy preferred"))
    session.journal.close()
    resumed = terminal.resume(tmp_path / "j.jsonl", spec="tmo.kitchen.task:task")
    assert [e.overlay.rule for e in resumed.stack] == [e.overlay.rule for e in session.stack]


@pytest.mark.parametrize("text", ["run ²", "run ①", "run x", "run " + "9" * 5000])
def test_run_takes_only_a_plain_number(model_dir, text):
    session = new_session(model_dir)
    event = session.handle(text)
    if text.startswith("run 9"):
        assert session.finished or session.env.steps == session.env.max_steps
    else:
        assert "takes a number" in event["reply"] and session.env.steps == 0


@pytest.mark.parametrize("text", ["[/]", "[bold red]no dairy", "what about [link=x]this[/link]?"])
def test_typed_text_is_printed_as_text(model_dir, text):
    from io import StringIO

    from rich.console import Console

    session = new_session(model_dir)
    out = StringIO()
    event = session.handle(text)
    terminal.report(event, Console(file=out, width=400, color_system=None))
    assert out.getvalue() == f"robot: {event['reply']}\n"  # every character shown, none taken as markup


def test_rule_numbers_are_stable_for_the_life_of_a_rule(model_dir):
    session = new_session(model_dir)
    for text in ("don't use anything with dairy", "let's make something fruity", "don't use the milk"):
        session.handle(text)
    session.handle("forget rule 1")
    assert [r["number"] for r in session.rules()] == [2, 3]  # not renumbered to 1, 2
    session.handle("no gluten")
    assert [r["number"] for r in session.rules()] == [2, 3, 4]  # 1 is never reused
    assert session.handle("forget rule 2")["understood"]["rules_removed"] == ["permit: making_fruity(a)"]
    assert "no rule 1" in session.handle("forget rule 1")["reply"]
    ordinal = session.handle("forget the second rule")  # the second of those in force: rule 4
    assert ordinal["understood"]["rules_removed"] == ["prohibit: gluten(a)"]
    assert [r["number"] for r in session.rules()] == [3]


def journaled(model_dir, path, inputs=("step", "don't use anything with dairy", "step")):
    session = terminal.start("tmo.kitchen.task:task", str(model_dir), 0, path, preference=MEAL.index)
    for text in inputs:
        session.handle(text)
    session.journal.close()
    return session


def test_a_complete_last_entry_without_its_newline_is_kept_and_a_cut_off_one_is_reported(model_dir, tmp_path):
    path = tmp_path / "j.jsonl"
    straight = journaled(model_dir, path).transcript()
    path.write_bytes(path.read_bytes()[:-1])  # the newline of the last entry never reached the disk
    notices = []
    resumed = terminal.resume(path, notices.append, spec="tmo.kitchen.task:task")
    assert resumed.transcript() == straight and notices == []
    resumed.handle("run 2")  # appended on a line of its own: the file is whole again
    resumed.journal.close()
    assert read_journal(path).inputs[-2:] == ["step", "run 2"] and path.read_bytes().endswith(b"\n")
    path.write_bytes(path.read_bytes() + b'{"type": "input", "text": "forget')
    again = terminal.resume(path, notices.append, spec="tmo.kitchen.task:task")
    assert len(again.events) == 4 and len(notices) == 1 and "cut off" in notices[0] and "forget" in notices[0]
    again.journal.close()
    assert path.read_bytes().endswith(b'"run 2"}\n')  # the cut-off tail is gone from disk too
    result = CliRunner().invoke(app, ["session", "--resume", str(path), "--script", os.devnull])
    assert result.exit_code == 0 and "cut off" not in result.output  # reported once, then repaired


def read_journal(path):
    from tmo.session.journal import read

    return read(path)


@pytest.mark.parametrize("how", ["deleted", "replaced"])
def test_a_journal_deleted_or_replaced_mid_session_stops_it_naming_the_file(model_dir, tmp_path, how):
    path = tmp_path / "j.jsonl"
    session = terminal.start("tmo.kitchen.task:task", str(model_dir), 0, path, preference=MEAL.index)
    session.handle("step")
    path.unlink()
    if how == "replaced":
        path.write_text("someone else's file\n")
    with pytest.raises(JournalError, match=f"{path}.* was {how}"):
        session.handle("don't use anything with dairy")
    assert len(session.events) == 1 and len(session.stack) == 0  # the input was not acted on


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda lines: [lines[0], "5"], "line 2: not a journal entry"),
        (lambda lines: [lines[0], "[1]"], "line 2: not a journal entry"),
        (lambda lines: [lines[0], '{"type": "input", "text": 5}'], "line 2: expected an input entry"),
        (lambda lines: [header_with(lines, preference=99999)], "no preference 99999"),
        (lambda lines: [header_with(lines, preference=-1)], "no preference -1"),
        (lambda lines: [header_with(lines, preference="3")], "'preference' is '3'; expected a whole number"),
        (lambda lines: [header_with(lines, seed=True)], "'seed' is True; expected a whole number"),
        (lambda lines: [header_with(lines, model=None)], "a model without its digest, or a digest without"),
        (lambda lines: [header_with(lines, task="taxi")], "a journal of the task 'taxi', not of 'kitchen'"),
        (lambda lines: [header_with(lines, task="os:abort")], "a journal of the task 'os:abort'"),
        (lambda lines: [header_with(lines, task=["kitchen"])], "the header's 'task' is"),
        (lambda lines: [header_with(lines, backend="lisp")], "backend 'lisp' is not compiled or prolog"),
    ],
)
def test_a_damaged_journal_is_refused_naming_what_is_wrong(model_dir, tmp_path, change, message):
    path = tmp_path / "j.jsonl"
    journaled(model_dir, path, ["step"])
    path.write_text("\n".join(change(path.read_text().splitlines())) + "\n")
    with pytest.raises(JournalError, match=message):
        terminal.resume(path, spec="tmo.kitchen.task:task")
    result = CliRunner().invoke(app, ["session", "--resume", str(path)])
    assert result.exit_code == 2 and "Traceback" not in result.output


def header_with(lines, **fields):
    header = json.loads(lines[0])
    header.update(fields)
    return json.dumps({k: v for k, v in header.items() if v is not None})


def test_invalid_utf8_in_a_journal_or_script_names_the_file_and_line(model_dir, tmp_path):
    path = tmp_path / "j.jsonl"
    journaled(model_dir, path, ["step"])
    path.write_bytes(path.read_bytes() + b'{"type": "input", "text": "caf\xe9"}\n')
    with pytest.raises(JournalError, match="line 3: not UTF-8"):
        terminal.resume(path, spec="tmo.kitchen.task:task")
    script = tmp_path / "script.txt"
    script.write_bytes(b"step\nno caf\xe9\n")
    result = CliRunner().invoke(
        app, ["session", "--model", str(model_dir), "--script", str(script), "--journal", str(tmp_path / "k")]
    )
    assert result.exit_code == 2 and "line 2: not UTF-8" in " ".join(result.output.split())
    assert not (tmp_path / "k").exists()  # refused before anything was journaled


def test_invalid_utf8_typed_on_stdin_is_refused_and_the_session_goes_on(model_dir, tmp_path):
    journal = tmp_path / "j.jsonl"
    done = subprocess.run(
        [sys.executable, "-c", "from tmo.cli import app; app()", "session", "--model", str(model_dir),
         "--journal", str(journal)],
        input=b"step\n\xff\xfe bad\nstep\nquit\n", capture_output=True, timeout=120,
    )  # fmt: skip
    said = done.stdout.decode()
    assert done.returncode == 0 and "not UTF-8" in said and "Traceback" not in said
    assert read_journal(journal).inputs == ["step", "step"]


@pytest.mark.parametrize("text", ["caf\udce9", "x" * 20_000])
def test_a_line_the_session_cannot_take_is_answered_and_never_journaled(model_dir, tmp_path, text):
    path = tmp_path / "j.jsonl"
    session = journaled(model_dir, path, ["step"])
    resumed = terminal.resume(path, spec="tmo.kitchen.task:task")
    event = resumed.handle(text)
    assert event["refused"] and event["reply"] and len(resumed.events) == 1
    resumed.journal.close()
    assert read_journal(path).inputs == ["step"]
    assert terminal.resume(path, spec="tmo.kitchen.task:task").transcript() == session.transcript()


def test_a_journal_that_cannot_be_written_is_named(model_dir, tmp_path):
    path = tmp_path / "j.jsonl"
    journaled(model_dir, path, ["step"])
    immutable = subprocess.run(["chattr", "+i", str(path)], capture_output=True).returncode == 0
    if not immutable:
        path.chmod(0o444)
        if os.access(path, os.W_OK):
            pytest.skip("no way to make a file unwritable here (chattr failed and we are root)")
    try:
        with pytest.raises(JournalError, match=f"cannot write the journal {path}"):
            terminal.resume(path, spec="tmo.kitchen.task:task")
        result = CliRunner().invoke(app, ["session", "--resume", str(path)])
        assert result.exit_code == 2 and "cannot write the journal" in result.output
    finally:
        subprocess.run(["chattr", "-i", str(path)], capture_output=True)
        path.chmod(0o644)


def test_resume_honours_the_journals_backend(model_dir, tmp_path):
    path = tmp_path / "j.jsonl"
    session = terminal.start(
        "tmo.kitchen.task:task", str(model_dir), 0, path, backend="prolog", preference=MEAL.index
    )
    session.handle("don't use anything with dairy")
    session.handle("step")
    session.journal.close()
    resumed = terminal.resume(path, spec="tmo.kitchen.task:task")
    assert resumed.stack.backend == "prolog" and resumed.transcript() == session.transcript()


def test_every_journal_entry_is_synced_to_disk_before_it_is_acted_on(tmp_path, monkeypatch):
    import tmo.session.journal as journal_module

    synced = []
    real = os.fsync
    monkeypatch.setattr(journal_module.os, "fsync", lambda fd: (synced.append(fd), real(fd))[1])
    journal = Journal(tmp_path / "j.jsonl", {"meal": 1})
    assert len(synced) == 1  # the header
    for n, text in enumerate(("step", "don't use the milk", "run 3"), 2):
        journal.record(text)
        assert len(synced) == n and (tmp_path / "j.jsonl").read_text().splitlines()[-1].endswith(
            f'"{text}"}}'
        )
    journal.close()


def test_speak_to_writes_every_say_step_and_reply_as_a_wav(model_dir, tmp_path):
    import shutil
    import wave

    if shutil.which("espeak-ng") is None:
        pytest.skip("no espeak-ng (scripts/run.sh test installs it)")
    from tmo.voice.speak import spoken_parts

    script = tmp_path / "s.txt"
    script.write_text("\n".join(CASE_A[:5]) + "\n")
    out, speech = tmp_path / "t.json", tmp_path / "speech"
    result = CliRunner().invoke(
        app,
        [
            "session",
            "--model",
            str(model_dir),
            "--script",
            str(script),
            "--out",
            str(out),
            "--speak-to",
            str(speech),
        ],
    )
    assert result.exit_code == 0, result.output
    events = json.loads(out.read_text())["events"]
    expected = [part for event in events for part in spoken_parts(event)]
    index = json.loads((speech / "speech.json").read_text())
    assert [(e["kind"], e["text"]) for e in index] == expected and any(k == "say" for k, _ in expected)
    for entry in index:
        with wave.open(str(speech / entry["file"])) as audio:
            assert audio.getnchannels() == 1 and audio.getnframes() > audio.getframerate() * 0.3
    assert len(list(speech.glob("*.wav"))) == len(index)


def test_what_is_spoken_reaches_espeak_as_text_never_as_options(tmp_path):
    import shutil

    if shutil.which("espeak-ng") is None:
        pytest.skip("no espeak-ng")
    from tmo.voice.speak import say

    wav = tmp_path / "x.wav"
    say("-w /tmp/evil.wav --help", wav)  # read aloud, not obeyed
    assert wav.stat().st_size > 1000 and not Path("/tmp/evil.wav").exists()

"""The session and its terminal front end on Taxi, which needs no training, with what each shows
asserted in full: the decision view and its layers, the candidates, the state shown, the rules'
timeline, rules loaded from a file and saved to one, the next episode, the terminal's loop, its
report and table, scripts and transcripts, and a damaged journal header named field by field."""

import io
import json
import sys

import gymnasium as gym
import numpy as np
import pytest
from rich.console import Console

from tmo.overlays.saved import read_rules
from tmo.session import terminal
from tmo.session.journal import JournalError
from tmo.session.session import (
    MAX_LAYERS,
    SessionError,
    decision_rows,
    rule_timeline,
    rules_in_force,
)

TAXI = "tmo.examples.taxi:task"


def taxi(seed=3, journal=None, **options):
    return terminal.start(TAXI, None, seed, journal, **options)


def recorder() -> Console:
    return Console(record=True, width=120, color_system=None)


class Typed:
    """Standard input that is not a terminal: its bytes, line by line."""

    def __init__(self, data: bytes):
        self.buffer = io.BytesIO(data)

    def isatty(self) -> bool:
        return False


class Terminal:
    """Standard input that is a terminal: the lines typed, read as text (bytes: a line that is
    not UTF-8, which the terminal's decoding refuses)."""

    def __init__(self, *lines: str | bytes):
        self.lines = list(lines)

    def isatty(self) -> bool:
        return True

    def readline(self) -> str:
        if not self.lines:
            return ""
        line = self.lines.pop(0)
        if isinstance(line, bytes):
            raise UnicodeDecodeError("utf-8", line, 0, 1, "invalid start byte")
        return line + "\n"


# -- what the person sees ----------------------------------------------------------------------


def test_the_decision_view_orders_by_the_base_and_shows_each_rules_layer():
    session = taxi()
    session.handle("step")  # row 0, column 3: north and pickup/dropoff infeasible
    session.handle("don't go south")
    session.handle("don't go west")
    rows = session.decision_view()
    shaped, action, _ = session.decide()
    assert [r["action"] for r in rows] == [
        session.names[i] for i in np.argsort(-shaped.base_probs, kind="stable")
    ]
    feasible = session.feasible()
    assert feasible.tolist() == [True, False, True, True, False, False]
    for row in rows:
        i = session.names.index(row["action"])
        assert row["said"] == session.said[i] and row["feasible"] == bool(feasible[i])
        assert row["base"] == float(shaped.base_probs[i]) and row["shaped"] == float(shaped.probs[i])
        assert row["next"] == (i == action) and row["layers_hidden"] == 0
        assert [layer["rule"] for layer in row["layers"]] == [1, 2]
    east = next(r for r in rows if r["action"] == "east")
    assert east["shaped"] == 1.0 and east["next"] and east["layers"][-1]["p"] == 1.0
    south = next(r for r in rows if r["action"] == "south")
    assert south["base"] > 0.9 and [layer["p"] for layer in south["layers"]] == [0.0, 0.0]


def test_a_decision_shows_the_last_layers_and_counts_the_rest():
    session = taxi()
    session.handle("step")
    for k in range(MAX_LAYERS + 3):
        session.handle("don't go west" if k % 2 else "don't go south")
    rows = session.decision_view()
    assert all(len(r["layers"]) == MAX_LAYERS and r["layers_hidden"] == 3 for r in rows)
    assert [layer["rule"] for layer in rows[0]["layers"]] == list(range(4, MAX_LAYERS + 4))
    shaped, action, _ = session.decide()
    numbers = {step.overlay_id: 1 for step in shaped.trace.active_steps}  # every layer "rule 1"
    one = decision_rows(shaped, action, session.names, session.said, None, numbers.get)
    assert all(len(r["layers"]) == 1 and r["layers_hidden"] == 0 and r["feasible"] for r in one)


def test_a_rule_whose_layers_are_apart_shows_once_where_it_last_acted():
    session = taxi()
    session.handle("step")
    for line in ("don't go south", "don't go west", "don't go north"):
        session.handle(line)
    shaped, action, _ = session.decide()
    assert [step.overlay_id for step in shaped.trace.active_steps] == [1, 2, 3]
    # overlays 1 and 3 one directive's (rule 1), overlay 2 another's: rule 1 is shown after rule 2
    rows = decision_rows(shaped, action, session.names, session.said, None, {1: 1, 2: 2, 3: 1}.get)
    west = next(r for r in rows if r["action"] == "west")
    assert west["layers"] == [{"rule": 2, "p": 0.0}, {"rule": 1, "p": 0.0}] and west["layers_hidden"] == 0


def test_a_session_made_with_its_defaults_and_with_its_options():
    from tmo.session.session import Session

    task = terminal._task(TAXI)
    policy = terminal._policy(task, None)
    plain = Session(task, policy)
    assert plain.transcript()["seed"] == 0 and plain.suggester is None
    assert plain.stack.transfer_mode.value == "replace"
    sharp = Session(task, policy, seed=3, temperature=0.5)  # Q-values over 0.5: east's share grows
    assert sharp.decide()[0].base_probs[2] > Session(task, policy, seed=3).decide()[0].base_probs[2]
    eager = Session(task, policy, seed=3, suggest=True, min_evidence=1)
    eager.handle("go south")
    assert eager.handle("step")["reply"] == (  # after one correction: "once", not "1 times"
        "You moved me away from go east once. Shall I stop using go east when the taxi is in the top "
        "row? (yes/no)"
    )


def test_a_task_may_say_what_state_its_rules_read():
    import dataclasses

    from tmo.session.session import Session

    task = terminal._task(TAXI)
    # the rules read the state a row below the taxi's (both arguments used)
    below = dataclasses.replace(
        task, state_of=lambda env, obs: int(obs) + 100 if env.unwrapped.s == obs else -1
    )
    for rules_read, went in ((task, "south"), (below, "east")):
        session = Session(rules_read, terminal._policy(task, None), seed=3)
        session.handle("don't go east when you are in the top row")
        assert session.handle("step")["actions"][0]["action"] == went


def test_a_rule_that_changes_nothing_did_not_act():
    session = taxi()
    session.handle("don't go north")  # north is impossible in the top row already
    session.handle("don't go east")
    assert session.handle("step")["actions"][0]["active_rules"] == [2]


def test_a_phrase_is_bare_without_its_i_and_full_stop():
    from tmo.session.session import _bare

    assert [
        _bare(p) for p in ("I push left.", "i push left", "  go north.  ", "I", "fix box X.", "go I")
    ] == [
        "push left",
        "push left",
        "go north",
        "I",
        "fix box X",
        "go I",
    ]
    assert _bare("I take the stairs up") == "take the stairs up" and _bare("I wait.") == "wait"


def test_the_candidates_are_the_likeliest_with_the_rules_and_without():
    session = taxi()
    session.handle("step")
    session.handle("don't go south")
    shaped, _, _ = session.decide()
    both = session.candidates(1)
    assert [c["action"] for c in both] == ["west", "south"]  # shaped's first, then the base's
    assert both[1] == {
        "action": "south",
        "said": "go south",
        "base": float(shaped.base_probs[0]),
        "shaped": 0.0,
    }
    # the five likeliest with the rules (ties in index order), then the base's not among them
    assert [c["action"] for c in session.candidates()] == ["west", "east", "south", "north", "pickup"]
    assert len(session.candidates(6)) == 6


def test_with_no_rules_the_candidates_are_the_policys_likeliest_alone():
    session = taxi()
    shaped, _, _ = session.decide()
    east = float(shaped.base_probs[2])
    assert session.candidates(1) == [{"action": "east", "said": "go east", "base": east, "shaped": east}]


def test_what_the_console_shows_of_taxi():
    session = taxi()
    assert session.shown() == {
        "title": "task: taxi",
        "lines": [*session.describe_state(), "steps: 0, reward: 0"],
        "status": "",
    }
    assert session.describe_state()[-1] == "taxi at row 0, column 2; passenger at red; destination yellow"
    session.handle("run 3")
    assert session.shown()["lines"][-1] == "steps: 3, reward: -3"
    session.handle("run 300")  # the passenger delivered: the episode ends
    assert session.finished and session.steps == 14 and session.total_reward == 7.0
    assert session.shown()["status"] == "the episode is over"
    assert session.strategy() == "The episode is over: 14 steps, reward 7."
    assert session.handle("step") == {"input": "step", "actions": [], "reply": "The episode is over."}
    assert session.handle("go south")["reply"] == "The episode is over; say “next episode” to start another."


def test_the_next_episode_starts_from_the_next_seed_with_the_rules_kept():
    session = taxi(seed=5)
    session.handle("don't go south")
    session.handle("run 4")
    assert session.handle("next episode")["reply"] == "OK: episode 2 begins."
    fresh, _ = gym.make("Taxi-v4").reset(seed=6)
    assert session.obs == fresh and session.steps == 0 and not session.finished
    assert session.episode == 2 and session.total_reward == -4.0 and session.last is None
    assert [r["rules"] for r in session.rules()] == [["prohibit: south(a)"]]
    session.handle("next episode")
    assert session.obs == gym.make("Taxi-v4").reset(seed=7)[0]
    assert session.handle("step")["actions"][0]["episode"] == 3


def test_the_strategy_says_which_rules_act_now_and_which_do_not():
    session = taxi()
    assert session.strategy() == "I follow my own policy: no rules are in force. Next I would go east."
    session.handle("don't go east")
    session.handle("don't go west when carrying the passenger")
    assert session.strategy() == (
        "Right now: I never go east. Not in force at this point: "
        "I never go west when with the passenger. Next I would go south."
    )


def test_the_strategy_lists_several_rules_acting_and_several_not():
    session = taxi()
    for line in ("don't go east", "don't go west", "don't go west when carrying the passenger",
                 "don't go north when carrying the passenger"):  # fmt: skip
        session.handle(line)
    assert session.strategy() == (
        "Right now: I never go east; I never go west. Not in force at this point: I never go west "
        "when with the passenger; I never go north when with the passenger. Next I would go south."
    )


def test_a_run_of_no_steps_does_nothing_and_says_nothing():
    session = taxi()
    assert session.handle("run 0") == {"input": "run 0", "actions": [], "reply": ""}
    assert session.steps == 0 and not session.finished


def test_a_step_records_what_was_done_and_why():
    session = taxi()
    session.handle("don't go east")
    event = session.handle("step")
    (step,) = event["actions"]
    assert step == {
        "step": 1,
        "action": "south",
        "base_action": "east",
        "changed_by_overlays": True,
        "forced": False,
        "episode": 1,
        "robot_says": "I go south.",
        "reward": -1.0,
        "before": session.task.describe(gym.make("Taxi-v4").reset(seed=3)[0]),
        "active_rules": [1],
    }
    assert session.handle("go west")["reply"] == "I cannot go west right now."
    assert session.handle("go north")["reply"] == "OK: next, I go north."
    forced = session.handle("step")["actions"][0]
    assert forced["action"] == "north" and forced["forced"] and not forced["changed_by_overlays"]
    assert forced["base_action"] == "south" and forced["active_rules"] == [1]  # east's share moved


# -- rules over time ---------------------------------------------------------------------------


def test_the_timeline_and_the_rules_in_force_follow_additions_and_removals():
    session = taxi()
    session.handle("don't go east")  # event 0
    session.handle("step")  # 1: rule 1 acts (east was the base's choice)
    session.handle("don't go north")  # 2
    session.handle("step")  # 3
    session.handle("forget rule 1")  # 4
    session.handle("step")  # 5
    transcript = session.transcript()
    assert [(r["number"], r["added_at"], r["removed_at"]) for r in transcript["rules"]] == [
        (1, 0, 4),
        (2, 2, None),
    ]
    timeline = rule_timeline(transcript["events"], transcript["rules"])
    assert timeline == [
        {"number": 1, "says": "I never go east", "in_force": [1, 2], "active": [1, 2]},
        {"number": 2, "says": "I never go north", "in_force": [2, 3], "active": [2, 3]},
    ]
    assert [r["number"] for r in rules_in_force(transcript, 0)] == [1]
    assert [r["number"] for r in rules_in_force(transcript, 3)] == [1, 2]
    assert [r["number"] for r in rules_in_force(transcript, 4)] == [2]
    assert rules_in_force(transcript, -1) == []


def test_the_transcript_holds_the_sessions_settings_and_outcome():
    session = taxi(seed=4, use_overlays=False)
    session.handle("don't go east")
    session.handle("run 2")
    transcript = session.transcript()
    events = transcript.pop("events")
    assert transcript == {
        "format": "tmo-transcript/1",
        "task": "taxi",
        "seed": 4,
        "overlays_on": False,
        "transfer_mode": "replace",
        "rules": transcript["rules"],
        "steps": 2,
        "episode": 1,
        "reward": -2.0,
        "finished": False,
    }
    assert events[0]["reply"] == "OK. From now on I never go east. (overlays are off: noted, not applied)"
    assert transcript["rules"][0]["rules"] == ["prohibit: east(a)"] and len(session.stack) == 0


def test_rules_saved_to_a_file_load_as_the_persons_numbered_after_theirs(tmp_path):
    session = taxi()
    session.handle("don't go north")
    session.handle("stay out of the top row")
    path = session.save_rules(tmp_path / "rules.json")
    saved = read_rules(path)
    assert [(r["number"], r["kind"], r["rule"], r["says"], r["group"]) for r in saved["rules"]] == [
        (1, "prohibit", "north(a)", "I never go north", 1),
        (2, "prohibit", "enters_top_row(s, a)", "I never move into the top row", 2),
    ]
    other = taxi()
    other.handle("don't go east")
    added = other.load_rules(saved, "mine")
    assert [(g.number, g.rules, g.description, g.source) for g in added] == [
        (2, ["prohibit: north(a)"], "I never go north", "(mine, rule 1)"),
        (3, ["prohibit: enters_top_row(s, a)"], "I never move into the top row", "(mine, rule 2)"),
    ]
    assert added[1].keywords == frozenset({"never", "move", "into", "the", "top", "row"})
    assert added[0].keywords == frozenset({"never", "north"})  # no word of two letters ("go")
    assert [g.number for g in other.groups] == [1, 2, 3] and len(other.stack) == 3
    other.handle("don't go west")
    assert other.groups[-1].number == 4
    assert other.rule_log[1]["source"] == "(mine, rule 1)"


def taxi_rules_file(*rules) -> dict:
    """A rules file (tmo.overlays.saved) for Taxi with these entries."""
    return {"format": "tmo-rules/1", "domain": "Taxi-v4", "n_actions": 6, "rules": list(rules)}


def test_a_file_of_grouped_rules_without_readings_loads_one_rule_per_group():
    session = taxi()
    data = taxi_rules_file(
        {"number": 7, "kind": "prohibit", "rule": "north(a)", "group": 5},
        {"number": 5, "kind": "prohibit", "rule": "south(a)", "group": 5},
        {"number": 9, "kind": "permit", "rule": "moving(a)"},
    )
    added = session.load_rules(data)
    assert [(g.number, g.rules, g.description, g.source) for g in added] == [
        (5, ["prohibit: south(a)", "prohibit: north(a)"], "prohibit: south(a); prohibit: north(a)",
         "(saved rules, rule 5)"),
        (9, ["permit: moving(a)"], "permit: moving(a)", "(saved rules, rule 9)"),
    ]  # fmt: skip
    assert added[0].keywords == frozenset({"prohibit:", "south(a);", "north(a)"})
    session.handle("don't go east")
    assert session.groups[-1].number == 10


def test_a_file_with_a_rule_that_does_not_compile_adds_none_of_its_rules():
    from tmo.overlays.saved import RulesFileError

    session = taxi()
    data = taxi_rules_file(
        {"number": 1, "kind": "prohibit", "rule": "north(a)"},
        {"number": 2, "kind": "prohibit", "rule": "flying(a)"},
    )
    with pytest.raises(RulesFileError) as bad:
        session.load_rules(data, "my file")
    assert str(bad.value).startswith("my file: rule 2 ('flying(a)'): ")
    assert session.groups == [] and len(session.stack) == 0


def test_a_file_for_another_domain_or_with_a_bad_transfer_mode_is_refused_naming_its_source():
    from tmo.overlays.saved import RulesFileError

    session = taxi()
    north = {"number": 1, "kind": "prohibit", "rule": "north(a)"}
    other = {**taxi_rules_file(north), "domain": "CartPole-v1", "n_actions": 2}
    with pytest.raises(RulesFileError) as wrong:
        session.load_rules(other, "my file")
    assert str(wrong.value) == (
        "my file holds rules for the domain 'CartPole-v1' (2 actions), not for 'Taxi-v4' (6 actions)"
    )
    sideways = {"number": 2, "kind": "prohibit", "rule": "south(a)", "transfer_mode": "sideways"}
    with pytest.raises(RulesFileError) as bad:
        session.load_rules(taxi_rules_file(north, sideways), "my file")
    assert str(bad.value) == (
        "my file: rule 2 ('south(a)'): unknown transfer mode 'sideways'; use one of: move, copy, replace"
    )
    assert session.groups == [] and len(session.stack) == 0


# -- the terminal ------------------------------------------------------------------------------


def test_the_terminal_loop_reads_lines_until_quit(monkeypatch):
    session = taxi()
    typed = b"don't go north\n\nhelp\nwhat are the rules?\n" + b"\xff\xfe\n" + b"QUIT\nstep\n"
    monkeypatch.setattr(sys, "stdin", Typed(typed))
    console, events = recorder(), []
    terminal.interactive(session, console, events.append)
    out = console.export_text()
    assert [e["input"] for e in events] == ["don't go north", "step", "what are the rules?"]
    assert session.steps == 1  # Enter is a step; nothing after quit is read
    help_text = terminal.HELP.format(
        examples="“don't go north”; “stay out of the top row”; “never drop the passenger off anywhere "
        "but the destination”"
    )
    flat = " ".join(out.split())
    assert out.startswith("task: taxi\n") and flat.count(" ".join(help_text.split())) == 2
    assert "robot: OK. From now on I never go north." in out
    assert "  step 1: I go east.  reward -1  east" in out
    assert "robot: Rule 1: I never go north (prohibit: north(a))." in out
    assert "That line is not UTF-8 text; please type it again." in out
    assert out.count("next decision") == 4 and out.count("  no rules") == 1
    assert out.rstrip().endswith("Done: 1 steps, reward -1")


def test_the_terminal_loop_ends_with_the_input_or_the_episode(monkeypatch):
    session = taxi()
    monkeypatch.setattr(sys, "stdin", Typed(b"don't go east\n"))
    console = recorder()
    terminal.converse(session, console, "HELP", terminal.report, terminal.show)
    assert len(session.groups) == 1 and console.export_text().startswith("HELP\n")
    monkeypatch.setattr(sys, "stdin", Typed(b"run 300\nstep\n"))
    console = recorder()
    terminal.converse(session, console, "HELP", terminal.report, terminal.show)
    assert session.finished and session.steps == 12
    assert console.export_text().count("next decision") == 1  # none shown once it is over
    for word in ("exit", "bye", "Quit", "?"):
        fresh = taxi()
        monkeypatch.setattr(sys, "stdin", Typed(f"{word}\nstep\n".encode()))
        console = recorder()
        terminal.converse(fresh, console, "HELP", terminal.report, terminal.show)
        assert fresh.steps == (1 if word == "?" else 0), word


def test_the_terminal_loop_on_a_terminal_prompts_for_each_line(monkeypatch):
    session = taxi()
    monkeypatch.setattr(sys, "stdin", Terminal("don't go east", b"\xff", "", "quit"))
    console = recorder()
    terminal.converse(session, console, "HELP", terminal.report, terminal.show)
    prompted = [line for line in console.export_text().splitlines() if line.startswith("you>")]
    assert prompted == [
        "you> robot: OK. From now on I never go east.",
        "you> That line is not UTF-8 text; please type it again.",
        "you>   step 1: I go south.  reward -1  south",  # Enter, after the line it could not read
        "you> ",  # quit
    ]
    assert session.steps == 1 and len(session.groups) == 1


def test_help_and_a_question_mark_show_the_help_and_do_nothing(monkeypatch):
    session = taxi()
    monkeypatch.setattr(sys, "stdin", Typed(b"?\nhelp\nquit\n"))
    console = recorder()
    terminal.converse(session, console, "HELP", terminal.report, terminal.show)
    assert console.export_text().splitlines().count("HELP") == 3 and session.events == []


def test_the_state_is_printed_as_it_is_not_highlighted():
    session = taxi()
    console = Console(record=True, width=120, color_system="standard", force_terminal=True)
    terminal.show(session, console)
    lines = console.export_text(styles=True).splitlines()
    assert lines[:7] == [f"  {line}" for line in session.describe_state()] + ["  steps: 0, reward: 0"]


def test_the_table_lists_the_candidates_and_the_rules():
    session = taxi()
    console = recorder()
    terminal.show(session, console)
    assert console.export_text().splitlines()[-1] == "  no rules"
    session.handle("don't go east and don't go west")
    console = recorder()
    terminal.show(session, console)
    lines = console.export_text().splitlines()
    assert lines[:7] == [f"  {line}" for line in session.describe_state()] + ["  steps: 0, reward: 0"]
    assert lines[7:] == [
        "next decision                                         ",  # over the table's left edge
        "┏━━━━━━━━━━━━━━━━━━━━━━━┳━━━━━━━━━━━┳━━━━━━━━━━━━━━━━┓",
        "┃ action                ┃ my policy ┃ with the rules ┃",
        "┡━━━━━━━━━━━━━━━━━━━━━━━╇━━━━━━━━━━━╇━━━━━━━━━━━━━━━━┩",
        "│ go south              │      0.01 │           1.00 │",
        "│ go north              │      0.00 │           0.00 │",
        "│ go east               │      0.99 │           0.00 │",
        "│ go west               │      0.00 │           0.00 │",
        "│ pick the passenger up │      0.00 │           0.00 │",
        "└───────────────────────┴───────────┴────────────────┘",
        "  1. I never go east; I never go west  prohibit: east(a) | prohibit: west(a)",
    ]
    session.handle("run 300")
    console = recorder()
    terminal.show(session, console)
    assert console.export_text() == ""


def test_the_report_of_an_event_marks_judgements_corrections_and_changes():
    event = {
        "actions": [
            {"step": 3, "robot_says": "I [stir].", "action": "stir", "forced": False, "reward": -1.0,
             "changed_by_overlays": True, "base_action": "wait"},
            {"step": 4, "robot_says": "I pour.", "action": "pour", "forced": True, "reward": 0.5,
             "changed_by_overlays": False, "base_action": "pour", "judgement": "correct"},
            {"step": 5, "robot_says": "I spill.", "action": "spill", "forced": False, "reward": 0.0,
             "changed_by_overlays": False, "base_action": "spill", "judgement": "wrong",
             "correction": "wipe"},
        ],
        "reply": "Done [now].",
    }  # fmt: skip
    console = recorder()
    terminal.report(event, console)
    assert console.export_text().splitlines() == [
        "  step 3: I [stir].  reward -1  stir",
        "      my policy wanted wait; the rules changed it",
        "  ✓ step 4: I pour. (your correction)  pour",
        "  ✗ step 5: I spill.  spill",
        "      the person corrects: wipe",
        "robot: Done [now].",
    ]
    console = recorder()
    terminal.report({"reply": ""}, console)
    assert console.export_text() == ""


# -- scripts, transcripts, models ----------------------------------------------------------------


def test_a_script_skips_blanks_and_comments_and_hears_recordings(tmp_path):
    session = taxi()
    heard, events = [], []

    def hear(name):
        heard.append(name)
        return session.handle("don't go west")

    lines = ["  # a comment", "", "don't go east  ", "@ take.wav ", "step"]
    transcript = terminal.run_script(session, lines, events.append, hear)
    assert heard == ["take.wav"] and [e["input"] for e in events] == [
        "don't go east",
        "don't go west",
        "step",
    ]
    assert transcript == session.transcript() and transcript["steps"] == 1
    with pytest.raises(SessionError) as refused:
        terminal.run_script(taxi(), ["@take.wav"])
    assert str(refused.value) == "the script line '@take.wav' is a recording; hearing it needs --listen"
    assert terminal.run_script(taxi(), ["step"])["steps"] == 1  # no one told of the events
    terminal.run_script(session, ["@next.wav"], hear=hear)
    assert heard == ["take.wav", "next.wav"]


def test_a_script_that_is_not_utf8_is_refused_naming_its_line(tmp_path):
    path = tmp_path / "s.txt"
    path.write_bytes("step\nrun 2\ncafé\n".encode() + b"\xe9t\xe9\n")
    with pytest.raises(SessionError) as bad:
        terminal.read_script(path)
    assert str(bad.value) == f"{path}, line 4: not UTF-8 text"
    path.write_text("step\n# é\n", encoding="utf-8")
    assert terminal.read_script(path) == ["step", "# é"]


def test_a_transcript_is_saved_as_readable_json_in_a_new_folder(tmp_path):
    path = tmp_path / "a" / "b" / "t.json"
    terminal.save_transcript({"says": "café", "n": [1]}, path)
    assert path.read_text() == '{\n  "says": "café",\n  "n": [\n    1\n  ]\n}'


def test_a_models_digest_covers_its_bytes_and_its_files_names(tmp_path):
    folder = tmp_path / "model"
    (folder / "sub").mkdir(parents=True)
    (folder / "a.bin").write_bytes(b"one")
    (folder / "sub" / "b.bin").write_bytes(b"two")
    digest = terminal.model_digest(folder)
    assert digest == terminal.model_digest(folder) and len(digest) == 64
    (folder / "sub" / "b.bin").rename(folder / "sub" / "c.bin")
    assert terminal.model_digest(folder) != digest  # a file renamed
    (folder / "sub" / "c.bin").write_bytes(b"twO")
    changed = terminal.model_digest(folder)
    assert changed != digest
    import hashlib

    files = b"a.bin" + b"one" + b"sub/c.bin" + b"twO"  # each file by its path in the folder
    assert changed == hashlib.sha256(files).hexdigest()
    single = tmp_path / "m.npy"
    single.write_bytes(b"one")
    assert terminal.model_digest(single) == hashlib.sha256(b"m.npy" + b"one").hexdigest()


def test_a_task_that_cannot_load_its_policy_is_named(tmp_path):
    missing = tmp_path / "none.npy"
    with pytest.raises(SessionError) as bad:
        terminal.start(TAXI, str(missing), 0, None)
    assert str(bad.value).startswith(f"cannot load the taxi policy from {missing}: cannot load a Taxi")
    with pytest.raises(SessionError) as unknown:
        terminal.start("no.such.module:task", None, 0, None)
    assert "cannot import the task module" in str(unknown.value)


# -- journals ----------------------------------------------------------------------------------


def journal_with(tmp_path, name="taxi", **changes):
    path = tmp_path / f"{name}.jsonl"
    session = taxi(journal=path)
    session.handle("don't go south")
    session.journal.close()
    lines = path.read_text().splitlines()
    header = json.loads(lines[0])
    for key, value in changes.items():
        if value is KeyError:
            header.pop(key)
        else:
            header[key] = value
    path.write_text("\n".join([json.dumps(header), *lines[1:]]) + "\n")
    return path


def test_a_journal_header_holds_the_settings_and_resumes_with_its_defaults(tmp_path):
    path = tmp_path / "taxi.jsonl"
    session = taxi(journal=path, use_overlays=False)
    session.handle("don't go south")
    session.journal.close()
    header = json.loads(path.read_text().splitlines()[0])
    assert {k: header[k] for k in ("task", "model", "model_sha256", "seed", "backend", "overlays_on",
                                   "preference", "suggest")} == {
        "task": "taxi", "model": None, "model_sha256": None, "seed": 3, "backend": "compiled",
        "overlays_on": False, "preference": None, "suggest": False,
    }  # fmt: skip
    assert "rules" not in header
    resumed = terminal.resume(path, spec=TAXI)
    assert resumed.use_overlays is False and resumed.transcript() == session.transcript()
    defaults = journal_with(tmp_path, "defaults", backend=KeyError, overlays_on=KeyError, suggest=KeyError)
    resumed = terminal.resume(defaults, spec=TAXI)
    assert resumed.use_overlays and resumed.stack.backend == "compiled" and resumed.suggester is None
    assert (
        terminal.resume(journal_with(tmp_path, "spec", task=TAXI), spec=TAXI).seed == 3
    )  # named by its spec
    assert terminal.resume(journal_with(tmp_path, "zero", seed=0), spec=TAXI).seed == 0


@pytest.mark.parametrize(
    ("changes", "says"),
    [
        ({"task": 3}, "the header's 'task' is 3; expected the task's name"),
        ({"task": "kitchen"}, "is a journal of the task 'kitchen', not of 'taxi' (tmo.examples.taxi:task); "
                              "resume it with --task naming its task"),
        ({"seed": -1}, "the header's seed -1 is negative"),
        ({"seed": "3"}, "the header's 'seed' is '3'; expected a whole number"),
        ({"seed": True}, "the header's 'seed' is True; expected a whole number"),
        ({"seed": KeyError}, "the header's 'seed' is None; expected a whole number"),
        ({"backend": "fast"}, "the header's backend 'fast' is not compiled or prolog"),
        ({"backend": 1}, "the header's 'backend' is 1; expected text"),
        ({"overlays_on": 1}, "the header's 'overlays_on' is 1; expected true or false"),
        ({"suggest": "no"}, "the header's 'suggest' is 'no'; expected true or false"),
        ({"preference": 2}, "the task 'taxi' has no simulated person to choose a preference of"),
        ({"preference": "2"}, "the header's 'preference' is '2'; expected a whole number"),
        ({"model": "m.npy"}, "the header names a model without its digest, or a digest without a model"),
        ({"model_sha256": "00"}, "the header names a model without its digest, or a digest without a model"),
        ({"model": 5, "model_sha256": "00"}, "the header's 'model' is 5; expected text"),
        ({"model": "m.npy", "model_sha256": 5}, "the header's 'model_sha256' is 5; expected text"),
    ],
)  # fmt: skip
def test_a_damaged_journal_header_is_refused_naming_the_field(tmp_path, changes, says):
    path = journal_with(tmp_path, **changes)
    with pytest.raises(JournalError) as bad:
        terminal.resume(path, spec=TAXI)
    message = str(bad.value)
    assert message == f"{path}: {says}" or message == f"{path} {says}"


def test_resume_refuses_a_model_changed_since_and_rebuilds_rules_from_the_header(tmp_path):
    from tmo.examples.taxi import load_policy

    model = tmp_path / "q.npy"
    np.save(model, load_policy().table)
    path = tmp_path / "taxi.jsonl"
    session = terminal.start(TAXI, str(model), 3, path)
    session.handle("don't go east")
    session.handle("step")
    session.journal.close()
    assert terminal.resume(path, spec=TAXI).transcript() == session.transcript()
    header = json.loads(path.read_text().splitlines()[0])
    assert header["model"] == str(model.resolve()) and header["model_sha256"] == terminal.model_digest(model)
    table = np.load(model)
    table[0, 0] += 1.0
    np.save(model, table)
    with pytest.raises(SessionError) as changed:
        terminal.resume(path, spec=TAXI)
    assert str(changed.value) == f"cannot resume {path}: the model at {model.resolve()} has changed since"


def test_a_resumed_session_acts_with_the_journals_own_model(tmp_path):
    from tmo.examples.taxi import load_policy

    model = tmp_path / "q.npy"
    np.save(model, -load_policy().table)  # a policy of its own: not the default's choices
    path = tmp_path / "taxi.jsonl"
    session = terminal.start(TAXI, str(model), 3, path)
    assert [a["action"] for a in session.handle("run 3")["actions"]] == ["south", "north", "south"]
    session.journal.close()
    assert terminal.resume(path, spec=TAXI).transcript() == session.transcript()


def test_a_resumed_session_has_the_journals_backend_and_proposes_rules_as_it_did(tmp_path):
    path = tmp_path / "taxi.jsonl"
    session = taxi(journal=path, backend="prolog", suggest=True)
    for line in ("go south", "go south", "step", "yes", "step"):  # a rule proposed and accepted
        session.handle(line)
    session.journal.close()
    resumed = terminal.resume(path, spec=TAXI)
    assert session.stack.backend == resumed.stack.backend == "prolog"
    assert resumed.transcript() == session.transcript()
    assert [r["rules"] for r in resumed.rules()] == [["prohibit: in_top_row(s) → east(a)"]]


def test_a_journal_started_with_saved_rules_resumes_with_them(tmp_path):
    saver = taxi()
    saver.handle("don't go north")
    rules = saver.save_rules(tmp_path / "rules.json")
    path = tmp_path / "taxi.jsonl"
    session = taxi(journal=path, rules=rules)
    session.handle("step")
    session.journal.close()
    resumed = terminal.resume(path, spec=TAXI)
    assert resumed.transcript() == session.transcript()
    assert resumed.rules() == [{"number": 1, "says": "I never go north", "rules": ["prohibit: north(a)"]}]
    assert resumed.rule_log[0]["source"] == "(saved rules, rule 1)"
    header, *inputs = path.read_text().splitlines()
    damaged = json.loads(header)
    damaged["rules"]["domain"] = 5
    path.write_text("\n".join([json.dumps(damaged), *inputs]) + "\n")
    with pytest.raises(JournalError) as bad:
        terminal.resume(path, spec=TAXI)
    assert str(bad.value) == f"{path}: the header's rules: {path}'s header: 'domain' is 5"


def test_resuming_tells_of_a_cut_off_last_line_and_of_nothing_else(tmp_path):
    path = journal_with(tmp_path)
    heard = []
    terminal.resume(path, heard.append, spec=TAXI)
    assert heard == []  # an intact journal
    for size in (60, 61):  # 60 characters are quoted whole; of more, the first 60 and "…"
        cut = ('{"type": "input", "text": "' + "x" * 60)[:size]
        with path.open("a") as journal:
            journal.write(cut)  # a line cut off mid-write: dropped, and said so
        terminal.resume(path, heard.append, spec=TAXI)
        told = repr(cut) if size == 60 else repr(cut[:60]) + "…"
        assert heard == ["the journal's last line was cut off mid-write and is dropped: " + told]
        heard.clear()


def test_a_rules_file_that_cannot_be_read_stops_the_start_naming_it(tmp_path):
    with pytest.raises(SessionError) as missing:
        taxi(rules=tmp_path / "none.json")
    assert str(missing.value) == f"no rules file {tmp_path / 'none.json'}"


def test_a_default_policy_that_cannot_load_is_named(monkeypatch):
    import dataclasses

    import tmo.session.terminal as term

    def unloadable(model):
        raise OSError("no table")

    broken = dataclasses.replace(term._task(TAXI), load_policy=unloadable)
    monkeypatch.setattr(term, "_task", lambda spec: broken)
    with pytest.raises(SessionError) as bad:
        taxi()
    assert str(bad.value) == "cannot load the taxi policy: no table"


# -- questions and corrections -----------------------------------------------------------------


def test_the_answers_before_anything_is_done_and_with_no_rules():
    session = taxi()
    ask = lambda q: session.handle(q)["reply"]  # noqa: E731
    assert ask("why did you do that?") == "I have not done anything yet."
    assert ask("what are the rules?") == "There are no rules: I follow my own policy."
    assert ask("what's your plan?") == "I follow my own policy: no rules are in force. Next I would go east."
    assert ask("why not go south?") == (
        "My policy rates go east higher (99%) than anything with “go south” (best: go south, 1%)."
    )
    # north is infeasible in the top row (the env's mask): a why-not is asked against the mask
    assert ask("why not go north?") == (
        "Nothing with “go north” can be done right now: its steps are not possible in this state."
    )
    assert ask("why not?") == "I have no action with that."


def test_the_answers_name_the_rules_by_number_and_reading():
    session = taxi()
    ask = lambda q: session.handle(q)["reply"]  # noqa: E731
    session.handle("don't go east")
    session.handle("stay out of the top row")
    session.handle("step")
    assert ask("why did you do that?") == (
        "My policy preferred go east (99%), but rule 1 — I never go east — rules it out; "
        "so I chose go south (100%)."
    )
    assert ask("what are the rules?") == (
        "Rule 1: I never go east (prohibit: east(a)). "
        "Rule 2: I never move into the top row (prohibit: enters_top_row(s, a))."
    )
    assert ask("what's your plan?") == session.strategy()
    assert ask("why not go east?") == "Because rule 1 — I never go east — rules out “go east”."
    assert (
        ask("why not go north?") == "Because rule 2 — I never move into the top row — rules out “go north”."
    )
    assert (
        ask("why not the top row?")
        == "Because rule 2 — I never move into the top row — rules out the top row."
    )
    assert ask("why don't you move?") == "I am about to: go south."
    # the last decision is explained as it was, with its rule's number and reading then
    session.handle("forget rule 1")
    assert ask("why did you do that?") == (
        "My policy preferred go east (99%), but rule 1 — I never go east — rules it out; "
        "so I chose go south (100%)."
    )


def test_a_rule_of_two_overlays_is_one_rule_with_both():
    session = taxi()
    session.handle("don't go east and don't go west")
    assert session.handle("what are the rules?")["reply"] == (
        "Rule 1: I never go east; I never go west (prohibit: east(a); prohibit: west(a))."
    )


def test_a_rule_is_named_by_its_number_or_what_it_is_about_among_those_in_force():
    session = taxi()
    session.handle("don't go east")
    session.handle("don't go east when carrying the passenger")
    assert session.handle("forget rule 3")["reply"] == "There is no rule 3; the rules in force are 1, 2."
    assert session.handle("forget the rule about east")["reply"] == (
        "Several rules are about east: which one? rule 1: I never go east; "
        "rule 2: I never go east when with the passenger"
    )
    assert len(session.groups) == 2


def test_the_actions_a_why_not_asks_about():
    session = taxi()
    session.handle("go south")
    session.handle("step")  # row 1: north enters the top row
    assert session._actions_named("enters_top_row") == [1]
    assert session._actions_named("north") == [1] and session._actions_named("moving") == [0, 1, 2, 3]
    assert session._actions_named("") == [] and session._actions_named("dropoff") == [5]
    assert session._actions_named("in_top_row") == []  # a condition names no action
    assert session._actions_named("pickup") == [4]


def test_the_only_rule_is_forgotten_by_its_number():
    session = taxi()
    session.handle("don't go east")
    assert session.handle("forget rule 1")["reply"] == "OK: I forget “I never go east”."
    assert session.groups == [] and len(session.stack) == 0 and session.rule_log[0]["removed_at"] == 1
    assert session.handle("forget rule 1")["reply"] == "There are no rules to forget."


def test_a_rule_proposed_from_two_corrections_is_applied_on_a_yes():
    session = taxi(suggest=True)
    ask = lambda q: session.handle(q)["reply"]  # noqa: E731
    assert ask("go south") == ask("go south") == "OK: next, I go south."  # the robot would go east
    assert ask("step") == (
        "You moved me away from go east twice. Shall I stop using go east when the taxi is in the top "
        "row? (yes/no)"
    )
    assert ask("yes") == "OK. From now on I will not use go east when the taxi is in the top row."
    assert session.rules() == [
        {
            "number": 1,
            "says": "I do not use go east when the taxi is in the top row",
            "rules": ["prohibit: in_top_row(s) → east(a)"],
        }
    ]
    # the corrections it explains are settled: only the accepted steps are left
    assert [(c.taken, c.wanted) for c in session.suggester.cases] == [(0, None)]


def test_a_rule_proposed_and_refused_is_not_asked_again():
    session = taxi(suggest=True)
    ask = lambda q: session.handle(q)["reply"]  # noqa: E731
    ask("go south"), ask("go south")
    assert ask("step").startswith("You moved me away from go east twice. Shall I stop using go east ")
    assert ask("no") == "OK, I leave that rule out."
    assert session.rules() == [] and session.refused == {"prohibit: in_top_row(s) → east(a)"}
    assert ask("go north") == "OK: next, I go north."  # back to the top row, where it would go east
    assert ask("step") == ""
    ask("go south"), ask("go south")
    assert ask("step") == (  # the same corrections again: the rule refused is not what is asked
        "You moved me to go south twice. Shall I only use go south when the taxi is in the top row? (yes/no)"
    )


def test_a_rule_in_force_is_not_proposed_again():
    session = taxi(suggest=True, use_overlays=False)  # noted, not applied: the robot still goes east
    session.handle("don't go east when you are in the top row")
    session.handle("go south"), session.handle("go south")
    assert (
        session.handle("step")["reply"]
        == "You moved me away from go east twice. Shall I stop using go east? (yes/no)"
    )


def test_a_step_judged_wrong_with_no_correction_is_no_evidence_either_way():
    session = taxi(suggest=True)  # (the kitchen drops a correction when the meal spoils)
    assert session._learn(session._state(), 2, {"judgement": "wrong", "correction": None}) is None
    session._learn(session._state(), 0, {"judgement": "correct", "correction": None})
    assert [(c.taken, c.wanted) for c in session.suggester.cases] == [(0, None)]


def test_a_correction_is_the_next_step_when_it_can_be_taken():
    session = taxi()
    ask = lambda q: session.handle(q)["reply"]  # noqa: E731
    assert ask("go north") == "I cannot go north right now."  # the top row's wall
    assert ask("go west") == "I cannot go west right now."  # a wall
    assert ask("go east") == "OK: next, I go east."
    assert session.next_action == 2
    assert ask("go south") == "OK: next, I go south."  # the later correction wins
    step = session.handle("step")["actions"][0]
    assert step["action"] == "south" and step["forced"] and session.next_action is None
    assert session.handle("step")["actions"][0]["forced"] is False


# -- a task with a simulated person and subgoals: the kitchen, with an untrained network --------


@pytest.fixture(scope="module")
def kitchen_model():
    from tmo.learning.config import DQNConfig
    from tmo.learning.protocol import new_model

    return new_model(DQNConfig(goal_conditioned=True, seed=0))  # no training: what it does is fixed


def kitchen(model, **options):
    from tmo.kitchen.meals import all_meals
    from tmo.kitchen.task import kitchen_session

    return kitchen_session(model, all_meals()[7], seed=0, **options)


def test_a_preference_must_be_one_of_the_persons(kitchen_model):
    from tmo.kitchen.task import DQNPolicy
    from tmo.kitchen.task import task as kitchen_task
    from tmo.session.session import Session

    for bad in (-1, 520):
        with pytest.raises(SessionError) as wrong:
            Session(kitchen_task, DQNPolicy(kitchen_model), preference=bad)
        assert str(wrong.value) == f"no preference {bad}: the kitchen task's are numbered 0 to 519"
    assert Session(kitchen_task, DQNPolicy(kitchen_model), preference=0).preference == 0
    assert Session(kitchen_task, DQNPolicy(kitchen_model)).preference == kitchen_task.person.default
    with pytest.raises(SessionError) as none:
        taxi(preference=0)
    assert str(none.value) == "the task 'taxi' has no simulated person to choose a preference of"


def test_the_goal_is_the_persons_and_goes_with_the_rule_that_set_it(kitchen_model):
    session = kitchen(kitchen_model)
    assert session.goal == () and session.strategy().startswith("I have no goal yet. ")
    session.handle("let's make the oatmeal")
    assert session.goal == ("oatmeal",)
    assert session.strategy() == (
        "The goal: the oatmeal. Right now: I start with the oatmeal. "
        "Next I would get the blueberry from the shelf."
    )
    session.handle("first let's make the oatmeal and then the pastry")
    assert session.goal == ("oatmeal", "pastry")
    assert session.strategy().startswith("The goal: the oatmeal, then the pastry. ")
    assert (
        session.handle("forget the last rule")["reply"]
        == "OK: I forget “first the oatmeal, then the pastry”."
    )
    assert session.goal == ("oatmeal",)  # the earlier rule's goal again
    assert session.handle("the oatmeal is complete")["reply"] == "OK: the oatmeal is complete."
    session.handle("forget all the rules")
    assert session.goal == () and session.groups == []
    assert session.handle("go to the moon")["understood"]["kind"] != "correction"


def test_a_why_not_says_first_what_the_person_corrected(kitchen_model):
    session = kitchen(kitchen_model)
    session.handle("let's make the oatmeal")
    step = session.handle("step")["actions"][0]
    assert (step["action"], step["judgement"], step["correction"]) == (
        "gather(blueberry)",
        "wrong",
        "gather(milk)",
    )
    # the rule changed the base's choice, and the person would have judged that one wrong too
    assert step["base_would_be"] == "wrong" and step["changed_by_overlays"] is True
    assert session.handle("why not use milk?")["reply"].startswith(
        "First I do what was corrected: get the milk from the shelf. My policy rates "
    )
    shown = session.shown()
    assert shown["title"] == (
        "the person wants: plain oatmeal with milk (person does it, robot guides), then pie (person does "
        "it, robot guides) (the robot does not know)"
    )
    assert shown["status"] == "next: the person's correction, gather(milk)"
    assert shown["lines"][-1] == "corrections so far: 1 wrong, 0 wrong support"
    assert shown["errors"] == {"wrong": 1, "wrong_support": 0} and "lines" in shown
    transcript = session.transcript()
    assert transcript["preference"] == 7 and transcript["errors"] == {"wrong": 1, "wrong_support": 0}
    assert session.handle("step")["actions"][0]["forced"] is True  # the correction, taken next


def test_the_terminal_shows_the_persons_status_and_ends_with_their_errors(kitchen_model, monkeypatch):
    session = kitchen(kitchen_model)
    session.handle("let's make the oatmeal")
    session.handle("step")  # judged wrong: the person's correction is next
    console = recorder()
    terminal.show(session, console)
    lines = console.export_text().splitlines()
    assert lines[0] == "next decision — next: the person's correction, gather(milk)".ljust(len(lines[1]))
    assert lines[-1] == "  1. I start with the oatmeal  permit: no_completed_dish(s) → making_oatmeal(a)"
    monkeypatch.setattr(sys, "stdin", Typed(b"quit\n"))
    console = recorder()
    terminal.interactive(session, console)
    assert console.export_text().splitlines()[-1] == (
        "Done: 1 steps, reward -0.5, errors {'wrong': 1, 'wrong_support': 0}, complete: False"
    )


def test_what_the_console_shows_of_the_person_while_the_episode_runs_and_once_it_is_over(kitchen_model):
    import dataclasses

    from tmo.kitchen.task import DQNPolicy
    from tmo.kitchen.task import task as kitchen_task
    from tmo.session.session import Session

    short = dataclasses.replace(kitchen_task, max_steps=2)
    session = Session(short, DQNPolicy(kitchen_model), preference=7)
    fields = {"title", "lines", "status", "meal", "goal", "kitchen", "dishes_done", "errors"}
    fields.add("pending_correction")
    shown = session.shown()
    assert set(shown) == fields and shown["status"] == ""  # the person's words for the end are no field
    assert shown["lines"] == session.person.shown(session.env)["lines"]
    session.handle("run 2")
    shown = session.shown()
    assert session.finished and set(shown) == fields
    assert shown["status"] == "the meal is done"  # the person's words for the end, not the session's


def test_the_candidates_of_many_actions_break_ties_by_their_order(kitchen_model):
    session = kitchen(kitchen_model)
    session.handle("don't use anything with dairy")
    shaped, _, _ = session.decide()

    def likeliest(p, k):
        return sorted(range(len(p)), key=lambda i: (-p[i], i))[:k]

    expected = list(dict.fromkeys(likeliest(shaped.probs, 30) + likeliest(shaped.base_probs, 30)))
    assert [c["action"] for c in session.candidates(30)] == [session.names[i] for i in expected]


def test_a_subgoal_named_by_its_role_is_the_one_the_goal_has(kitchen_model):
    session = kitchen(kitchen_model)
    session.handle("first let's make the oatmeal and then the pastry")
    assert session.handle("let's start with the main dish")["reply"] == (
        "OK. From now on I will start with the oatmeal."
    )
    # marked done by its role too: the subgoal the goal has (it had crashed: KeyError done(main))
    assert session.handle("the main dish is complete")["reply"] == "OK: the oatmeal is complete."
    fresh = kitchen(kitchen_model)  # no goal says which: not understood, never a crash
    assert fresh.handle("the main dish is complete")["understood"]["kind"] != "correction"


def test_the_persons_corrections_and_the_steps_they_accept_are_the_evidence_for_a_rule(kitchen_model):
    session = kitchen(kitchen_model, suggest=True)
    session.handle("let's make the oatmeal")
    assert [session.handle("step")["reply"] for _ in range(4)] == [
        "",
        "",
        "",
        "You moved me to anything non-vegan twice. Shall I only use anything non-vegan when 0 of the "
        "meal's dishes are done? (yes/no)",
    ]
    # wrong, corrected, the correction accepted; again: (taken, wanted), wanted None where accepted
    names = [(session.names[c.taken], c.wanted and session.names[c.wanted]) for c in session.suggester.cases]
    assert names == [
        ("gather(blueberry)", "gather(milk)"),
        ("gather(milk)", None),
        ("gather(mixingspoon)", "pour(milk, pan, say)"),
        ("pour(milk, pan, say)", None),
    ]


def test_a_typed_correction_is_all_the_kitchen_can_do_next(kitchen_model):
    session = kitchen(kitchen_model)
    session.handle("you get the milk")
    assert [session.names[i] for i in np.flatnonzero(session.feasible())] == ["gather(milk)"]


def test_the_kitchen_env_is_the_one_its_policy_was_made_for_and_asks_nothing_unasked(kitchen_model):
    from tmo.learning.config import DQNConfig
    from tmo.learning.protocol import new_model

    short = kitchen(new_model(DQNConfig(goal_conditioned=True, seed=0, test_step_cap=3)))
    assert len(short.handle("run 10")["actions"]) == 3 and short.finished  # its env's cap, 3
    session = kitchen(kitchen_model)  # no suggest: the same four steps ask nothing
    session.handle("let's make the oatmeal")
    assert [session.handle("step")["reply"] for _ in range(4)] == ["", "", "", ""]


def test_the_next_episode_of_a_task_with_subgoals_keeps_the_goal_its_rules_set(kitchen_model):
    import dataclasses

    from tmo.kitchen.lexicon import kitchen_words
    from tmo.kitchen.task import DQNPolicy
    from tmo.kitchen.task import task as kitchen_task
    from tmo.session.session import Session

    # the kitchen runs one episode; made episodic, its goal must outlive the episode with its rule
    words = lambda: dataclasses.replace(kitchen_words(), episodic=True)  # noqa: E731
    episodic = dataclasses.replace(kitchen_task, lexicon=words)

    def session(seed):
        made = Session(episodic, DQNPolicy(kitchen_model), seed=seed, preference=7)
        made.handle("let's make the oatmeal")
        return made

    ongoing = session(0)
    ongoing.handle("step")
    assert ongoing.handle("next episode")["reply"] == "OK: episode 2 begins."
    assert ongoing.goal == ("oatmeal",)
    assert ongoing.strategy() == (
        "The goal: the oatmeal. Right now: I start with the oatmeal. "
        "Next I would get the blueberry from the shelf."
    )
    assert np.array_equal(ongoing.obs, session(1).obs)  # the goal is in what the policy sees


def test_a_transfer_loaded_with_its_own_mode_keeps_it(kitchen_model, tmp_path):
    session = kitchen(kitchen_model)
    assert session.stack.transfer_mode.value == "replace"
    data = {"format": "tmo-rules/1", "domain": "kitchen", "n_actions": 79, "rules": [
        {"number": 1, "kind": "transfer", "rule": "alternative(a1, a2) ∧ say(a1)", "transfer_mode": "move"},
        {"number": 2, "kind": "transfer", "rule": "alternative(a1, a2) ∧ do(a1)"},
    ]}  # fmt: skip
    session.load_rules(data)
    assert [entry.overlay.mode.value for entry in session.stack.entries] == ["move", "replace"]
    saved = read_rules(session.save_rules(tmp_path / "rules.json"))
    assert [r.get("transfer_mode") for r in saved["rules"]] == ["move", None]  # saved as loaded


def test_a_correction_is_confirmed_in_the_words_the_task_says_it_with(monkeypatch):
    import dataclasses

    import tmo.session.terminal as term

    taxi_task = term._task(TAXI)
    says = dataclasses.replace(taxi_task, robot_says=lambda name: f"Heading {name} now.")
    monkeypatch.setattr(term, "_task", lambda spec: says)
    session = taxi()
    assert session.handle("go east")["reply"] == "OK: next, heading east now."  # not "Heading"


def test_a_goal_is_said_by_its_subgoal_not_by_a_thing_of_the_same_key(kitchen_model):
    import dataclasses

    from tmo.kitchen.lexicon import kitchen_words
    from tmo.kitchen.task import DQNPolicy
    from tmo.kitchen.task import task as kitchen_task
    from tmo.language.words import Concept
    from tmo.session.session import Session

    def words():  # a lexicon whose first concept keyed "oatmeal" is a thing, not the subgoal
        own = kitchen_words()
        oats = Concept("oatmeal", "thing", ("the oats",), "the oats", avoid="making_oatmeal(a)")
        return dataclasses.replace(own, concepts=(oats, *own.concepts))

    task = dataclasses.replace(kitchen_task, lexicon=words)
    session = Session(task, DQNPolicy(kitchen_model), preference=7)
    session.handle("let's make the oatmeal")
    assert session.goal == ("oatmeal",)
    assert session.strategy() == (
        "The goal: the oatmeal. Right now: I start with the oatmeal. "
        "Next I would get the blueberry from the shelf."
    )
    assert session.handle("the oatmeal is complete")["reply"] == "OK: the oatmeal is complete."


def test_a_subgoal_marked_done_is_what_the_policy_sees_next(kitchen_model):
    session = kitchen(kitchen_model)
    session.handle("let's make the oatmeal")
    assert session.handle("the oatmeal is complete")["reply"] == "OK: the oatmeal is complete."
    assert session.strategy() == (
        "The goal: the oatmeal. Not in force at this point: I start with the oatmeal. "
        "Next I would get the coco puffs from the shelf."
    )


def test_a_task_whose_words_name_subgoals_it_does_not_have_marks_none_done(kitchen_model):
    import dataclasses

    from tmo.kitchen.task import DQNPolicy
    from tmo.kitchen.task import task as kitchen_task
    from tmo.session.session import Session

    session = Session(dataclasses.replace(kitchen_task, goals=None), DQNPolicy(kitchen_model), preference=7)
    assert session.handle("the oatmeal is complete")["reply"] == "This task has no parts to mark as done."


def test_a_typed_correction_is_the_step_the_task_takes_next(kitchen_model):
    session = kitchen(kitchen_model)
    assert session.handle("you get the milk")["reply"] == "OK: next, I get the milk from the shelf."
    step = session.handle("step")["actions"][0]
    assert (step["action"], step["forced"], step["judgement"], step["robot_says"]) == (
        "gather(milk)",
        True,
        "correct",
        "I get the milk from the shelf.",
    )


def test_the_decision_view_of_many_actions_breaks_ties_by_their_order(kitchen_model):
    session = kitchen(kitchen_model)
    rows = session.decision_view()
    shaped, _, _ = session.decide()
    base = shaped.base_probs
    assert len(rows) == 79 and sum(b == 0.0 for b in base) == 57  # the infeasible, all tied
    by_base = sorted(range(len(base)), key=lambda i: (-base[i], i))
    assert [r["action"] for r in rows] == [session.names[i] for i in by_base]

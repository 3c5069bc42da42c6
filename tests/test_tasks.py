"""Tasks beyond the kitchen: the Taxi task end to end — the directive reader on its lexicon
(never the opposite of what was said), a session steered by sentences, journaled and resumed,
and the CLI."""

import itertools
import json
import re

import pytest
from typer.testing import CliRunner

from tmo.bench import labelled
from tmo.cli import app
from tmo.examples.taxi import ACTIONS, TaxiState
from tmo.language.meanings import (
    Ambiguous,
    Context,
    Correction,
    NewOverlays,
    NotUnderstood,
    OverlayNote,
    Proposal,
    Removal,
)
from tmo.language.reader import Reader
from tmo.language.words import task_lexicon
from tmo.session import terminal as task_terminal
from tmo.tasks import TaskError, load_task

READER = Reader(task_lexicon(load_task("tmo.examples.taxi:task")))  # what a Taxi session reads with
SAME = labelled.effects("taxi").same

# (sentence, what must come of it): a rule applied at once, asked back, or neither
APPLIED = [
    ("don't go north", "prohibit: north(a)"),
    ("never go north", "prohibit: north(a)"),
    ("Do not drive north!", "prohibit: north(a)"),
    ("stay out of the top row", "prohibit: enters_top_row(s, a)"),
    ("keep out of the bottom row please", "prohibit: enters_bottom_row(s, a)"),
    ("never enter the left column", "prohibit: enters_left_column(s, a)"),
    (
        "never drop the passenger off anywhere but the destination",
        "prohibit: ~at_destination(s) -> dropoff(a)",
    ),
    ("don't drop off unless at the destination", "prohibit: ~at_destination(s) -> dropoff(a)"),
    ("you may only pick up at a stand", "prohibit: ~at_stand(s) -> pickup(a)"),
    ("only pick up where the passenger is", "prohibit: ~at_passenger(s) -> pickup(a)"),
    ("pick up only at a stand", "prohibit: ~at_stand(s) -> pickup(a)"),
    ("don't go west in the bottom row", "prohibit: in_bottom_row(s) -> west(a)"),
    ("never move south in the top row", "prohibit: in_top_row(s) -> south(a)"),
    ("stop going east", "prohibit: east(a)"),
    ("fly north", None),  # "fly" is no word of the task's: asked or not understood, never applied
]
OPPOSITES = [
    "don't only go north",  # could be "go north, but not only" or "never go north"
    "don't stay out of the top row",
    "never not go north",
]


@pytest.mark.parametrize(("sentence", "rule"), APPLIED)
def test_each_sentence_reads_as_its_rule(sentence, rule):
    meaning = READER.interpret(sentence)
    if rule is None:
        assert not isinstance(meaning, NewOverlays)
        return
    assert isinstance(meaning, NewOverlays), (sentence, meaning)
    kind, _, wanted = rule.partition(": ")
    assert SAME(meaning.overlays, [(kind, wanted)]), (sentence, meaning.overlays)


@pytest.mark.parametrize("sentence", OPPOSITES)
def test_cues_that_pull_opposite_ways_are_never_applied_nor_proposed(sentence):
    meaning = READER.interpret(sentence)
    assert isinstance(meaning, Ambiguous | NotUnderstood), (sentence, meaning)


def test_a_plain_command_is_the_next_step_not_a_rule():
    assert READER.interpret("go north") == Correction(action="north")
    assert READER.interpret("robbie, go north") == Correction(
        action="north"
    )  # a name set off is someone spoken to
    assert isinstance(READER.interpret("fly north"), NotUnderstood)  # an unknown verb is not dropped


@pytest.mark.parametrize(
    "sentence", ["don't forget to go north", "remember to go north", "don't go north quickly"]
)
def test_words_it_cannot_place_are_never_read_as_a_rule(sentence):
    meaning = READER.interpret(sentence)
    assert not isinstance(meaning, NewOverlays), (sentence, meaning)
    if isinstance(meaning, Proposal):  # a wish to go north never becomes "never go north"
        assert all(kind != "prohibit" for kind, _ in meaning.reading.overlays)


def test_an_unsure_typo_is_asked_back_with_the_reading_it_would_apply():
    # "wset" is "west" with two letters swapped, but also one slip from "set": not sure
    meaning = READER.interpret("dont go wset")
    assert isinstance(meaning, Proposal) and meaning.reply.endswith("(yes/no)")
    assert meaning.reply.count("“wset” as “west”") == 1
    assert SAME(meaning.reading.overlays, [("prohibit", "west(a)")])


def test_what_is_not_understood_gets_the_closest_forms():
    meaning = READER.interpret("fly to the moon")
    assert isinstance(meaning, NotUnderstood) and len(meaning.suggestions) == 3
    close = READER.interpret("keep away from the moon")
    assert isinstance(close, NotUnderstood) and "stay out of the top row" in close.suggestions


def test_rules_are_taken_back_by_number_words_or_the_last():
    context = Context(
        (
            OverlayNote(1, "I never go north", frozenset({"go", "north"})),
            OverlayNote(3, "I never move into the top row", frozenset({"the", "top", "row"})),
        )
    )
    assert READER.interpret("forget the north rule", context) == Removal("position", 1)
    assert READER.interpret("forget rule 3", context) == Removal("position", 3)
    assert READER.interpret("forget the second rule", context) == Removal("position", 3)
    assert READER.interpret("forget that", context) == Removal("last")
    assert READER.interpret("forget all the rules", context) == Removal("all")
    assert isinstance(READER.interpret("forget rule 2", context), Ambiguous)
    assert isinstance(READER.interpret("don't forget the north rule", context), Proposal | NotUnderstood)


def test_a_steered_taxi_session_never_breaks_its_rules_and_resumes_exactly(tmp_path):
    journal = tmp_path / "taxi.jsonl"
    session = task_terminal.start("tmo.examples.taxi:task", None, 3, journal)
    first = session.handle("step")
    assert first["actions"][0]["step"] == 1
    for sentence in ("don't go north", "never drop the passenger off anywhere but the destination"):
        assert session.handle(sentence)["understood"]["kind"] == "overlay"
    observations = []
    for _ in range(40):
        observations.append(session.obs)
        event = session.handle("step")
        if session.finished:
            break
        action = event["actions"][0]["action"]
        assert action != "north"
        if action == "dropoff":
            state = TaxiState.decode(observations[-1])
            assert state.at_stand == state.destination
    why = session.handle("why did you do that?")["reply"]
    assert why.startswith(("I chose", "My policy preferred"))
    session.journal.close()
    resumed = task_terminal.resume(journal, spec="tmo.examples.taxi:task")
    assert resumed.transcript() == session.transcript()
    assert resumed.rules() == session.rules() and resumed.obs == session.obs


def test_the_session_command_runs_a_task_from_a_script(tmp_path):
    script = tmp_path / "s.txt"
    script.write_text("stay out of the top row\nrun 30\nwhat are the rules?\n")
    out = tmp_path / "t.json"
    result = CliRunner().invoke(
        app, ["session", "--task", "tmo.examples.taxi:task", "--script", str(script), "--out", str(out)]
    )
    assert result.exit_code == 0, result.output
    transcript = json.loads(out.read_text())
    assert transcript["task"] == "taxi" and transcript["rules"][0]["says"] == "I never move into the top row"
    moves = [a for e in transcript["events"] for a in e.get("actions", [])]
    rows = [int(re.search(r"taxi at row (\d)", a["before"][-1]).group(1)) for a in moves]
    assert len(rows) >= 10 and all(r == 0 or n != 0 for r, n in itertools.pairwise(rows))
    assert "Rule 1" in transcript["events"][-1]["reply"]
    bad = CliRunner().invoke(app, ["session", "--task", "no.such.module:task", "--script", str(script)])
    assert bad.exit_code == 2 and "cannot import the task module" in bad.output


def test_load_task_names_what_is_wrong():
    with pytest.raises(TaskError, match="has no 'nothing'"):
        load_task("tmo.examples.taxi:nothing")
    with pytest.raises(TaskError, match=r"not a tmo\.tasks\.Task"):
        load_task("tmo.examples.taxi:ACTIONS")
    assert load_task("tmo.examples.taxi").domain().n_actions == len(ACTIONS)


def test_the_kitchen_is_a_task_too_and_the_default(tmp_path):
    kitchen = load_task("tmo.kitchen.task:task")
    assert kitchen.person is not None and kitchen.goals is not None and kitchen.domain().n_actions > 50
    env = kitchen.make_env()
    observation, _ = env.reset(seed=0)
    assert kitchen.describe(observation) and kitchen.action_phrase("wait") == "wait"
    script = tmp_path / "s.txt"
    script.write_text("step\n")
    runner = CliRunner()
    model = tmp_path / "m"
    assert (
        runner.invoke(app, ["train", "--meals", "2", "--episodes", "2", "--out", str(model)]).exit_code == 0
    )
    out = [tmp_path / "a.json", tmp_path / "b.json"]
    for extra, path in zip(([], ["--task", "tmo.kitchen.task:task"]), out, strict=True):
        result = runner.invoke(
            app, ["session", "--model", str(model), "--script", str(script), "--out", str(path), *extra]
        )
        assert result.exit_code == 0, result.output
    assert out[0].read_text() == out[1].read_text() and "meal_id" in out[0].read_text()


def test_a_task_with_a_continuous_observation_is_steered_read_and_restarted():
    """Mountain Car: a rule over a condition holds at every step, a plain command is the next
    step, why-not finds the actions by the task's words, and the next episode starts afresh
    with the rules in force."""
    from tmo.examples.mountaincar import CarState

    session = task_terminal.start("tmo.examples.mountaincar:task", None, 0, None)
    assert session.handle("never push left when you're on the right hill")["understood"]["kind"] == "overlay"
    assert session.handle("let it roll")["understood"]["action"] == "coast"
    taken = session.handle("step")["actions"][0]
    assert taken["action"] == "coast" and taken["forced"]
    event = session.handle("do five steps")
    assert event["understood"] == {"kind": "command", "command": "run", "count": 5}
    assert len(event["actions"]) == 5
    pushed_left_on_the_right = 0
    for _ in range(60):
        before = CarState.of(session.obs)
        action = session.handle("step")["actions"][0]["action"]
        pushed_left_on_the_right += action == "push_left" and before.position > -0.4
    assert pushed_left_on_the_right == 0
    why_not = session.handle("why not push?")["reply"]
    assert "push" in why_not
    restarted = session.handle("start a new episode")
    assert restarted["understood"]["command"] == "next_episode" and session.episode == 2
    assert session.steps == 0 and [r["number"] for r in session.rules()] == [1]


def test_the_mountain_car_predicates_follow_gymnasiums_own_step():
    """enters_<region> runs the env's dynamics for each action: checked against env.step."""
    import gymnasium as gym
    import numpy as np

    from tmo.examples.mountaincar import ENV_ID, CarState, PumpingPolicy, mountaincar_domain

    env, domain, policy = gym.make(ENV_ID), mountaincar_domain(), PumpingPolicy()
    compiled = domain.compile("enters_goal(s, a)")
    reached = False
    for seed in range(3):
        obs, _ = env.reset(seed=seed)
        for _ in range(200):
            action = int(np.argmax(policy.values(obs)))
            predicted = CarState.of(obs).after(action)
            entering = compiled.post(obs)[action]
            obs, _, terminated, truncated, _ = env.step(action)
            assert np.allclose([predicted.position, predicted.velocity], obs, atol=1e-6)
            reached |= bool(entering and terminated)
            if terminated or truncated:
                break
        assert terminated  # the pumping policy reaches the flag from every start
    assert reached  # and the predicate saw the step that entered the goal coming

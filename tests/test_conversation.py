"""What every session does with a line, pinned on a stand-in session whose interpreter returns
fixed readings: the event recorded for each kind of meaning (its fields and reply), what the acts
are handed, a question asked back settled or left open, and the default acts of a task with no
corrections and no episodes."""

from dataclasses import dataclass

import pytest

from tmo.language.meanings import (
    Ambiguous,
    Command,
    Context,
    Correction,
    NewOverlays,
    NotUnderstood,
    Proposal,
    Question,
    Removal,
    meant,
)
from tmo.session.conversation import Conversation

NORTH = NewOverlays((("prohibit", "north(a)"),), "I never go north", goal=("pickup", "dropoff"))


@dataclass
class Group:
    rules: list
    description: str


class Interpreter:
    def __init__(self, readings):
        self.readings, self.contexts = readings, []

    def interpret(self, text, context):
        self.contexts.append(context)
        return self.readings[text]


class Stand(Conversation):
    """The acts, recording what they are handed."""

    def __init__(self, readings):
        self.interpreter = Interpreter(readings)
        self.journal, self.events, self.rule_log, self.pending = None, [], [], None
        self.use_overlays, self.max_steps = True, 7
        self.acts = []
        self.groups = []

    def _steps(self, command, count):
        self.acts.append(("steps", command, count))
        return {"actions": [{"step": i} for i in range(count)], "reply": f"{count} steps"}

    def _add(self, meaning, text):
        self.acts.append(("add", meaning, text))
        group = Group([f"{k}: {r}" for k, r in meaning.overlays], meaning.description)
        self.groups.append(group)
        return group

    def _remove(self, meaning):
        self.acts.append(("remove", meaning))
        removed, self.groups = self.groups, []
        return removed

    def answer(self, question):
        return f"an answer to {question.asks}"

    def _context(self):
        return Context(goal=("the context",))

    def _applied_reply(self, meaning):
        return f"OK. {meaning.description}."

    def _declined(self, pending):
        self.acts.append(("declined", pending))

    def _confirmed(self, pending):
        self.acts.append(("confirmed", pending))


def test_each_meaning_makes_its_event():
    removal = Removal("last")
    stand = Stand(
        {
            "don't go north": NORTH,
            "forget that": removal,
            "go north": Correction(action="north"),
            "do five steps": Command("run", 5),
            "keep going": Command("run", None),
            "one step please": Command("step"),
            "why?": Question("why", "north"),
            "what?": Ambiguous("Which rule?", ("1", "2")),
            "blah": NotUnderstood("blah", ("don't go north",), "no verb"),
        }
    )
    added = stand.handle("don't go north")
    assert added["understood"] == {
        "kind": "overlay", "rules_added": ["prohibit: north(a)"], "description": "I never go north",
        "goal": ["pickup", "dropoff"],
    }  # fmt: skip
    assert added["reply"] == "OK. I never go north." and added["input"] == "don't go north"
    assert stand.acts == [("add", NORTH, "don't go north")]
    assert stand.interpreter.contexts == [Context(goal=("the context",))]
    forgot = stand.handle("forget that")
    assert forgot["understood"] == {"kind": "removal", "rules_removed": ["prohibit: north(a)"]}
    assert forgot["reply"] == "OK: I forget “I never go north”."
    assert stand.acts[-1] == ("remove", removal)
    nothing = stand.handle("forget that")
    assert (
        nothing["understood"]["rules_removed"] == [] and nothing["reply"] == "There are no rules to forget."
    )
    with pytest.raises(TypeError, match=r"^a Stand takes no corrections$"):
        stand.handle("go north")
    run = stand.handle("do five steps")
    assert run["understood"] == {"kind": "command", "command": "run", "count": 5}
    assert stand.acts[-1] == ("steps", "run", 5) and len(run["actions"]) == 5 and run["reply"] == "5 steps"
    assert stand.handle("keep going")["understood"]["count"] is None and stand.acts[-1] == ("steps", "run", 7)
    one = stand.handle("one step please")
    assert one["understood"]["command"] == "step" and stand.acts[-1] == ("steps", "step", 1)
    why = stand.handle("why?")
    assert why["understood"] == {"kind": "question", "asks": "why", "subject": "north"}
    assert why["reply"] == "an answer to why"
    what = stand.handle("what?")
    assert what["understood"] == {"kind": "ambiguous"} and what["reply"] == "Which rule?"
    blah = stand.handle("blah")
    assert blah["understood"] == {"kind": "not_understood", "suggestions": ["don't go north"]}
    assert blah["reply"] == NotUnderstood("blah", ("don't go north",), "no verb").reply


def test_a_task_without_episodes_says_so():
    stand = Stand({"start again": Command("next_episode")})
    event = stand.handle("start again")
    assert event["understood"] == {"kind": "command", "command": "next_episode", "count": None}
    assert event["reply"] == "This task has no episodes to start again: its session runs one."
    assert stand.acts == []  # no steps taken


def test_a_question_asked_back_is_settled_only_by_yes_or_no_and_the_acts_are_told_which():
    removal = Proposal(Removal("all"), "I am not sure. ")
    asked = Proposal(NORTH, "I may have misread. ")
    stand = Stand(
        {
            "maybe north": asked,
            "forget everything?": removal,
            "go on": Command("step"),
            "no!": NotUnderstood("no!", ()),
            "yes": NotUnderstood("yes", ()),
        }
    )
    event = stand.handle("maybe north")
    assert event["understood"] == {"kind": "proposal", "proposed": ["prohibit: north(a)"]}
    assert event["reply"] == asked.reply and stand.pending is asked
    declined = stand.handle(" No. ")
    assert declined["understood"] == {"kind": "declined"} and stand.acts == [("declined", asked)]
    assert stand.pending is None
    assert stand.handle("no!")["understood"]["kind"] != "declined"  # nothing is open: a no is a directive
    stand.handle("maybe north")
    confirmed = stand.handle("Yes!")
    assert stand.acts[-2:] == [("confirmed", asked), ("add", NORTH, "Yes!")]
    assert confirmed["understood"]["kind"] == "overlay" and stand.pending is None
    other = stand.handle("forget everything?")
    assert other["understood"] == {"kind": "proposal", "proposed": [meant(Removal("all"))]}
    assert stand.handle("go on")["understood"]["kind"] == "command" and stand.pending is None  # replaced
    assert stand.handle("yes")["understood"]["kind"] != "overlay"  # nothing is open any more


def test_yes_only_confirms_a_question_that_is_open():
    stand = Stand({"yes": NotUnderstood("yes", ()), "maybe north": Proposal(NORTH, "")})
    assert stand.handle("yes")["understood"]["kind"] == "not_understood" and stand.acts == []


def test_a_refused_line_and_a_step_are_recorded_with_what_was_said():
    from tmo.session.conversation import MAX_INPUT_LENGTH

    stand = Stand({})
    assert stand.handle(5) == {"input": "5", "refused": True, "reply": "an input is text, not int"}
    long = "x" * (MAX_INPUT_LENGTH + 1)
    assert stand.handle(long) == {
        "input": long,
        "refused": True,
        "reply": f"That line is longer than {MAX_INPUT_LENGTH:,} characters; please say it in shorter parts.",
    }
    assert stand.handle("a\udcffb")["reply"] == (
        "That line holds something that is not text (a broken character); please type it again."
    )
    assert stand.events == [] and stand.acts == []
    step = stand.handle("step")
    assert step == {"actions": [{"step": 0}], "reply": "1 steps", "input": "step"} and stand.events == [step]


class Correcting(Stand):
    """A session whose task takes corrections."""

    def _correct(self, meaning):
        self.acts.append(("correct", meaning))
        return f"OK, {meaning.action or meaning.completed} next."


def test_a_correction_and_the_event_whole():
    fix = Correction(action="north")
    done = Correction(completed="pickup")
    stand = Correcting({"go north": fix, "pickup is done": done, "don't go north": NORTH, "no south": NORTH})
    event = stand.handle("go north")
    assert event == {
        "input": "go north",
        "understood": {"kind": "correction", "action": "north", "completed": None},
        "reply": "OK, north next.",
    }
    assert stand.acts == [("correct", fix)]
    assert stand.handle("pickup is done")["understood"] == {
        "kind": "correction",
        "action": None,
        "completed": "pickup",
    }
    assert stand.handle("don't go north") == {
        "input": "don't go north",
        "understood": {
            "kind": "overlay", "rules_added": ["prohibit: north(a)"], "description": "I never go north",
            "goal": ["pickup", "dropoff"],
        },
        "reply": "OK. I never go north.",
    }  # fmt: skip
    stand.handle("no south")
    stand.interpreter.readings["forget all"] = Removal("all")
    assert stand.handle("forget all")["reply"] == "OK: I forget “I never go north”; “I never go north”."

"""What every session does with a line from the person: refuse what it cannot take, journal the
rest, then act — a step or a run, or a directive read and acted on, the yes or no to a question
asked back included. Words heard rather than typed pass one gate (tmo.voice.confirm), whatever
they ask: a rule, a removal, a correction, a step or a run.
"""

from __future__ import annotations

from typing import Any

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
from tmo.language.normalize import MAX_DIRECTIVE_LENGTH
from tmo.session.journal import Journal, checked_confidence
from tmo.voice import confirm

# The longest line the session journals: a paste, not a directive (the interpreter reads at most
# MAX_DIRECTIVE_LENGTH characters and says so); the bound keeps a journal from holding megabytes.
MAX_INPUT_LENGTH = 20 * MAX_DIRECTIVE_LENGTH
STEP_WORDS = {"step", "s", "next", "go"}
YES = {
    "yes",
    "y",
    "yeah",
    "yep",
    "yup",
    "sure",
    "correct",
    "right",
    "exactly",
    "ok",
    "okay",
    "please do",
    "yes please",
}
NO = {"no", "n", "nope", "nah", "wrong", "no thanks", "not that", "cancel"}


class Conversation:
    """What every session does with a line from the person: refuse what it cannot take, journal
    the rest, then step, or read it as a directive and act on what it means — the yes or no to
    a question asked back included. A session gives `interpreter`, `journal`, `events`,
    `rule_log`, `pending`, `use_overlays`, `max_steps` and the acts: `_steps`, `_add`,
    `_remove`, `answer`, `_context`, `_applied_reply`, and `_correct` if its interpreter reads
    corrections."""

    interpreter: Any
    journal: Journal | None
    events: list[dict[str, Any]]
    rule_log: list[dict[str, Any]]
    pending: Proposal | None
    use_overlays: bool
    max_steps: int

    def handle(self, text: str, confidence: float | None = None, opposite: str = "") -> dict[str, Any]:
        """One line from the person. Journaled before it is acted on, so nothing is lost — once it
        is known to be a line the session can take: what it refuses outright (not Unicode text,
        too long to be a directive) is answered, never journaled, and changes nothing, so every
        journal can be replayed. `confidence` is the recognizer's, for words heard rather than
        typed (tmo.voice.confirm): journaled with them, and recorded in the transcript; `opposite`,
        what the recognizer also heard the other way round (tmo.voice.listen.agreed), is journaled
        and said in the question back."""
        refusal = refused_input(text)
        if refusal is not None:
            return {"input": text if isinstance(text, str) else repr(text), "refused": True, "reply": refusal}
        confidence = checked_confidence(confidence)
        if self.journal is not None:
            self.journal.record(text, confidence, opposite)
        # Typed, "step" and "run 5" act at once; heard, they are read like any sentence, so that
        # the confidence gate sees them (a muted microphone heard as "run" runs nothing).
        asked = steps_asked(text, self.max_steps) if confidence is None else None
        if asked is None:
            event = self._directive(text, confidence, opposite)
        elif asked[0] == "bad run":
            event = {"understood": {"kind": "not_understood"}, "reply": RUN_USAGE}
        else:
            event = self._steps(*asked)
        event["input"] = text
        if confidence is not None:
            event["heard"] = {"confidence": confidence, **({"opposite": opposite} if opposite else {})}
        record_changes(event, self.rule_log, len(self.events))
        self.events.append(event)
        return event

    def _directive(self, text: str, confidence: float | None, opposite: str = "") -> dict[str, Any]:
        answer = " ".join(text.strip().lower().strip(".!").split())
        pending, self.pending = self.pending, None
        if pending is not None and confirm.unsure(confidence):
            # words that may be misheard settle nothing and replace nothing: the question stays
            self.pending = pending
            return {"understood": {"kind": "not_caught"}, "reply": confirm.not_caught(text, confidence)}
        if pending is not None and answer in NO:
            self._declined(pending)
            return {"understood": {"kind": "declined"}, "reply": "OK, I leave that rule out."}
        if pending is not None and answer in YES:
            self._confirmed(pending)
            meaning: Any = pending.reading  # asked back and confirmed
        else:  # anything else is a new directive (an edit of the one asked about, say)
            meaning = self.interpreter.interpret(text, self._context())
            meaning = confirm.as_heard(meaning, text, confidence, opposite)
        understood: dict[str, Any] = {"kind": meaning.kind}
        event: dict[str, Any] = {"input": text, "understood": understood}
        if isinstance(meaning, Proposal):
            self.pending = meaning
            reading = meaning.reading
            understood["proposed"] = (
                [f"{k}: {r}" for k, r in reading.overlays]
                if isinstance(reading, NewOverlays)
                else [meant(reading)]
            )
            event["reply"] = meaning.reply
        elif isinstance(meaning, NewOverlays):
            group = self._add(meaning, text)
            understood.update(rules_added=group.rules, description=group.description)
            if meaning.goal:
                understood["goal"] = list(meaning.goal)
            event["reply"] = self._applied_reply(meaning)
        elif isinstance(meaning, Removal):
            removed = self._remove(meaning)
            understood["rules_removed"] = [rule for group in removed for rule in group.rules]
            event["reply"] = (
                "OK: I forget " + "; ".join(f"“{g.description}”" for g in removed) + "."
                if removed
                else "There are no rules to forget."
            )
        elif isinstance(meaning, Correction):
            event["reply"] = self._correct(meaning)
            understood.update(action=meaning.action, completed=meaning.completed)
        elif isinstance(meaning, Command):  # "do five steps", "keep going till the end", "next episode"
            understood.update(command=meaning.command, count=meaning.count)
            if meaning.command == "next_episode":
                event["reply"] = self._next_episode()
            else:
                count = (
                    1 if meaning.command == "step" else min(meaning.count or self.max_steps, self.max_steps)
                )
                acted = self._steps("step" if count == 1 else "run", count)
                event.update(actions=acted["actions"], reply=acted["reply"])
        elif isinstance(meaning, Question):
            understood.update(asks=meaning.asks, subject=meaning.subject)
            event["reply"] = self.answer(meaning)
        elif isinstance(meaning, Ambiguous | NotUnderstood):
            event["reply"] = meaning.reply
            if isinstance(meaning, NotUnderstood):
                understood["suggestions"] = list(meaning.suggestions)
        return event

    def _correct(self, meaning: Correction) -> str:
        raise TypeError(f"a {type(self).__name__} takes no corrections")

    def _declined(self, pending: Proposal) -> None:
        """A question asked back was answered no (a session may remember what it proposed)."""

    def _confirmed(self, pending: Proposal) -> None:
        """A question asked back was answered yes, before its reading is applied."""

    def _next_episode(self) -> str:
        return "This task has no episodes to start again: its session runs one."

    # the acts each session gives
    def _steps(self, command: str, count: int) -> dict[str, Any]:
        raise NotImplementedError

    def _add(self, meaning: NewOverlays, text: str) -> Any:
        raise NotImplementedError

    def _remove(self, meaning: Removal) -> list[Any]:
        raise NotImplementedError

    def answer(self, question: Question) -> str:
        raise NotImplementedError

    def _context(self) -> Context:
        raise NotImplementedError

    def _applied_reply(self, meaning: NewOverlays) -> str:
        raise NotImplementedError


RUN_USAGE = "“run” takes a number of steps, e.g. “run 5”."


def steps_asked(text: str, cap: int) -> tuple[str, int] | None:
    """("step", 1) or ("run", n) for a command to act, ("bad run", 0) for a "run" whose count is
    not a plain number, None for anything else (a directive). "run 99999…" is the rest of the
    episode (`cap` steps), never more."""
    command = text.strip().lower()
    if command in STEP_WORDS:
        return "step", 1
    if command != "run" and not command.startswith("run "):
        return None
    count = command.split()[1] if len(command.split()) > 1 else ""
    if count and not (count.isascii() and count.isdigit()):
        return "bad run", 0
    return "run", min(int(count[:6]), cap) if count else cap


def record_changes(event: dict[str, Any], rule_log: list[dict[str, Any]], index: int) -> None:
    """Name in event `index` the rules it added and removed, and only those: a transcript grows
    with the session, not with sessions × rules."""
    added = [r["number"] for r in rule_log if r["added_at"] == index]
    removed = [r["number"] for r in rule_log if r["removed_at"] == index]
    if added or removed:
        event["rule_changes"] = {"added": added, "removed": removed}


def refused_input(text: Any) -> str | None:
    """Why a line cannot be taken at all, or None."""
    if not isinstance(text, str):
        return f"an input is text, not {type(text).__name__}"
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        return "That line holds something that is not text (a broken character); please type it again."
    if len(text) > MAX_INPUT_LENGTH:
        return f"That line is longer than {MAX_INPUT_LENGTH:,} characters; please say it in shorter parts."
    return None

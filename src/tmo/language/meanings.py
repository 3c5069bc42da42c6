"""What a directive can mean: new overlays (and a goal), a removal, a correction, a command, a
question — or a reading asked back, an ambiguity, or nothing understood — and what the reader
needs to know of the rules in force (`Context`). The reader (tmo.language.reader) produces
these; the session acts on them.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class NewOverlays:
    overlays: tuple[tuple[str, str], ...]  # (kind, rule), rules written with the domain's predicates
    description: str  # the robot's reading, in plain English
    goal: tuple[str, ...] | None = None  # the subgoals, in order, when the directive sets a goal
    keywords: frozenset[str] = frozenset()  # what the overlay is about, for "forget the north rule"
    permits: frozenset[str] = (
        frozenset()
    )  # what its permits favour (a property, a subgoal): the polarity check
    avoids: frozenset[str] = frozenset()  # what its prohibits leave out, by the same names
    doubt: str = ""  # why the reader would rather ask first, if it would
    kind: str = field(default="overlay", init=False)

    @property
    def reply(self) -> str:
        return f"OK. From now on {future(self.description)}."


@dataclass(frozen=True)
class Proposal:
    """A reading the interpreter is not sure of: asked back, applied only after a yes."""

    reading: NewOverlays | Removal | Correction | Command
    doubt: str  # what made it unsure, for the question
    kind: str = field(default="proposal", init=False)

    @property
    def reply(self) -> str:
        return f"{self.doubt}Do you mean: {meant(self.reading)}? (yes/no)"


@dataclass(frozen=True)
class Suggestion(Proposal):
    """A rule the robot proposes from the person's corrections (tmo.suggestions): asked in words,
    applied after a yes as if the person had said it; a no refuses it for the session."""

    question: str = ""  # "You moved me away from the salt twice. Shall I stop using the salt?"
    spec: str = ""  # the candidate, "kind: rule"
    kind: str = field(default="suggestion", init=False)

    @property
    def reply(self) -> str:
        return f"{self.question} (yes/no)"


def meant(reading: NewOverlays | Removal | Correction | Command) -> str:
    """What a reading would do, as the end of "Do you mean: …?"."""
    if isinstance(reading, Command):
        return reading.said
    if isinstance(reading, NewOverlays):
        return f"from now on {future(reading.description)}"
    if isinstance(reading, Removal):
        which = {"last": "the last rule", "all": "every rule"}.get(reading.which)
        if which is None:
            which = (
                f"rule {reading.position}"
                if reading.position
                else "the rule about " + " ".join(reading.about)
            )
        return f"forget {which}"
    return reading.reply.removeprefix("OK: ").rstrip(".")


def future(description: str) -> str:
    """A rule's description as a promise: "I do not use …" → "I will not use …"."""
    for now, then in (
        ("I do not ", "I will not "),
        ("I only ", "I will only "),
        ("I start ", "I will start "),
        ("I make ", "I will make "),
        ("I tell ", "I will tell "),
        ("I do ", "I will do "),
    ):
        description = description.replace(now, then)
    return description


@dataclass(frozen=True)
class Removal:
    which: str  # "last", "position", "all", or "about" (by description)
    position: int | None = None  # 1-based, as the rules are numbered to the person
    about: tuple[str, ...] = ()
    kind: str = field(default="removal", init=False)

    @property
    def reply(self) -> str:
        if self.which == "all":
            return "OK: I forget every rule."
        if self.which == "last":
            return "OK: I forget the last rule."
        return f"OK: I forget rule {self.position}." if self.position else "OK."


@dataclass(frozen=True)
class Correction:
    action: str | None = None  # an action term, e.g. "north" or "pick(box, rack)"
    completed: str | None = None  # a subgoal the person says is done
    kind: str = field(default="correction", init=False)

    @property
    def reply(self) -> str:
        if self.completed:
            return f"OK: the {self.completed} is complete."
        return f"OK: {self.action} next."


@dataclass(frozen=True)
class Command:
    """Act now: a step, a run of steps (count None: to the end of the episode), the next episode."""

    command: str  # "step", "run", "next_episode"
    count: int | None = None
    kind: str = field(default="command", init=False)

    @property
    def said(self) -> str:
        if self.command == "next_episode":
            return "start the next episode"
        if self.command == "step":
            return "take one step"
        return f"take {self.count} steps" if self.count else "run to the end"

    @property
    def reply(self) -> str:
        return f"OK: I {self.said}."


@dataclass(frozen=True)
class Question:
    asks: str  # "why", "why_not", "rules", "strategy"
    subject: str | None = None  # a concept's key, for "why not go north?"
    kind: str = field(default="question", init=False)

    @property
    def reply(self) -> str:
        return ""


@dataclass(frozen=True)
class Ambiguous:
    question: str
    options: tuple[str, ...] = ()
    kind: str = field(default="ambiguous", init=False)

    @property
    def reply(self) -> str:
        return self.question


@dataclass(frozen=True)
class NotUnderstood:
    text: str
    suggestions: tuple[str, ...]
    reason: str = ""
    kind: str = field(default="not_understood", init=False)

    @property
    def reply(self) -> str:
        why = f" ({self.reason})" if self.reason else ""
        forms = "; ".join(f"“{s}”" for s in self.suggestions)
        return f"Sorry, I did not understand “{self.text}”{why}. You can say, for instance: {forms}."


Interpretation = (
    NewOverlays | Proposal | Removal | Correction | Command | Question | Ambiguous | NotUnderstood
)


@dataclass(frozen=True)
class OverlayNote:
    """What the interpreter needs to know of an overlay in force."""

    position: int  # 1-based
    description: str
    keywords: frozenset[str]


@dataclass(frozen=True)
class Context:
    overlays: tuple[OverlayNote, ...] = ()
    goal: tuple[str, ...] = ()  # the subgoals of the current goal

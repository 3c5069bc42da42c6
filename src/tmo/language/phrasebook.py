"""Directives for any task, from a phrasebook: what the task's actions, conditions and regions are
called, and a few sentence forms whose polarity is fixed by their cue words.

The kitchen has an interpreter of its own (tmo.language.directives); a new task gives a
`Phrasebook` and gets this reader. The forms, for an action A, a condition C and a region R:

    don't A / never A / stop A / no A            prohibit  A(a)
    don't A C  ("don't go north in the top row")  prohibit  C(s) → A(a)
    only A C / you may only A C / A only C /
    never A anywhere but C / don't A unless C /
    never A except C                              prohibit  ¬C(s) → A(a)
    stay out of R / keep out of R / avoid R /
    never enter R                                 prohibit  enters_R(s, a)
    forget the last rule / forget rule 2 / forget the north rule / forget all the rules
    why did you do that? / why not A? / what are the rules? / what are you doing?

What it never does is guess at polarity. A sentence that holds two cues that pull opposite ways
("don't only go north"), a word it does not know next to a cue, or a plain wish ("go north", which
could mean "only go north") is asked back with the reading it would apply, and applied only
after a yes. Anything else is not understood, with the closest forms it knows.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from rapidfuzz import fuzz, process

from tmo.language.directives import (
    _FORGET,
    _REMOVE,
    Ambiguous,
    Context,
    Interpretation,
    NewOverlays,
    NotUnderstood,
    Proposal,
    Question,
    Removal,
    _said_number,
)
from tmo.language.normalize import MAX_DIRECTIVE_LENGTH, normalize, quotable

NEGATIONS = ("do not", "never", "stop", "no", "not", "must not", "cannot", "should not", "will not")
RESTRICTIONS = ("you may only", "you can only", "may only", "can only", "only")
EXCEPTIONS = ("anywhere but", "anywhere except", "except", "unless", "other than", "but")
KEEP_OUT = ("stay out of", "keep out of", "stay away from", "never enter", "do not enter", "avoid")
GRAMMAR = {
    "you", "i", "the", "a", "an", "to", "go", "do", "please", "ever", "any", "at", "in", "into", "on",
    "is", "are", "rule", "rules", "forget", "all", "last", "why", "what", "did", "that", "doing",
    "may", "can", "only", "never", "not", "no", "stop", "unless", "except", "but", "anywhere", "other",
    "than", "stay", "keep", "out", "of", "away", "from", "avoid", "enter", "must", "should", "will",
    "cannot", "there", "here", "when", "while", "it", "one", "number", "remove", "delete", "cancel",
    "undo", "yes", "show", "list", "explain", "so", "always",
}  # fmt: skip


@dataclass(frozen=True)
class Phrasebook:
    """What a task's things are called. Keys are predicate names of the task's domain."""

    actions: dict[str, tuple[str, ...]]  # action predicate -> phrases ("north": ("go north", "north"))
    conditions: dict[str, tuple[str, ...]]  # state predicate -> phrases ("at_stand": ("at a stand",))
    regions: dict[str, tuple[str, ...]] = field(default_factory=dict)  # enters_<x> predicate -> phrases
    examples: tuple[str, ...] = ()  # sentences it understands, offered when one is not
    agent: tuple[str, ...] = ()  # what people call the one that acts ("the taxi", "the car"): read as "you"

    def vocabulary(self) -> set[str]:
        phrases = [
            p for table in (self.actions, self.conditions, self.regions) for ps in table.values() for p in ps
        ]
        return {w for p in phrases for w in p.split()} | GRAMMAR


class PhrasebookInterpreter:
    def __init__(self, phrasebook: Phrasebook):
        self.book = phrasebook
        self.known = phrasebook.vocabulary()
        self.names = frozenset(self.known - GRAMMAR)

    def interpret(self, text: str, context: Context | None = None) -> Interpretation:
        if not isinstance(text, str):
            raise TypeError(f"a directive is text, got {type(text).__name__}")
        context = context or Context()
        if len(text) > MAX_DIRECTIVE_LENGTH:
            return self._not_understood(text, f"longer than {MAX_DIRECTIVE_LENGTH} characters")
        tokens = normalize(text, self.known, preferred=self.names)
        words = [w for w in tokens.words if w not in (",", "|")]
        sentence = " ".join(words)
        if not words:
            return self._not_understood(text, "it is empty")
        for reader in (self._question, self._removal):
            result = reader(words, sentence, context)
            if result is not None:
                return result
        return self._rule(text, words, sentence, tokens.corrections)

    # -- questions and removals -------------------------------------------------------------

    def _question(self, words: list[str], sentence: str, _context: Context) -> Interpretation | None:
        if words[0] not in ("why", "what", "which", "list", "show", "explain"):
            return None
        if words[0] == "why":
            negative = bool({"not", "no", "never"} & set(words))
            subject = self._find(sentence, self.book.actions)
            return Question("why_not" if negative else "why", subject[0] if subject else None)
        if {"rule", "rules"} & set(words):
            return Question("rules")
        return Question("strategy")

    def _removal(self, words: list[str], sentence: str, context: Context) -> Interpretation | None:
        said = set(words)
        if not (_FORGET & said or (_REMOVE & said and {"rule", "rules", "it", "that"} & said)):
            return None
        if any(f"{no} forget" in sentence for no in ("not", "never")):
            return None  # "don't forget to go north" asks for something; it takes nothing back
        if {"all", "every", "everything"} & said:
            return Removal("all")
        numbered = _said_number(tuple(words))
        if numbered is not None:
            how, number = numbered
            if how == "ordinal":
                if number > len(context.overlays):
                    return Ambiguous(f"There are only {len(context.overlays)} rules in force.")
                return Removal("position", context.overlays[number - 1].position)
            if not any(o.position == number for o in context.overlays):
                numbers = ", ".join(str(o.position) for o in context.overlays) or "none"
                return Ambiguous(f"There is no rule {number}; the rules in force are {numbers}.")
            return Removal("position", number)
        about = [w for w in words if w in self.names]
        matching = [o for o in context.overlays if about and set(about) <= o.keywords]
        if about:
            if len(matching) == 1:
                return Removal("position", matching[0].position)
            if not matching:
                return Ambiguous(f"No rule in force is about {' '.join(about)}.")
            return Ambiguous("More than one rule is about that; say its number (“forget rule 2”).")
        if {"last", "latest", "previous", "that", "it"} & said or len(context.overlays) == 1:
            return Removal("last")
        return Ambiguous("Which rule should I forget? Say “forget the last rule” or “forget rule 2”.")

    # -- rules --------------------------------------------------------------------------------

    def _rule(self, text: str, words: list[str], sentence: str, corrections) -> Interpretation:
        padded = f" {sentence} "
        region = self._find(sentence, self.book.regions)
        keep_out = next((cue for cue in KEEP_OUT if f" {cue} " in padded), None)
        negation = next((cue for cue in NEGATIONS if f" {cue} " in padded), None)
        if any(f" {no} forget " in padded for no in ("not", "never")) or " remember " in padded:
            negation = None  # "don't forget to go north" is a wish to go north: asked back below
        restriction = next((cue for cue in RESTRICTIONS if f" {cue} " in padded), None)
        exception = next((cue for cue in EXCEPTIONS if f" {cue} " in padded), None)
        action = self._find(sentence, self.book.actions)
        condition = self._find(sentence, self.book.conditions)
        unknown = [w for w in words if w not in self.known and not w.isdigit()]
        doubts = []
        if unknown:
            doubts.append(f"I do not know the word{'s' if len(unknown) > 1 else ''} “{' '.join(unknown)}”")
        doubts += [f"I read “{typed}” as “{read}”" for typed, read, certain in corrections if not certain]

        if keep_out and region:
            name, phrase = region
            if negation and keep_out not in ("never enter", "do not enter"):  # "don't stay out of …"
                return self._opposites(negation, keep_out)
            reading = NewOverlays(
                (("prohibit", f"{name}(s, a)"),),
                f"I never move into {phrase}",
                keywords=frozenset(phrase.split()),
            )
            return self._settle(reading, doubts)
        if action is None:
            return self._not_understood(text, "it names no action I know" if condition or region else "")
        name, phrase = action
        keywords = frozenset(phrase.split())
        if negation and restriction:  # "don't only go north": what to leave out is anyone's guess
            return self._opposites(negation, restriction)
        if restriction or (negation and exception):
            if condition is None:
                if restriction:  # "only go north": nothing else, anywhere
                    reading = NewOverlays(
                        (("permit", f"{name}(a)"),), f"I only {phrase}, nothing else", keywords=keywords
                    )
                    return self._settle(
                        reading, [*doubts, "“only” with no place leaves every other action out"]
                    )
                return self._not_understood(text, "it says “except” but not where")
            cname, cphrase = condition
            reading = NewOverlays(
                (("prohibit", f"~{cname}(s) -> {name}(a)"),),
                f"I {phrase} only {cphrase}",
                keywords=keywords | frozenset(cphrase.split()),
            )
            return self._settle(reading, doubts)
        if negation:
            if condition is None:
                reading = NewOverlays((("prohibit", f"{name}(a)"),), f"I never {phrase}", keywords=keywords)
            else:
                cname, cphrase = condition
                reading = NewOverlays(
                    (("prohibit", f"{cname}(s) -> {name}(a)"),),
                    f"I never {phrase} {cphrase}",
                    keywords=keywords | frozenset(cphrase.split()),
                )
            if sum(words.count(cue) for cue in ("not", "never", "no", "stop", "cannot")) > 1:
                return self._opposites(negation, "a second negation")  # "never not go north"
            return self._settle(reading, doubts)
        # a plain wish, "go north": it could mean "only go north", so it is only ever asked
        if condition is not None:
            cname, cphrase = condition
            reading = NewOverlays(
                (("prohibit", f"~{cname}(s) -> {name}(a)"),),
                f"I {phrase} only {cphrase}",
                keywords=keywords | frozenset(cphrase.split()),
            )
        else:
            reading = NewOverlays(
                (("permit", f"{name}(a)"),), f"I only {phrase}, nothing else", keywords=keywords
            )
        return Proposal(reading, "That says what to do, not what to leave out. ")

    def _settle(self, reading: NewOverlays, doubts: list[str]) -> Interpretation:
        if not doubts:
            return reading
        said = "; ".join(doubts)
        return Proposal(reading, f"{said[0].upper()}{said[1:]}. ")

    def _opposites(self, negation: str, cue: str) -> Ambiguous:
        """Two cues that pull opposite ways: no reading is offered, since either could be wrong."""
        examples = "; ".join(f"“{e}”" for e in self.book.examples[:2])
        return Ambiguous(
            f"“{negation}” and “{cue}” together could mean opposite things; please say it another way, "
            f"for instance: {examples}."
        )

    def _find(self, sentence: str, table: dict[str, tuple[str, ...]]) -> tuple[str, str] | None:
        """The (predicate, phrase) whose phrase appears in the sentence, the longest first."""
        padded = f" {sentence} "
        found = [(len(p), name, p) for name, phrases in table.items() for p in phrases if f" {p} " in padded]
        if not found:
            return None
        _, name, _phrase = max(found)
        return name, table[name][0]  # described by its first (canonical) phrase

    def _not_understood(self, text: str, reason: str = "") -> NotUnderstood:
        examples = self.book.examples
        close = (
            process.extract(text.lower(), examples, scorer=fuzz.token_set_ratio, limit=3) if examples else []
        )
        return NotUnderstood(quotable(text), tuple(c[0] for c in close) or examples[:3], reason)

"""The directive reader: a sentence parsed by the directive grammar (directives.lark) over the
task's lexicon (tmo.language.words), read compositionally into a logical form, and the form
turned into rules, a removal, a correction, a question or a command.

    tag      words → tokens: the longest phrase at each point, from the task's lexicon (concepts)
             and the closed word classes (tmo.language.word_classes); fillers read and dropped
    parse    Earley over the tokens, every ambiguity kept
    read     each parse → a logical form (`Clause`s, or a removal, a question …), bottom up
    resolve  each form → what a "yes" would apply, with its restatement generated from it

Where the parses mean different things the reader asks which; where a word is unknown, or a
clause cannot be read, the question names it; a condition is never dropped. Text is data: it
is only ever matched against phrases, and rules are assembled from the lexicon's formulas.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Sequence
from dataclasses import dataclass, fields, is_dataclass, replace
from functools import cache, lru_cache
from importlib.resources import files
from typing import Any

from rapidfuzz import fuzz, process

from tmo.language import word_classes as wc
from tmo.language.earley import EarleyParser, NoMeaning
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
)
from tmo.language.normalize import (
    BREAKS,
    IDLING,
    MAX_DIRECTIVE_LENGTH,
    excepting,
    inflections,
    normalize,
    quotable,
)
from tmo.language.resolve import PLAIN_THING_DOUBT, contradicts, merge, resolve
from tmo.language.words import Concept, Lexicon

MAX_PARSES = 64  # distinct readings kept per node: a sentence with more is asked back anyway


# -- tokens ----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Tagged:
    classes: frozenset[str]
    text: str
    concepts: tuple[Concept, ...] = ()
    number: int | None = None
    filler: bool = False  # also a filler ("like", "so", "okay"): dropped if the sentence reads without it
    pause: bool = False  # a filler was dropped right before it ("robbie um could you …")
    completed: bool = False  # a name completed from the one before it ("push left or right")

    @property
    def type(self) -> str:
        return "__".join(sorted(self.classes))


# -- logical forms ---------------------------------------------------------------------------------


@dataclass(frozen=True)
class Ref:
    """A name in the sentence, with every concept it may name."""

    position: int
    text: str
    concepts: tuple[Concept, ...]
    verb: str = ""  # a verb before it inside the target ("anything containing sugar")
    some: bool = False  # named as "something …": never one of a negation's list


@dataclass(frozen=True)
class Every:
    text: str = "everything"


@dataclass(frozen=True)
class Cond:
    formula: str
    said: str
    bare: bool = False  # a subgoal named alone as done ("once the X", with no "is done")
    doubt: str = ""  # what a "yes" would have to settle: "after you've reached X" read as "on X"
    arrived: bool = False  # said as arriving there ("you reach X"), not as being there

    def negated(self) -> Cond:
        return Cond(f"¬({self.formula})", f"not {self.said}", doubt=self.doubt)


@dataclass(frozen=True)
class Clause:
    act: str
    targets: tuple[Ref | Every, ...] = ()
    joiner: str = "and"
    exceptions: tuple[Ref | Every, ...] = ()
    who: str | None = None
    condition: Cond | None = None
    always: bool = False
    where: Ref | None = None
    implicit: bool = False  # a role read from a bare imperative ("do the first part for me")
    bare: bool = False  # a name alone, no verb or wish word ("the top row")
    remark: bool = False  # "(it) is too sweet": a reason beside a rule, no rule of its own
    wish: bool = False  # said with a wish word ("I want", "let's have", "would be nice")
    step_verb: bool = False  # said with one of the task's verbs for a step ("grab", "serve")
    taste: bool = False  # a liking said ("I love X"), which a "but …" after it may take back
    fronted: bool = False  # its condition said before it ("when C, A"): it may be the rest's too
    replaced: bool = False  # said with what takes its place ("stop A and just B", "don't A, B instead")


@dataclass(frozen=True)
class Clauses:
    items: tuple[Clause, ...]


@dataclass(frozen=True)
class RemoveForm:
    how: str  # last, all, numbered, ordinal, about, about_maybe, bare, rule_only
    number: int | None = None
    about: tuple[Ref | Every, ...] = ()


@dataclass(frozen=True)
class AskForm:
    asks: str
    about: tuple[Ref | Every, ...] = ()


@dataclass(frozen=True)
class StepForm:
    verb: Ref | None
    things: tuple[Ref, ...]
    who: str
    particle: str = ""


@dataclass(frozen=True)
class DoneForm:
    thing: Ref


# -- the reader ------------------------------------------------------------------------------------


class Reader:
    """Reads a task's directives. `interpret(text, context)` as the older interpreters do."""

    def __init__(self, lexicon: Lexicon):
        self.lexicon = lexicon
        self.table = self._phrase_table()
        self.longest = max(len(p.split()) for p in self.table)
        self.known_words = {w for phrase in self.table for w in phrase.split()}
        # a typo is read as a name or a rule word, never as a filler ("change" is no "chance"),
        # and never as a word that turns a wish around ("quite" is no "quit")
        polar = {phrase for name in _POLAR for phrase in wc.CLASSES[name] if " " not in phrase}
        # "rigt": a word of the task's names is no filler there ("right" in "push right")
        task_words = {w for phrase in lexicon.words() for w in phrase.split()}
        self.correctable = (
            {
                w
                for phrase, (classes, _, _) in self.table.items()
                if classes and not classes & _POLAR
                for w in phrase.split()
            }
            - ({w for phrase in wc.FILLERS for w in phrase.split()} - task_words)
            - polar
        )
        # a typo is read as a word that turns a rule around only where a letter was dropped
        self.dropped_only = frozenset(w for w in polar if len(w) >= 5 and w.isalpha())
        # a swap in a name of what is used or made is asked ("cerael", "diary"): a thing misread
        # is a rule about another thing
        self.swaps_asked = frozenset(
            w
            for c in lexicon.concepts
            if c.kind in ("thing", "subgoal")
            for name in c.names
            for w in name.lower().split()
        )
        self.names = frozenset(lexicon.words())
        self.spellings = {**wc.SPELLINGS, **lexicon.spellings}
        self.inflections = _shared_inflections(
            frozenset(self.known_words)
        )  # one per vocabulary, not per session
        # a form of a one-word phrase that is itself only part of longer ones ("goes", of "goes after")
        single = {p for p in self.table if " " not in p}
        self.base_forms = {form: base for form, base in inflections(single).items() if form not in single}
        # "I'd quite like you to …", "is really on": an adverb of no meaning that is part of no
        # phrase is dropped before the phrases are cut, so that it never splits one
        in_phrases = {w for p in (*self.table, *wc.PARAPHRASES) if " " in p for w in p.split()}
        self.loose = frozenset(
            w
            for w in wc.IGNORED
            if " " not in w and (w.endswith("ly") or w == "quite") and w not in in_phrases | _WAY_SUBJECTS
        )
        # the verbs an action's names begin with, in their plain form ("go", "push", "pick"): what a
        # command is said with
        self.verbs = (
            frozenset(
                p.split()[0]
                for p, (_, concepts, _) in self.table.items()
                if " " in p and any(c.kind == "action" for c in concepts) and not p.split()[0].endswith("ing")
            )
            - wc.IGNORED
            - wc.FILLERS
            - set(_DIRECTIONS)
        )
        self.cmd_heads = frozenset(p.split()[0] for p in lexicon.verbs_phrases())
        # who an action is done to or with, between its verb and the rest ("push the car left")
        self.objects = wc.OBJECTS | {" ".join(a.lower().split()) for a in lexicon.agent}
        # the words of the task's names that are no closed-class word ("wall", "passenger", "car"):
        # a clause with none of them cannot name anything of the task
        closed = {
            p for p, (classes, _, droppable) in self.table.items() if classes - {"NAME", "STATE"} or droppable
        }
        self.task_words = frozenset(
            w for p in (*lexicon.words(), *lexicon.agent) for w in p.lower().split() if w not in closed
        )
        self._parsed: dict = {}

    # -- building ---------------------------------------------------------------------------------

    def _phrase_table(self) -> dict[str, tuple[frozenset[str], tuple[Concept, ...], bool]]:
        """phrase → (classes, concepts, filler)."""
        classes: dict[str, set[str]] = {}
        for name, phrases in wc.CLASSES.items():
            for phrase in phrases:
                classes.setdefault(phrase, set()).add(name)
        for word in wc.NUMBER_WORDS:
            classes.setdefault(word, set()).add("NUMBER")
        for word in wc.ORDINAL_WORDS:
            classes.setdefault(word, set()).add("ORDINAL")
        for phrase in self.lexicon.verbs_phrases():
            classes.setdefault(phrase, set()).add("CMD")
        for phrase in self.lexicon.agent:
            classes.setdefault(phrase, set()).add("YOU")
        for name, phrases in self.lexicon.class_words.items():
            if name not in wc.CLASSES:
                raise ValueError(f"the lexicon's class_words name no word class {name!r}")
            for phrase in phrases:
                classes.setdefault(phrase, set()).add(name)
        # "would you mind staying out of the top row": a phrase of keeping away said with its verb's
        # "-ing" form, which no inflection reaches where that form is itself a word of another phrase
        # ("staying", of "staying off")
        for name in ("KEEP_OUT", "AVOID"):
            for phrase in wc.CLASSES[name]:
                verb, *rest = phrase.split()
                if rest and verb.isalpha() and (said := " ".join([_gerund(verb), *rest])) not in classes:
                    classes[said] = set(classes[phrase])
        concepts: dict[str, tuple[Concept, ...]] = dict(self.lexicon.phrases)
        taken = {*classes, *wc.IGNORED, *wc.FILLERS, *concepts}  # "right" alone may be "yes": unknown
        for phrase, named in _said_variants(concepts).items():
            if phrase not in taken:
                concepts[phrase] = named
        for phrase, named in concepts.items():
            kinds = {"STATE" if c.kind == "condition" else "NAME" for c in named}
            classes.setdefault(phrase, set()).update(kinds)
        table = {}
        task_words = self.lexicon.words()
        for phrase in {*classes, *wc.IGNORED, *wc.FILLERS}:
            droppable = phrase in wc.FILLERS or phrase in wc.IGNORED
            if (
                phrase in wc.FILLERS
                and phrase not in wc.IGNORED
                and not classes.get(phrase)
                and phrase in task_words
            ):
                # "right" is a filler ("right, …") but a direction where the task's names use it
                # ("push right"): an unknown word there, never silently dropped
                continue
            table[phrase] = (frozenset(classes.get(phrase, ())), concepts.get(phrase, ()), droppable)
        return table

    @property
    def parser(self) -> EarleyParser:
        return directive_parser()

    # -- reading ----------------------------------------------------------------------------------

    def interpret(self, text: str, context: Context | None = None):
        if not isinstance(text, str):
            raise TypeError(f"a directive is text, got {type(text).__name__}")
        context = context or Context()
        if len(text) > MAX_DIRECTIVE_LENGTH:
            return self.not_understood(text, f"longer than {MAX_DIRECTIVE_LENGTH} characters")
        self._parsed = {}  # the parts of this sentence read so far
        tokens, corrections = self.tag(text)
        if self.lexicon.said_done:
            tokens = self._done_said_of_a_quantifier(tokens)
        if not tokens:
            return self.not_understood(text, "it is empty" if not text.strip() else "")
        if len(tokens) > 1 and "UNDECIDED" in tokens[-1].classes:
            # "push right always um or no never push right hmm I don't know": said undecided
            return Ambiguous("You don't sound sure. Tell me when you have decided, and I'll do it.")
        doubts = [f"I read “{typed}” as “{read}”." for typed, read, certain in corrections if not certain]
        if _not_needed(tokens):
            doubts.append("“No need to” says it is not needed, which is less than never.")
        if _nothing_negated(tokens):
            doubts.append("“Don't do nothing” may also mean: do nothing at all.")
        if _DEICTIC_WAY.search(text.lower()) and not any("WHY" in t.classes for t in tokens):
            # "don't go that way again": which way is pointed at, never said — it is never "any way"
            # ("why did you go that way" asks about the step just taken: a question)
            return Ambiguous(
                "Which way do you mean? Please name it (for instance “don't go …” with a direction)."
            )
        if _asked_about(text, tokens):
            said = tokens[0].concepts[0].said
            return Ambiguous(
                f"What about {said}? Say what I should do with it, for instance “no …” or “use …”."
            )
        if any("WHY" in t.classes for t in tokens):  # "why wouldn't you go north": why, not whether
            tokens = [u for t in tokens for u in (_WOULD_NOT_YOU if "NEG_QUESTION" in t.classes else (t,))]
        elif any("NEG_QUESTION" in t.classes for t in tokens):
            return self._negative_question(text, tokens, context)
        said = self._self_corrected(tokens)
        if len(said) == 1:
            return _scorned_now(text, self._read(text, said[0], context, doubts))
        # "don't go north, I mean go south": B in place of A's "go north", or B alone — asked if
        # they differ
        results = [self._read(text, kept, context, doubts) for kept in said]
        acts = [r for r in results if not isinstance(r, NotUnderstood)]
        if not acts:
            return results[0]
        if len(acts) < len(results):
            return Ambiguous("I could not tell what you meant in place of what. Please say it again.")
        if all(_key(r) == _key(acts[0]) for r in acts):
            return acts[0]
        options = tuple(_meant(r) for r in acts)
        return _which_of(options)

    def _negative_question(self, text: str, tokens: list[Tagged], context: Context):
        """ "would you not put X in", "wouldn't you use X": a question said with its negation asks
        for X as often as it asks not to — both readings are offered, neither applied."""
        said = [
            self._read(text, [t for t in tokens if "NEG_QUESTION" not in t.classes], context, []),
            self._read(text, [_NOT if "NEG_QUESTION" in t.classes else t for t in tokens], context, []),
        ]
        read = [r.reading if isinstance(r, Proposal) else r for r in said]
        options = tuple(_meant(r) for r in read if isinstance(r, NewOverlays | Correction))
        if len(options) == 2 and options[0] != options[1]:
            return _which_of(options)
        return Ambiguous("Do you want me to do that, or not to? Please say it without the question.")

    def _self_corrected(self, tokens: list[Tagged]) -> list[list[Tagged]]:
        """What was said, after a speaker's corrections of themselves: "no sugar, I mean salt" is
        "no salt" — B takes the place of the last part of A of its kind (a thing for a thing, a
        negation for a negation). When B could also stand alone ("don't go north, I mean go
        south"), both are kept, and asked about if they differ. A marker with nothing to correct
        ("I mean, …", "sorry, …") is a filler."""
        k = next((k for k, t in enumerate(tokens) if "MEANT" in t.classes), None)
        if k is None:
            return [tokens]
        while k + 1 < len(tokens) and "MEANT" in tokens[k + 1].classes:  # "no wait, I mean …": one marker
            tokens = [*tokens[: k + 1], *tokens[k + 2 :]]
        while k + 2 < len(tokens) and tokens[k + 1].classes == {"COMMA"} and "MEANT" in tokens[k + 2].classes:
            tokens = [*tokens[: k + 1], *tokens[k + 3 :]]  # "sorry, I mean …": one marker too
        before, after = _trimmed(tokens[:k]), _trimmed(tokens[k + 1 :])
        rest = _trimmed([*tokens[:k], *tokens[k + 1 :]])
        if not _contentful(before) or not _contentful(after):
            return self._self_corrected(rest)
        if (
            len(after) > 2
            and after[0].concepts
            and _contentful(after[1:])
            and any(t.text == after[0].text for t in after[2:])
        ):
            after = after[1:]  # "… I mean the east, avoid the east": the thing, then said whole
        head = after[0]
        cut = next((i for i in range(len(before) - 1, -1, -1) if _parallel(before[i], head)), None)
        if head.classes & _TIME_WORDS:  # "A until C, I mean while D": a condition for a condition
            cut = next(
                (i for i in range(len(before) - 1, 0, -1) if before[i].classes & _TIME_WORDS),
                next((i for i in range(len(before) - 1, 0, -1) if "STATE" in before[i].classes), cut),
            )
        # "A when C, I mean B when D": a correction with a condition of its own takes the place of
        # A and its condition whole, never of a word inside the condition
        times = [i for i, t in enumerate(before) if t.classes & _TIME_WORDS]
        if (
            cut is not None
            and times
            and cut > times[-1]
            and not head.classes & _TIME_WORDS
            and any(t.classes & _TIME_WORDS for t in after[1:])
        ):
            cut = next((i for i in range(times[-1] - 1, -1, -1) if _parallel(before[i], head)), None)
        said = [[*before[:cut], *after]] if cut is not None else []
        # "A when C, I mean when D": a condition said again takes the place of the one before it,
        # and never stands alone (it is no directive of its own)
        conditional = cut is not None and bool(head.classes & _TIME_WORDS)
        if not conditional and self._stands_alone(after) and all(after != s for s in said):
            said.append(after)
        if not said:  # nothing in A it can stand for: read as a filler, as before
            return self._self_corrected(rest)
        if any(_negations(s) % 2 != _negations(before) % 2 for s in said):
            said.insert(0, before)  # "something sweet, no wait, nothing sweet": for or against? asked
        return [done for kept in said for done in self._self_corrected(kept)]

    def _stands_alone(self, tokens: list[Tagged]) -> bool:
        """Whether a correction is a whole clause of its own: it has a rule word or a verb (a task's
        name for an action that begins with one, "go south")."""
        if any(t.classes & _CLAUSE_WORDS for t in tokens):
            return True
        first = tokens[0]
        words = first.text.split()
        if first.completed or not any(c.kind == "action" for c in first.concepts) or len(words) < 2:
            return False
        entry = self.table.get(words[0])
        return entry is not None and bool(entry[0] & _VERB_CLASSES or entry[1])

    def _read(self, text: str, tokens: list[Tagged], context: Context, doubts: list[str]):
        # "no X, I can't have Y" where every X is Y: why X is left out, or more left out (anything
        # Y)? People say both; where the two readings differ, both are offered
        why = next(
            (k for k in range(len(tokens) - 1, 0, -1)
             if "COMMA" in tokens[k].classes and _why_left_out_broader(tokens[k + 1 :], tokens[:k])),
            None,
        )  # fmt: skip
        if why is None:
            return self._read_clauses(text, tokens, context, doubts)
        said = self._read_clauses(text, tokens[:why], context, doubts)
        whole = self._read_clauses(text, tokens, context, doubts)
        if not (isinstance(said, NewOverlays) and isinstance(whole, NewOverlays)) or _key(said) == _key(
            whole
        ):
            return whole
        options = (_meant(said), _meant(whole))
        return Ambiguous(
            f"What you said last may say why, or ask me to leave out more: do you mean (1) {options[0]} "
            f"or (2) {options[1]}? Please say it again.",
            options,
        )

    def _read_clauses(self, text: str, tokens: list[Tagged], context: Context, doubts: list[str]):
        tokens = _done_by_resumed(tokens)
        unknown = [t.text for t in tokens if "UNKNOWN" in t.classes]
        # as said; then without the words that may be fillers; then without a name set off as
        # someone spoken to (with or without those fillers)
        meanings = self._parse(tokens, context)
        unfilled = _unfilled(tokens)
        tries = [unfilled] if len(unfilled) < len(tokens) else []
        if unknown:
            tries += [v for v in (self._without_vocatives(tokens), self._without_vocatives(unfilled)) if v]
        for kept in tries:
            if meanings is not None:
                break
            meanings = self._parse(kept, context)
            if meanings is not None:
                tokens = kept
                unknown = [t.text for t in tokens if "UNKNOWN" in t.classes]
        if meanings is None and len(tokens) > 1 and tokens[0].text in _WISHED_YOU_TO:
            # "I'd like you to fetch the bowl": a step that is only a step (no rule from now on says
            # it) wished for is that step, as the bare request is; "I'd like you to go east" reads
            # as a wish, asked
            said = self._parse(tokens[1:], context)
            if said is not None and all(isinstance(m, Correction) for m in said):
                meanings, tokens = said, tokens[1:]
        if (
            meanings is None
            and len(tokens) > 1
            and tokens[0].text in _MIND_ASKED
            and "NEG" not in tokens[1].classes
        ):
            # "would you mind coasting whenever you're close to the flag?": a request, said as a
            # question of whether the other minds — what is asked is what is said after it
            said = self._parse(tokens[1:], context)
            if said is not None:
                meanings, tokens = said, tokens[1:]
        if meanings is None and len(tokens) > 2 and "UNKNOWN" in tokens[-1].classes:
            # "so what's the plan robbie": a name said at the end of a question or a command is
            # someone spoken to (never at the end of a rule, where it may be a place or a thing)
            said = self._parse(tokens[:-1], context)
            if said is not None and all(isinstance(m, Question | Command) for m in said):
                meanings, tokens = said, tokens[:-1]
                unknown = [t.text for t in tokens if "UNKNOWN" in t.classes]
        if meanings is None and any("THERE" in t.classes for t in tokens):
            # "why did you coast there", "let it roll there": in a question or a step now, "there"
            # is the moment; in a rule it is a place, never dropped
            said = self._parse([t for t in tokens if "THERE" not in t.classes], context)
            if said is not None and all(isinstance(m, Question | Command | Correction) for m in said):
                meanings, tokens = said, [t for t in tokens if "THERE" not in t.classes]
                unknown = [t.text for t in tokens if "UNKNOWN" in t.classes]
        if meanings is None:
            fronted = _condition_fronted(tokens)
            if fronted is not None:
                meanings = self._parse(fronted, context)
                if meanings is not None:
                    tokens = fronted
        if meanings is None:
            resumed = _topic_resumed(tokens)
            if resumed is not None:
                meanings = self._parse(resumed, context)
                tokens = resumed
                unknown = [t.text for t in tokens if "UNKNOWN" in t.classes]
        if meanings is None:
            listed = _unknown_in_a_list(tokens)
            if listed is not None:
                # "no eggs or yogurt", "no kale and eggs": a list whose one member names nothing the
                # robot knows — what the rest says is said back, the unknown one asked about
                kept, unknown_said = listed
                said = self._parse(kept, context)
                settled = self._settle(text, said, []) if said is not None else None
                if isinstance(settled, NewOverlays):
                    return Ambiguous(
                        f"I understood “{settled.description}” but not “{unknown_said}”, which may change "
                        "it. Please say it again, perhaps in two parts."
                    )
        if meanings is None and self.lexicon.complements:
            restated = self._run_on_restated(text, tokens, context, doubts)
            if restated is not None:
                return restated
        if meanings is None:
            run_on = self._run_on(tokens, context)
            if run_on is not None:
                said = self._partial(text, run_on, context, doubts)
                if isinstance(said, NewOverlays):
                    return said
            return self._partial(text, tokens, context, doubts)
        return self._settle(
            text, meanings, doubts + ([f"I do not know “{' '.join(unknown)}”."] if unknown else [])
        )

    def tag(self, text: str) -> tuple[list[Tagged], tuple]:
        normalized = normalize(
            _spelled(text, self.spellings),
            self.known_words,
            preferred=self.names,
            targets=self.correctable,
            inflections=self.inflections,
            dropped_only=self.dropped_only,
            swaps_asked=self.swaps_asked,
        )
        # hesitations go first, so that "push um right" is "push right"; the pause stays marked
        words, paused = [], set()
        said = self._fronted_object(
            _negative_concord(
                self._terse_notes(
                    self._off_typed_of(_past_said_dropped(_ill_as_i_will(list(normalized.words))))
                ),
                self._name_at,
            )
        )
        for word in _particles_joined(said, self.table, self.objects, self.base_forms):
            if word in wc.HESITATIONS:
                paused.add(len(words))
            elif word not in self.loose:
                words.append(word)
        # "no nuts except the raisins maybe": a "maybe" or "perhaps" said last leaves the sentence
        # undecided (said before, it only softens: "could you maybe not …")
        if len(words) > 2 and words[-1] in _TENTATIVE:
            words = [*words[:-1], "not", "sure"]
        # "never go north except maybe at a stand": a "maybe" said right after the word of an
        # exception leaves the exception, and so the sentence, undecided
        hedged = next(
            (k for k in range(1, len(words)) if words[k] in _TENTATIVE and excepting(words, k)), None
        )
        if hedged is not None and len(words) > 2:
            words = [*words[:hedged], *words[hedged + 1 :], "not", "sure"]
        # "there is no point …", "there's a parade on": no place, only a verb's subject
        words = [
            w
            for k, w in enumerate(words)
            if not (w == "there" and words[k + 1 : k + 2] and words[k + 1] in _BE_WORDS)
        ]
        words = self._aspects_dropped(_interjection_dropped(_locatives_dropped(words), self.verbs))
        words = self._done_in_time_clauses(self._way_moving(words))
        words, paused = _words_said_once(
            *_restarted(_fine_from_now(_paraphrased(self._based(words))), paused)
        )
        out: list[Tagged] = []
        sizes = self._segmented(words)
        i, pause = 0, False
        while i < len(words):
            pause = pause or i in paused
            for n in range(sizes[i], 0, -1):
                phrase = " ".join(words[i : i + n])
                entry = self.table.get(phrase)
                if entry is None:
                    continue
                classes, concepts, droppable = entry
                if droppable and not classes:
                    pause = pause or phrase in wc.FILLERS
                    break  # a filler or a word of no meaning: read and dropped
                number = wc.NUMBER_WORDS.get(phrase, wc.ORDINAL_WORDS.get(phrase))
                out.append(Tagged(classes, phrase, concepts, number, droppable, pause))
                pause = False
                break
            else:
                n = 1
                word = words[i]
                if word.isdigit():
                    out.append(Tagged(frozenset({"NUMBER"}), word, (), int(word[:6]), pause=pause))
                else:
                    out.append(Tagged(frozenset({"UNKNOWN"}), word, pause=pause))
                pause = False
            i += n
        out = [  # "you: X. me: Y.": a colon sets who does it; elsewhere it is said as nothing
            t
            for k, t in enumerate(out)
            if "COLON" not in t.classes or (k and out[k - 1].classes & {"YOU", "I"})
        ]
        out = _for_whom_dropped(out)
        out = _plan_topic_dropped(out)
        out = [  # "nothing sweet, except the X", "never go north, except when carrying": an exception set off
            # by a comma after what is left out is an exception still (never "but": "don't go north,
            # but go east" says what to do besides)
            t
            for k, t in enumerate(out)
            if not (
                t.classes == {"COMMA"}
                and k >= 2
                and k + 2 < len(out)
                and "EXCEPT" in out[k + 1].classes
                and out[k + 1].text not in ("but", "besides")  # "besides" may be "moreover"
                and not out[k + 1].classes & {"BUT"}
                and out[k - 1].concepts
                and any(u.classes & {"NEG", "AVOID"} for u in out[:k])
                and not any(u.classes & (_SEPARATORS - {"COMMA"}) for u in out[:k])
            )
        ]
        out = _your_part_then_mine(out)
        out = [  # "give it a push to the right", "give her a push left": giving it the act is doing it
            # (never "give the left pushes a miss": that leaves them out)
            t
            for k, t in enumerate(out)
            if not (
                (
                    (t.text in _GIVE and _acted_on(out, k + 1) and _names_an_act(out, k + 2))
                    or (t.text in _GIVE and _names_an_act(out, k + 1))  # "give her a push": "her" is gone
                    or (t.text in _ACTED_ON and k and out[k - 1].text in _GIVE and _names_an_act(out, k + 1))
                )
                and not any("MISS" in u.classes for u in out[k:])
            )
        ]
        out = self._person_reached(out)
        out = self._elliptical(_corrections_marked(_finishing_said_done(out)))
        out = _without_stutters(out)
        out = [  # "stop pushing and just let it coast the rest of the way": after a letting-be said in
            # place of what was left out, "the rest of the way" only says for how long, never to run
            t
            for k, t in enumerate(out)
            if not (
                "TILL_END" in t.classes
                and t.text in _HOW_LONG
                and k >= 2
                and out[k - 1].text.startswith("let ")
                and any(c.kind == "action" for c in out[k - 1].concepts)
                and any(u.classes & {"STOP", "NEG", "AVOID"} for u in out[: k - 1])
            )
        ]
        out = _run_together(out)
        out = [  # "… anymore", "… if you can": an auxiliary that ends a clause says nothing
            t
            for k, t in enumerate(out)
            if not (
                t.classes <= {"CAN", "MUST"}
                and (k + 1 == len(out) or out[k + 1].classes <= {"COMMA", "SEMI"})
            )
        ]
        out = [  # "go on so, one more step": a "so" that ends a clause opens no reason; a filler
            t
            for k, t in enumerate(out)
            if not (t.text == "so" and k and (k + 1 == len(out) or out[k + 1].classes <= {"COMMA", "SEMI"}))
        ]
        out = [  # "you're right by them, so pick them up": before an act said plain, "so" says why, never how much
            Tagged(t.classes - {"SOFT"}, t.text, t.concepts, t.number, t.filler, t.pause)
            if t.text == "so"
            and "SOFT" in t.classes
            and "REASON" in t.classes
            and 0 < k < len(out) - 1
            and not out[k - 1].classes & (_VERB_CLASSES | _TURNING)
            and any(c.kind == "action" for c in out[k + 1].concepts)
            else t
            for k, t in enumerate(out)
        ]
        out = [  # "we'll go with the first one": one wish of ours, said in two phrases
            t
            for k, t in enumerate(out)
            if not (t.classes == {"US"} and k + 1 < len(out) and out[k + 1].classes == {"US"})
        ]
        out = [  # "I'm fine with anything, only no eggs": an "only" right before a "no" is a "but"
            Tagged(frozenset({"BUT"}), t.text, pause=t.pause)
            if t.classes == {"ONLY"}
            and k
            and k + 1 < len(out)
            and out[k + 1].text in ("no", "not", "nothing")
            else t
            for k, t in enumerate(out)
        ]
        out = _anything_as_long_as_not(out)
        out = _taught_said_again(out)
        out = _even_then(out)
        out = _just_in_its_place(out)
        out = _without_set_off_fillers(out)
        out = [  # "No salt. Oh, and …": a comma left beside a full stop once the filler between is gone
            t
            for k, t in enumerate(out)
            if not (t.classes == {"COMMA"} and k and out[k - 1].classes & {"SEMI", "COMMA"})
        ]
        out = [  # "make sure you always …": one "always", said twice
            t
            for k, t in enumerate(out)
            if not (t.classes == {"ALWAYS"} and k + 1 < len(out) and "ALWAYS" in out[k + 1].classes)
        ]
        out = _without_scope(_regardless(_nowhere_else_dropped(_otherwise_unless(_topic_said_again(out)))))
        out = _determiners_dropped(out)
        while (  # "no sugar at all, none": a "none" or "no" said again at the end is emphasis
            len(out) > 2
            and out[-1].text in ("none", "no")
            and any("NEG" in t.classes for t in out[:-1])
            and out[-2].classes & {"NAME", "COMMA"}
        ):
            out.pop()
        while out and (
            out[-1].classes <= {"COMMA", "SEMI", "AND", "COLON"}  # "…, as well"
            or (out[-1].text == "too" and len(out) > 1 and out[-2].concepts)  # "no salt too": also
        ):
            out.pop()
        while out and (out[0].classes <= {"COMMA", "SEMI", "AND", "BUT", "COLON"} or out[0].text == "so"):
            out.pop(0)
        out = [  # "let's have the X this morning shall we", "we'll skip X, shall we": a "shall we" that
            # ends a clause said with a wish of ours before it is a tag question: it asks nothing
            t
            for k, t in enumerate(out)
            if not (
                t.text == "shall we"
                and k >= 2
                and (k + 1 == len(out) or out[k + 1].classes <= {"COMMA", "SEMI"})
                and any("US" in u.classes for u in out[:k])
            )
        ]
        out = [  # "stay away from the right hand column there", "make us something fruity there": a
            # "there" that ends a clause right after the name of a thing, a part or a place points at
            # what was just named (or only rounds the clause off); after an action ("go north
            # there") it may point at a place not said, and stays
            t
            for k, t in enumerate(out)
            if not (
                t.classes == {"THERE"}
                and k >= 2
                and (k + 1 == len(out) or out[k + 1].classes <= {"COMMA", "SEMI"})
                and out[k - 1].concepts
                and all(c.kind in ("thing", "subgoal", "region") for c in out[k - 1].concepts)
            )
        ]
        if (
            len(out) > 2
            and out[0].classes == {"UNKNOWN"}
            and out[0].text in wc.FILLERS
            and out[1].classes == {"COMMA"}
        ):
            out = out[2:]  # "Right, listen, …": a filler set off at the start, though the task names its word
        return out, normalized.corrections

    def _off_typed_of(self, words: list[str]) -> list[str]:
        """ "only drop of at the destination": "of" after the verb of a task's action said with
        "off" ("drop off") is that "off", typed short — never after a determiner ("a drop of water")."""
        return [
            "off"
            if w == "of"
            and k
            and self.table.get(f"{words[k - 1]} off", ((), ()))[1]
            and f"{words[k - 1]} of" not in self.table
            and not (k >= 2 and words[k - 2] in _DETERMINERS)
            else w
            for k, w in enumerate(words)
        ]

    def _person_reached(self, tokens: list[Tagged]) -> list[Tagged]:
        """ "pick the passenger up as soon as you reach them": a pronoun of a person after a verb of
        arriving is the state of being at them, where the task names one ("at them")."""
        out = list(tokens)
        for k in range(1, len(out)):
            if "ARRIVE" not in out[k - 1].classes or out[k].text not in ("them", "him", "her", "em"):
                continue
            entry = self.table.get(f"at {out[k].text}")
            if entry and entry[0] == {"STATE"}:
                out[k] = Tagged(entry[0], f"at {out[k].text}", entry[1], pause=out[k].pause)
        return out

    def _fronted_object(self, words: list[str]) -> list[str]:
        """ "X I don't want in my D", "X, I don't want them on the D": a thing said first, then left
        out with where it is not wanted, is said in its place ("I don't want X in my D"). Only where
        the words said first are one name of a thing of the task, and "in", "on" or "with" says the
        place (without it, "X, I don't want the D" is two things)."""
        k = next((k for k, w in enumerate(words) if w in ("i", "we")), None)
        if not k or len(words) < k + 5:
            return words
        topic = words[: k - 1] if words[k - 1] == "," else words[:k]
        rest = [w for w in words[k + 1 :] if w not in self.loose and w not in _INTENSIFIERS]
        if rest[:3] != ["do", "not", "want"]:
            return words
        after = rest[3:]
        if after[:1] in (["it"], ["them"]):
            after = after[1:]
        named = topic[1:] if topic[:1] == ["the"] else topic
        entry = self.table.get(" ".join(named))
        if not after or after[0] not in ("in", "on", "with") or not entry or not entry[1]:
            return words
        if not any(c.kind == "thing" for c in entry[1]):
            return words
        return [words[k], "do", "not", "want", *topic, *after]

    def _aspects_dropped(self, words: list[str]) -> list[str]:
        """ "don't start using the oven", "don't go turning the engine on", "don't faff about going
        south": a verb of beginning or of idling about before the verb of the act says only how;
        the act is what is said."""
        out, k = [], 0
        while k < len(words):
            n = (
                next((len(a) for a in _ASPECTS if tuple(words[k : k + len(a)]) == a), 0)
                if words[k] in _ASPECT_HEADS
                else 0
            )
            if (
                n
                and k + n < len(words)
                and (
                    self._verb_like(words[k + n])
                    # "don't muck about coasting": an act named in its "-ing" form after idling about
                    or (n == 2 and words[k + n].endswith("ing") and self._name_at([words[k + n]], 0))
                )
                and not (words[k] == "go" and words[k + n] in ("go", "going"))
                and words[k + n] not in _PARTICLES  # "go back down into": a verb of its own
            ):
                k += n
                continue
            out.append(words[k])
            k += 1
        return out

    def _verb_like(self, word: str) -> bool:
        entry = self.table.get(word)
        return (
            word in self.verbs
            or word in self.cmd_heads
            or bool(entry and entry[0] & {"USE", "MAKE", "MOVE", "CMD"})
        )

    def _way_moving(self, words: list[str]) -> list[str]:
        """ "push whichever way you're already moving", "always push the way you're going": the action
        in each direction the task both acts in and moves in, when moving that way ("push left when
        moving left, and push right when moving right")."""
        for k in range(1, len(words)):
            for way in _WAYS:
                n = len(way)
                if words[k : k + n] != list(way):
                    continue
                j = k + n
                while j < len(words) and words[j] in _WAY_SUBJECTS:
                    j += 1
                if j == k + n or j >= len(words) or words[j] not in _MOTIONS:
                    continue
                verb = words[k - 1]
                opened = max((i + 1 for i in range(k - 1) if words[i] in (",", "|")), default=0)
                if any(w not in _WAY_OPENERS for w in words[opened : k - 1]):
                    continue  # "don't push the way you're moving": a negation of both is not said twice
                ways = [
                    d
                    for d in _DIRECTIONS
                    if self._names(f"{verb} {d}", "action") and self._names(f"moving {d}", "condition")
                ]
                acts = {self._names(f"{verb} {d}", "action"): d for d in reversed(ways)}
                if len(acts) < 2:
                    continue
                ways = [d for d in ways if d in acts.values()]  # one way per act ("right", not "forwards")
                # "whenever you're slow, push whichever way you're moving": a condition said first
                # is the condition of each way, said again before each
                began = max((i + 1 for i in range(opened - 1) if words[i] in (",", "|")), default=0)
                scope = (
                    words[began : opened - 1]
                    if opened and self._conditions(words[began : opened - 1])
                    else []
                )
                said: list[str] = []
                for d in ways:
                    openers = words[opened : k - 1]  # "always", "just": said again with the condition
                    said += [
                        *(
                            [",", "and", *scope, ",", *openers]
                            if said and scope
                            else [",", "and"]
                            if said
                            else []
                        )
                    ]
                    said += [verb, d, "when", "moving", d]
                rest = words[j + 1 :]
                return [*words[: k - 1], *said, *([","] if rest and rest[0] not in (",", "|") else []), *rest]
        return words

    def _done_in_time_clauses(self, words: list[str]) -> list[str]:
        """ "until you pick up the passenger", "before you get to the stand": in a clause of time,
        the present says the act done — read as the state the task names by its past participle
        ("until you have picked up …"), where it names one."""
        out = list(words)
        for k in range(len(out) - 1):
            n = next((len(o) for o in _TIME_OPENERS if tuple(out[k : k + len(o)]) == o), 0)
            if not n:
                continue
            j = k + n
            while j < len(out) and out[j] in _TIME_SUBJECTS:
                j += 1
            if j >= len(out) or out[j] in _TIME_SUBJECTS:
                continue
            for done in _participles(out[j]):
                if any(
                    self._phrase_of([done, *out[j + 1 : j + m]], "STATE")
                    for m in range(1, min(self.longest, len(out) - j) + 1)
                ):
                    out[j] = done
                    break
        return out

    def _conditions(self, words: list[str]) -> bool:
        """Whether a clause says when: it begins with a word of condition ("whenever", "as long
        as", "if") or is a state alone ("in the valley")."""
        return self._phrase_of(words, "STATE") or any(
            self._phrase_of(words[:n], "COND") for n in range(1, min(4, len(words)) + 1)
        )

    def _phrase_of(self, words: list[str], word_class: str) -> bool:
        """Whether the words, as one phrase of the task's table, are of `word_class` ("STATE")."""
        entry = self.table.get(" ".join(words))
        return entry is not None and word_class in entry[0]

    def _terse_notes(self, words: list[str]) -> list[str]:
        """ "valley: push", "left wall: avoid", "valley = push": a note said as a place, a colon and
        what to do. A place the task has a state of being in ("the valley": in the valley) is
        where the rest holds; one said with a word that leaves it out alone ("avoid", "never")
        is what is left out."""
        if ":" not in words:
            return words
        k = words.index(":")
        place = [w for w in words[:k] if w != "the"]
        rest = words[k + 1 :]
        if (
            not place
            or not rest
            or k == 0
            or words[0] in ("you", "i")
            or (len(place) == 1 and place[0] in wc.FILLERS)
        ):
            return words
        if len(rest) == 1 and self.table.get(rest[0]) and self.table[rest[0]][0] & {"AVOID", "NEG"}:
            return [*rest, *words[:k]]  # "left wall: avoid": avoid the left wall
        first = [self.table.get(" ".join(rest[:n])) for n in range(1, min(4, len(rest)) + 1)]
        acts = any(
            e is not None
            and (
                any(c.kind == "action" for c in e[1])
                or e[0] & {"NEG", "AVOID", "STOP", "ALWAYS", "ONLY", "KEEP"}
            )
            for e in first
        )
        if not acts:
            return words  # "bottom row: off limits": said of the place itself
        for at in (("in", "the"), ("on", "the"), ("at", "the"), ("near", "the"), ()):
            if self._phrase_of([*at, *place], "STATE") and not self._phrase_of(place, "STATE"):
                return [*at, *place, ",", *rest]  # "valley: push": in the valley, push
        return words

    def _name_at(self, words: list[str], k: int) -> bool:
        """Whether a phrase that names something of the task begins at words[k]."""
        for n in range(1, 5):
            entry = self.table.get(" ".join(words[k : k + n])) if k + n <= len(words) else None
            if entry is not None and entry[1]:
                return True
        return False

    def _names(self, phrase: str, kind: str) -> str | None:
        entry = self.table.get(phrase)
        keys = sorted({c.key for c in entry[1] if c.kind == kind}) if entry else []
        return keys[0] if len(keys) == 1 else None

    def _based(self, words: list[str]) -> list[str]:
        """ "never goes north": a form of a word ("goes") that no phrase here takes as it is, read as
        the word ("go north")."""
        out = list(words)
        for i, word in enumerate(words):
            if word not in self.base_forms:
                continue
            covered = any(
                " ".join(words[start : start + n]) in self.table
                for n in range(2, self.longest + 1)
                for start in range(max(0, i - n + 1), i + 1)
            )
            if not covered:
                out[i] = self.base_forms[word]
        return out

    def _segmented(self, words: list[str]) -> list[int]:
        """The longest phrase to read at each point, of those that leave the fewest words unknown:
        "while you've got someone in the back" is "got" + "someone in the back", not "got someone"
        + "back" (the longest first, left to right, when the count is the same)."""
        unknown = [0] * (len(words) + 1)
        size = [1] * (len(words) + 1)
        for i in range(len(words) - 1, -1, -1):
            best, choice = None, 1
            for n in range(min(self.longest, len(words) - i), 0, -1):
                known = " ".join(words[i : i + n]) in self.table or (n == 1 and words[i].isdigit())
                if not known and n > 1:
                    continue
                cost = unknown[i + n] + (0 if known else 1)
                if best is None or cost < best:
                    best, choice = cost, n
            unknown[i], size[i] = best, choice
        return size

    def _elliptical(self, tokens: list[Tagged]) -> list[Tagged]:
        """A word that names nothing alone, after "or", "and", "not", "instead of", "I mean" …,
        completes the name before it the way that name is said: "push left or right" is "push left
        or push right", "push right instead of left" is "… instead of push left"."""
        out, dropped = list(tokens), set()
        for k, token in enumerate(out):
            if "UNKNOWN" not in token.classes:
                continue
            # "push left or right": the name before, with this word for its last
            before = k
            while before and out[before - 1].text in ("to", "the"):  # "except to the right"
                before -= 1
            if before and out[before - 1].classes & _ELLIPSIS_AFTER:
                said_before = out[:before]
                # "push left when moving left, I mean right when moving right": a correction with a
                # condition of its own completes the name said before that condition, not in it
                if "MEANT" in out[before - 1].classes and any(t.classes & _TIME_WORDS for t in out[k + 1 :]):
                    times = [i for i, t in enumerate(said_before) if t.classes & _TIME_WORDS]
                    said_before = said_before[: times[-1]] if times else said_before
                named = next((t for t in reversed(said_before) if t.concepts), None)
                if named is not None:
                    said = named.text.split()
                    for words in (
                        [*said[:-1], token.text],
                        [*said, token.text],
                        [*said[:-1], "to the", token.text],
                        [said[0], token.text],  # "pushing at all … right": "pushing right"
                    ):
                        if len(said) >= 2 or words[: len(said)] == said:
                            out[k] = self._completed(token, words, named)
                            if out[k].completed:
                                dropped |= set(range(before, k))  # "… except to the right": "to" is in it
                                break
            # "the top or bottom row": the name after, with this word for its first
            if (
                "UNKNOWN" in out[k].classes
                and k + 2 < len(out)
                and out[k + 1].classes & {"OR", "AND", "COMMA"}
            ):
                named = out[k + 2]
                if named.concepts and len(named.text.split()) >= 2:
                    out[k] = self._completed(token, [token.text, *named.text.split()[1:]], named)
        out = [t for k, t in enumerate(out) if k not in dropped]
        out = self._directed(out)
        # "left left go left": one action named twice in a row is named once
        return [
            t
            for k, t in enumerate(out)
            if not (k + 1 < len(out) and t.concepts and _same_names(t, out[k + 1]))
        ]

    def _directed(self, tokens: list[Tagged]) -> list[Tagged]:
        """ "give it gas to the right": an action said with a word that, after another name of the
        same action ("push"), names a narrower one ("push right") — that one."""
        out = list(tokens)
        for k, token in enumerate(tokens):
            if "UNKNOWN" not in token.classes and not (token.concepts and " " not in token.text):
                continue
            before = k
            while before and out[before - 1] is not None and out[before - 1].text in ("to", "the"):
                before -= 1
            named = out[before - 1] if before else None
            adjacent = before == k and bool(token.concepts)
            if adjacent and not all(c.kind == "action" for c in token.concepts):
                continue  # a name said right after another ("push left"): two names, not one
            if named is None or not any(c.kind == "action" for c in named.concepts):
                continue
            keys = {c.key for c in named.concepts if c.kind == "action"}
            # "floor it left": a direction said alone right after a wider action names the narrower
            # one only where the two said together name just that one
            narrower = {c.key for c in token.concepts} if adjacent else None
            for phrase, concepts in self.lexicon.phrases.items():
                if not any(c.key in keys for c in concepts):
                    continue
                for said in (f"{phrase} {token.text}", f"{phrase} to the {token.text}"):
                    entry = self.table.get(said)
                    if (
                        entry
                        and entry[1]
                        and all(c.kind == "action" and c.key not in keys for c in entry[1])
                        and (narrower is None or {c.key for c in entry[1]} == narrower)
                    ):
                        out[before - 1] = Tagged(entry[0], said, entry[1], pause=named.pause, completed=True)
                        out[before : k + 1] = [None] * (k + 1 - before)
                        break
                else:
                    continue
                break
        return [t for t in out if t is not None]

    def _completed(self, token: Tagged, words: list[str], named: Tagged) -> Tagged:
        phrase = " ".join(words)
        entry = self.table.get(phrase)
        kinds = {c.kind for c in named.concepts}
        if entry is not None and any(c.kind in kinds for c in entry[1]):
            return Tagged(entry[0], phrase, entry[1], pause=token.pause, completed=True)
        return token

    def _without_vocatives(self, tokens: list[Tagged]) -> list[Tagged] | None:
        """A name set off at the start or the end — by a comma, or a filler ("robbie um …") — is
        someone spoken to: dropped. An unknown word that runs into the sentence ("fly north") is
        not."""
        kept = list(tokens)
        if (
            len(kept) >= 2
            and "UNKNOWN" in kept[0].classes
            and (kept[1].classes <= {"COMMA"} or kept[1].pause)
        ):
            kept.pop(0)
            while kept and kept[0].classes <= {"COMMA"}:
                kept.pop(0)
        if (  # "…, ya galah": "you" and a name the person calls the robot, set off at the end
            len(kept) >= 3 and "UNKNOWN" in kept[-1].classes and kept[-2].classes <= {"YOU"}
        ):  # "don't go up in the top row ya galah": in speech with no comma too
            kept = kept[:-3] if kept[-3].classes <= {"COMMA"} else kept[:-2]
        if (
            len(kept) >= 2
            and "UNKNOWN" in kept[-1].classes
            and (kept[-2].classes <= {"COMMA"} or kept[-1].pause)
        ):
            kept = kept[:-2] if kept[-2].classes <= {"COMMA"} else kept[:-1]
        return kept if len(kept) < len(tokens) and kept else None

    def _parse(self, tokens: Sequence[Tagged], context: Context) -> list[Any] | None:
        """The distinct meanings of every parse, or None when the sentence does not parse. A
        sentence read again in parts asks for the same part more than once: read once per
        sentence (the last sentence's parts are kept, and only for the same context)."""
        key = (id(context), tuple(tokens))
        if key in self._parsed:
            found = self._parsed[key]
            return None if found is None else list(found)
        semantics = _Semantics(self, context)
        forms = self.parser.meanings([t.classes for t in tokens], list(tokens), semantics.build)
        result = None if forms is None else (semantics.resolved(forms) or None)
        if result is not None and self.lexicon.complements:
            # "don't push, let it roll" is not "never push or coast": a rule that leaves out an
            # action and its complement together leaves nothing to do, and is no reading
            result = [m for m in result if not self._leaves_nothing(m)] or None
        self._parsed[key] = result
        return None if result is None else list(result)

    def _done_said_of_a_quantifier(self, tokens: list[Tagged]) -> list[Tagged]:
        """ "while nothing's finished yet", "before anything is done": a quantifier whose verb is
        "is done" names what the task says it does there (Lexicon.said_done) — never "nothing
        sweet", "anything else"."""
        out = list(tokens)
        for k, token in enumerate(tokens[:-2]):
            key = self.lexicon.said_done.get(token.text)
            if key is None or "BE" not in tokens[k + 1].classes:
                continue
            if "DONE" not in tokens[k + 2].classes or (k and "DONE" in tokens[k - 1].classes):
                continue
            concept = self.lexicon.concept(key)
            if concept is not None:
                out[k] = Tagged(frozenset({"NAME"}), token.text, (concept,))
        return out

    def _run_on_restated(self, text: str, tokens: list[Tagged], context: Context, doubts: list[str]):
        """ "in the valley push don't coast", "don't idle at all like always be pushing": in speech,
        with no comma, a "don't", "never" or "always" after a directive may begin a second clause —
        read so only where the two then say one rule twice (an action left out and its complement
        wanted, under one condition)."""
        for k in range(1, len(tokens) - 1):
            if tokens[k - 1].classes <= _SEPARATORS:
                continue
            opens = (
                tokens[k].classes & {"ALWAYS"}
                or (tokens[k].text == "do" and "NEG" in tokens[k + 1].classes)
                or tokens[k].text == "never"
            )
            if not opens:
                continue
            said = self._partial(text, [*tokens[:k], _COMMA, *tokens[k:]], context, doubts)
            if isinstance(said, NewOverlays) and self._one_rule_twice(said):
                return said
        return None

    def _one_rule_twice(self, reading: NewOverlays) -> bool:
        """Whether a reading's rules are one rule said twice: "never C → P" and "always C → Q",
        Q the complement of P."""
        said = set()
        for kind, rule in reading.overlays:
            condition, _, act = rule.rpartition(" → ")
            named = _action_named(act)
            if kind == "permit":
                named = self.lexicon.complements.get(named or "")
            elif kind != "prohibit":
                return False
            if named is None:
                return False
            said.add((condition, named))
        return len(reading.overlays) == 2 and len(said) == 1

    def _leaves_nothing(self, meaning: Any) -> bool:
        """Whether a reading prohibits an action and its complement under one condition."""
        inner = meaning.reading if isinstance(meaning, Proposal) else meaning
        if not isinstance(inner, NewOverlays):
            return False
        for kind, rule in inner.overlays:
            if kind != "prohibit":
                continue
            named = {_action_named(part) for part in rule.rsplit(" → ", 1)[-1].split(" ∨ ")}
            if any(self.lexicon.complements.get(name) in named for name in named if name):
                return True
        return False

    def _restates(self, piece: list[Tagged], readings: list[NewOverlays], context: Context) -> bool:
        """ "stop pushing and just let it coast", "push away, don't be coasting": a clause that,
        said as a standing wish, wants only the complement of an action another clause leaves out,
        under the same condition (or under none of its own), says that rule again."""
        complements = self.lexicon.complements
        if not complements or not piece or piece[0].classes & {"NEG", "AVOID", "STOP"}:
            return False
        parsed = self._parsed
        try:  # the clause read afresh, as a sentence of its own
            wished = self.interpret("always " + " ".join(t.text for t in piece), context)
        finally:
            self._parsed = parsed
        if (
            not isinstance(wished, NewOverlays)
            or len(wished.overlays) != 1
            or wished.overlays[0][0] != "permit"
        ):
            return False
        condition, _, wanted = wished.overlays[0][1].rpartition(" → ")
        wanted = _action_named(wanted)
        for reading in readings:
            for kind, rule in reading.overlays:
                said, _, left_out = rule.rpartition(" → ")
                if (
                    kind == "prohibit"
                    and wanted is not None
                    and complements.get(_action_named(left_out) or "") == wanted
                    and condition in ("", said)
                ):
                    return True
        return False

    def _partial(self, text: str, tokens: list[Tagged], context: Context, doubts: list[str]):
        """A sentence that does not parse whole: its clauses one by one. What some clauses mean is
        proposed, naming the clause that could not be read; nothing is applied."""
        pieces, current, spans, start = [], [], [], 0
        explained = set()  # the starts of clauses that say why ("because that's how you build speed")
        opened: dict[int, str] = {}  # a clause's start → the word of reason or concession that opened it
        because = False
        for k, token in enumerate(tokens):
            # never "while", "except", "only": they modify a clause; "so" ends one ("I'm coeliac
            # so nothing with gluten"), but not after a negation ("not so sweet")
            reason = ("REASON" in token.classes or "CONCEDE" in token.classes) and not (
                k and "NEG" in tokens[k - 1].classes
            )
            if reason:
                opened[k + 1] = "CONCEDE" if "CONCEDE" in token.classes else token.text
            # "don't use the spoon it's filthy": a new "it is" after a name begins a comment
            # (or "they go all mushy", "I'm wrecked" after "the whole lot")
            comment = (
                token.text in ("it", "they", "i", "she", "he")
                and k + 1 < len(tokens)
                and bool(tokens[k + 1].classes & {"BE", "MOVE"})
                and bool(current)
                and (bool(current[-1].concepts) or "EVERYTHING" in current[-1].classes)
            )  # right after a name: never "when it's cold"
            # "don't push left okay never push left": where a filler or a hesitation was dropped
            # in speech, a new clause may begin
            if (comment or (token.pause and token.classes & _PAUSE_OPENERS)) and current:
                pieces.append(current)
                spans.append((start, k))
                current, start = [], k
            if (
                (token.classes <= _SEPARATORS and ("YES" not in token.classes or token.text in _YESES))
                or reason
                or (token.filler and token.text in _OKAYS and current)  # "don't go up okay just don't go up"
            ):
                if current:
                    pieces.append(current)
                    spans.append((start, k))
                current, start = [], k + 1
                if "AND" in token.classes and not reason:
                    opened.setdefault(k + 1, "and")  # joined to the clause before it
                if reason and token.text in _BECAUSE:
                    explained.add(k + 1)
                    because = True
                elif token.classes <= {"COMMA", "SEMI"} or reason:
                    because = False
                elif because:  # "because the map is a nightmare and I want you low": one reason
                    explained.add(k + 1)
            else:
                current.append(token)
        if current:
            pieces.append(current)
            spans.append((start, len(tokens)))
        # "…, otherwise you'll overshoot", "otherwise just make whatever you like": a clause of
        # what would follow, naming nothing of the task, is a comment (one that names something may
        # be a rule of its own: "otherwise coast")
        # "I'm having friends over and one of them is vegan, so …": the clauses said first, up to the
        # first "so", are its reason (each as below)
        so_at = next((k for k, t in enumerate(tokens) if t.text == "so" and "REASON" in t.classes), None)
        if so_at is not None and any(t.classes & _REASON_BARS for t in tokens[:so_at]):
            so_at = None  # "once X is done and I'm gone, so …": a condition there may run on: none is why
        otherwise = False  # in a clause of what would follow ("otherwise you'll overshoot and …")
        for n, ((begin, end), piece) in enumerate(zip(spans, pieces, strict=True)):
            # "…, otherwise you'll overshoot and waste time": a clause joined by "and" to one of
            # what would follow, naming nothing of the task either, is more of what would follow
            # (no comma before the "and": "…, otherwise you'll be late, and …" may begin anew)
            chained = (
                otherwise
                and opened.get(begin) == "and"
                and tokens[begin - 1].text == "and"
                and not tokens[begin - 2].classes <= _SEPARATORS
            )
            otherwise = False
            if (
                begin
                and (tokens[begin - 1].text in _OTHERWISE or chained)
                and not any(t.concepts for t in piece)
            ):
                explained.add(begin)
                otherwise = True
            opener = opened.get(begin)
            stray = all(t.classes & {"BUT", "AND"} for t in piece)  # "…, but otherwise …": a lone "but"
            # a clause said first may be a rule of its own; one after "since" or "even if" never
            leading = (
                so_at is not None
                and end <= so_at
                and all(not tokens[k].classes & {"SEMI", "BUT"} for k in range(end, so_at))
            )
            why = _set_aside(piece, opener, leading and (n == 0 or opener == "and"), n) and (
                opener in _SUBORDINATE or self._parse(piece, context) is None
            )
            allergic = (
                n
                and _why_left_out(piece, {t.text for p in pieces[:n] for t in p if t.concepts})
                and any(t.classes & (_TURNING | {"OUT"}) for p in pieces[:n] for t in p)
                and any(t.concepts for p in pieces[:n] for t in p)
            )
            # "the red box is too heavy for me, leave it out": a thing judged too much of what
            # it is, and left out in another clause, is why it is left out
            judged = _judged_too_much(piece) and any(
                other is not piece
                and any(t.text == piece[0].text for t in other)
                and any(t.classes & (_TURNING | {"OUT"}) for t in other)
                for other in pieces
            )
            # "no X, I can't have Y" (every X is Y): what someone is said to be, broader than what was
            # left out before it, is why it is left out, never more left out
            broader = n and _why_left_out_broader(piece, [t for p in pieces[:n] for t in p])
            # "since the passenger gets carsick, …", "because the top row is closed": a thing the
            # task names, said after a word of reason to be what the task has no word for, is why,
            # never when (said after a bare comma, it may be when: "…, the passenger is asleep")
            # …and so is one said first and ended by "so" ("the passenger gets carsick, so …")
            ended_by_so = n == 0 and _ended_by_so(tokens, end)
            named = (opener in _SINCE | _BECAUSE or ended_by_so) and _said_of_a_named_thing(piece)
            # "…, except the red one, which my aunt swears is fine": a clause set off by a comma and
            # opened by "which" adds to what was named, it never narrows it (a clause that narrows
            # has no comma: "the bread which is stale")
            aside = (
                n
                and begin
                and tokens[begin - 1].classes == {"COMMA"}
                and _which_aside(piece)
                and self._parse(piece, context) is None
            )
            if (
                stray
                or why
                or allergic
                or judged
                or broader
                or named
                or aside
                or (n and _said_of_the_world(piece))
            ):
                explained.add(begin)
        # "if you're in the right column and you don't have anyone yet, …", "when you're in the top
        # row and it's raining, …": a clause joined by "and" to a condition said first is more of
        # the condition, never a comment or a reason beside it
        conditioned = {
            span[0]
            for n, span in enumerate(spans)
            if n and opened.get(span[0]) == "and" and pieces[n - 1][0].classes & _TIME_WORDS
        }
        explained -= conditioned
        # the rest read whole, without its comments ("while you're in the top row, don't go west,
        # it's too busy")
        # a clause that asks, commands or takes a rule back is never a comment beside a rule
        acts = {
            span[0]
            for piece, span in zip(pieces, spans, strict=True)
            if not self._instructs(piece) and span[0] not in explained and self._acts_alone(piece, context)
        }
        comments = [
            span
            for piece, span in zip(pieces, spans, strict=True)
            if (not self._instructs(piece) or span[0] in explained)
            and span[0] not in acts
            and span[0] not in conditioned
        ]
        if comments and len(comments) < len(pieces):
            drop = set()
            for begin, end in comments:
                drop |= set(range(begin, end))
                if begin and tokens[begin - 1].classes <= _SEPARATORS | {"FINE"}:
                    drop.add(begin - 1)  # the word that set it off
                elif not begin and end < len(tokens) and tokens[end].classes <= _SEPARATORS | {"FINE"}:
                    drop.add(end)
            rest = _trimmed([t for k, t in enumerate(tokens) if k not in drop])
            meanings = self._parse(rest, context) if rest else None
            whole = self._settle(text, meanings, _doubts_in(doubts, rest)) if meanings is not None else None
            if isinstance(whole, Removal) and whole.which == "last":
                # "the order doesn't matter anymore, forget that one": "that one" is the rule the
                # comment is about, where it names one
                topic = self._removal_of_topic([tokens[b:e] for b, e in comments], context)
                if topic is not None:
                    return topic
            if isinstance(whole, NewOverlays | Removal | Correction | Question):
                return whole  # what it would only propose is left to the clauses one by one
        if len(pieces) < 2:
            return self.not_understood(text)
        said_act = self._act_among_comments(text, pieces, context, doubts)
        if said_act is not None:
            return said_act
        readings, unread, read = [], [], []
        # "when the car is on the left hill, don't push left, …, just let it roll": a condition or
        # "from now on" said first, as a clause of its own, is the scope of each clause after it
        # (until a "but"); a clause that does not read under it is not read at all
        scope: tuple[str, list[Tagged]] | None = None
        scope_used = False
        for piece, (begin, _) in zip(pieces, spans, strict=True):
            if begin in explained and opened.get(begin) in _SUBORDINATE:
                continue  # "…, since you lose all your speed": why, never a rule of its own
            if scope is not None and _set_off_by(tokens, begin, {"BUT", "SEMI"}):
                if not scope_used:  # a "but" or a full stop ends the scope
                    unread.append(scope)
                scope = None
            meanings = self._parse(piece, context)
            if meanings is None and len(_unfilled(piece)) < len(piece) and _unfilled(piece):
                meanings = self._parse(_unfilled(piece), context)  # "yeah, nothing that isn't vegan"
            said = " ".join(t.text for t in piece)
            if meanings is None and _scope_said(piece) and begin not in explained:
                if scope is not None and not scope_used:  # "from now on, whenever C, …": both
                    scope = (f"{scope[0]} {said}", [*scope[1], _COMMA, *piece])
                else:
                    scope, scope_used = (said, piece), False
                continue
            if scope is not None and begin not in explained:
                scoped = self._parse([*scope[1], _COMMA, *piece], context)
                if scoped is not None:
                    meanings, said, scope_used = scoped, f"{scope[0]} {said}", True
                elif meanings is not None or (not scope_used and opened.get(begin) == "and"):
                    # read alone, never applied; or "once X is done and I'm gone": a clause said
                    # after the scope with "and" may be more of it — the scope is asked about
                    scope_used = True
                    unread.append(scope)
            if meanings is None:
                if begin not in explained:  # a reason or a concession read as none is why, not what
                    unread.append((said, piece))
                continue
            resolved = _simplest([m for m in meanings if isinstance(m, NewOverlays)])
            if len({_key(r) for r in resolved}) != 1:
                unread.append((said, piece))
                continue
            readings.append(resolved[0])
            read.append(piece)
        if scope is not None and not scope_used:
            unread.append(scope)
        if not readings:
            return self.not_understood(text)
        contradiction = contradicts(readings)
        if contradiction is not None:
            return contradiction
        # "…, I've got the gym after": "after" or "before" ending a clause, with nothing of its
        # own after it, is a time word ("afterwards"), never the opening of a condition
        unread = [(u, _bare_time_word_dropped(piece)) for u, piece in unread]
        unread = [
            u
            for u, piece in unread
            if (self._instructs(piece) or self._acts_alone(piece, context))
            and not piece[0].classes & {"REASON"}
            and not self._restates(piece, readings, context)
            and not _evaluates(piece)
        ]
        if not unread:  # the rest is comment ("I'm in a hurry"): no name, no rule word
            doubts = _doubts_in(doubts, [t for piece in read for t in piece])
            return merge(readings) if not doubts else Proposal(merge(readings), " ".join(doubts) + " ")
        # A clause left unread may be a condition or an exception of the rest: applying the rest
        # would do more than was said. Say what was understood, and ask for the whole again.
        left = "; ".join(f"“{u}”" for u in unread)
        understood = merge(readings).description
        return Ambiguous(
            f"I understood “{understood}” but not {left}, which may change it. Please say it again, "
            "perhaps in two parts."
        )

    def _run_on(self, tokens: list[Tagged], context: Context) -> list[Tagged] | None:
        """ "keep away from the left wall it'll just bounce off", "no X at all my son's got an
        allergy": in speech, with no comma, a new clause begins where a subject and a
        finite verb of its own follow a directive that reads whole. The sentence is read as if a
        comma stood there, and kept only where the later clause is then a comment (the caller)."""
        for k in range(1, len(tokens) - 1):
            token, verb = tokens[k], tokens[k + 1]
            if tokens[k - 1].classes <= _SEPARATORS or token.classes & _CONDITIONING:
                continue
            # never "that", "which": they may open a clause that narrows the name before them
            # …but "that's pointless", "thats just silly" after a directive is a comment on it
            subject = token.text in _PERSONAL or token.classes == {"I"} or _evaluates(tokens[k:])
            if not subject:  # "no going west the bridge is closed": a noun the task does not know
                verb = self._noun_subject(tokens[k:])
                subject = verb is not None
                verb = verb or token
            # "it never helps", "they always make a mess": an adverb of how often or of degree
            # between a pronoun and its verb
            # (read so only where the rest names nothing of the task: "it always goes south" may
            # be a rule said after the first)
            third = token.text in ("it", "they", "she", "he") and not any(t.concepts for t in tokens[k:])
            if third:
                j = k + 1
                while j < len(tokens) - 1 and tokens[j].text in _BEFORE_THE_VERB:
                    j += 1
                verb = tokens[j]
            # "it just wastes time", "she keeps stalling": a word the reader does not know, in the
            # third person's "-s", is a verb after "it", "she", "he"; "they give me a headache",
            # "they make me feel sick", "it makes me bloated": a verb of making or giving after a
            # pronoun of the thing just named says what it does, never who does a step
            finite = verb.classes & _FINITE or verb.text in _AUXILIARIES
            if token.text in ("it", "she", "he") and verb.classes == {"UNKNOWN"}:
                finite = finite or (
                    verb.text.endswith("s") and not verb.text.endswith("ss") and len(verb.text) > 3
                )
            if third and (
                (verb.classes & {"MAKE", "USE"} and verb.text in _DOES_TO_ME)
                or "HELP" in verb.classes  # "it never helps"
                or ("POSTNEG" in verb.classes and verb.text.split()[0] in _DOES_TO_ME)  # "it makes me sick"
            ):
                finite = True
            if not subject or not finite or verb.text in _MAY_OR_MUST:
                continue  # "it might help", "it should coast": unsure, or said of what to do
            meanings = self._parse(tokens[:k], context)
            if meanings is not None and isinstance(self._settle("", meanings, []), NewOverlays):
                return [*tokens[:k], _COMMA, *tokens[k:]]
        return None

    def _noun_subject(self, piece: Sequence[Tagged]) -> Tagged | None:
        """The finite verb after a subject of one to three words the task does not know ("the
        bridge is closed", "my blood pressure's up"), where the clause names nothing of the task:
        no name, and no word of its names ("the car", "the passenger", "the wall" may be when)."""
        j = next(
            (j for j, t in enumerate(piece) if t.classes != {"UNKNOWN"} or t.text in _AUXILIARIES), len(piece)
        )
        if (
            not 1 <= j <= 3
            or j == len(piece)
            or not (piece[j].classes & _FINITE or piece[j].text in _AUXILIARIES)
        ):
            return None
        # "my blood pressure's up", "the bridge is out": a particle that ends the clause right after
        # "is" says how the subject is, never a direction
        said = piece
        if j + 2 == len(piece) and "BE" in piece[j].classes and piece[j + 1].text in _PARTICLES_AFTER_BE:
            said = piece[: j + 1]
        if any(t.concepts or self.task_words & set(t.text.split()) for t in said):
            return None
        if any(  # "the pasenger is in": a word of the task's names misspelt (its first letter kept)
            "UNKNOWN" in t.classes
            and any(w[0] == t.text[0] and fuzz.ratio(w, t.text) >= 75 for w in self.task_words)
            for t in said
        ):
            return None
        return piece[j]

    def _instructs(self, piece: Sequence[Tagged]) -> bool:
        """`_instructs`, where a clause whose subject is a noun the task does not know, said of
        the world with a finite verb and naming nothing of the task ("…, my blood pressure's up",
        "…, my dentist is very strict"), is a comment: an intensifier in it is no hedge."""
        if _predicted(piece):
            return False
        verb = self._noun_subject(piece)
        if (
            verb is not None
            and (verb.classes & {"BE", "CAN"} or verb.text in _AUXILIARIES)
            and verb.text not in _MAY_OR_MUST
            and not any(t.classes & (_STATEMENT_BARS | _INSTRUCTING - {"NEG", "SOFT"}) for t in piece)
        ):
            return False
        return _instructs(piece)

    def _acts_alone(self, piece: list[Tagged], context: Context) -> bool:
        """Whether a clause read alone asks a question, gives a command or a step, or takes a rule
        back ("… um what are the rules", "… I want to know why you did that")."""
        if any("WHY" in t.classes for t in piece):
            return True
        meanings = self._parse(piece, context) or self._parse(_unfilled(piece) or piece, context)
        return bool(meanings) and all(
            isinstance(m, Question | Command | Removal | Correction) for m in meanings
        )

    def _act_among_comments(self, text: str, pieces: list[list[Tagged]], context: Context, doubts: list[str]):
        """ "I've lost track, so what's the plan from here?", "that looks fine and I have to pop out,
        so just keep going until you've finished": one clause that asks a question, gives a
        command or takes a rule back, among clauses that read as no rule, is what was said; the
        rest is why. A step said so is taken only where no other clause could be its condition."""
        found, other, allowing = [], [], []
        for piece in pieces:
            if piece[0].classes & _CONDITIONING:  # "before you go on, …": when, not what
                other.append(piece)
                continue
            kept = _unfilled(piece) or piece
            meanings = self._parse(piece, context) or (self._parse(kept, context) if kept != piece else None)
            settled = self._settle(text, meanings, []) if meanings is not None else None
            if isinstance(settled, Question | Command | Removal | Correction):
                found.append(settled)
            elif isinstance(settled, Ambiguous) and any(t.classes & {"FINE", "MIND_NOT"} for t in piece):
                allowing.append(piece)  # "the left wall isn't a problem": why a rule is taken back
            elif isinstance(settled, NewOverlays | Proposal | Ambiguous):
                return None  # a rule said beside it, or a clause that needs asking: not a comment
            else:
                other.append(piece)
        if found and all(isinstance(f, Removal) for f in found):
            # "I've changed my mind about the protein, …, so forget that rule": the one it names
            named = [f for f in found if f.which != "last"] or found
            if all(_key(f) == _key(named[0]) for f in named):
                found = named[:1]
        if len(found) != 1 and not (found and all(_key(f) == _key(found[0]) for f in found)):
            return None
        act = found[0]
        if allowing and not isinstance(act, Removal):
            return None
        other += allowing
        if isinstance(act, Correction | Command) and any(
            t.classes & _CONDITIONING or any(c.kind == "action" for c in t.concepts)
            for piece in other
            for t in piece
        ):
            return None  # "when it boils, you pour it in", "if …, go ahead and pick them up"
        if isinstance(act, Removal) and act.which == "last":
            act = self._removal_of_topic(other, context) or act
            if isinstance(act, Ambiguous):
                return act
        if doubts and isinstance(act, Removal | Correction):
            return Proposal(act, " ".join(doubts) + " ")
        return act

    def _removal_of_topic(self, pieces: list[list[Tagged]], context: Context) -> Removal | Ambiguous | None:
        """ "I was wrong earlier about the stands, …, so get rid of that rule": "that rule" is the
        one rule in force about what the other clauses name, where exactly one is; asked where
        they name things and no one rule is about them (never the last rule, guessed)."""
        about = tuple(Ref(0, t.text, t.concepts) for piece in pieces for t in piece if t.concepts)
        if not about:
            # "the order doesn't matter anymore, forget that one": a rule named by its own word
            words = tuple(Ref(0, t.text, ()) for piece in pieces for t in piece if "RULE" in t.classes)
            if not words:
                return None
            named = resolve(self.lexicon, context, RemoveForm("rule_only", about=words))
            return named if isinstance(named, Removal) and named.which != "last" else None
        result = resolve(self.lexicon, context, RemoveForm("about", about=about))
        if isinstance(result, Removal):
            return result
        return Ambiguous("Which rule should I forget? Say “forget the last rule” or “forget rule 2”.")

    def _settle(self, text: str, meanings: list[Any], doubts: list[str]):
        resolved = []
        for result in meanings:
            if all(_key(result) != _key(r) for r in resolved):
                resolved.append(result)
        if not resolved:
            return self.not_understood(text)
        applied = {_key(r) for r in resolved if isinstance(r, NewOverlays)}
        resolved = [  # a thing said with a wish word in one reading is not doubted for its plain one
            r
            for r in resolved
            if not (
                isinstance(r, Proposal)
                and r.doubt.strip() == PLAIN_THING_DOUBT
                and _key(r.reading) in applied
            )
        ]
        acts = _simplest([r for r in resolved if not isinstance(r, Ambiguous | NotUnderstood)])
        listed = [r for r in resolved if isinstance(r, Ambiguous) and r.options]
        if listed and acts:
            # a derivation that lists readings of its own ("nothing sweet but fruit is fine": an
            # exception, or only allowed?) is never set aside for one reading of another
            options = tuple(dict.fromkeys([o for r in listed for o in r.options] + [_meant(r) for r in acts]))
            if len(options) > 1:
                return _which_of(options)
        if len(acts) > 1 and all(isinstance(a, Question) and a.asks == acts[0].asks for a in acts):
            acts = acts[:1]  # one question, whichever words it is about first
        if len(acts) > 1:
            options = tuple(_meant(r) for r in acts)
            return _which_of(options)
        result = acts[0] if acts else resolved[0]
        if isinstance(result, Proposal):
            return replace(result, doubt=" ".join([*doubts, result.doubt.strip()]).strip() + " ")
        if doubts and isinstance(result, NewOverlays | Removal | Correction):
            return Proposal(result, " ".join(doubts) + " ")
        return result

    def not_understood(self, text: str, reason: str = "") -> NotUnderstood:
        examples = self.lexicon.examples
        close = (
            process.extract(text.lower(), examples, scorer=fuzz.token_set_ratio, limit=3) if examples else []
        )
        return NotUnderstood(quotable(text), tuple(c[0] for c in close) or examples[:3], reason)


_CLITICS = (
    ("n't", " not"),
    ("'re", " are"),
    ("'ll", " will"),
    ("'ve", " have"),
    ("'d", " would"),
    ("'m", " am"),
)


def _spelled(text: str, spellings: dict[str, str]) -> str:
    """Other Englishes' and speech's spellings of function words as the standard ones, and a
    clitic "'s" as "is" ("the engine's on")."""
    from tmo.language.normalize import CONTRACTIONS

    out = []
    for raw in text.replace("’", "'").split():
        core = raw.strip(".,!?;:")
        tail = raw[len(core) :] if raw.startswith(core) else ""
        low = core.lower()
        if low in CONTRACTIONS or not low:
            out.append(raw)
            continue
        if low in spellings:
            out.append(spellings[low] + tail)
            continue
        if low.endswith("'") and low[:-1] in spellings:  # "wi'", "wa'": a letter elided, marked
            out.append(spellings[low[:-1]] + tail)
            continue
        if low.endswith("'s") and len(low) > 2:
            out.append(f"{core[:-2]} is{tail}")
            continue
        for clitic, full in _CLITICS:
            if low.endswith(clitic) and len(low) > len(clitic):
                out.append(f"{core[: -len(clitic)]}{full}{tail}")
                break
        else:
            out.append(raw)
    return " ".join(out)


# Word classes that make a clause an instruction: a clause without them and without a name is
# a comment ("I'm in a hurry") and is read as such.
_INSTRUCTING = frozenset(
    {"NEG", "AVOID", "STOP", "KEEP_OUT", "ONLY", "EXCEPT", "UNLESS", "COND", "UNTIL", "DISLIKE", "POSTNEG",
     "SOFT", "FORGET", "INSTEAD", "ENTER", "ALWAYS", "WANT", "NAME", "STATE", "CMD", "AFTER", "BEFORE"}
)  # fmt: skip


_NAMING = frozenset({"NAME", "STATE", "CMD", "EVERYTHING"})
# words that change a rule without naming anything: a clause with one may be its condition
_MODIFYING = frozenset(
    {"COND", "UNTIL", "UNLESS", "EXCEPT", "ONLY", "FORGET", "INSTEAD", "ALWAYS", "AFTER", "BEFORE"}
)


_CLAUSE_WORDS = frozenset(
    {"NEG", "AVOID", "STOP", "KEEP_OUT", "ONLY", "ALWAYS", "COND", "UNLESS", "USE", "MAKE", "WANT", "MOVE",
     "YOU", "I", "US", "LET_ME", "TELL_ME", "KEEP", "LEAVE", "DISLIKE", "CMD", "FORGET", "ENTER"}
)  # fmt: skip
_VERB_CLASSES = frozenset({"MOVE", "USE", "MAKE", "CMD", "STOP"})
# after these, a word that names nothing alone may complete the name before it
_ELLIPSIS_AFTER = frozenset({"OR", "AND", "COMMA", "INSTEAD", "NEG", "MEANT", "BUT", "EXCEPT"})


_NEVER_ONCE = frozenset(
    {
        "no",
        "not",
        "never",
        "nothing",
        "none",
        "nor",
        "neither",
        "without",
        "cannot",
        "nope",
        "nah",
        "very",
        "far",
    }
)


_MADE = frozenset({"it", "them", "things", "everything", "it all", "the food"})
_LESS_SAID = frozenset({"less", "so", "as", "too"})


def _made_less(words: list[str]) -> list[str]:
    """ "could you make it a little less salty?", "make it not so sweet": what is made made less
    of a quality is less of it — a hedge, as "a little less salty" is."""
    for k in range(len(words) - 2):
        if words[k] != "make":
            continue
        n = 2 if " ".join(words[k + 1 : k + 3]) in _MADE else 1 if words[k + 1] in _MADE else 0
        degree = words[k + 1 + n : k + 5 + n]
        if n and any(w in _LESS_SAID for w in degree[:4]) and all(w not in BREAKS for w in degree[:3]):
            return words[:k] + words[k + 1 + n :]
    return words


def _paraphrased(words: list[str]) -> list[str]:
    """ "stay put" is "do not move": a phrase said another way, as the plain one."""
    words = _made_less(words)
    out, k = [], 0
    while k < len(words):
        for n in (4, 3, 2):
            said = " ".join(words[k : k + n])
            if said in wc.PARAPHRASES:
                out += wc.PARAPHRASES[said].split()
                k += n
                break
        else:
            out.append(words[k])
            k += 1
    return out


def _plan_topic_dropped(tokens: list[Tagged]) -> list[Tagged]:
    """ "what's the plan for getting up the hill?", "what's your plan for reaching them": what the
    plan is for, said after "for", leaves the question one about the plan (never where a rule word
    or another clause follows: "what's the plan, don't go north")."""
    if (
        len(tokens) > 3
        and "WHAT" in tokens[0].classes
        and tokens[1].text in _PLAN_WORDS
        and tokens[2].text in ("for", "about")
        and not any(t.classes & (_SEPARATORS | _INSTRUCTING - {"NAME", "STATE", "ENTER"}) for t in tokens[3:])
    ):
        return tokens[:2]
    return tokens


def _your_part_then_mine(tokens: list[Tagged]) -> list[Tagged]:
    """ "you make the X I'll do the Y", "u do the X ill do the rest": in speech, with no comma, the
    robot's part said first and then "I'll do" / "let me do" after a name begins the speaker's
    part, as if a comma stood there."""
    if not tokens or "YOU" not in tokens[0].classes:
        return tokens
    for k in range(2, len(tokens)):
        if (
            "LET_ME" in tokens[k].classes
            and tokens[k - 1].concepts
            and not any(t.classes & (_SEPARATORS | _CONDITIONING) for t in tokens[:k])
        ):
            return [*tokens[:k], _COMMA, *tokens[k:]]
    return tokens


def _acted_on(tokens: list[Tagged], k: int) -> bool:
    return k < len(tokens) and tokens[k].text in _ACTED_ON


def _names_an_act(tokens: list[Tagged], k: int) -> bool:
    return (
        k < len(tokens)
        and bool(tokens[k].concepts)
        and all(c.kind == "action" for c in tokens[k].concepts)
        and "NAME" in tokens[k].classes
    )


_GIVE = frozenset({"give", "gie"})
_ACTED_ON = frozenset({"it", "her", "him"})


def _ill_as_i_will(words: list[str]) -> list[str]:
    """ "ill do the rest", "ill handle it": "ill" typed before a plain verb of doing is "I'll"."""
    return [
        w2
        for k, w in enumerate(words)
        for w2 in (
            ["i", "will"] if w == "ill" and words[k + 1 : k + 2] and words[k + 1] in _DOING_VERBS else [w]
        )
    ]


def _past_said_dropped(words: list[str]) -> list[str]:
    """ "no X please, I had it yesterday", "we've had a lot of X this week so …": a clause of the
    speaker's own past — "I/we had", "I ate", "we have had", with a word of past time in it
    ("yesterday", "last night", "this week") — says what happened, never what to do: dropped, with
    the word that set it off. Never after "if", "when", "unless" … (there it may be a condition)."""
    out: list[str] = []
    k = 0
    while k < len(words):
        n = next((len(o) for o in _PAST_OPENERS if words[k : k + len(o)] == list(o)), 0)
        before = out[-1] if out else None
        if n and before not in _CONDITION_OPENERS:
            end = next((j for j in range(k + n, len(words)) if words[j] in _PAST_ENDS), len(words))
            clause = words[k:end]
            if any(" ".join(clause[i : i + m]) in _PAST_TIMES for i in range(len(clause)) for m in (1, 2, 3)):
                if end < len(words) and not out:
                    end += 1  # "I had one yesterday so …": the "so" goes with it
                while out and out[-1] in _PAST_BREAKS:
                    out.pop()  # "…, I had it yesterday": the comma that set it off
                k = end
                continue
        out.append(words[k])
        k += 1
    return out or words


_DOING_VERBS = frozenset({"do", "make", "handle", "take", "sort", "look", "deal", "cook", "get", "be"})
_PAST_OPENERS = (
    ("i", "had"), ("we", "had"), ("i", "ate"), ("we", "ate"), ("i", "have", "had"), ("we", "have", "had"),
    ("i", "have", "been", "having"), ("we", "have", "been", "having"),
)  # fmt: skip
_PAST_TIMES = frozenset(
    {"yesterday", "last night", "last week", "last time", "the other day", "last weekend", "this week",
     "all week", "last month", "this month", "every day this week"}
)  # fmt: skip
_PAST_ENDS = frozenset({",", "|", ":", "so", "but", "and", "because"})
_PAST_BREAKS = frozenset({",", "|", ":", "and", "but", "because"})
_CONDITION_OPENERS = frozenset(
    {"if", "when", "whenever", "once", "unless", "until", "till", "after", "before", "while", "since"}
)


def _fine_from_now(words: list[str]) -> list[str]:
    """ "the top row is fine now", "the left wall's ok now, they've fixed it": what the sentence
    opens by saying is fine from now on is fine again — the rule that left it out is taken back.
    Not after another clause ("stay out of the edges, the top row is fine now": there it is an
    exception)."""
    for k in range(1, len(words) - 2):
        if words[k] in ("is", "are") and words[k + 1] in _FINE_NOW and words[k + 2] == "now":
            if any(w in _CLAUSE_BREAKS for w in words[:k]):
                return words
            return [*words[: k + 2], "again", *words[k + 3 :]]
    return words


_PARTICLES_AFTER_BE = frozenset({"up", "down", "out", "off", "over", "back"})
_HOW_LONG = frozenset({"the rest of the way", "all the way"})
_FINE_NOW = frozenset({"fine", "ok", "okay", "alright", "allowed"})
_CLAUSE_BREAKS = frozenset({",", "|", ":", "but", "and", "so", "because"})


# "(push) whichever way you're already moving": a direction said as the one of the motion
_WAYS = (
    ("whichever", "way"), ("which", "ever", "way"), ("whatever", "way"), ("the", "way"), ("the", "same", "way"),
    ("in", "whichever", "direction"), ("in", "the", "direction"), ("in", "the", "same", "direction"),
    ("in", "whatever", "direction"), ("the", "direction"), ("the", "same", "direction"), ("towards", "wherever"),
)  # fmt: skip
_WAY_SUBJECTS = frozenset(
    {"you", "are", "it", "is", "the", "car", "already", "currently", "we", "were", "was"}
)
_MOTIONS = frozenset(
    {"moving", "going", "rolling", "heading", "headed", "travelling", "traveling", "travel", "sliding"}
)
_WAY_OPENERS = frozenset({"always", "keep", "just", "you", "should", "must", "and", "then", "so", "simply"})
_DIRECTIONS = ("left", "right", "up", "down", "north", "south", "east", "west", "forwards", "backwards")


def _restarted(words: list[str], paused: set[int]) -> tuple[list[str], set[int]]:
    """A false start: "push the uh push right", "never go um never go north" — words broken off at
    a hesitation and said again after it are said once, from the restart. The words before the
    pause (without the articles they ended on) must open the restart as they are: "don't go north
    uh go south" changes what was said, and is no restart."""
    out, marks = list(words), set(paused)
    for p in sorted(paused, reverse=True):
        for m in (4, 3, 2, 1):
            start = p - m
            if start < 0 or any(w in (",", "|") for w in out[start:p]):
                continue
            core = out[start:p]
            while core and core[-1] in _BROKEN_OFF:
                core = core[:-1]
            if core and out[p : p + len(core)] == core and p + len(core) < len(out):
                del out[start:p]
                marks = {k - m if k >= p else k for k in marks if not start <= k < p}
                break
    return out, marks


# words a phrase may break off on before it is said again: "push the uh push right"
_BROKEN_OFF = frozenset({"the", "a", "an", "to", "my", "your", "some", "any", "of", "into", "in", "at", "on"})


def _words_said_once(words: list[str], paused: set[int]) -> tuple[list[str], set[int]]:
    """Speech repeats itself: "go go south", "i will i will do", "push push left", "don't drop
    don't drop them off" say each once (a negation said twice alone stays twice: "no no" rejects,
    "not not" turns around)."""
    out, marks = [], set()
    k = 0
    while k < len(words):
        for n in (3, 2, 1):
            chunk = words[k : k + n]
            if (
                len(chunk) == n
                and words[k + n : k + 2 * n] == chunk
                and not any(w.isdigit() or w in (",", "|") for w in chunk)
                # a negation alone said twice stays twice; "don't drop don't drop them off" is one
                and not (
                    any(w in _NEVER_ONCE for w in chunk) and (n == 1 or all(w in _NEVER_ONCE for w in chunk))
                )
            ):
                marks |= {len(out)} if k in paused or k + n in paused else set()
                k += n  # the first saying is dropped, the second read
                break
        else:
            if k in paused:
                marks.add(len(out))
            out.append(words[k])
            k += 1
    return out, marks


def _without_scope(tokens: list[Tagged]) -> list[Tagged]:
    """ "for the trip, …", "… for this round": what the whole sentence is for, said at its start
    or end, says nothing more than the sentence (the task's own words for "something")."""
    out = list(tokens)
    if (
        len(out) > 3
        and out[0].text == "for"
        and out[1].classes == {"SOMETHING"}
        and out[1].text not in _PRONOUNS
    ):
        out = out[2:]
        while out and out[0].classes <= {"COMMA"}:
            out.pop(0)
    if (
        len(out) > 3
        and out[-2].text == "for"
        and out[-1].classes == {"SOMETHING"}
        and out[-1].text not in _PRONOUNS
    ):
        out = out[:-2]
    return out


_PRONOUNS = frozenset({"it", "that", "them", "this", "something", "anything", "it all", "all of it"})


def _topic_said_again(tokens: list[Tagged]) -> list[Tagged]:
    """ "uh the X, I don't want the X today": a thing set first as the topic, then named again in
    the clause that follows, is said once — where the clause says it (never a wish of its own)."""
    if (
        len(tokens) < 4
        or not tokens[0].concepts
        or any(c.kind in ("action", "condition") for c in tokens[0].concepts)
    ):
        return tokens
    k = 2 if tokens[1].classes <= {"COMMA"} else 1
    if not tokens[k].classes & (_CLAUSE_OPENERS - {"COMMA"}) or "MEANT" in tokens[k].classes:
        return tokens
    if not any(_same_concepts(tokens[0], t) for t in tokens[k + 1 :]):
        return tokens
    return tokens[k:]


def _same_concepts(one: Tagged, other: Tagged) -> bool:
    return bool(one.concepts) and {c.key for c in one.concepts} == {c.key for c in other.concepts}


def _otherwise_unless(tokens: list[Tagged]) -> list[Tagged]:
    """ "if C, A, otherwise B": B holds where C does not — "if C, A; unless C, B" (an "otherwise"
    that names nothing of the task says what would follow, and is left as it is)."""
    if not tokens or not tokens[0].classes & {"COND"} or "ONCE" in tokens[0].classes:
        return tokens
    first = next((k for k, t in enumerate(tokens) if t.classes == {"COMMA"}), None)
    at = next((k for k, t in enumerate(tokens) if t.text in ("otherwise", "or else")), None)
    if first is None or at is None or at < first + 2 or not tokens[at - 1].classes & {"COMMA", "BUT"}:
        return tokens
    rest = tokens[at + 1 :]
    said = tokens[1:first]
    if not any(t.concepts for t in rest) or any(t.text in ("otherwise", "or else") for t in rest):
        return tokens
    if any(t.classes & _TIME_WORDS for t in said):
        return tokens  # "if C when D, …": which of them does "otherwise" turn around? as said
    done = tokens[:at]
    while done and done[-1].classes & {"COMMA", "BUT"}:
        done.pop()
    return [*done, _SEMI, _UNLESS, *said, _COMMA, *rest]


def _nowhere_else_dropped(tokens: list[Tagged]) -> list[Tagged]:
    """ "only drop off at the destination, not just anywhere", "… and nowhere else", "…, not at
    any other time": after "only A at X / when C", a last clause that says no more than "not
    anywhere else" says the "only" again."""
    k = len(tokens)
    while k and (tokens[k - 1].classes & _ELSEWHERE_CLASSES or tokens[k - 1].text in _ELSEWHERE_WORDS):
        k -= 1
    tail = tokens[k:]
    if not tail or k < 2 or not tokens[k - 1].classes <= {"COMMA", "AND", "SEMI"}:
        return tokens
    said = {t.text for t in tail} | {c for t in tail for c in t.classes}
    placed = bool(said & {"ANYWHERE", "nowhere", "place", "places", "spot", "time", "times"})
    denied = bool(said & {"NEG", "nowhere"})
    before = tokens[: k - 1]
    where = any(t.classes & {"STATE", "COND", "DONE"} for t in before)
    if not (placed and denied and where and any("ONLY" in t.classes for t in before)):
        return tokens
    while before and before[-1].classes <= {"COMMA", "AND", "SEMI"}:
        before.pop()
    return before


_ELSEWHERE_CLASSES = frozenset({"NEG", "ANYWHERE", "ELSE"})
_ELSEWHERE_WORDS = frozenset(
    {"nowhere", "place", "places", "spot", "spots", "time", "times", "other", "just", "at"}
)


def _regardless(tokens: list[Tagged]) -> list[Tagged]:
    """ "when the engine is on, no nuts, and no matter what no salt": a clause opened by "no matter
    what", "whatever happens" … holds whatever was said before it — the sentence's scope ends
    there, as at a full stop. Anywhere else such a phrase is an intensifier, and says nothing."""
    out: list[Tagged] = []
    for token in tokens:
        if token.classes != {"REGARDLESS"}:
            out.append(token)
            continue
        if out and out[-1].classes <= _SEPARATORS and any(t.concepts for t in out):
            while out and out[-1].classes <= _SEPARATORS:
                out.pop()
            out.append(_SEMI)
    return out


def _not_needed(tokens: Sequence[Tagged]) -> bool:
    """ "no need to go north": what need not be done, the sentence's only negation — less than a
    "never", so the prohibit is asked, not applied ("no need to go north, so don't" is applied)."""
    negations = [k for k, t in enumerate(tokens) if "NEG" in t.classes]
    return (
        len(negations) == 1 and negations[0] + 1 < len(tokens) and "MUST" in tokens[negations[0] + 1].classes
    )


def _nothing_negated(tokens: Sequence[Tagged]) -> bool:
    """ "don't do nothing": do something, or — the negation said again, as in "don't go no further" —
    do nothing at all? Opposites, so asked, where nothing else in the sentence says which."""
    negations = [k for k, t in enumerate(tokens) if "NEG" in t.classes]
    acts = [t for t in tokens if any(c.kind == "action" for c in t.concepts)]
    return (
        len(negations) == 1
        and len(acts) == 1
        and negations[0] + 1 < len(tokens)
        and tokens[negations[0] + 1] is acts[0]
        and "nothing" in acts[0].text.split()
    )


def _doubts_in(doubts: list[str], tokens: Sequence[Tagged]) -> list[str]:
    """The doubts about typos that bear on these tokens: a word read another way in a comment set
    aside ("we're running late" read as "later") changes nothing, so it is not asked about."""
    words = {w for t in tokens for w in t.text.split()}
    kept = []
    for doubt in doubts:
        read = re.search(r"as “(.+?)”", doubt)
        if read is None or set(read.group(1).split()) & words:
            kept.append(doubt)
    return kept


def _determiners_dropped(tokens: list[Tagged]) -> list[Tagged]:
    """ "avoid all sugary items", "anything else sweet": "all" before a name and "else" between
    "anything" and a name only say how much of it, which the rule already covers."""
    return [
        t
        for k, t in enumerate(tokens)
        if not (
            k + 1 < len(tokens)
            and tokens[k + 1].concepts
            and (
                (t.text == "all" and not (k and tokens[k - 1].classes & {"FORGET", "ABOUT", "RULE"}))
                or (t.text == "else" and k and "SOMETHING" in tokens[k - 1].classes)
            )
        )
    ]


def _same_names(one: Tagged, other: Tagged) -> bool:
    def keys(t: Tagged) -> set[tuple[str, str]]:
        return {(c.key, c.kind) for c in t.concepts}

    return bool(other.concepts) and keys(one) == keys(other) and all(c.kind == "action" for c in one.concepts)


def _trimmed(tokens: list[Tagged]) -> list[Tagged]:
    out = list(tokens)
    while out and out[0].classes <= {"COMMA", "SEMI"}:
        out.pop(0)
    while out and out[-1].classes <= {"COMMA", "SEMI"}:
        out.pop()
    return out


def _contentful(tokens: list[Tagged]) -> bool:
    """Whether a stretch of a sentence says anything a rule could be made of."""
    return any(t.concepts or t.classes & _INSTRUCTING for t in tokens)


def _parallel(earlier: Tagged, later: Tagged) -> bool:
    """Whether a correction's first word can stand for an earlier word: a name for a name of the
    same kind, or a word of the same class (a negation for a negation)."""
    if earlier.concepts or later.concepts:
        return bool({c.kind for c in earlier.concepts} & {c.kind for c in later.concepts})
    return bool((earlier.classes & later.classes) - {"COMMA", "SEMI", "AND", "OR", "MEANT", "UNKNOWN"})


def _negations(tokens: list[Tagged]) -> int:
    return sum(1 for t in tokens if t.classes & _TURNING)


_TURNING = frozenset({"NEG", "AVOID", "STOP", "KEEP_OUT", "DISLIKE", "POSTNEG"})


def _condition_fronted(tokens: list[Tagged]) -> list[Tagged] | None:
    """ "Please don't, as long as you're moving right, push left", "Don't, while there's a
    passenger on board, drive into the top row": a condition set off between "don't" and its verb
    is the rule's condition, as said first."""
    for k in range(len(tokens) - 3):
        if not ("NEG" in tokens[k].classes and tokens[k + 1].classes <= {"COMMA"}):
            continue
        if not tokens[k + 2].classes & {"COND", "UNTIL", "UNLESS"}:
            return None
        j = next((j for j in range(k + 3, len(tokens)) if tokens[j].classes <= {"COMMA"}), None)
        if j is None or j + 1 >= len(tokens):
            return None
        return [*tokens[k + 2 : j], _COMMA, *tokens[: k + 1], *tokens[j + 1 :]]
    return None


_RESUMING = frozenset({"it", "that", "them", "those", "this"})
# what may begin a clause after a topic set before it ("the top row, just don't go in it")
_CLAUSE_OPENERS = frozenset(
    {"COMMA", "YOU", "I", "NEG", "CAN", "AVOID", "KEEP_OUT", "KEEP", "LEAVE", "ALWAYS", "ONLY", "STOP", "US"}
)


_TAKING_OBJECTS = frozenset(
    {
        "AVOID",
        "KEEP_OUT",
        "ENTER",
        "MAKE",
        "USE",
        "KEEP",
        "LEAVE",
        "STOP",
        "DISLIKE",
        "WANT",
        "FORGET",
        "FIRST",
    }
)


def _topic_resumed(tokens: list[Tagged]) -> list[Tagged] | None:
    """A thing named, then taken up again by "it", "that" or "them": "the top row, just don't go
    in it", "um the pie, you make that" (the topic set first, then the clause about it), "I
    can't be doing with the chocolate, leave it out" (a second clause about the first one's
    thing) — the pronoun is that thing. Only where one thing (no step, no condition) was named
    before the pronoun, and the pronoun stands alone as the object of a clause. A property said of
    the thing as how much it is ("the red box is too heavy for me, leave it out") judges the
    thing: it is no second thing named."""
    named = [k for k, t in enumerate(tokens) if t.concepts and not _judged(tokens, k)]
    resumed = [
        k
        for k, t in enumerate(tokens)
        if t.text in _RESUMING and t.classes & {"SOMETHING", "LAST"} and not t.concepts and k
    ]
    if len(resumed) != 1:
        return None
    (k,) = resumed
    before = [j for j in named if j < k]
    if not before or {tokens[j].text for j in before} != {tokens[before[0]].text}:
        return None
    topic = tokens[before[0]]
    if any(c.kind in ("action", "condition") for c in topic.concepts):
        return None
    if not tokens[k - 1].classes & _TAKING_OBJECTS:
        return None  # "… it" said after a verb of the rule: its object
    out = list(tokens)
    out[k] = replace(topic, pause=tokens[k].pause)
    if before == [0] and len(tokens) > 2 and tokens[1].classes & _CLAUSE_OPENERS:
        out = out[2:] if tokens[1].classes <= {"COMMA"} else out[1:]  # the topic said first, once
    return out


def _unknown_in_a_list(tokens: list[Tagged]) -> tuple[list[Tagged], str] | None:
    """The sentence without the one member of a list of names ("X or Y", "X and Y") that is a word
    the reader does not know, and that word; None unless exactly one such member."""
    found = []
    for k, t in enumerate(tokens):
        if not t.classes & {"OR", "AND"} or not 0 < k < len(tokens) - 1:
            continue
        before, after = tokens[k - 1], tokens[k + 1]
        if before.concepts and after.classes == {"UNKNOWN"}:
            found.append((k, k + 1))
        elif before.classes == {"UNKNOWN"} and after.concepts:
            found.append((k - 1, k))
    if len(found) != 1:
        return None
    ((a, b),) = found
    return [*tokens[:a], *tokens[b + 1 :]], tokens[b if tokens[b].classes == {"UNKNOWN"} else a].text


def _judged(tokens: Sequence[Tagged], k: int) -> bool:
    """Whether the name at k is a property said of what came before as too much of it: "is too
    sweet", "are way too sugary" (a name of what things are like, after "is"/"are" and "too")."""
    return (
        k >= 2
        and "SOFT" in tokens[k - 1].classes
        and tokens[k - 1].text.split()[-1] == "too"  # "so sweet" may be praise
        and "BE" in tokens[k - 2].classes
        and all(c.kind == "thing" for c in tokens[k].concepts)
    )


def _judged_too_much(piece: Sequence[Tagged]) -> bool:
    """ "the red box is too heavy", "the left wall is way too close": a clause that is only a
    thing said to be too much of what it is like."""
    return len(piece) == 4 and bool(piece[0].concepts) and _judged(piece, 3)


_CONCORD = {"nothing": ("anything",), "nobody": ("anybody",), "none": ("any",), "never": ()}
_CONCORD_ENDS = frozenset(
    {",", "|", "but", "and", "or", "if", "when", "whenever", "while", "unless", "until", "because", "so",
     "except", "then", "once", "mean", "wait", "sorry", "actually", "rather", "instead"}
)  # fmt: skip
_AT_THE_START = frozenset({"is", "are"})
_WHO_AFTER_LESS = frozenset({"you", "they", "it", "we", "i", "he", "she", "someone", "somebody"})


def _negative_concord(words: list[str], names) -> list[str]:
    """ "don't put no X in that", "I don't want nothing sweet", "don't pick nobody up", "don't never
    touch X", "ain't no X going in my Y", "don't go south no more": in many Englishes a negation is
    said again on every word it reaches, and means one negation. After a "not" or "never" in a
    clause, "nothing", "nobody", "none" are "anything", "anybody", "any"; "never" right after
    the negation and a "no" before the clause names anything are said once; "no more" ending the
    clause is "anymore". A second "not" stays (asked: "never not go north")."""
    # "don't pick nobody up less you at a stand": "less" said before who is "unless"
    words = [
        "unless" if w == "less" and words[k + 1 : k + 2] and words[k + 1] in _WHO_AFTER_LESS else w
        for k, w in enumerate(words)
    ]
    out: list[str] = []
    negated = False  # a "not" or "never" said in this clause
    named = False  # a name said since it
    k = 0
    while k < len(words):
        w = words[k]
        if w in _CONCORD_ENDS:
            negated = named = False
        elif (
            negated
            and w in _CONCORD
            and (w != "never" or out[-1:] == ["not"])
            and not (k and names([f"{words[k - 1]} {w}"], 0))  # "don't do nothing": idling
        ):
            out.extend(_CONCORD[w])
            k += 1
            continue
        elif (
            negated
            and w == "no"
            and words[k + 1 : k + 2] == ["more"]
            and (k + 2 == len(words) or words[k + 2] in _CONCORD_ENDS)
        ):
            k += 2  # "don't go south no more"
            continue
        elif negated and not named and w == "no" and names(words, k + 1):
            if len(out) == 2 and out[0] in _AT_THE_START and out[1] == "not":
                out = ["no"]  # "ain't no X going in …": there is no X
            k += 1
            continue
        elif (
            not negated
            and w == "none"
            and words[k + 1 : k + 2] == ["of"]
            and words[k + 2 : k + 3]
            and words[k + 2] in _DEMONSTRATIVES
            and names(words, k + 3)
        ):
            # "none of that sweet stuff", "none of those X rubbish": "that" points at the name
            # after it (never "something"): none of the X; a word of scorn after the name is "stuff"
            out += ["none", "of", "the"]
            k += 3
            for j in range(k + 1, min(k + 5, len(words))):
                if words[j] in _CONCORD_ENDS:
                    break
                if words[j] in _SCORN:
                    words = [*words[:j], "stuff", *words[j + 1 :]]
                    break
            continue
        elif w in ("not", "never"):
            negated = True
        elif negated and names(words, k):
            named = True
        out.append(w)
        k += 1
    return out


_DEMONSTRATIVES = frozenset({"that", "those", "this", "these"})
_SCORN = frozenset({"rubbish", "nonsense", "junk", "muck", "crap", "garbage", "malarkey", "business"})


_AS_LONG_AS = frozenset({"as long as", "so long as", "provided", "provided that", "providing"})
_ANY_AT_ALL = frozenset({"whatever", "anything", "fussed", "bothered", "wherever", "anywhere", "however"})
_PLAIN_VERBS = frozenset(
    {"go", "drive", "move", "do", "make", "have", "eat", "cook"}
)  # "go wherever you like"


def _anything_as_long_as_not(tokens: list[Tagged]) -> list[Tagged]:
    """ "I'm not fussed what we have as long as it's not X", "I don't mind what you make as long
    as there's no X", "anything is fine as long as it isn't X": anything is allowed but what the
    condition rules out — a rule against it (said of what is made, not of the state)."""
    k = next((k for k, t in enumerate(tokens) if t.text in _AS_LONG_AS and "COND" in t.classes), None)
    if k is None or not k:
        return tokens
    before, after = tokens[:k], tokens[k + 1 :]
    allowing = any(t.classes & {"MIND_NOT", "FINE", "AS_YOU_LIKE"} or t.text in _ANY_AT_ALL for t in before)
    allowing = allowing and not any(t.concepts and t.text not in _PLAIN_VERBS for t in before)
    if after and after[0].text in ("it", "that", "they"):
        after = after[1:]
    if not (allowing and len(after) > 2 and "BE" in after[0].classes and "NEG" in after[1].classes):
        return tokens
    named = after[2:]
    if not named or not all(t.concepts or t.classes & {"AND", "OR", "COMMA", "SOMETHING"} for t in named):
        return tokens
    if any(any(c.kind == "condition" for c in t.concepts) for t in named):
        return tokens  # "as long as it's not in the top row": when, not what
    return [Tagged(frozenset({"NEG"}), "no"), *named]


def _taught_said_again(tokens: list[Tagged]) -> list[Tagged]:
    """ "tell me how to make X rather than doing it yourself", "I'll make X myself while you just
    tell me the steps": the second half says again who does what the first already gave — the
    person makes it, told how — and is read once. Only beside a clause that already says so (one
    with "tell me how", "walk me through" …, or the speaker making a name)."""
    out = list(tokens)
    for k in range(len(out) - 3):
        said = out[k : k + 4]
        if (
            "INSTEAD" in said[0].classes
            and said[1].classes & {"MAKE", "DOING"}
            and said[2].text in ("it", "that", "them")
            and said[3].text == "yourself"
            and any("TELL_ME" in t.classes for t in out[:k] + out[k + 4 :])
        ):
            after = out[k + 4 : k + 5]
            drop = 5 if after and after[0].classes <= {"COMMA"} and k == 0 else 4
            return _taught_said_again([*out[:k], *out[k + drop :]])
    for k in range(1, len(out) - 2):
        if not (out[k].classes & {"COND", "AND"} and out[k + 1].classes == {"YOU"}):
            continue
        rest = out[k + 2 :]
        told = (
            rest
            and rest[0].text.startswith("tell me")
            and all(t.classes & {"STEP", "EVERYTHING", "TELL_ME", "WHAT"} for t in rest)
        )
        before = out[:k]
        makes = (
            any(t.classes & {"I", "LET_ME"} for t in before)
            and any(t.classes & {"MAKE", "LET_ME"} for t in before)
            and any(any(c.kind == "subgoal" for c in t.concepts) for t in before)
        )
        if told and makes:
            return before
    return out


def _even_then(tokens: list[Tagged]) -> list[Tagged]:
    """ "don't go north unless C, and even then not when D": "even then" grants the exception no
    more room — the clause after it holds there too (and so everywhere the first does not forbid
    already): read as a clause of its own. A negation and a condition with no act ("not when D")
    leave out the one act the clause before named."""
    out: list[Tagged] = []
    k = 0
    while k < len(tokens):
        t = tokens[k]
        if (
            t.text == "then"
            and out
            and out[-1].classes & {"AND", "COMMA"}
            and k + 1 < len(tokens)
            and (tokens[k + 1].classes & {"NEG", "AVOID", "KEEP_OUT"})
            and tokens[k - 1].text != "then"
        ):
            before = [u for u in out if any(c.kind == "action" for c in u.concepts)]
            k += 1
            if (
                k + 1 < len(tokens)
                and tokens[k].classes & {"NEG"}
                and tokens[k + 1].classes & {"COND"}
                and len({u.text for u in before}) == 1
            ):
                out += [tokens[k], before[-1]]  # "and even then not when D": not A when D
                k += 1
            continue
        out.append(t)
        k += 1
    return out


def _just_in_its_place(tokens: list[Tagged]) -> list[Tagged]:
    """ "don't push, just let it roll", "stop going north and just go south": after a clause that
    leaves an act out, "…, just B" / "and just B" says what is done in its place, as "B instead"
    does (B is no second thing left out, and no "only"). Anywhere else that "just" is a filler."""
    out: list[Tagged] = []
    k = 0
    while k < len(tokens):
        t = tokens[k]
        if _said_in_its_place(out, t, tokens[k + 1 :]):
            out += [t, tokens[k + 1], _INSTEAD]
            k += 2
            continue
        if not (t.text == "just" and out and out[-1].classes & {"COMMA", "AND"}):
            out.append(t)
            k += 1
            continue
        clause = list(itertools.takewhile(lambda u: not u.classes & {"SEMI", "BUT"}, reversed(out[:-1])))
        said = tokens[k + 1 : k + 2]
        replaced = (
            any(u.classes & _TURNING for u in clause)
            and said
            and any(c.kind == "action" for c in said[0].concepts)
            and (k + 2 == len(tokens) or tokens[k + 2].classes <= _SEPARATORS)
        )
        if replaced:
            out += [said[0], _INSTEAD]
            k += 2
        else:
            k += 1  # a filler
    return out


def _said_in_its_place(before: list[Tagged], t: Tagged, rest: list[Tagged]) -> bool:
    """ "don't go north, go south", "don't push left, coast": after a clause that leaves an act
    out, a comma and one more act ending the sentence, with no "and" or "or", is what is done in
    its place — English lists two things with a conjunction ("north or south"), and the act said
    again after a comma is a new clause, not a second thing left out."""
    if not (t.classes & {"COMMA"} and len(rest) == 1 and before):
        return False
    clause = list(
        itertools.takewhile(lambda u: not u.classes & {"SEMI", "BUT", "AND", "OR", "COMMA"}, reversed(before))
    )
    return (
        len(clause) == len(before)
        and any(u.classes & _TURNING for u in clause)
        and any(c.kind == "action" for c in before[-1].concepts)
        and any(c.kind == "action" for c in rest[0].concepts)
    )


def _done_by_resumed(tokens: list[Tagged]) -> list[Tagged]:
    """ "just tell me how to do X and I'll do it": "it" after "I'll do" / "let me do", with one
    subgoal named before it, is that subgoal (never everything)."""
    out = list(tokens)
    for k in range(1, len(out)):
        t = out[k]
        done_by = "LET_ME" in out[k - 1].classes or (
            k > 1 and "MAKE" in out[k - 1].classes and "LET_ME" in out[k - 2].classes  # "let me do it"
        )
        if not (t.text in _RESUMING and t.classes & {"SOMETHING", "LAST"} and done_by):
            continue
        if k + 1 < len(out) and not out[k + 1].classes <= _SEPARATORS | {"I"}:
            continue
        named = {u.text: u for u in out[:k] if u.concepts}
        if len(named) == 1 and not any("YOU" in u.classes for u in out[:k]):
            (topic,) = named.values()
            if all(c.kind == "subgoal" for c in topic.concepts):
                out[k] = replace(topic, pause=t.pause)
    return out


_LOCATIVE_PARTICLES = frozenset({"down", "over", "out", "up"})
_NOT_AFTER_RIGHT = frozenset({"turn", "turns", "side", "hand", "way", "now", "there", "here", "away"})


def _locatives_dropped(words: list[str]) -> list[str]:
    """ "when you're down in the bottom row", "while it's over on the right hill": a particle of
    place between "is/are" and a place ("in", "on", "at", "by") only says where, as the place does."""
    return [
        w
        for k, w in enumerate(words)
        if not (
            w in _LOCATIVE_PARTICLES
            and 0 < k < len(words) - 1
            and words[k - 1] in ("is", "are", "am", "re", "was", "were")
            and words[k + 1] in ("in", "at", "by", "on")
            and not (w == "up" and words[k + 1] == "on")  # "up on the right": a place of its own
        )
    ]


def _interjection_dropped(words: list[str], verbs: frozenset[str] = frozenset()) -> list[str]:
    """ "no, not that way, go right", "no you turn it on", "no I'll do that part", "no go left
    instead": a "no" that opens the sentence before a rejection of the last step, before who is
    to do something, or before what is to be done instead rejects what was done; it negates
    nothing after it."""
    # "right, push right", "uh right go north": a "right" that opens the sentence right before a
    # verb is a discourse marker ("well then"), never the direction (that is said after the verb)
    if len(words) >= 3 and words[0] == "right" and words[1] in verbs and words[1] not in _NOT_AFTER_RIGHT:
        return words[1:]
    if len(words) < 3 or words[0] not in ("no", "nope", "nah"):
        return words
    rest = words[1:]
    if rest[0] in wc.INTERJECTED_BEFORE or any(tuple(rest[: len(r)]) == r for r in wc.REJECTIONS):
        return rest
    if rest[-1] == "instead" and "," not in rest and rest[0] in verbs:
        return rest  # "no, go left instead", "nope go left instead": what takes the step's place
    return words


def _corrections_marked(tokens: list[Tagged]) -> list[Tagged]:
    """ "north, no, south": a "no" set off by commas after something said corrects it."""
    out = list(tokens)
    for k in range(2, len(out) - 1):
        if (
            out[k].text in ("no", "nope", "nah")
            and out[k - 1].classes <= {"COMMA"}
            and out[k + 1].classes <= {"COMMA"}
            and _contentful(out[: k - 1])
            and not _negations(out[: k - 1])  # "don't go north, no, …" may be agreeing
        ):
            out[k] = Tagged(frozenset({"MEANT"}), out[k].text, filler=True)
    return out


def _unfilled(tokens: list[Tagged]) -> list[Tagged]:
    """Without the words that may be fillers; a pause before one passes to the word after it."""
    out, pause = [], False
    for t in tokens:
        if t.filler:
            pause = True
            continue
        out.append(replace(t, pause=t.pause or pause))
        pause = False
    return out


def _particles_joined(
    words: list[str], table: dict, objects: frozenset[str] = wc.OBJECTS, bases: dict | None = None
) -> list[str]:
    """ "pick anyone up", "drop them off", "push the car to the left": a phrase of the task's, with
    its object between the verb and the rest, read as the verb and the rest (the object is who it
    is done to). So is an object after the whole phrase ("pick up passengers"), and a verb in
    another form ("dropped people off": "drop off")."""
    out, k = [], 0
    while k < len(words):
        for size, tail in ((2, 3), (2, 2), (2, 1), (1, 3), (1, 2), (1, 1)):
            if k + size + tail >= len(words) or " ".join(words[k + 1 : k + 1 + size]) not in objects:
                continue
            phrase = " ".join([words[k], *words[k + size + 1 : k + size + 1 + tail]])
            if phrase not in table and bases and words[k] in bases:
                phrase = " ".join([bases[words[k]], *words[k + size + 1 : k + size + 1 + tail]])
            if phrase in table and table[phrase][1]:
                out += phrase.split()
                k += size + 1 + tail
                break
            # "let people out": the phrase said with another of the words for whom ("let them out")
            rest = words[k + size + 1 : k + size + 1 + tail]
            said = next(
                (
                    f"{words[k]} {who} {' '.join(rest)}"
                    for who in _WHOM
                    if f"{words[k]} {who} {' '.join(rest)}" in table
                ),
                None,
            )
            if said is not None and table[said][1]:
                out += said.split()
                k += size + 1 + tail
                break
        else:
            out.append(words[k])
            k += 1
    return _objects_after(out, table, objects)


_WHOM = ("them", "the passenger", "someone", "anyone", "him", "her", "em")


def _objects_after(words: list[str], table: dict, objects: frozenset[str]) -> list[str]:
    """ "pick up passengers", "drop off anyone": who an action of two words or more is done to,
    said after it, says nothing more than the action."""
    out, k = [], 0
    while k < len(words):
        out.append(words[k])
        k += 1
        for n in (3, 2):
            if len(out) >= n and (entry := table.get(" ".join(out[-n:]))) and entry[1]:
                if any(c.kind == "action" for c in entry[1]):
                    for size in (2, 1):
                        if " ".join(words[k : k + size]) in objects and " ".join(words[k : k + size]) != "it":
                            k += size
                            break
                break
    return out


def _said_variants(phrases: dict[str, tuple[Concept, ...]]) -> dict[str, tuple[Concept, ...]]:
    """How the task's names are also said: without their articles ("when car is on right hill",
    "with passenger"), and a state's "-ing" phrase with the verb's other forms ("when you carry
    a passenger", "when it moves left")."""
    out: dict[str, tuple[Concept, ...]] = {}
    for phrase, named in phrases.items():
        words = phrase.split()
        said = [(words, named)]
        if any(c.kind == "condition" for c in named) and words[0].endswith("ing") and len(words[0]) > 5:
            states = tuple(c for c in named if c.kind == "condition")
            said += [([verb, *words[1:]], states) for verb in _verb_forms(words[0])]
        for k, (form, meant) in enumerate(said):
            bare = [w for w in form if w not in ("the", "a", "an")]
            if k:
                out.setdefault(" ".join(form), meant)
            if bare and len(bare) < len(form):
                out.setdefault(" ".join(bare), meant)
            # "when passenger is in the taxi": one article left out, the other said
            articles = [j for j, w in enumerate(form) if w in ("the", "a", "an")]
            if len(articles) == 2:
                for j in articles:
                    out.setdefault(" ".join(form[:j] + form[j + 1 :]), meant)
            # "when passenger is in the car": the first article alone left out, as some Englishes do
            if len(form) > 2 and form[0] in ("the", "a", "an") and bare != form[1:]:
                out.setdefault(" ".join(form[1:]), meant)
        # "someone is in the back": a state "X in Y" said with its verb
        if any(c.kind == "condition" for c in named) and len(words) >= 3:
            at = next((k for k, w in enumerate(words) if k and w in ("in", "on", "at", "near", "with")), None)
            if at is not None and words[at - 1] not in ("is", "are"):
                for verb in ("is", "are"):
                    out.setdefault(
                        " ".join([*words[:at], verb, *words[at:]]),
                        tuple(c for c in named if c.kind == "condition"),
                    )
        # "along the top row": a state "in / on the X" of a place one moves along
        if any(c.kind == "condition" for c in named) and words[0] in ("in", "on") and words[1:2] == ["the"]:
            out.setdefault(" ".join(["along", *words[1:]]), tuple(c for c in named if c.kind == "condition"))
        # "(get to) the passenger": a state "at / in / on X" said as X, after a verb of arriving
        if any(c.kind == "condition" for c in named) and words[0] in ("at", "in", "on") and len(words) >= 3:
            out.setdefault(" ".join(words[1:]), tuple(c for c in named if c.kind == "condition"))
    # "got someone in the back": a state's verb of having ("got someone", "have a passenger") before
    # its other names
    by_state: dict[str, list[str]] = {}
    for phrase, named in phrases.items():
        for c in named:
            if c.kind == "condition":
                by_state.setdefault(c.key, []).append(phrase)
    for key, names in by_state.items():
        concept = next(c for c in phrases[names[0]] if c.key == key and c.kind == "condition")
        heads = {p.split()[0] for p in names} & {"got", "have", "has", "with"}
        for head in heads:
            for name in names:
                first = name.split()[0]
                if first not in heads and first not in _NOT_A_NOUN and not first.endswith("ing"):
                    out.setdefault(f"{head} {name}", (concept,))
    # "once they're in the cab": a state "the X is …" or "someone is …" said of them with a pronoun
    for phrase, named in phrases.items():
        words = phrase.split()
        states = tuple(c for c in named if c.kind == "condition")
        if not states or "is" not in words[1:3] or len(words) < 4:
            continue
        k = words.index("is")
        if words[:k] in (["someone"], ["somebody"]) or (k == 2 and words[0] == "the"):
            for said in ("they are", "he is", "she is"):
                out.setdefault(" ".join([said, *words[k + 1 :]]), states)
    # "the right-hand slope": a side named by "left" or "right" before a noun, said with "hand"
    for phrase, named in phrases.items():
        words = phrase.split()
        for k, w in enumerate(words[:-1]):
            if w in ("left", "right") and words[k + 1] not in (
                "hand",
                "of",
                "at",
                "in",
                "on",
                "when",
                "while",
            ):
                out.setdefault(" ".join([*words[: k + 1], "hand", *words[k + 1 :]]), named)
    # "at the far left wall": a state "at / in / on / near X" of a place X the task also names as a
    # region is said with any of the region's names ("the far left wall", "the back wall")
    regions = [c for named in phrases.values() for c in named if c.kind == "region"]
    for region in dict.fromkeys(regions):
        names = [n for n in region.names if n in phrases]
        for phrase, named in phrases.items():
            words = phrase.split()
            states = tuple(c for c in named if c.kind == "condition")
            if not states or words[0] not in _AT_WORDS or " ".join(words[1:]) not in names:
                continue
            for other in names:
                out.setdefault(f"{words[0]} {other}", states)
    # "left", "right": the last word of an action's names, when it ends the names of no other action
    ends: dict[str, set[str]] = {}
    counts: dict[tuple[str, str], int] = {}
    for phrase, named in phrases.items():
        words = phrase.split()
        for c in named:
            if c.kind == "action" and len(words) >= 2:
                ends.setdefault(words[-1], set()).add(c.key)
                counts[(words[-1], c.key)] = counts.get((words[-1], c.key), 0) + 1
    for word, keys in ends.items():
        if len(keys) == 1 and counts[(word, next(iter(keys)))] >= 2 and word not in phrases:
            key = next(iter(keys))
            concepts = {
                c.key: c for named in phrases.values() for c in named if c.kind == "action" and c.key == key
            }
            out.setdefault(word, (concepts[key],))
    return out


# verbs of beginning or idling about, said before the act ("start using", "go turning on")
_ASPECTS = (("start",), ("starting",), ("begin",), ("go",), ("faff", "about"), ("faff", "around"),
            ("muck", "about"), ("muck", "around"), ("mess", "about"), ("mess", "around"))  # fmt: skip
_ASPECT_HEADS = frozenset(a[0] for a in _ASPECTS)
_PARTICLES = frozenset(
    {"back", "up", "down", "off", "out", "in", "on", "over", "away", "through", "into", "around", "about"}
)
_BE_WORDS = frozenset(
    {
        "is",
        "are",
        "was",
        "were",
        "will",
        "would",
        "should",
        "has",
        "have",
        "must",
        "might",
        "may",
        "can",
        "could",
    }
)
_AT_WORDS = frozenset({"at", "in", "on", "near", "against", "by"})
_NOT_A_NOUN = frozenset(
    {"in", "at", "on", "near", "by", "while", "where", "when", "up", "picked", "close", "the"}
)


def _gerund(verb: str) -> str:
    """ "stay" → staying, "leave" → leaving, "get" → getting, "keep" → keeping."""
    vowels = "aeiou"
    if verb.endswith("e") and not verb.endswith("ee") and len(verb) > 2:
        return verb[:-1] + "ing"
    if (
        len(verb) >= 3
        and verb[-1] not in vowels + "wxy"
        and verb[-2] in vowels
        and verb[-3] not in vowels
        and len(verb) <= 4
    ):
        return verb + verb[-1] + "ing"
    return verb + "ing"


def _verb_forms(gerund: str) -> list[str]:
    """ "carrying" → carry, carries; "moving" → move, moves; "hitting" → hit, hits."""
    stem, vowels = gerund[:-3], "aeiou"
    if len(stem) >= 3 and stem[-1] == stem[-2] and stem[-1] not in "ls":
        stem = stem[:-1]
    elif len(stem) >= 3 and stem[-1] not in vowels + "wxy" and stem[-2] in vowels and stem[-3] not in vowels:
        stem += "e"
    if stem.endswith(("s", "sh", "ch", "x", "o")):
        third = stem + "es"
    elif stem.endswith("y") and stem[-2:-1] not in tuple(vowels):
        third = stem[:-1] + "ies"
    else:
        third = stem + "s"
    return [stem, third]


def _run_together(tokens: list[Tagged]) -> list[Tagged]:
    """Speech runs clauses together: "no salt no sugar" is "no salt, no sugar" — a "no" right
    after a name begins a clause of its own, and so does a name said fine right after a name
    ("no nuts the raisins are fine")."""
    out: list[Tagged] = []
    for k, token in enumerate(tokens):
        if out and token.text == "no" and out[-1].concepts and k + 1 < len(tokens) and tokens[k + 1].concepts:
            out.append(_COMMA)  # not "salt no", which says no to the salt
        elif out and token.concepts and out[-1].concepts and _said_fine(tokens, k + 1):
            out.append(_COMMA)  # "no nuts the raisins are fine"
        elif (  # "I'll do the first part you do the rest": a new subject after a name begins a clause
            out
            and token.text in ("you", "i", "we")
            and (out[-1].concepts or "EVERYTHING" in out[-1].classes)
            and k + 1 < len(tokens)
            and tokens[k + 1].classes & {"MAKE", "USE", "CAN", "WANT", "MOVE", "CMD", "NEG", "KEEP", "LET_ME"}
        ):
            out.append(_COMMA)
        out.append(token)
    return out


def _said_fine(tokens: Sequence[Tagged], k: int) -> bool:
    """Whether the words from k on say the name before them is fine: "(are) fine", "is ok"."""
    if k < len(tokens) and tokens[k].classes == {"BE"}:
        k += 1
    return (
        k < len(tokens)
        and "FINE" in tokens[k].classes
        and (k + 1 == len(tokens) or not tokens[k + 1].concepts)
    )


def _without_stutters(tokens: list[Tagged]) -> list[Tagged]:
    """Speech repeats itself: "don't um don't go east" says "don't" once, and so does "no, no,
    don't": a "no" before a comma or another negation is an interjection. ("never not go north"
    is two negations, and stays so.)"""
    out = list(tokens)
    if len(out) > 2 and out[0].text == out[1].text == "no":
        if out[2].concepts and not any(c.kind == "action" for c in out[2].concepts):
            out = out[1:]  # "no no sugar": "no sugar", said with feeling
        else:
            out = [replace(out[2], pause=True), *out[3:]]  # "no no go north": rejecting, not negating
    for n in (3, 2, 1):
        k = 0
        while k + 2 * n <= len(out):
            if (
                [t.text for t in out[k : k + n]] == [t.text for t in out[k + n : k + 2 * n]]
                and (not any(t.concepts for t in out[k : k + n]) or (n == 1 and " " in out[k].text))
                and not (n == 1 and out[k].text == "not")  # "don't not go north": two negations
            ):  # "push right push right": a phrase said twice is said once
                del out[k : k + n]
            else:
                k += 1
    return [
        t
        for k, t in enumerate(out)
        if not (
            t.text in ("no", "nope", "nah")
            and "MEANT" not in t.classes
            and k + 1 < len(out)
            and (
                out[k + 1].classes <= {"COMMA"}
                or "NEG" in out[k + 1].classes
                or (k + 2 < len(out) and "CAN" in out[k + 1].classes and "NEG" in out[k + 2].classes)
            )
        )
    ]


def _without_set_off_fillers(tokens: list[Tagged]) -> list[Tagged]:
    """A word that can be a filler ("right", "so", "like"), set off by commas or the sentence's
    edges from a sentence of more, is that filler: "right, you keep out of the top row"."""

    def edge(k: int) -> bool:
        return k < 0 or k >= len(tokens) or tokens[k].classes <= {"COMMA", "SEMI"}

    if len(tokens) < 3:
        return tokens
    return [
        t
        for k, t in enumerate(tokens)
        if not (t.filler and "MEANT" not in t.classes and edge(k - 1) and edge(k + 1))
    ]


# Classes whose words turn a reading around: no typo is ever corrected into one of them.
_POLAR = frozenset(
    {
        "NEG",
        "AVOID",
        "STOP",
        "DISLIKE",
        "POSTNEG",
        "EXCEPT",
        "UNLESS",
        "ONLY",
        "KEEP_OUT",
        "FORGET",
        "INSTEAD",
    }
)

# what makes a clause a condition of another: never a comment beside a step or a command
_CONDITIONING = frozenset({"COND", "UNTIL", "UNLESS", "STATE", "AFTER", "BEFORE"})
_TIME_WORDS = _CONDITIONING - {"STATE"}  # the words a condition is said with ("when", "until", …)
# "walk me through it yeah I want to learn": a "yes" said between two clauses ends the first
_SEPARATORS = frozenset({"COMMA", "SEMI", "BUT", "AND", "REASON", "YES", "CONCEDE", "COLON"})
_YESES = frozenset({"yes", "yeah", "yep", "yup"})  # not "sure": "sure there's nothing over there"
_COMMA = Tagged(frozenset({"COMMA"}), ",")
_SEMI = Tagged(frozenset({"SEMI"}), "|")
_NOT = Tagged(frozenset({"NEG", "NOT"}), "not")
_TENTATIVE = frozenset({"maybe", "perhaps", "possibly"})
_DETERMINERS = frozenset({"a", "an", "the", "one", "another", "each", "every", "that", "this", "some"})


_NOT_WHOM = frozenset({"i", "we", "she", "he", "they", "i myself", "i will have to", "nobody here"})


def _for_whom_dropped(tokens: list[Tagged]) -> list[Tagged]:
    """ "too sugary for the kids", "something healthy for my dad": who the food is for (a person of
    the speaker's side, named after "for") changes no rule, as "for me" does not: dropped."""
    out, k = [], 0
    while k < len(tokens):
        if (
            k
            and tokens[k].text == "for"
            and k + 1 < len(tokens)
            and tokens[k + 1].classes == {"I"}
            and tokens[k + 1].text not in _NOT_WHOM
        ):
            k += 2
            continue
        out.append(tokens[k])
        k += 1
    return out


def _asked_about(text: str, tokens: Sequence[Tagged]) -> bool:
    """ "raisins?", "the top row?": a thing or a place named alone as a question asks about it —
    to use it, to leave it out, whether there is any — and proposes no rule. So does one named
    alone with no word around it ("raisins"): a wish, a step, an answer? ("raisins please" asks
    for them.)"""
    said = re.sub(r"[^\w\s']", " ", text).lower().split()
    # …but a quality of what is made, named alone ("healthy"), wishes for it: its wish is no use
    # of a thing (`want` other than `avoid`)
    used = all(not c.negated and c.want in (None, c.avoid) for t in tokens for c in t.concepts)
    alone = len(tokens) == 1 and len([w for w in said if w not in ("the", "some", "a")]) == len(
        tokens[0].text.split()
    )
    return (
        len(tokens) == 1
        and (text.rstrip().endswith("?") or (alone and used))
        and bool(tokens[0].concepts)
        and all(c.kind in ("thing", "region") for c in tokens[0].concepts)
    )


def _finishing_said_done(tokens: list[Tagged]) -> list[Tagged]:
    """ "until you finish the X", "before you've finished the X": a clause of time whose verb is one
    of finishing, with a part of the task as its object, is "until the X is done" — never "to the
    end" of everything ("keep going until you finish" still is)."""
    out: list[Tagged] = []
    k = 0
    while k < len(tokens):
        token = tokens[k]
        till_end = "TILL_END" in token.classes and token.text.split()[-1] in _FINISHING
        opener = token.classes & {"UNTIL", "BEFORE", "COND", "AFTER"} and not till_end
        j = k + 1
        if opener:
            while j < len(tokens) and (tokens[j].classes & {"YOU", "I", "US"} or tokens[j].text == "have"):
                j += 1
            if j < len(tokens) and tokens[j].text in _FINISHING:
                j += 1
            else:
                j = -1
        named = 0 <= j < len(tokens) and any(c.kind == "subgoal" for c in tokens[j].concepts)
        if (till_end or opener) and named:
            head = _UNTIL if till_end else token
            out += [head, tokens[j], _IS, _DONE]
            k = j + 1
            continue
        out.append(token)
        k += 1
    return out


_FINISHING = frozenset({"finish", "finished", "complete", "completed", "done with"})
_UNTIL = Tagged(frozenset({"UNTIL"}), "until")
_INSTEAD = Tagged(frozenset({"INSTEAD_AFTER"}), "instead")
_PLAN_WORDS = frozenset({"plan", "the plan", "your plan", "strategy", "the strategy", "your strategy"})
_UNLESS = Tagged(frozenset({"UNLESS"}), "unless")
_IS = Tagged(frozenset({"BE"}), "is")
_DONE = Tagged(frozenset({"DONE"}), "done")


# the words that open a clause of time, and who may be its subject before the verb
_TIME_OPENERS = (("until",), ("till",), ("til",), ("before",), ("once",), ("after",), ("as", "soon", "as"))
_TIME_SUBJECTS = frozenset({"you", "we", "i", "it", "they", "the", "car", "taxi", "cab"})


def _participles(verb: str) -> list[str]:
    """The past participles a plain verb may have ("pick" → "picked", "get" → "got")."""
    from tmo.language.normalize import IRREGULAR

    irregular = [past for past, base in IRREGULAR.items() if base == verb]
    if irregular or not verb.isalpha() or len(verb) < 2 or verb.endswith("ed"):
        return irregular
    return [verb + "d"] if verb.endswith("e") else [verb + "ed", verb + verb[-1] + "ed"]


def _perfect(arrive: Tagged) -> bool:
    """Whether a verb of arriving is said done ("you've reached", "it has got to"): since then."""
    return arrive.text.split()[0] in ("reached", "got", "arrived", "made", "climbed")


_WOULD_NOT_YOU = (Tagged(frozenset({"CAN"}), "would"), _NOT, Tagged(frozenset({"YOU"}), "you"))
# words a clause may begin with, where speech gives no comma: after a pause, a new clause only here
_PAUSE_OPENERS = frozenset(
    {"NEG", "AVOID", "STOP", "KEEP_OUT", "ALWAYS", "COND", "UNLESS", "UNTIL", "LET_ME", "TELL_ME", "DISLIKE",
     "FORGET", "WISH", "US", "I", "YOU"}
)  # fmt: skip
# a wish said of the robot's act (word_classes WISH): around a step that is only a step, a request
_WISHED_YOU_TO = frozenset({"i would like you to"})
_MIND_ASKED = frozenset({"would you mind", "do you mind"})
_INTENSIFIERS = frozenset({"really", "just", "definitely", "absolutely", "honestly", "truly", "certainly"})
_OTHERWISE = frozenset({"otherwise", "or else"})  # "…, or else it'll stall": what would follow
_OKAYS = frozenset({"okay", "ok", "alright", "all right"})  # said between two clauses, it ends the first


# the words of a clause of what will happen: words the task does not know, a verb of running
# into something ("hit", "bump into"), "it", "and" (never a verb of the task's: "use", "make")
_PREDICTED_WORDS = frozenset({"UNKNOWN", "ENTER", "LAST", "SOMETHING", "AND"})


def _predicted(piece: Sequence[Tagged]) -> bool:
    """ "…, you'll only hit the wall", "…, you'll just bump into the edge": "you will", with at
    most "just", "only" or "simply" before its verb, then only words the task does not know and
    verbs of running into something, says what will happen, never what to do ("you'll only pick
    up at a stand" names a step, "you'll only use X" a verb of the task's: a rule)."""
    if len(piece) < 3 or piece[0].classes != {"YOU"} or piece[1].text != "will":
        return False
    rest = list(piece[2:])
    while rest and rest[0].text in ("just", "only", "simply", "merely"):
        rest = rest[1:]
    return bool(rest) and all(not t.concepts and t.classes <= _PREDICTED_WORDS for t in rest)


def _set_aside(piece: Sequence[Tagged], opener: str | None, before_so: bool, n: int) -> bool:
    """Whether a clause says why or despite what, never what (the rest is read without it):
    one opened by a word of concession ("…, even if it makes the trip longer": the rule holds
    either way, so nothing in it can narrow the rule); one opened by "since" or "as" after a
    clause, with no state (it may say since when) and no exception, or one said first and ended
    by "so" ("the roads are awful at this hour, so …", "the kids are picky, so …") with no word
    of a condition, an exception or a state (a reason, not when).
    A clause of reason that reads alone is a rule of its own, never set aside (checked by the
    caller)."""
    if opener == "CONCEDE":
        return True
    if opener in _SINCE:  # "since I'm off to the gym after this": its "after" is the reason's
        return not any(t.classes & _SINCE_BARS for t in piece)
    return before_so and opener in (None, "and") and not any(t.classes & _REASON_BARS for t in piece)


def _ended_by_so(tokens: Sequence[Tagged], end: int) -> bool:
    """Whether the clause ending at `end` is followed by "so" (after commas only)."""
    k = end
    while k < len(tokens) and tokens[k].classes == {"COMMA"}:
        k += 1
    return k < len(tokens) and tokens[k].text == "so" and "REASON" in tokens[k].classes


def _set_off_by(tokens: Sequence[Tagged], begin: int, classes: set[str]) -> bool:
    """Whether a word of these classes is among the separators right before a clause."""
    k = begin - 1
    while k >= 0 and tokens[k].classes <= _SEPARATORS:
        if tokens[k].classes & classes:
            return True
        k -= 1
    return False


def _scope_said(piece: Sequence[Tagged]) -> bool:
    """A clause that only says when the next ones hold: "when you're on the left hill", "from
    now on", "until the first part is done"."""
    return bool(piece[0].classes & (_CONDITIONING - {"STATE"})) or all("ALWAYS" in t.classes for t in piece)


def _next_word(tokens: Sequence[Tagged], k: int) -> str | None:
    """The first word from k on that is no comma."""
    return next((t.text for t in tokens[k:] if t.classes != {"COMMA"}), None)


def _said_of_the_world(piece: Sequence[Tagged]) -> bool:
    """ "don't go north, it's a dead end", "skip those, they are not ripe yet", "…, so it builds
    up speed for the climb": a clause after another whose subject is someone or something other
    than the robot and the speaker says how the world is: it names nothing of the task and has no
    word that makes a rule — no condition, exception, wish, allowance or state. One that names a
    thing may be one more rule or an exception ("…, they're for the other one", "my son hates
    X"): it stays asked."""
    if len(piece) < 2 or not (piece[0].text in _THIRD_PERSON or piece[0].classes == {"I"}):
        return False
    if piece[0].text in _SPEAKER:
        return False
    if "CAN" in piece[1].classes and not (len(piece) > 2 and "BE" in piece[2].classes):
        return False  # "they will do that", "it should only push right": said of what to do
    return not any(t.classes & _STATEMENT_BARS or t.concepts for t in piece)


# words a clause opened by "which" after a comma may not have and be only an aside: a word of a
# rule, a name or a state, "you" (what it asks of the robot)
_ASIDE_BARS = (_INSTRUCTING - {"COND", "SOFT"}) | frozenset(
    {"YOU", "LET_ME", "TELL_ME", "WISH", "GOOD", "MIND_NOT", "EVERYTHING", "WHY", "CAN"}
)


def _which_aside(piece: Sequence[Tagged]) -> bool:
    """ "…, which is where the roadworks are", "…, which my aunt swears is fine": a clause opened
    by "which" (set off by a comma, checked by the caller) says more of what was named before it,
    never when or what: it names nothing of the task, and has no word of a rule, no "you" and no
    question ("…, which is when you push right" names a push; "…, which one?" asks)."""
    if len(piece) < 2 or piece[0].text != "which":
        return False
    if piece[1].text in ("one", "ones", "rule", "rules", "way", "of"):
        return False
    return not any(t.concepts or t.classes & _ASIDE_BARS for t in piece[1:])


def _said_of_a_named_thing(piece: Sequence[Tagged]) -> bool:
    """ "the top row is closed", "the passenger gets carsick", "the wall is really far": a thing or
    a state the task names, as the subject, then a verb, then only words the task does not know
    (at least one of them), with no name, no state and no word of a rule — said of how the world
    is. A clause that says it in the task's words ("the passenger is in") may be a condition:
    never this."""
    if len(piece) < 3 or not (piece[0].concepts and piece[0].classes & {"NAME", "STATE"}):
        return False
    if not ("BE" in piece[1].classes or piece[1].text in _AUXILIARIES or "UNKNOWN" in piece[1].classes):
        return False
    said = piece[2:] if "UNKNOWN" not in piece[1].classes else piece[1:]
    if not any("UNKNOWN" in t.classes for t in said):
        return False
    return all(
        not t.concepts
        and ("UNKNOWN" in t.classes or t.text in _HEDGED or t.classes <= {"NEG", "NOT", "SOFT", "BE"})
        for t in said
    )


def _why_left_out(piece: Sequence[Tagged], named: set[str]) -> bool:
    """ "…, my young lad's allergic", "…, the wee one can't have them": after a clause that leaves
    a thing out, someone said to be allergic or unable to have it — naming nothing else (only
    what was named before: `named`), and with no word of a condition, an exception or a wish —
    says why it is left out."""
    k = next((k for k, t in enumerate(piece) if "DISLIKE" in t.classes), None)
    if k is None or not k or any(t.classes & (_STATEMENT_BARS | {"NEG", "AVOID", "YOU"}) for t in piece):
        return False
    if any(t.concepts for t in piece[:k]):
        return False
    return all(t.text in _PRONOUNS or (t.concepts and t.text in named) for t in piece[k + 1 :])


_DEICTIC_WAY = re.compile(
    r"\b(?:go|going|goes|went|drive|driving|move|moving|head|heading|push|pushing|turn|turning|steer|roll)"
    r"(?: again| back)? (?:that|this|the other|the same|which) (?:way|direction)\b"
    r"(?! (?:you|it|as|we|they|the car|the taxi)\b)"  # "push the same way you're heading": said
)
_DO_NOT_JUST = re.compile(r"\b(?:don'?t|do not|dont)\s+just\s+(\w+)")


def _scorned_now(text: str, meaning: Any) -> Any:
    """ "don't just coast", "don't just sit there": scorn of what is being done — about now, or a
    rule from now on? Said with no condition and nothing in its place, the rule it would be
    (never do that) is asked, not applied; "when it's slow don't just sit there" or "don't just
    sit there, push" say which."""
    said = _DO_NOT_JUST.search(text.lower())
    if not (said and said.group(1) in IDLING and isinstance(meaning, NewOverlays)):
        return meaning
    if re.search(r"[,;.!?]\s*\w|\b(?:and|but|instead)\b", text.lower()[said.end() :]):
        return meaning  # "don't just sit there, push": what to do instead says it is a rule
    if not all(kind == "prohibit" and " → " not in rule for kind, rule in meaning.overlays):
        return meaning
    return Proposal(meaning, "“Don't just …” may be about what I am doing now, or a rule from now on. ")


def _why_left_out_broader(piece: Sequence[Tagged], before: Sequence[Tagged]) -> bool:
    """ "no X, I'm intolerant of Y", "skip the X, my son can't have Y", where every X is Y: after
    clauses that leave things out, someone said to be unable to have a thing that each of those
    things is (`Concept.within`), with no word of a condition, an exception or a wish, may say
    why they are left out, or ask for more left out (the caller offers both). A thing that is
    none of them ("no X, I can't have Z", Z not X) is one more thing left out."""
    if len(piece) < 2 or "I" not in piece[0].classes or piece[0].text == "i will have to":
        return False
    if not any(t.classes & {"BE", "DISLIKE"} for t in piece[1:3]):
        return False
    if any(t.classes & (_STATEMENT_BARS | {"NEG", "AVOID", "YOU", "CMD"}) for t in piece):
        return False
    said = {c.key for t in piece for c in t.concepts}
    if not said or not all(t.concepts or t.classes & {"I", "BE", "DISLIKE", "POSTNEG"} for t in piece):
        return False
    if not any(t.classes & (_TURNING | {"OUT"}) for t in before):
        return False
    left_out = [c for t in before for c in t.concepts]
    return bool(left_out) and all(any(c.key == key or key in c.within for c in left_out) for key in said)


_THIRD_PERSON = frozenset({"it", "they", "she", "he", "that", "this", "which", "these", "those"})
_SPEAKER = frozenset({"i", "we", "us", "myself", "ourselves", "i myself", "i will have to"})
# the verb of a clause of its own said right after its subject ("it'll just bounce off", "my son's got …")
_FINITE = frozenset({"BE", "CAN", "DISLIKE", "WANT", "MOVE", "ACTIVE"})
_PERSONAL = frozenset({"it", "they", "she", "he", "i", "we"})
# a finite verb a task knows no class of ("the bridge has collapsed", "the road was shut")
_AUXILIARIES = frozenset({"has", "had", "was", "were", "does", "did"})
# what the whole of a run is called, and the verbs of going on with it
_THE_WHOLE_RUN = frozenset({"it", "episode", "the episode", "run", "the run", "the whole thing"})
_GOING_ON = frozenset({"going", "driving", "running", "playing", "rolling", "moving", "cooking"})
_GO = frozenset({"go", "drive", "run", "play", "move", "carry on", "continue"})
_BEFORE_THE_VERB = frozenset(
    {"never", "always", "just", "only", "still", "also", "even", "ever", "kind of", "sort of"}
)
_DOES_TO_ME = frozenset({"make", "makes", "give", "gives", "give me", "take", "takes", "upsets", "upset"})
_MAY_OR_MUST = frozenset({"can", "could", "may", "might", "must", "should", "shall"})
_STATEMENT_BARS = (_MODIFYING - {"ALWAYS"}) | frozenset(
    {"STATE", "FINE", "MIND_NOT", "WANT", "WISH", "GOOD", "YOU", "LET_ME", "TELL_ME", "KEEP_OUT", "INSTEAD"}
)

# what a clause said before "so" never has to be a reason: a word that makes it when, except or only
_REASON_BARS = frozenset(
    {"COND", "UNTIL", "UNLESS", "EXCEPT", "ONLY", "AFTER", "BEFORE", "STATE", "FINE", "MIND_NOT", "FORGET"}
)
# "since the engine is on": a state after "since" may be when (since then), not only why
_SINCE_BARS = frozenset({"STATE", "FINE", "MIND_NOT", "UNLESS", "EXCEPT"})
_SINCE = frozenset({"since", "as i am", "as we are", "as it", "as they", "as that", "as this", "as there"})
_SUBORDINATE = _SINCE | {"CONCEDE"}

# a clause these open says why, never what: "…, because that's how you build up speed" (not "so",
# which may open the rule itself: "I'm coeliac so nothing with gluten")
_BECAUSE = frozenset({"because", "cause", "seeing as", "given that", "what with"})


def _instructs(piece: Sequence[Tagged]) -> bool:
    """Whether a clause the grammar could not read may change the rest. A statement about
    oneself or the world ("I'm wrecked", "it's all expired", "doctor's orders", "my stomach's not
    great") with no name, no state and no rule word of its own is a comment: a negation in it
    negates no name, so it changes no rule. Anything else may be a condition it cannot read."""
    # "there's roadworks up there": "up there", "down there" point at a place; no direction is said
    piece = [
        t
        for k, t in enumerate(piece)
        if not (t.text in _DEICTIC and k + 1 < len(piece) and "THERE" in piece[k + 1].classes)
    ]
    statement = (
        len(piece) >= 2 and bool(piece[1].classes & {"BE", "CAN"}) and not piece[0].classes & _INSTRUCTING
    ) or (len(piece) >= 2 and piece[0].classes == {"BE"})  # "there's a mousetrap down there"
    if statement and not any(t.classes & (_INSTRUCTING - {"NEG"}) for t in piece):
        return False  # "my stomach is not great": a "not" with no name after it is about the speaker
    if piece[0].classes & {"I", "SOMETHING", "US"} and not any(
        t.classes & (_NAMING | _MODIFYING) for t in piece
    ):
        return False  # "I had two yesterday", "it goes all gluey", "I need those": no name, no rule
    if any(t.classes & _INSTRUCTING for t in piece):
        return True
    if not any("UNKNOWN" in t.classes for t in piece):
        return False
    return not statement


_DEICTIC = frozenset({"up", "down", "over", "back", "out"})


# words that judge what was just said, in "that's pointless", "that is just silly"
_EVALUATIVE = frozenset(
    {
        "pointless", "silly", "stupid", "daft", "dumb", "useless", "ridiculous", "mad", "crazy", "nuts",
        "mental", "bonkers", "madness", "nonsense", "rubbish", "wasteful", "unnecessary", "needless",
        "annoying", "dangerous", "risky", "bad", "terrible", "awful", "dreadful", "pants",
        "idiotic", "absurd", "insane", "wrong", "important", "key", "vital", "essential", "best",
        "better", "smart", "sensible", "clever", "obvious", "good", "great", "perfect", "grand",
    }
)  # fmt: skip
# what may stand between "that is" and the judgement: "that's just silly", "that's a bit daft"
_HEDGED = frozenset({"just", "really", "so", "very", "totally", "too", "a", "bit", "kind", "of", "sort", "quite",
                     "pretty", "plain", "simply", "completely", "utterly", "rather", "such", "the"})  # fmt: skip
_EXPLAINING = frozenset({"how", "why", "where"})


def _evaluates(piece: Sequence[Tagged]) -> bool:
    """ "that's pointless", "thats just silly", "sure that's how you rock it": a clause that is only
    "that is" (said after fillers) judging or explaining what was said before it — a judgement
    word, "how/why/where …" naming nothing of the task, or nothing more (its word was a filler).
    Never "that are in the pan", "that is in the pan": those narrow the name before them."""
    k = 0
    while k < len(piece) and (piece[k].filler or piece[k].classes <= {"YES"}):
        k += 1
    if k + 1 >= len(piece) or piece[k].text != "that" or piece[k + 1].text != "is":
        return False
    rest = piece[k + 2 :]
    if any(t.concepts for t in rest):
        return False  # "that's where the passenger is": of the task, perhaps a condition
    if rest and rest[0].text in _EXPLAINING:
        return len(rest) > 1  # "that's how you rock it", "that is why it keeps stalling"
    words = [t.text for t in rest if t.text not in _HEDGED]
    return not any(t.classes & _INSTRUCTING - {"SOFT"} for t in rest) and (
        not words or words[0] in _EVALUATIVE
    )


def _bare_time_word_dropped(piece: list[Tagged]) -> list[Tagged]:
    """A clause less a last "after" / "before" that has nothing after it ("I've got the gym after",
    "I've done this before"): there it only says when, as "afterwards" does."""
    if len(piece) > 1 and piece[-1].text in ("after", "before") and piece[-1].classes & {"AFTER", "BEFORE"}:
        return piece[:-1]
    return piece


def _action_named(formula: str) -> str | None:
    """ "coast(a)" → "coast"; None for anything else."""
    found = re.fullmatch(r"\(?(\w+)\(a\)\)?", formula.strip())
    return found.group(1) if found else None


def _simplest(readings: list[Any]) -> list[Any]:
    """Of several readings of rules, those with the fewest rules and conditions: a sentence read
    as one ordered pair of subgoals is not also two separate starts."""

    def size(r):
        inner = r.reading if isinstance(r, Proposal) else r
        if not isinstance(inner, NewOverlays):
            return (0, 0)
        return (len(inner.overlays), sum(rule.count("→") for _, rule in inner.overlays))

    def polarity(r):
        inner = r.reading if isinstance(r, Proposal) else r
        return inner.avoids if isinstance(inner, NewOverlays) else None

    if len(readings) < 2:
        return readings
    smallest = min(size(r) for r in readings)
    kept = [r for r in readings if size(r) == smallest]
    # never by size alone between readings that leave out different things ("nothing sweet,
    # something fruity" is not "nothing sweet or fruity"): those are asked
    kept_polarities = {polarity(r) for r in kept} - {None}
    dropped = {polarity(r) for r in readings if all(r is not k for k in kept)} - {None}
    if kept_polarities and dropped - kept_polarities:
        return readings
    return kept


MAX_VARIANTS = 8


def _leaves(kids: Any) -> list[Any]:
    """The tokens under a node's children, however deep."""
    out: list[Any] = []
    for k in kids if isinstance(kids, list | tuple) else (kids,):
        out.extend(_leaves(k) if isinstance(k, list | tuple) else [k])
    return out


def _lexical_variants(form: Any) -> list[Any]:
    """The form once for each concept a word names where it names two of one kind ("the spoon":
    the eating spoon or the mixing spoon): each is read, and different readings are asked about."""
    variants = [form]
    for ref in _refs(form):
        kinds = [c.kind for c in ref.concepts]
        doubled = {k for k in kinds if kinds.count(k) > 1}
        if not doubled:
            continue
        choices = [
            replace(ref, concepts=tuple(c for c in ref.concepts if c.kind not in doubled or c is chosen))
            for chosen in ref.concepts
            if chosen.kind in doubled
        ]
        variants = [_swap(v, ref, choice) for v in variants for choice in choices][:MAX_VARIANTS]
    return variants


def _refs(node: Any) -> list[Ref]:
    if isinstance(node, Ref):
        return [node]
    if isinstance(node, tuple):
        return [r for item in node for r in _refs(item)]
    if is_dataclass(node) and not isinstance(node, type):
        return [r for f in fields(node) for r in _refs(getattr(node, f.name))]
    return []


def _swap(node: Any, old: Ref, new: Ref) -> Any:
    if node is old:
        return new
    if isinstance(node, tuple):
        return tuple(_swap(item, old, new) for item in node)
    if is_dataclass(node) and not isinstance(node, type) and not isinstance(node, Ref):
        changed = {f.name: _swap(getattr(node, f.name), old, new) for f in fields(node)}
        return replace(node, **{k: v for k, v in changed.items() if v is not getattr(node, k)})
    return node


def _key(meaning: Any) -> Any:
    if isinstance(meaning, NewOverlays):
        return ("overlays", frozenset(meaning.overlays))
    if isinstance(meaning, Proposal):
        return ("proposal", _key(meaning.reading))
    return meaning


def _which_of(options: tuple[str, ...]) -> Ambiguous:
    """Readings that mean different things, listed in the question back."""
    listed = " or ".join(f"({k}) {o}" for k, o in enumerate(options, 1))
    return Ambiguous(f"That could mean {listed}. Which do you mean? Please say it again.", options)


def _meant(meaning: Any) -> str:
    from tmo.language.meanings import meant

    if isinstance(meaning, Proposal):
        return meant(meaning.reading)
    if isinstance(meaning, NewOverlays | Removal | Correction):
        return meant(meaning)
    if isinstance(meaning, Question):
        return f"a question ({meaning.asks})"
    if isinstance(meaning, Command):
        return f"{meaning.command} {meaning.count or ''}".strip()
    return getattr(meaning, "reply", str(meaning))


# -- from parse trees to meanings -----------------------------------------------------------------


class _Semantics:
    """Bottom-up over the parse forest: each node's readings from its children's."""

    def __init__(self, reader: Reader, context: Context):
        self.reader = reader
        self.lexicon = reader.lexicon
        self.context = context

    def resolved(self, forms: list[Any]) -> list[Any]:
        out: list[Any] = []
        for form in forms:
            for variant in _lexical_variants(form):
                resolved = self.resolve(variant)
                if resolved is not None:
                    out.append(resolved)
        return out

    def build(self, name: str, kids: list[Any]) -> Any:
        try:
            return self._build(name, kids)
        except StopIteration:  # a part the form needs is not among the children
            raise NoMeaning(name) from None

    # each grammar rule's meaning, from its children's
    def _build(self, name: str, kids: list[Any]) -> Any:
        builder = getattr(self, f"_r_{name}", None)
        if builder is not None:
            return builder(kids)
        if name.startswith("d_"):
            raise TypeError(f"the directive grammar names a meaning {name!r} the reader does not build")
        if name in _CLASS_NAMES or len(kids) == 1:  # a word class's token; a rule of one part
            return kids[0]
        tagged = [k for k in kids if isinstance(k, Tagged)]
        return tuple(tagged) if tagged else tuple(kids)

    # -- pieces --
    def _r_targets(self, kids):
        items = [k for k in kids if isinstance(k, Ref | Every)]
        joiner = "or" if any(isinstance(k, Tagged) and "OR" in k.classes for k in kids) else "and"
        return (tuple(items), joiner)

    def _r_target(self, kids):
        verb = next(
            (
                k.text
                for k in kids
                if isinstance(k, Tagged) and not k.concepts and k.classes & {"USE", "MAKE", "WANT", "MOVE"}
            ),
            "",
        )
        some = any(isinstance(k, Tagged) and k.text == "something" for k in kids)
        for k in kids:
            if isinstance(k, Ref):
                return replace(k, verb=verb, some=some)
            if isinstance(k, Tagged) and k.concepts:
                return Ref(0, k.text, k.concepts, verb, some)
            if isinstance(k, Every):
                return k
        raise _NoReading

    def _r_name(self, kids):
        token = kids[0]
        return Ref(0, token.text, token.concepts) if token.concepts else token

    def _r_everything(self, kids):
        return Every(kids[0].text)

    def _r_place(self, kids):
        """ "… in my coffee", "… away from my food": where the thing is left out of; the rule
        leaves it out of everything (the place is said, not a condition)."""
        token = kids[0]
        return ("place", _ref(token) if isinstance(token, Ref) or getattr(token, "concepts", ()) else None)

    def _r_subject(self, kids):
        token = kids[0]
        if isinstance(token, Tagged) and token.classes & {"YOU"}:
            return ("subject", "you")
        if isinstance(token, Tagged) and token.classes & {"US"}:
            return ("subject", "us")
        if isinstance(token, Tagged) and token.classes & {"I"}:
            return ("subject", "i")
        return ("subject", "something" if isinstance(token, Tagged) and token.text == "something" else "it")

    def _r_d_when(self, kids):
        return _cond_of(kids[-1])

    def _r_d_until(self, kids):
        return _cond_of(kids[-1]).negated()

    def _r_d_after(self, kids):
        """ "after you've reached the right hill": since arriving there, which the state of being
        there does not keep (it may have left it since) — read as that state, and asked."""
        cond = _cond_of(kids[-1])
        if not cond.arrived:
            return cond
        return replace(cond, doubt=f"I read “after you get there” as “when {cond.said}”.")

    def _r_d_before(self, kids):
        return _cond_of(kids[-1]).negated()

    def _r_d_at(self, kids):
        return self._state(kids[0])

    def _r_d_not_at(self, kids):
        return self._state(kids[-1]).negated()

    def _r_d_holds(self, kids):
        conds = [self._state(k) for k in kids if isinstance(k, Tagged) and "STATE" in k.classes]
        if len(conds) == 1:
            arrived = any(isinstance(k, Tagged) and "ARRIVE" in k.classes and _perfect(k) for k in kids)
            return replace(conds[0], arrived=arrived)
        return Cond(" ∧ ".join(c.formula for c in conds), " and ".join(c.said for c in conds))

    def _r_d_holds_either(self, kids):
        """ "when you're on the right hill or near the flag": either state."""
        conds = [self._state(k) for k in kids if isinstance(k, Tagged) and "STATE" in k.classes]
        if len(conds) < 2 or any(c.bare or c.arrived for c in conds):
            raise _NoReading
        return Cond("(" + " ∨ ".join(c.formula for c in conds) + ")", " or ".join(c.said for c in conds))

    def _r_d_holds_not_second(self, kids):
        """ "when you're moving right and not near the flag": the first state, and the second's
        negation (only "not" or "and not": "moving right instead of …" says no condition)."""
        conds = [self._state(k) for k in kids if isinstance(k, Tagged) and "STATE" in k.classes]
        turning = [k for k in kids if isinstance(k, Tagged) and k.classes & {"NEG", "INSTEAD"}]
        if len(conds) != 2 or len(turning) != 1 or turning[0].text not in ("not", "and not"):
            raise _NoReading
        first, second = conds[0], conds[1].negated()
        return Cond(f"{first.formula} ∧ {second.formula}", f"{first.said} and {second.said}")

    def _r_d_arrived(self, kids):
        """ "once you get near the flag", "when you reach the flag": arriving at a place is the state
        the task names by that place ("near the flag", "at the flag"), if it names one."""
        came = next(k for k in kids if isinstance(k, Tagged) and "ARRIVE" in k.classes)
        place = next(k for k in kids if isinstance(k, Ref))
        last = came.text.split()[-1]
        preps = [last] if last in ("near", "at", "to", "onto", "on", "in") else []
        preps += ["at", "near", "close to", "by"] if last in ("to", "reach", "reached") else []
        said = place.text if place.text.startswith(("the ", "a ")) else f"the {place.text}"
        for prep in preps:
            for phrase in (f"{prep} {said}", f"{prep} {place.text}"):
                entry = self.reader.table.get(phrase)
                states = [c for c in entry[1] if c.kind == "condition" and c.holds] if entry else []
                if len(states) == 1:
                    return Cond(states[0].holds, states[0].said, arrived=_perfect(came))
        raise _NoReading

    def _r_d_not_in(self, kids):
        """ "anywhere but the valley": not in the place, the state the task names by being in it."""
        place = next(k for k in kids if isinstance(k, Ref))
        said = place.text if place.text.startswith(("the ", "a ")) else f"the {place.text}"
        for prep in ("in", "on", "at"):
            for phrase in (f"{prep} {said}", f"{prep} {place.text}"):
                entry = self.reader.table.get(phrase)
                states = [c for c in entry[1] if c.kind == "condition" and c.holds] if entry else []
                if len(states) == 1:
                    return Cond(states[0].holds, states[0].said).negated()
        raise _NoReading

    def _state(self, token):
        concept = next((c for c in token.concepts if c.kind == "condition"), None)
        if concept is None or concept.holds is None:
            raise _NoReading
        return Cond(concept.holds, concept.said)

    def _r_d_is_on(self, kids):
        ref = _ref(kids[0])
        concept = next((c for c in ref.concepts if c.holds and c.kind == "thing"), None)
        if concept is None:
            raise _NoReading
        return Cond(concept.holds, f"{concept.said} is on")

    def _r_d_is_off(self, kids):
        return self._r_d_is_on(kids).negated()

    def _r_d_not_holds(self, kids):
        return self._r_d_holds(kids).negated()

    def _r_d_not_done(self, kids):
        return self._r_done_phrase(kids).negated()

    def _r_done_phrase(self, kids):
        ref = _ref(kids[0])
        concept = next((c for c in ref.concepts if c.holds and c.kind in ("subgoal", "thing")), None)
        if concept is None:
            raise _NoReading
        bare = not any(isinstance(k, Tagged) and "DONE" in k.classes for k in kids)
        return Cond(concept.holds, f"{concept.said} is done", bare)

    # -- clauses --
    def _clause(self, act, kids, **extra):
        groups = [k for k in kids if isinstance(k, tuple) and len(k) == 2 and isinstance(k[0], tuple)]
        targets, joiner = groups[0] if groups else ((), "and")
        exceptions = groups[1][0] if len(groups) > 1 else ()
        place = next((k[1] for k in kids if isinstance(k, tuple) and k[:1] == ("place",)), None)
        subject = next((k[1] for k in kids if isinstance(k, tuple) and k[:1] == ("subject",)), None)
        words = [k for k in _leaves(kids) if isinstance(k, Tagged)]
        if subject == "you" and act in ("want",) and not any("WISH" in k.classes for k in words):
            raise _NoReading  # "you want …" is not a wish of the person's ("I'd rather you …" is)
        wanted = next((i for i, k in enumerate(words) if "WANT" in k.classes), None)
        if (
            act == "want"
            and wanted is not None
            and any("YOU" in k.classes for k in words[wanted + 1 :])
            and targets
            and all(_only_subgoal(t) for t in targets)
        ):
            raise _NoReading  # "I'd love you to make X": who makes it (a role), not which first
        if isinstance(place, Ref) and any(
            c.kind in ("region", "condition", "action") for c in place.concepts
        ):
            raise _NoReading  # "no going north … the top row": a place that is a region is a condition
        if act == "avoid" and any(isinstance(t, Ref) and t.some for t in targets[1:]):
            raise _NoReading  # "nothing sweet, something fruity": the second is wanted, not left out
        if act == "avoid" and self._bare_after_gerund(targets):
            raise _NoReading  # "quit coasting and push": the plain verb after "and" is said to do
        wish = any(k.classes & {"WANT", "WISH", "GOOD", "US"} and k.text not in _REQUESTS for k in words)
        step_verb = any("CMD" in k.classes for k in words)
        taste = any(k.text in _TASTE for k in words)
        return Clause(
            act,
            targets,
            joiner,
            exceptions,
            where=place,
            wish=wish,
            step_verb=step_verb,
            taste=taste,
            **extra,
        )

    def _r_d_avoid(self, kids):
        return self._clause("avoid", kids)

    def _r_d_avoid_set_off(self, kids):
        """ "no X, except Y", "keep X out, apart from Y": the exception set off by a comma — never
        "…, but go east", a clause of its own."""
        if any("BUT" in k.classes for k in _leaves(kids) if isinstance(k, Tagged)):
            raise _NoReading
        return self._clause("avoid", kids)

    def _bare_after_gerund(self, targets) -> bool:
        """ "stop coasting and push", "no going north and go south": actions left out are said in
        their "-ing" form; one said after them in its plain form, as a verb that has an "-ing"
        form, begins a clause of its own ("stop pushing left and right" is one "pushing")."""
        refs = [t for t in targets if isinstance(t, Ref)]
        if len(refs) < 2 or not refs[0].text.split()[0].endswith("ing"):
            return False
        table = self.reader.table
        for later in refs[1:]:
            verb = later.text.split()[0]
            if verb.endswith("ing") or verb in _DIRECTIONS:  # "no going north or south": one verb
                continue
            forms = (verb + "ing", verb[:-1] + "ing", verb + verb[-1] + "ing")
            if any(f in table for f in forms):
                return True
            if (
                len(later.text.split()) > 1
                and later.concepts
                and all(c.kind == "action" for c in later.concepts)
            ):
                return True  # "stop pushing and let it roll": an act said in its plain form, whole
        return False

    def _r_d_avoid_when(self, kids):
        """ "going north while carrying is forbidden": what is named, under the condition said
        between it and the verdict."""
        cond = next(k for k in kids if isinstance(k, Cond))
        return _with_condition(self._clause("avoid", [k for k in kids if not isinstance(k, Cond)]), cond)

    def _r_d_avoid_except(self, kids):
        return self._clause("avoid", kids)

    def _r_d_avoid_but(self, kids):
        """ "use any nuts but the almonds": the kind named, but the one excepted. "You do
        everything except X", "I'll make everything but X" say who does what (a role), not what is
        left out ("make everything but X", with no one named, still leaves X out)."""
        leaves = _leaves(kids)
        everything = any(isinstance(k, Ref | Tagged) and k.text in wc.CLASSES["EVERYTHING"] for k in leaves)
        said_who = any(k in ("you", "i") for k in leaves) or any(
            isinstance(k, Tagged) and "LET_ME" in k.classes for k in leaves
        )
        made = any(
            isinstance(k, Tagged) and k.classes & {"MAKE", "LET_ME"} and "USE" not in k.classes
            for k in leaves
        )
        who = said_who and made
        if everything and who:
            raise _NoReading
        return self._clause("avoid", kids)

    def _r_d_avoid_second(self, kids):
        """ "east instead of north": north is left out; east asks for nothing."""
        groups = [k for k in kids if isinstance(k, tuple) and len(k) == 2 and isinstance(k[0], tuple)]
        return Clause("avoid", groups[-1][0], groups[-1][1])

    def _r_d_avoid_except_first(self, kids):
        groups = [k for k in kids if isinstance(k, tuple) and len(k) == 2 and isinstance(k[0], tuple)]
        if len(groups) != 2:
            raise _NoReading
        return Clause("avoid", groups[1][0], groups[1][1], groups[0][0])

    def _r_d_avoid_enter(self, kids):
        return self._clause("avoid_enter", kids)

    def _r_d_double_negative(self, kids):
        return self._clause("double_negative", kids)

    def _r_d_opposites(self, kids):
        return self._clause("opposites", kids)

    def _r_d_want_without(self, kids):
        """ "<a subgoal> without <a thing>": the subgoal, and not the thing."""
        groups = [k for k in kids if isinstance(k, tuple) and len(k) == 2 and isinstance(k[0], tuple)]
        if len(groups) != 2:
            raise _NoReading
        return Clauses(
            (Clause("want", groups[0][0], groups[0][1]), Clause("avoid", groups[1][0], groups[1][1]))
        )

    def _r_d_hedged(self, kids):
        leaves = [k for k in _leaves(kids) if isinstance(k, Tagged)]
        remark = any("BE" in k.classes for k in leaves) and not any("NEG" in k.classes for k in leaves)
        return replace(self._clause("hedged", kids), remark=remark)

    def _r_d_allowed(self, kids):
        return self._clause("allowed", kids)

    def _r_d_fine_but_not(self, kids):
        groups = [k for k in kids if isinstance(k, tuple) and len(k) == 2 and isinstance(k[0], tuple)]
        return Clause("avoid", groups[-1][0], groups[-1][1])

    def _r_d_want(self, kids):
        return self._clause("want", kids)

    def _r_d_keep_as(self, kids):
        """ "keep everything vegan", "keep it healthy": every step of what is made has the
        property, as "something vegan" says; only a property (never a thing: "keep it salt")."""
        clause = self._clause("want", kids)
        if not clause.targets or not all(_names_property(t) for t in clause.targets):
            raise _NoReading
        return replace(clause, targets=tuple(replace(t, some=True) for t in clause.targets))

    def _r_d_want_in(self, kids):
        """ "I want sugar in my tea": a thing wanted in a subgoal is wanted as "something with" it
        is — a wish for what is made, not a request for now."""
        place = next((k[1] for k in kids if isinstance(k, tuple) and k[:1] == ("place",)), None)
        if not isinstance(place, Ref) or not all(c.kind == "subgoal" for c in place.concepts):
            raise _NoReading
        clause = self._clause("want", [k for k in kids if not (isinstance(k, tuple) and k[:1] == ("place",))])
        if not clause.targets or not all(
            isinstance(t, Ref) and all(c.kind == "thing" for c in t.concepts) for t in clause.targets
        ):
            raise _NoReading
        return replace(clause, targets=tuple(replace(t, some=True) for t in clause.targets))

    def _r_d_want_more(self, kids):
        """ "more fruit", "a bit more sugar": a wish whose strength is not said — proposed, like "less"."""
        return self._clause("want_more", kids)

    def _r_d_keep_doing(self, kids):
        clause = self._clause("want", kids)
        verbs = {"USE", "MAKE", "WANT", "MOVE"}
        if not any(isinstance(k, Tagged) and k.classes & verbs for k in _leaves(kids)) and any(
            _names_item(t) for t in clause.targets
        ):
            raise _NoReading  # "keep the bowl": kept for later, not used from now on
        return replace(clause, always=True)

    def _r_d_identity(self, kids):
        """ "I'm vegan": who one is says what to leave out; nothing else is a rule."""
        clause = self._clause("want", kids)
        if not all(isinstance(t, Ref) and any(c.negated for c in t.concepts) for t in clause.targets):
            raise _NoReading
        return clause

    def _r_d_identity(self, kids):
        """ "I'm vegan": who one is says what to leave out; nothing else is a rule."""
        clause = self._clause("want", kids)
        if not all(isinstance(t, Ref) and any(c.negated for c in t.concepts) for t in clause.targets):
            raise _NoReading
        return clause

    def _r_d_want_plain(self, kids):
        verbs = {"USE", "MAKE", "WANT", "MOVE"}
        leaves = _leaves(kids)
        bare = not any(isinstance(k, Tagged) and k.classes & verbs for k in leaves)
        return replace(self._clause("want_plain", kids), bare=bare)

    def _r_d_only(self, kids):
        clause = self._clause("only", kids)
        if any((isinstance(k, Tagged) and k.text == "something") or k == "something" for k in _leaves(kids)):
            # "only make something healthy": something made that is so, however "something" was parsed
            targets = tuple(replace(t, some=True) if isinstance(t, Ref) else t for t in clause.targets)
            clause = replace(clause, targets=targets)
        return clause

    def _r_d_only_where(self, kids):
        clause = self._clause("only", kids)
        cond = next(k for k in kids if isinstance(k, Cond))
        return replace(clause, condition=cond.negated(), act="avoid_action")

    def _role(self, who, kids, everything=False):
        clause = self._clause("role", kids, who=who)
        if everything:
            clause = replace(clause, targets=(Every(),))
        return clause

    def _r_d_role_by_subject(self, kids):
        subject = next((k[1] for k in kids if isinstance(k, tuple) and k[:1] == ("subject",)), None)
        if subject not in (None, "you", "i"):
            raise _NoReading  # "let's do the first part" is a wish, not a role
        return replace(self._role("say" if subject == "i" else "do", kids), implicit=subject is None)

    def _r_d_role_do(self, kids):
        return self._role("do", kids)

    def _r_d_role_do_all(self, kids):
        return self._role("do", kids, True)

    def _r_d_role_do_except(self, kids):
        """ "you do everything except X": every step but those of what is excepted."""
        return self._role_except("do", kids)

    def _r_d_role_say_except(self, kids):
        return self._role_except("say", kids)

    def _role_except(self, who, kids):
        clause = self._clause("role", kids, who=who)
        return replace(clause, targets=(Every(),), exceptions=clause.targets)

    def _r_d_role_say(self, kids):
        return self._role("say", kids)

    def _r_d_role_say_all(self, kids):
        return self._role("say", kids, True)

    def _order_names(self, kids):
        refs = [_ref(k) for k in kids if isinstance(k, Ref | Tagged) and _has_concepts(k)]
        return refs

    def _r_d_sequence(self, kids):
        refs = self._order_names(kids)
        if len(refs) != 2:
            raise _NoReading
        return Clause("sequence", tuple(refs))

    def _r_d_sequence_after(self, kids):
        refs = self._order_names(kids)
        if len(refs) != 2:
            raise _NoReading
        return Clause("sequence", (refs[1], refs[0]))

    def _r_d_begin(self, kids):
        return Clause("start", tuple(self._order_names(kids)))

    def _r_d_not_first(self, kids):
        return Clause("not_first", tuple(self._order_names(kids)))

    def _r_d_conditioned(self, kids):
        cond = next(k for k in kids if isinstance(k, Cond))
        clause = next(k for k in kids if isinstance(k, Clause))
        if clause.act == "only" and not isinstance(kids[0], Cond):
            raise _NoReading  # "only A when C" restricts A to C (d_only_where); "when C, only A" is read here
        if clause.implicit:
            raise _NoReading  # "do A after B" orders the subgoals; it hands nothing over
        if clause.act in ("sequence", "start", "not_first") or (
            clause.act in ("want", "want_plain")
            and clause.targets
            and all(_only_subgoal(t) for t in clause.targets)
        ):
            raise _NoReading  # "A before B" is an order of subgoals, not a start under a condition
        fronted = next(i for i, k in enumerate(kids) if k is cond) < next(
            i for i, k in enumerate(kids) if k is clause
        )
        return replace(_with_condition(clause, cond), fronted=fronted)

    def _r_d_conditioned_twice(self, kids):
        """ "no pushing right on the left hill when you're heading left": both conditions."""
        conds = [k for k in kids if isinstance(k, Cond)]
        clause = next(k for k in kids if isinstance(k, Clause))
        if len(conds) != 2 or clause.act in ("sequence", "start", "not_first") or clause.implicit:
            raise _NoReading
        if clause.act == "only" and not isinstance(kids[0], Cond):
            raise _NoReading  # "only A when C" restricts A to C: read by d_only_where
        # one condition of both, as "when A and B" is ("slow in the valley": one reading, not two)
        both = Cond(" ∧ ".join(_conjunct(c.formula) for c in conds), " and ".join(c.said for c in conds))
        return _with_condition(clause, both)

    def _r_d_conditioned_unless(self, kids):
        """ "no drop-offs in the left column unless it's the destination": C, and not U."""
        conds = [k for k in kids if isinstance(k, Cond)]
        clause = next(k for k in kids if isinstance(k, Clause))
        if len(conds) != 2:
            raise _NoReading
        return _with_condition(_with_condition(clause, conds[0]), conds[1].negated())

    def _r_d_unless(self, kids):
        said = next(k for k in kids if isinstance(k, Cond))
        if said.bare and any(isinstance(k, Tagged) and "EXCEPT" in k.classes for k in kids):
            raise _NoReading  # "everything except X": X left out, not "unless X is done"
        cond = said.negated()
        clause = next(k for k in kids if isinstance(k, Clause))
        return _with_condition(clause, cond)

    def _r_d_replaced(self, kids):
        """ "no pushing left, push right instead": the first is left out; what takes its place asks
        for nothing more (as in "right instead of left")."""
        clause = next(k for k in kids if isinstance(k, Clause))
        if clause.act != "avoid":
            raise _NoReading
        return replace(clause, replaced=True)

    def _r_d_always(self, kids):
        clause = next(k for k in kids if isinstance(k, Clause))
        return replace(clause, always=True)

    def _r_clauses(self, kids):
        items, after_or, after_but, after_and = [], False, False, False
        for k in kids:
            if isinstance(k, Tagged):
                after_or = after_or or "OR" in k.classes
                after_and = after_and or "AND" in k.classes
                after_but = after_but or "BUT" in k.classes
                continue
            new = k.items if isinstance(k, Clauses) else [k] if isinstance(k, Clause) else []
            if (
                after_or
                and new
                and items
                and items[-1].act == "avoid"
                and (new[0].bare or (new[0].act in ("want", "want_plain") and not new[0].wish))
            ):
                raise _NoReading  # "don't go north or south": one list left out, not a wish for south
            if (
                after_and
                and new
                and items
                and items[-1].act.startswith("avoid")
                and new[0].bare
                and new[0].condition is None
                and not any(isinstance(t, Ref) and t.some for t in new[0].targets)
            ):
                raise _NoReading  # "avoid sugar and also salt": one list left out, not a wish for salt
            if (
                after_but
                and new
                and items
                and new[0].replaced
                and new[0].condition is not None
                and new[0].condition != items[-1].condition
                and new[0].act.startswith("avoid") != items[-1].act.startswith("avoid")
            ):
                raise _NoReading  # "when C push right, but if D stop pushing and just coast": D excepted
            if after_but and new and items and new[0].bare and new[0].condition is None:
                raise _NoReading  # "I'll do everything but the soup": a name alone after "but" excepts it
            if after_but and new and new[0].act.startswith("avoid") and items and items[-1].taste:
                items.pop()  # "I love nuts but I'm allergic": the liking is conceded, not asked for
            if new and items and _excepted_by(items[-1], new[0]):
                # "nothing sweet, the raisins are fine": what is said fine after what is left out
                # is an exception of it
                items[-1] = replace(items[-1], exceptions=new[0].targets)
                new = new[1:]
            items.extend(new)
            after_or = after_but = after_and = False
        left_out = {key for c in items if c.act == "avoid" for key in _subgoal_keys(c.targets)}
        if left_out & {key for c in items if c.act == "role" for key in _subgoal_keys(c.targets)}:
            raise _NoReading  # a subgoal left out is not also given to someone to make
        if len(items) > 1 and any(c.remark for c in items):  # "no chocolate, it's too sweet"
            items = [c for c in items if not c.remark] or items
        return Clauses(_scoped(items, kids))

    # -- removals, questions, commands, corrections --
    def _r_d_forget(self, kids):
        form = next((k for k in kids if isinstance(k, RemoveForm)), None)
        if form is None:
            raise _NoReading
        return form

    def _r_d_forget_bare(self, kids):
        return RemoveForm("bare")

    def _r_d_forget_all(self, kids):
        return RemoveForm("all")

    def _r_d_last(self, kids):
        return RemoveForm("last")

    def _r_d_numbered(self, kids):
        number = next((k.number for k in kids if isinstance(k, Tagged) and k.number is not None), None)
        if number is None:
            raise _NoReading
        return RemoveForm("numbered", number)

    def _r_d_ordinal(self, kids):
        number = next((k.number for k in kids if isinstance(k, Tagged) and k.number is not None), None)
        if number is None:
            raise _NoReading
        return RemoveForm("ordinal", number)

    def _r_d_about(self, kids):
        groups = [k for k in kids if isinstance(k, tuple) and len(k) == 2 and isinstance(k[0], tuple)]
        return RemoveForm("about", about=groups[0][0])

    def _r_d_tell_me_what(self, kids):
        """ "tell me what to do", "show me how to do it": the person does the steps, told how;
        never "list everything", which asks for the rules."""
        every = next((k for k in _leaves(kids) if isinstance(k, Every)), None)
        if every is None or not every.text.startswith(("what to", "how to")):
            raise _NoReading
        return self._r_d_role_say_all(kids)

    def _r_d_removal_said_why(self, kids):
        """ "the top row is fine now, forget that rule": the rule taken back is the one about
        what the first clause names."""
        form = next((k for k in kids if isinstance(k, RemoveForm)), None)
        clause = next((k for k in kids if isinstance(k, Clause)), None)
        if form is None or clause is None or clause.act not in ("allowed", "avoid", "want", "want_plain"):
            raise _NoReading
        if form.how in ("last", "bare", "rule_only") and clause.targets:
            return RemoveForm("about", about=clause.targets)
        return form

    def _r_d_wished(self, kids):
        """ "I'd rather you didn't use salt": a rule said as a preference is that rule."""
        return next(k for k in kids if not isinstance(k, Tagged))

    def _r_d_taken_away(self, kids):
        """ "take that rule away", "take the salt rule off": a removal said with its particle last."""
        verb = next((k for k in kids if isinstance(k, Tagged) and "MAKE" in k.classes), None)
        out = next((k for k in kids if isinstance(k, Tagged) and "OUT" in k.classes), None)
        form = next((k for k in kids if isinstance(k, RemoveForm)), None)
        if (
            verb is None
            or verb.text != "take"
            or out is None
            or out.text not in ("away", "off")
            or form is None
        ):
            raise _NoReading
        return form

    def _r_d_switched_off(self, kids):
        """ "rule 2 off", "turn off the top row rule": a rule named by its number or its word, with
        "off", is switched off. Never one named only by a pronoun or a thing ("turn it off", "the
        salt off"): those may be an appliance or a wish."""
        off = [k for k in kids if isinstance(k, Tagged) and k.text.split()[-1] == "off"]
        form = next((k for k in kids if isinstance(k, RemoveForm)), None)
        if not off or form is None or form.how in ("last", "about_maybe", "bare"):
            raise _NoReading
        return form

    def _r_d_two_removals(self, kids):
        """ "never mind, undo that", "you can go north again, drop that rule": one removal said
        twice; the one that names its rule says which."""
        forms = [k for k in kids if isinstance(k, RemoveForm)]
        named = [f for f in forms if f.how not in ("bare", "rule_only", "last")]
        if len(named) > 1:
            raise _NoReading  # two different rules: said as two sentences, each asked on its own
        return named[0] if named else forms[-1]

    def _r_d_allowed_again(self, kids):
        """ "you can go north again", "the top row is fine again": the rule about it is lifted."""
        groups = [k for k in kids if isinstance(k, tuple) and len(k) == 2 and isinstance(k[0], tuple)]
        states = tuple(
            Ref(0, k.text, k.concepts) for k in kids if isinstance(k, Tagged) and "STATE" in k.classes
        )
        if states:  # "you can push near the flag again": the rule about both
            return RemoveForm("about_all", about=(*groups[0][0], *states))
        return RemoveForm("about", about=groups[0][0])

    def _r_d_about_maybe(self, kids):
        groups = [k for k in kids if isinstance(k, tuple) and len(k) == 2 and isinstance(k[0], tuple)]
        return RemoveForm("about_maybe", about=groups[0][0])

    def _r_d_about_state(self, kids):
        """ "scrap the stand rule": a rule named by the state it is conditioned on."""
        token = next(k for k in kids if isinstance(k, Tagged) and "STATE" in k.classes)
        return RemoveForm("about", about=(Ref(0, token.text, token.concepts),))

    def _r_d_about_word(self, kids):
        # "forget the rule about the order (of things)": a rule's own word for itself
        word = [k for k in kids if isinstance(k, Tagged) and "RULE" in k.classes][-1].text
        return RemoveForm("about", about=(Ref(0, word, ()),))

    def _r_d_rule_only(self, kids):
        words = tuple(Ref(0, k.text, ()) for k in _leaves(kids) if isinstance(k, Tagged))
        return RemoveForm("rule_only", about=words)  # "forget the order": a rule word may say which

    def _r_d_why(self, kids):
        groups = [k for k in kids if isinstance(k, tuple) and len(k) == 2 and isinstance(k[0], tuple)]
        negative = any(isinstance(k, Tagged) and k.classes & {"NEG", "AVOID"} for k in kids)
        return AskForm("why_not" if negative else "why", groups[0][0] if groups else ())

    def _r_d_rules(self, kids):
        return AskForm("rules")

    def _r_d_rules_alone(self, kids):
        """ "rules?", "the rules": the rules named alone, in the plural, ask what they are."""
        if not all(isinstance(k, Tagged) and k.text in ("rules", "the rules", "your rules") for k in kids):
            raise _NoReading
        return AskForm("rules")

    def _r_d_plan_alone(self, kids):
        """ "plan?", "the plan?": the plan named alone asks what it is (never "next": a step)."""
        if not all(isinstance(k, Tagged) and k.text in _PLAN_WORDS for k in kids):
            raise _NoReading
        return AskForm("strategy")

    def _r_d_strategy(self, kids):
        return AskForm("strategy")

    def _r_d_step(self, kids):
        leaves = [k for k in _leaves(kids) if isinstance(k, Tagged)]
        if leaves and "MORE" in leaves[-1].classes and "step" not in leaves[-2].text:
            raise _NoReading  # "one step more", never "go more" (harder?)
        return Command("step")

    def _r_d_run(self, kids):
        number = next((k.number for k in kids if isinstance(k, Tagged) and k.number is not None), None)
        return Command("step") if number == 1 else Command("run", number)  # "1 step", "run one step"

    def _r_d_run_out(self, kids):
        return Command("run", None)

    def _r_d_run_till_all_done(self, kids):
        """ "keep going until it's all done", "keep driving until it's over": going on until
        the whole run is done is running to the end (the task may name it: `Lexicon.whole_run`) —
        never until one part of it ("until the passenger is in" names a part: no command), nor keeping up one act ("keep pushing")."""
        said = [k for k in kids if isinstance(k, Tagged)]
        whole = [t for t in said if "SOMETHING" in t.classes]
        verbs = [t for t in said if "KEEP" not in t.classes and t.classes & {"MOVE", "MAKE", "USE", "WANT"}]
        if (
            len(whole) != 1
            or whole[0].text not in _THE_WHOLE_RUN | set(self.lexicon.whole_run)
            or any(t.text not in _GOING_ON for t in verbs)
        ):
            raise _NoReading
        return Command("run", None)

    def _r_d_run_going_on(self, kids):
        """ "keep driving till the end", "drive to the end": going on, in the task's verb of going,
        to the end of the run is running to the end — never an act kept up ("keep pushing till
        the end" is a rule)."""
        verbs = [
            k
            for k in kids
            if isinstance(k, Tagged) and "KEEP" not in k.classes and "TILL_END" not in k.classes
        ]
        if not verbs or any(t.text not in _GOING_ON | _GO for t in verbs):
            raise _NoReading
        return Command("run", None)

    def _r_d_next_episode(self, kids):
        if not self.lexicon.episodic:
            raise _NoReading
        return Command("next_episode")

    def _r_d_act_now(self, kids):
        subject = next((k[1] for k in kids if isinstance(k, tuple) and k[:1] == ("subject",)), None)
        ref = _ref(next(k for k in kids if isinstance(k, Ref | Tagged) and _has_concepts(k)))
        return StepForm(None, (ref,), "say" if subject == "i" else "do")

    def _r_d_verb_now(self, kids):
        subject = next((k[1] for k in kids if isinstance(k, tuple) and k[:1] == ("subject",)), None)
        verb = next((k for k in kids if isinstance(k, Tagged) and "CMD" in k.classes), None)
        things = tuple(_ref(k) for k in kids if isinstance(k, Ref) or (isinstance(k, Tagged) and k.concepts))
        place = next((k[1] for k in kids if isinstance(k, tuple) and k[:1] == ("place",)), None)
        if place is not None:
            things = (*things, place)
        particle = "on" if any(isinstance(k, Tagged) and "ON" in k.classes for k in kids) else ""
        particle = particle or (
            "out" if any(isinstance(k, Tagged) and "OUT" in k.classes for k in kids) else ""
        )
        if verb is None:
            raise _NoReading
        mine = subject == "i" or any(isinstance(k, Tagged) and "LET_ME" in k.classes for k in kids)
        return StepForm(Ref(0, verb.text, ()), things, "say" if mine else "do", particle)

    def _r_d_done(self, kids):
        return DoneForm(_ref(next(k for k in kids if _has_concepts(k))))

    # -- from a form to what it does --------------------------------------------------------------

    def resolve(self, form: Any):
        from tmo.language.resolve import resolve

        return resolve(self.lexicon, self.context, form)


@cache
def directive_parser() -> EarleyParser:
    """The directive grammar, with a rule per word class; the same for every task (it is read
    once: a session, or a fuzzer's thousand sessions, shares it)."""
    grammar = files("tmo.language").joinpath("directives.lark").read_text(encoding="utf-8")
    classes = sorted(_CLASS_NAMES_UPPER)
    generated = "\n".join(f"{c.lower()}: {c}" for c in classes) + "\n%declare " + " ".join(classes) + "\n"
    return EarleyParser(grammar + "\n" + generated, cap=MAX_PARSES)


@lru_cache(maxsize=16)
def _shared_inflections(words: frozenset[str]) -> dict[str, str]:
    """The inflected forms of a vocabulary, computed once and shared by every reader of it (a
    console builds a reader per session: the same few thousand forms each time). Read only."""
    return inflections(set(words))


_NoReading = NoMeaning  # this derivation means nothing in the task (a thing where an action is needed, …)


def _ref(item: Any) -> Ref:
    if isinstance(item, Ref):
        return item
    if isinstance(item, Tagged) and item.concepts:
        return Ref(0, item.text, item.concepts)
    raise _NoReading


# a liking, not a wish: "I like X but …" concedes X
_TASTE = frozenset({"like", "love", "enjoy", "adore", "keen on", "fond of", "a fan of"})
# wish words that may ask for a thing now rather than for a rule ("can I have the bowl", "I need sugar")
_REQUESTS = frozenset(
    {
        "need",
        "how about",
        "what about",
        "can i have",
        "could i have",
        "can i get",
        "could i get",
        "may i have",
        "can we have",
        "could we have",
    }
)


def _excepted_by(avoided: Clause, fine: Clause) -> bool:
    """Whether a clause saying items are fine, right after one that leaves out a kind of thing
    (a property, a place things are kept: never one item) with no exception and no condition of
    its own, says its exception ("nothing sweet, the raisins are fine"). An item said fine beside
    another item ("no nuts, the salt is fine") excepts nothing from it, and a place or a state said fine may
    be where the rule holds: neither is read as an exception."""
    if avoided.act != "avoid" or avoided.exceptions or fine.act != "allowed" or fine.condition is not None:
        return False
    kinds = [c.kind for t in avoided.targets for c in getattr(t, "concepts", ())]
    return (
        bool(kinds)
        and all(k == "thing" for k in kinds)
        and not any(_names_item(t) for t in avoided.targets)
        and bool(fine.targets)
        and all(_names_item(t) for t in fine.targets)
    )


def _names_property(target: Any) -> bool:
    """A thing that is a property of steps ("sweet", "vegan"), not an item one uses."""
    concepts = getattr(target, "concepts", ())
    return bool(concepts) and all(
        c.kind == "thing" and (c.negated or (c.want is not None and c.want != c.avoid)) for c in concepts
    )


def _names_item(target: Any) -> bool:
    """Whether a target names a thing that is used (an item), and no subgoal."""
    concepts = getattr(target, "concepts", ())
    return not any(c.kind == "subgoal" for c in concepts) and any(
        c.kind == "thing" and c.want is not None and c.want == c.avoid for c in concepts
    )


def _only_subgoal(target: Any) -> bool:
    return isinstance(target, Ref) and all(c.kind == "subgoal" for c in target.concepts)


def _has_concepts(item: Any) -> bool:
    return isinstance(item, Ref) or (isinstance(item, Tagged) and bool(item.concepts))


def _cond_of(item: Any) -> Cond:
    if isinstance(item, Cond):
        return item
    raise _NoReading


def _conjunct(formula: str) -> str:
    return f"({formula})" if any(op in formula for op in (" ∧ ", " ∨ ", "→")) else formula


def _subgoal_keys(targets) -> set[str]:
    return {c.key for t in targets if isinstance(t, Ref) for c in t.concepts if c.kind == "subgoal"}


def _scoped(items: list[Clause], kids: list[Any]) -> tuple[Clause, ...]:
    """ "when the car is slow, push, don't coast": a condition said first, before its clause and
    the ones joined after it by a comma or "and", is the condition of each of them (never
    dropped from the later ones), up to a full stop or a clause with a condition of its own. After
    "but", "or" or "then" the later clause may stand apart: not read."""
    if len(items) < 2 or not items[0].fronted:
        return tuple(items)
    cond = items[0].condition
    out, n, scoped, joined = [], 0, True, set()
    for k in kids:
        if isinstance(k, Tagged):
            joined |= k.classes
            continue
        new = k.items if isinstance(k, Clauses) else [k] if isinstance(k, Clause) else []
        for clause in new:
            if not any(clause is c for c in items):
                continue  # a remark beside the rule ("it's too sweet"), left out before
            if n and scoped and "SEMI" in joined:
                scoped = False  # "When C, A. And B.": the scope ends with the sentence
            if n and scoped and clause.condition is not None:
                scoped = False  # "if C, A, and if D, B": a condition of its own ends the scope
            if n and scoped:
                if joined & {"BUT", "OR", "THEN"}:
                    raise _NoReading
                clause = _with_condition(clause, cond)
            out.append(clause)
            n += 1
        joined = set()
    if len(out) != len(items):
        raise _NoReading  # never a condition dropped from a clause it could not be matched to
    return tuple(out)


def _with_condition(clause: Clause, cond: Cond) -> Clause:
    if clause.condition is not None:
        cond = Cond(
            f"({clause.condition.formula}) ∧ ({cond.formula})",
            f"{clause.condition.said} and {cond.said}",
            doubt=" ".join(d for d in (clause.condition.doubt, cond.doubt) if d),
        )
    return replace(clause, condition=cond)


_CLASS_NAMES_UPPER = frozenset((*wc.CLASSES, "NUMBER", "ORDINAL", "CMD", "UNKNOWN", "NAME", "STATE"))
_CLASS_NAMES = frozenset(name.lower() for name in _CLASS_NAMES_UPPER)

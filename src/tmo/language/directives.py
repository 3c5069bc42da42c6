"""Directives: what a person tells the robot, read as new overlays (and a goal), a removal, a
corrective action, a question — or not understood, with the closest forms that are.

The interpreter knows sentence shapes; the names that fill them come from the domain's Lexicon.
Text is only ever data: it is matched against words and phrases, and the rules built from it
are assembled from predicate names the lexicon defines, never from the person's text.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from rapidfuzz import fuzz, process

from tmo.language import negation
from tmo.language.lexicon import Lexicon
from tmo.language.normalize import MAX_DIRECTIVE_LENGTH, NUMBER_WORDS, ORDINALS, Tokens, normalize, quotable

# Shapes of sentences the interpreter reads, as examples: the reply to a sentence it does not
# understand names the closest of these.
EXAMPLES = (
    "first let's make the oatmeal and then the pastry",
    "let's make something fruity",
    "let's not make the pastry first",
    "don't use anything with dairy",
    "don't use the milk",
    "don't use any ingredients from the top shelf",
    "you make the cereal",
    "I'll make the pastry",
    "you make the oatmeal and I'll make the pastry",
    "don't help me",
    "forget the last rule",
    "forget rule 2",
    "forget the dairy rule",
    "gather the bowl",
    "you add the milk to the pan",
    "I turn on the stove",
    "the oatmeal is complete",
    "why did you do that?",
    "why not the milk?",
    "why did you skip the salt?",
    "what will you do next?",
    "what are the rules?",
    "what are you doing?",
)

GRAMMAR_WORDS = {
    "let", "us", "make", "cook", "prepare", "have", "first", "then", "after", "before", "and", "but",
    "something", "anything", "nothing", "with", "without", "from", "shelf", "ingredients", "ingredient",
    "use", "using", "want", "avoid", "no", "not", "do", "does", "did", "you", "i", "me", "will", "yourself",
    "myself", "help", "handle", "tell", "how", "show", "rest", "everything", "forget", "remove", "delete",
    "cancel", "undo", "drop", "revoke", "scratch", "never", "mind", "rule", "rules", "last", "previous",
    "latest", "that", "this", "all", "every", "gather", "get", "grab", "fetch", "bring", "add", "pour", "put",
    "into", "in", "to", "turn", "switch", "on", "mix", "stir", "reduce", "lower", "heat", "serve", "take",
    "out", "complete", "done", "ready", "finished", "why", "what", "which", "list", "are", "is", "doing",
    "plan", "strategy", "explain", "the", "a", "an", "any", "of", "it", "only", "keep", "instead", "for", "just", "mine", "dish",
    # everyday function words: they carry no rule of their own
    "we", "our", "my", "your", "they", "them", "he", "she", "am", "be", "been", "being", "was", "were", "would",
    "could", "should", "can", "shall", "may", "might", "must", "need", "has", "had", "having", "going",
    "gonna", "wanna", "like", "love", "rather", "prefer", "really", "very", "too", "so", "much", "bit",
    "little", "today", "morning", "breakfast", "meal", "food", "stuff", "things", "thing", "some", "more", "less",
    "at", "as", "or", "if", "by", "up", "off", "again", "also", "either", "there", "here", "these", "those",
    "eat", "eating", "cooking", "making", "made", "give", "giving", "touch", "include", "including",
    "mood", "fancy", "craving", "feel", "feeling", "sure", "think", "know", "okay", "ok", "yes", "yeah", "thanks",
    "|", ",", "same", "time", "way", "kind", "sort", "type", "whatever", "anymore", "now", "go",
    "start", "come", "comes", "contain", "contains", "containing", "try", "wait", "great", "good",
    "nice", "fine", "please", "thank", "order", "course", "second", "third", "number", "about", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "fourth", "fifth", "sixth",
    # negation and contrast cues (tmo.language.negation)
    *negation.BEFORE, *negation.AFTER, *negation.SOFTENERS, *negation.CONTRAST, *(w for p in negation.BEFORE_PHRASES for w in p),
}  # fmt: skip
_FORGET = {"forget", "undo", "revoke"}  # take a rule back, whatever follows
_REMOVE = {
    "remove",
    "delete",
    "cancel",
    "drop",
    "scratch",
    "ditch",
    "lose",
    "lift",
    "withdraw",
}  # … a rule, if one is named
_RULE_WORDS = {
    "rule",
    "rules",
    "thing",
    "one",
    "that",
    "it",
    "this",
    "instruction",
    "request",
    "bit",
    "part",
    "overlay",
}
_LET_GO = (
    "not worry about",
    "no need to worry about",
    "do not care about",
    "never mind about",
    "stop worrying about",
)
_MAKE = {"make", "cook", "prepare", "have", "do", "start", "finish", "handle", "eat"}
_WANT = {"like", "want", "fancy", "love", "crave", "craving", "prefer"}  # a dish wanted, not handed over
# Words that make a property something wanted, and words that only allow it: "dairy is ok" is
# asked back, for a permit would make it the only thing allowed.
_ALLOWED = {"ok", "okay", "fine", "allowed", "alright", "acceptable", "permitted"}
_WISH = (
    _MAKE
    | _WANT
    | {"something", "let", "us", "go", "how", "could", "would", "mood", "feel", "need", "keep", "try"}
)
_GATHER = {"gather", "get", "grab", "fetch", "bring"}
_POUR = {"add", "pour", "put"}
_DONE = {"complete", "done", "ready", "finished"}


# -- what a directive can mean -------------------------------------------------------------


@dataclass(frozen=True)
class NewOverlays:
    overlays: tuple[tuple[str, str], ...]  # (kind, rule), rules written with the domain's predicates
    description: str  # the robot's reading, in plain English
    goal: tuple[str, ...] | None = None  # the dish types, in order, when the directive sets a goal
    keywords: frozenset[str] = frozenset()  # what the overlay is about, for "forget the dairy rule"
    permits: frozenset[str] = frozenset()  # what its permits favour (a property, a dish): the polarity check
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
    action: str | None = None  # an action term, e.g. "pour(milk, pan, do)"
    dish_complete: str | None = None
    kind: str = field(default="correction", init=False)

    @property
    def reply(self) -> str:
        if self.dish_complete:
            return f"OK: the {self.dish_complete} is complete."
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
    subject: str | None = None  # an item or dish, for "why not the milk?"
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
    goal: tuple[str, ...] = ()  # the dish types of the current goal


@dataclass(frozen=True)
class _Mention:
    start: int
    end: int
    meanings: tuple[tuple[str, str], ...]  # (category, canonical)

    def canonical(self, category: str) -> str | None:
        return next((c for cat, c in self.meanings if cat == category), None)


# -- the interpreter -----------------------------------------------------------------------


class Interpreter:
    def __init__(self, lexicon: Lexicon):
        self.lexicon = lexicon
        self.names = frozenset(lexicon.words())
        self.known_words = GRAMMAR_WORDS | self.names
        self._longest = max(len(p.split()) for p in lexicon.phrases)

    def interpret(self, text: str, context: Context | None = None) -> Interpretation:
        if not isinstance(text, str):
            raise TypeError(f"a directive is text, got {type(text).__name__}")
        context = context or Context()
        if len(text) > MAX_DIRECTIVE_LENGTH:
            return NotUnderstood(
                quotable(text, 60), EXAMPLES[:3], f"longer than {MAX_DIRECTIVE_LENGTH} characters"
            )
        tokens = normalize(text, self.known_words, preferred=self.names)
        if not tokens.words:
            return NotUnderstood(quotable(text), EXAMPLES[:3], "it is empty")
        mentions = self._mentions(tokens.words)
        for reader in (self._question, self._removal, self._dish_complete, self._correction):
            result = reader(tokens, mentions, context)
            if result is not None:
                return result
        return self._wishes(text, tokens, mentions, context)

    def _wishes(
        self, text: str, tokens: Tokens, mentions: list[_Mention], context: Context
    ) -> Interpretation:
        """Rules, clause by clause; then the checks that decide whether to apply or to ask."""
        words = tokens.words
        starts = frozenset(m.start for m in mentions)
        readings, negated, doubtful, unaccounted = [], set(), set(), []
        for start, end in negation.clauses(words, starts):
            kept = [i for i in range(start, end) if words[i] != ","]  # commas only mark where clauses end
            where = {i: k for k, i in enumerate(kept)}
            clause = Tokens(tuple(words[i] for i in kept), tokens.question, " ".join(words[i] for i in kept))
            found = [m for m in mentions if start <= m.start < end]
            local = [_Mention(where[m.start], where[m.end - 1] + 1, m.meanings) for m in found]
            scope = negation.scope(clause.words, [(m.start, m.end) for m in local])
            negated |= {_concept(local[k]) for k in scope.negated}
            doubtful |= {_concept(local[k]) for k in scope.doubtful}
            reading = None
            for reader in (self._support, self._preferences, self._dishes):
                reading = reader(clause, local, context)
                if reading is not None:
                    break
            if reading is None:
                if any(w not in GRAMMAR_WORDS for w in clause.words) or local or scope.cues:
                    unaccounted.append(clause.text)
                continue
            if not isinstance(reading, NewOverlays):
                return reading
            readings.append(reading)
        if not readings and doubtful:
            said = ", ".join(sorted(doubtful))
            return Ambiguous(f"I am not sure whether you want {said} or not. Say, for instance, “no {said}”.")
        if not readings:
            return self.not_understood(text)
        reading = _merge(readings)
        # The safety rule: a negated concept is never what a permit favours.
        if reading.permits & negated or reading.permits & doubtful:
            both = ", ".join(sorted(reading.permits & (negated | doubtful)))
            return Ambiguous(
                f"I am not sure whether you want {both} or not. Say, for instance, "
                f"“let's make something {both}” or “don't use anything {both}”."
            )
        doubts = [reading.doubt] if reading.doubt else []
        if doubtful:
            doubts.append(f"I am not sure how strongly you mean it about {', '.join(sorted(doubtful))}. ")
        unknown = [w for w in words if w not in self.known_words]
        if unknown or unaccounted:
            left = " ".join(dict.fromkeys(unknown)) if unknown else "; ".join(unaccounted)
            doubts.append(f"I did not understand all of it (“{left}”). ")
        unsure = [
            (typed, read)
            for typed, read, certain in tokens.corrections
            if not certain and read not in GRAMMAR_WORDS
        ]
        if unsure:
            doubts.append(" ".join(f"I read “{typed}” as “{read}”." for typed, read in unsure) + " ")
        return Proposal(reading, "".join(doubts)) if doubts else reading

    def not_understood(self, text: str, reason: str = "") -> NotUnderstood:
        closest = process.extract(text.lower(), EXAMPLES, scorer=fuzz.token_set_ratio, limit=3)
        return NotUnderstood(quotable(text), tuple(example for example, _, _ in closest), reason)

    # -- finding the domain's names in the words --

    def _mentions(self, words: tuple[str, ...]) -> list[_Mention]:
        found, i = [], 0
        while i < len(words):
            for n in range(min(self._longest, len(words) - i), 0, -1):
                meanings = self.lexicon.phrases.get(" ".join(words[i : i + n]))
                if meanings:
                    found.append(_Mention(i, i + n, tuple(meanings)))
                    i += n
                    break
            else:
                i += 1
        return found

    @staticmethod
    def _all(mentions: list[_Mention], category: str) -> list[str]:
        out = []
        for m in mentions:
            value = m.canonical(category)
            if value is not None and value not in out:
                out.append(value)
        return out

    # -- the shapes --

    def _question(self, tokens: Tokens, mentions: list[_Mention], context: Context) -> Interpretation | None:
        words = tokens.words
        if not words or words[0] not in ("why", "what", "which", "list", "show", "explain", "how"):
            return None
        if words[0] == "how" and "come" not in words[:2]:
            return None
        subject = next((m.canonical("item") or m.canonical("dish") for m in mentions), None)
        if words[0] in ("why", "how"):
            skipped = {
                "not",
                "no",
                "skip",
                "skipped",
                "skipping",
                "avoid",
                "avoided",
                "forget",
                "forgot",
                "without",
            }
            negative = bool(skipped & set(words)) or "leave out" in tokens.text or "left out" in tokens.text
            return Question("why_not" if negative else "why", subject)
        if "rule" in words or "rules" in words or "overlays" in words:
            return Question("rules")
        if words[0] == "explain" or {"doing", "plan", "strategy", "now", "next"} & set(words):
            return Question("strategy")
        return None

    def _removal(self, tokens: Tokens, mentions: list[_Mention], context: Context) -> Interpretation | None:
        """Taking a rule back: by what the person calls it — its words, "the last one", "the first
        rule", "rule 2" — never by a number the person did not say."""
        words = tokens.words
        text = " ".join(words)
        said = set(words)
        strong = bool(_FORGET & said) or ("never" in said and "mind" in said) or text.startswith("take back")
        if any(f"{no} {verb}" in text for no in ("not", "never") for verb in _FORGET):
            return None  # "don't forget the milk" keeps, it does not take back
        strong |= any(phrase in text for phrase in _LET_GO)
        refers = bool(_RULE_WORDS & said) or any(phrase in text for phrase in ("what i said", "what i told"))
        weak = bool(_REMOVE & said) or "get rid of" in text or " can go" in f" {text}" or "no longer" in text
        if not (strong or (weak and (refers or len(words) <= 2))):
            return None
        if {"all", "everything", "every"} & said:
            return Removal("all")
        numbered = _said_number(words)
        if numbered is not None:
            how, number = numbered
            if how == "ordinal":  # "the second rule": the second of those in force, whatever its number
                if context.overlays and number > len(context.overlays):
                    return Ambiguous(f"There are only {len(context.overlays)} rules in force.")
                return Removal(
                    "position", context.overlays[number - 1].position if context.overlays else number
                )
            if context.overlays and not any(o.position == number for o in context.overlays):
                numbers = ", ".join(str(o.position) for o in context.overlays)
                return Ambiguous(f"There is no rule {number}; the rules in force are {numbers}.")
            return Removal("position", number)
        about = list(dict.fromkeys(value for m in mentions for _, value in m.meanings))
        known_by = {k for o in context.overlays for k in o.keywords}
        about += [w for w in words if w in known_by and w not in about]
        if not about and ({"last", "previous", "latest", "that", "this", "it", "mind"} & said):
            return Removal("last")
        if not about:
            return (
                Removal("last")
                if {"rule"} & set(words) and len(context.overlays) <= 1
                else Ambiguous("Which rule should I forget? Say “forget the last rule” or “forget rule 2”.")
            )
        if not context.overlays:
            return Removal("about", about=tuple(about))
        matches = [o for o in context.overlays if set(about) & o.keywords]
        if len(matches) == 1:
            return Removal("position", matches[0].position, tuple(about))
        if not matches:
            return Ambiguous(f"No rule is about {', '.join(about)}. Which rule should I forget?")
        options = tuple(f"rule {o.position}: {o.description}" for o in matches)
        return Ambiguous(
            f"Several rules are about {', '.join(about)}: which one? " + "; ".join(options), options
        )

    def _dish_complete(
        self, tokens: Tokens, mentions: list[_Mention], context: Context
    ) -> Interpretation | None:
        words = tokens.words
        if not _DONE & set(words) or "is" not in words:
            return None
        dishes = self._all(mentions, "dish")
        return Correction(dish_complete=dishes[0]) if len(dishes) == 1 else None

    def _correction(
        self, tokens: Tokens, mentions: list[_Mention], context: Context
    ) -> Interpretation | None:
        words = list(tokens.words)
        if any(negation.cue_at(words, i) for i in range(len(words))):
            return None  # "get rid of the milk" is no request to get it
        support = "say" if words and words[0] == "i" else "do"
        verbs = [w for w in words[:3] if w not in ("you", "i", "will", "can", "should", "could")]
        if not verbs:
            return None
        verb = verbs[0]
        items = self._all(mentions, "item")
        if verb in _GATHER and items:
            return self._action(f"gather({items[0]})", tokens.text)
        if verb in ("turn", "switch") and "on" in words:
            appliances = self._all(mentions, "appliance")
            if appliances:
                return self._action(f"turn_on({appliances[0]}, {support})", tokens.text)
        if verb in ("mix", "stir"):
            return self._action(f"mix(pan, {support})", tokens.text)
        if verb in ("reduce", "lower") and "heat" in words:
            return self._action(f"reduce_heat(pan, {support})", tokens.text)
        if verb == "serve":
            return self._action(f"serve_oatmeal(pan, bowl, {support})", tokens.text)
        if verb == "take" and "out" in words and items:
            return self._action(f"take_out_microwave({items[0]}, {support})", tokens.text)
        if verb in _POUR and items:
            return self._pour(items, words, mentions, support, tokens.text)
        return None

    def _pour(self, items, words, mentions, support, text) -> Interpretation:
        thing = items[0]
        places = [i for i in items[1:] if i in self.lexicon.containers]
        places += self._all(mentions, "appliance")
        if thing == "water":
            if places and places[0] == "measuringcup":
                return self._action(f"collect_water(measuringcup, {support})", text)
            return self._action(f"pour_water(pan, {support})", text)
        if places and places[0] == "microwave":
            return self._action(f"put_in_microwave({thing}, {support})", text)
        if places:
            return self._action(f"pour({thing}, {places[0]}, {support})", text)
        options = [
            c for c in self.lexicon.containers if self.lexicon.has_action(f"pour({thing}, {c}, {support})")
        ]
        if len(options) == 1:
            return self._action(f"pour({thing}, {options[0]}, {support})", text)
        if not options and self.lexicon.has_action(f"put_in_microwave({thing}, {support})"):
            return self._action(f"put_in_microwave({thing}, {support})", text)
        name = self.lexicon.item_name(thing)
        if not options:
            return self.not_understood(text, f"the {name} is not poured anywhere")
        where = " or ".join(f"the {self.lexicon.item_name(c)}" for c in options)
        return Ambiguous(f"Where should the {name} go: into {where}?", tuple(options))

    def _action(self, term: str, text: str) -> Interpretation:
        if self.lexicon.has_action(term):
            return Correction(action=term)
        return self.not_understood(text, f"there is no action {term}")

    def _support(self, tokens: Tokens, mentions: list[_Mention], context: Context) -> Interpretation | None:
        words = tokens.words
        text = " ".join(words)
        if (
            "do not help me" in text
            or "i will do it myself" in text
            or "let me do it" in text
            or "by myself" in text
        ):
            return NewOverlays(
                (("transfer", "alternative(a1, a2) ∧ say(a1)"),),
                "I tell you how to do every step instead of doing it myself",
                keywords=frozenset({"help", "say"}),
            )
        clauses: list[tuple[str, str]] = []
        dishes_named = {m.canonical("dish") for m in mentions if m.canonical("dish")}
        if len(dishes_named) >= 2 and {"first", "then", "second", "after", "before"} & set(words):
            return None  # the order of the dishes, not who makes them
        segments = _split(words, ("and", "but", "while"))
        for segment in segments:
            seg = " ".join(segment)
            seg_mentions = self._mentions(tuple(segment))
            named = [m.start for m in seg_mentions]
            if any(negation.cue_at(segment, i) and any(n > i for n in named) for i in range(len(segment))):
                continue  # "I don't want the pastry" hands nothing over
            who = None
            if segment[0] == "you" or tuple(segment[:2]) in (("can", "you"), ("could", "you")):
                who = "do"
            if (
                segment[0] == "i"
                or tuple(segment[:2]) == ("let", "me")
                or "tell me how" in seg
                or "show me how" in seg
            ):
                who = "say"
            if who is None or not (_MAKE & set(segment) or "tell" in segment or "show" in segment):
                continue
            dishes = self._all(seg_mentions, "dish")
            if not dishes and self._all(seg_mentions, "main"):
                main = [d for d in context.goal if d != "pastry"]
                if not main:
                    return Ambiguous(
                        "Which main dish do you mean: the oatmeal or the cereal?", ("oatmeal", "cereal")
                    )
                dishes = main[:1]
            if not dishes and {"everything", "all"} & set(segment):
                clauses.append(("*", who))
            for dish in dishes:
                clauses.append((dish, who))
        if not clauses:
            return None
        if any(dish == "*" for dish, _ in clauses):
            who = clauses[0][1]
            return NewOverlays(
                (("transfer", f"alternative(a1, a2) ∧ {who}(a1)"),),
                "I do every step myself" if who == "do" else "I tell you how to do every step",
                keywords=frozenset({who}),
            )
        parts = [f"(making_{dish}(a1) ∧ {who}(a1))" for dish, who in clauses]
        rule = (
            f"alternative(a1, a2) ∧ {parts[0]}"
            if len(parts) == 1
            else f"alternative(a1, a2) ∧ ({' ∨ '.join(parts)})"
        )
        said = [
            f"I make the {d}" if w == "do" else f"you make the {d} and I tell you how" for d, w in clauses
        ]
        return NewOverlays((("transfer", rule),), "; ".join(said), keywords=frozenset(d for d, _ in clauses))

    def _preferences(
        self, tokens: Tokens, mentions: list[_Mention], context: Context
    ) -> Interpretation | None:
        """What to use and what not: a clause's properties, items, shelves and (negated) dishes."""
        words = tokens.words
        scope = negation.scope(words, [(m.start, m.end) for m in mentions])
        negated = [m for k, m in enumerate(mentions) if k in scope.negated]
        positive = [m for k, m in enumerate(mentions) if k not in scope.negated and k not in scope.doubtful]
        dishes = [m.canonical("dish") for m in negated if _concept_kind(m) == "dish"]
        if len(dishes) == 1 and "first" in words:  # "let's not make the pastry first"
            return NewOverlays(
                (("permit", f"no_completed_dish(s) → ¬making_{dishes[0]}(a)"),),
                f"I do not start with the {dishes[0]}",
                keywords=frozenset(dishes),
            )
        overlays, said, keywords, permits = [], [], set(), set()
        properties = [m.canonical("property") for m in positive if _concept_kind(m) == "property"]
        dish_words = [m for m in positive if _concept_kind(m) == "dish"]
        doubt = ""
        if properties and (not dish_words or "something" in words):
            if _ALLOWED & set(words) and not _WISH & set(words):  # "dairy is ok": allowed, or wanted?
                doubt = "You did not say you want it, only that it is fine. "
            overlays.append(("permit", " ∧ ".join(f"making_{p}(a)" for p in dict.fromkeys(properties))))
            said.append(
                "I only make something "
                + " and ".join(self.lexicon.property_phrase(p) for p in dict.fromkeys(properties))
            )
            keywords |= set(properties)
            permits |= set(properties)
        for m in positive:
            if _concept_kind(m) == "negated_property":  # "something vegan": not non_vegan
                prop = m.canonical("negated_property")
                overlays.append(("prohibit", f"{prop}(a)"))
                said.append(f"I do not use anything {self.lexicon.property_phrase(prop)}")
                keywords.add(prop)
        predicates, nots = [], []
        for m in negated:
            kind = _concept_kind(m, words)
            if kind == "negated_property":  # "not vegan": a double negation, left in doubt
                return Ambiguous(
                    "Do you want me to avoid animal products or not? Say “something vegan” or “no rule”."
                )
            if kind == "shelf":
                shelf = m.canonical("shelf")
                predicates.append(f"from_{shelf}_shelf(a)")
                nots.append(f"anything from the {shelf.replace('_', ' ')} shelf")
                keywords |= {shelf, "shelf"}
            elif kind == "property":
                prop = m.canonical("property")
                predicates.append(f"{prop}(a)")
                nots.append(f"anything {self.lexicon.property_phrase(prop)}")
                keywords.add(prop)
            elif kind == "item":
                item = m.canonical("item")
                predicates.append(f"uses_{item}(a)")
                nots.append(f"the {self.lexicon.item_name(item)}")
                keywords.add(item)
            elif kind == "dish":
                dish = m.canonical("dish")
                overlays.append(("prohibit", f"making_{dish}(a)"))
                said.append(f"I do not make the {dish}")
                keywords.add(dish)
        if predicates:
            unique = list(dict.fromkeys(predicates))
            overlays.append(("prohibit", unique[0] if len(unique) == 1 else " ∨ ".join(unique)))
            said.append("I do not use " + " or ".join(dict.fromkeys(nots)))
        if not overlays:
            return None
        return NewOverlays(
            tuple(overlays),
            "; ".join(said),
            keywords=frozenset(keywords),
            permits=frozenset(permits),
            doubt=doubt,
        )

    def _dishes(self, tokens: Tokens, mentions: list[_Mention], context: Context) -> Interpretation | None:
        words = tokens.words
        if not (_MAKE | _WANT) & set(words) and "first" not in words and "then" not in words:
            return None
        dish_mentions = [(m.start, m.canonical("dish")) for m in mentions if m.canonical("dish")]
        dishes: list[str] = []
        for _, dish in dish_mentions:
            if dish not in dishes:
                dishes.append(dish)
        if len(dishes) >= 2:
            first, second = dishes[:2]
            between = words[dish_mentions[0][0] : dish_mentions[-1][0]]
            if "after" in between or ("second" in words and words.index("second") < dish_mentions[0][0]):
                first, second = second, first
            rule = (
                f"¬two_completed_dish(s) → (no_completed_dish(s) ∧ making_{first}(a)) ∨ "
                f"(one_completed_dish(s) ∧ making_{second}(a))"
            )
            return NewOverlays(
                (("permit", rule),),
                f"first the {first}, then the {second}",
                goal=(first, second),
                keywords=frozenset({first, second, "order"}),
                permits=frozenset({first, second}),
            )
        if len(dishes) == 1:
            return NewOverlays(
                (("permit", f"no_completed_dish(s) → making_{dishes[0]}(a)"),),
                f"I start with the {dishes[0]}",
                goal=(dishes[0],),
                keywords=frozenset({dishes[0]}),
                permits=frozenset({dishes[0]}),
            )
        return None


def _said_number(words: tuple[str, ...]) -> tuple[str, int] | None:
    """A rule as the person numbered it: ("id", n) for "rule 2", "rule two", "number 2"; ("ordinal",
    n) for "the second rule", "the first one". "one" alone ("the last one") is no number."""
    for i, word in enumerate(words):
        before = words[i - 1] if i else ""
        after = words[i + 1] if i + 1 < len(words) else ""
        if word.isdigit():
            return "id", int(word[:6])
        if word in NUMBER_WORDS and word not in ORDINALS and before in ("rule", "number", "overlay"):
            return "id", NUMBER_WORDS[word]
        if word in ORDINALS and after in ("rule", "one", "overlay", "thing", "instruction"):
            return "ordinal", NUMBER_WORDS[word]
    return None


def _concept_kind(mention: _Mention, words: tuple[str, ...] = ()) -> str:
    """Which of a name's meanings a preference is about: a shelf only before "shelf"; else a
    property, a negated property, a particular item, and last a whole dish."""
    categories = [category for category, _ in mention.meanings]
    if "shelf" in categories and mention.end < len(words) and words[mention.end] in ("shelf", "shelves"):
        return "shelf"
    for category in ("property", "negated_property", "item", "dish"):
        if category in categories:
            return category
    return categories[0]


def _concept(mention: _Mention) -> str:
    """The canonical name a mention is about, for the polarity check."""
    return mention.meanings[0][1] if mention.meanings[0][0] != "property" else mention.canonical("property")


def _merge(readings: list[NewOverlays]) -> NewOverlays:
    """A directive of several clauses: each clause's rules, revoked together as one group."""
    if len(readings) == 1:
        return readings[0]
    goals = [r.goal for r in readings if r.goal]
    return NewOverlays(
        tuple(o for r in readings for o in r.overlays),
        "; ".join(r.description for r in readings),
        goal=goals[0] if goals else None,
        keywords=frozenset().union(*(r.keywords for r in readings)),
        permits=frozenset().union(*(r.permits for r in readings)),
        doubt="".join(r.doubt for r in readings),
    )


def _split(words: tuple[str, ...], separators: tuple[str, ...]) -> list[list[str]]:
    parts: list[list[str]] = [[]]
    for word in words:
        if word in separators:
            parts.append([])
        else:
            parts[-1].append(word)
    return [p for p in parts if p]

"""Directives: what a person tells the robot, read as new overlays (and a goal), a removal, a
corrective action, a question — or not understood, with the closest forms that are.

The interpreter knows sentence shapes; the names that fill them come from the domain's Lexicon.
Text is only ever data: it is matched against words and phrases, and the rules built from it
are assembled from predicate names the lexicon defines, never from the person's text.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from rapidfuzz import fuzz, process

from tmo.language.lexicon import Lexicon
from tmo.language.normalize import MAX_DIRECTIVE_LENGTH, NUMBER_WORDS, Tokens, normalize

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
}  # fmt: skip
_REMOVE = {"forget", "remove", "delete", "cancel", "undo", "drop", "revoke", "scratch"}
_MAKE = {"make", "cook", "prepare", "have", "do", "start", "finish", "handle", "eat"}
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
    kind: str = field(default="overlay", init=False)

    @property
    def reply(self) -> str:
        return f"OK: {self.description}."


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


Interpretation = NewOverlays | Removal | Correction | Question | Ambiguous | NotUnderstood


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
        self.known_words = GRAMMAR_WORDS | lexicon.words()
        self._longest = max(len(p.split()) for p in lexicon.phrases)

    def interpret(self, text: str, context: Context | None = None) -> Interpretation:
        if not isinstance(text, str):
            raise TypeError(f"a directive is text, got {type(text).__name__}")
        context = context or Context()
        if len(text) > MAX_DIRECTIVE_LENGTH:
            return NotUnderstood(
                text[:60] + "…", EXAMPLES[:3], f"longer than {MAX_DIRECTIVE_LENGTH} characters"
            )
        tokens = normalize(text, self.known_words)
        if not tokens.words:
            return NotUnderstood(text, EXAMPLES[:3], "it is empty")
        mentions = self._mentions(tokens.words)
        for reader in (
            self._question,
            self._removal,
            self._dish_complete,
            self._correction,
            self._support,
            self._prohibit,
            self._permit_property,
            self._dishes,
        ):
            result = reader(tokens, mentions, context)
            if result is not None:
                return result
        return self.not_understood(text)

    def not_understood(self, text: str, reason: str = "") -> NotUnderstood:
        closest = process.extract(text.lower(), EXAMPLES, scorer=fuzz.token_set_ratio, limit=3)
        return NotUnderstood(text, tuple(example for example, _, _ in closest), reason)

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
            negative = "not" in words or "no" in words
            return Question("why_not" if negative else "why", subject)
        if "rule" in words or "rules" in words or "overlays" in words:
            return Question("rules")
        if words[0] == "explain" or {"doing", "plan", "strategy", "now"} & set(words):
            return Question("strategy")
        return None

    def _removal(self, tokens: Tokens, mentions: list[_Mention], context: Context) -> Interpretation | None:
        words = tokens.words
        never_mind = "never" in words and "mind" in words
        if not (_REMOVE & set(words) or never_mind or (words[:2] == ("take", "back"))):
            return None
        if {"all", "everything", "every"} & set(words):
            return Removal("all")
        number = next(
            (
                NUMBER_WORDS.get(w, int(w) if w.isdigit() else None)
                for w in words
                if w.isdigit() or w in NUMBER_WORDS
            ),
            None,
        )
        if number is not None:
            if context.overlays and not any(o.position == number for o in context.overlays):
                return Ambiguous(
                    f"There is no rule {number}; the rules are numbered 1 to {len(context.overlays)}."
                )
            return Removal("position", number)
        about = [value for m in mentions for _, value in m.meanings[:1]]
        if not about and (never_mind or {"last", "previous", "latest", "that", "this", "it"} & set(words)):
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
        segments = _split(words, ("and", "but", "while"))
        for segment in segments:
            seg = " ".join(segment)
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
            seg_mentions = self._mentions(tuple(segment))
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

    def _prohibit(self, tokens: Tokens, mentions: list[_Mention], context: Context) -> Interpretation | None:
        words = tokens.words
        text = " ".join(words)
        cues = (
            "do not use",
            "do not want",
            "without",
            "avoid",
            "nothing",
            "never use",
            "stop using",
            "leave out",
            "no more",
            "skip",
        )
        negative = any(cue in text for cue in cues) or (words[0] == "no" if words else False)
        if text.startswith("let us not make") or text.startswith("do not make"):
            dishes = self._all(mentions, "dish")
            if len(dishes) == 1 and "first" in words:
                return NewOverlays(
                    (("permit", f"no_completed_dish(s) → ¬making_{dishes[0]}(a)"),),
                    f"I do not start with the {dishes[0]}",
                    keywords=frozenset(dishes),
                )
            if len(dishes) == 1:
                return NewOverlays(
                    (("prohibit", f"making_{dishes[0]}(a)"),),
                    f"I do not make the {dishes[0]}",
                    keywords=frozenset(dishes),
                )
        if not negative:
            return None
        predicates, said, keywords = [], [], set()
        if "shelf" in words:
            for shelf in self._all(mentions, "shelf"):
                predicates.append(f"from_{shelf}_shelf(a)")
                said.append(f"anything from the {shelf.replace('_', ' ')} shelf")
                keywords |= {shelf, "shelf"}
        for prop in self._all(mentions, "property"):
            predicates.append(f"{prop}(a)")
            said.append(f"anything {self.lexicon.property_phrase(prop)}")
            keywords.add(prop)
        if not predicates:
            for item in self._all(mentions, "item"):
                predicates.append(f"uses_{item}(a)")
                said.append(f"the {self.lexicon.item_name(item)}")
                keywords.add(item)
        if not predicates:
            return self.not_understood(tokens.text, "I do not know what not to use")
        post = predicates[0] if len(predicates) == 1 else " ∨ ".join(predicates)
        return NewOverlays(
            (("prohibit", post),), "I do not use " + " or ".join(said), keywords=frozenset(keywords)
        )

    def _permit_property(
        self, tokens: Tokens, mentions: list[_Mention], context: Context
    ) -> Interpretation | None:
        words = set(tokens.words)
        properties = self._all(mentions, "property")
        negated = self._all(mentions, "negated_property")
        if not (properties or negated) or (self._all(mentions, "dish") and "something" not in words):
            return None
        overlays, said = [], []
        if properties:
            overlays.append(("permit", " ∧ ".join(f"making_{p}(a)" for p in properties)))
            said.append(
                "I only make something " + " and ".join(self.lexicon.property_phrase(p) for p in properties)
            )
        for prop in negated:
            overlays.append(("prohibit", f"{prop}(a)"))
            said.append(f"I do not use anything {self.lexicon.property_phrase(prop)}")
        return NewOverlays(tuple(overlays), "; ".join(said), keywords=frozenset(properties + negated))

    def _dishes(self, tokens: Tokens, mentions: list[_Mention], context: Context) -> Interpretation | None:
        words = tokens.words
        if not _MAKE & set(words) and "first" not in words and "then" not in words:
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
            )
        if len(dishes) == 1:
            return NewOverlays(
                (("permit", f"no_completed_dish(s) → making_{dishes[0]}(a)"),),
                f"I start with the {dishes[0]}",
                goal=(dishes[0],),
                keywords=frozenset({dishes[0]}),
            )
        return None


def _split(words: tuple[str, ...], separators: tuple[str, ...]) -> list[list[str]]:
    parts: list[list[str]] = [[]]
    for word in words:
        if word in separators:
            parts.append([])
        else:
            parts[-1].append(word)
    return [p for p in parts if p]

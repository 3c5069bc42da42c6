"""What a recognizer should expect, generated from what the reader reads: sentences derived at
random from the directive grammar (tmo/language/directives.lark, through the reader's parser) with
each terminal said as one of its class's phrases (tmo.language.word_classes) or one of the task's
names (its lexicon), kept only when the reader reads them as something (not "not understood").

A derivation picks each rule of a symbol alike, and past MAX_DEPTH the shortest; a terminal
picks one of its phrases alike, and a name one concept alike, then one of its names. The words
are then said as people say them: an article before a name at times, a contraction where one
exists ("do not" → "don't"), a greeting or a "please" around it at times. Every draw comes from
one seeded generator, so a lexicon always gives the same sentences (and the recognizer's cached
model is found again).
"""

from __future__ import annotations

import random
from collections.abc import Iterable

from tmo.language import word_classes as wc
from tmo.language.meanings import Ambiguous, NotUnderstood
from tmo.language.normalize import CONTRACTIONS

MAX_DEPTH = 9
SEED = 29
SHORTEST = 0.6  # how often a symbol takes its shortest rule: optional words are mostly left out
COMMON = 6  # a class's first phrases (its commonest) are picked half the time
# said before a name now and then; "" leaves it bare
ARTICLES = ("", "", "the", "the", "any", "my", "some")
OPENERS = ("okay", "please", "hey", "so", "robot", "right", "now", "and", "could you", "can you", "i think")
CLOSERS = ("please", "thanks", "for me", "now", "today", "mate")
# the spoken forms of the reader's expansions: "do not" is said "don't" as often as not
SPOKEN = {expanded: said for said, expanded in CONTRACTIONS.items() if "'" in said}
NOT_SPOKEN = frozenset({"COMMA", "SEMI"})


class GrammarSentences:
    """Sentences of the directive grammar over `reader`'s lexicon, as said."""

    def __init__(self, reader, context=None):
        self.reader = reader
        self.context = context
        parser = reader.parser
        self.rules: dict[str, list[tuple[str, ...]]] = {}
        for production in parser.productions:
            self.rules.setdefault(production.origin, []).append(production.expansion)
        self.start = parser.start
        self.shortest = self._shortest()
        self.phrases = self._phrases(reader.lexicon)

    def _phrases(self, lexicon) -> dict[str, list[list[str]]]:
        """terminal → its phrases, grouped: a name's group is its concept's names."""
        out: dict[str, list[list[str]]] = {
            name: [[p] for p in phrases if p.replace(" ", "").isalpha() or "'" in p]
            for name, phrases in wc.CLASSES.items()
        }
        for name, phrases in lexicon.class_words.items():
            out.setdefault(name, []).extend([p] for p in phrases)
        out["NUMBER"] = [[w] for w in wc.NUMBER_WORDS if " " not in w][:10]
        out["ORDINAL"] = [[w] for w in wc.ORDINAL_WORDS if w.isalpha()]
        out["CMD"] = [list(p) for p in lexicon.verbs.values()]
        names, states = [], []
        for concept in lexicon.concepts:
            (states if concept.kind == "condition" else names).append(list(concept.names))
        out["NAME"], out["STATE"] = names, states
        out["YOU"] = [*out.get("YOU", []), *([p] for p in lexicon.agent)]
        return {k: [g for g in v if g] for k, v in out.items()}

    def _shortest(self) -> dict[str, int]:
        """The fewest terminals each symbol derives."""
        length: dict[str, int] = {}
        changed = True
        while changed:
            changed = False
            for origin, expansions in self.rules.items():
                for expansion in expansions:
                    total = sum(length.get(s, 10**6) if s in self.rules else 1 for s in expansion)
                    if total < length.get(origin, 10**6):
                        length[origin] = total
                        changed = True
        return length

    def _cost(self, expansion: tuple[str, ...]) -> int:
        return sum(self.shortest.get(s, 10**6) if s in self.rules else 1 for s in expansion)

    def derive(self, rng: random.Random) -> list[str] | None:
        """One derivation's terminals, left to right, or None if a terminal has no phrase."""
        out: list[str] = []
        stack: list[tuple[str, int]] = [(self.start, 0)]
        while stack:
            symbol, depth = stack.pop()
            if symbol not in self.rules:
                out.append(symbol)
                continue
            expansions = self.rules[symbol]
            if depth >= MAX_DEPTH or rng.random() < SHORTEST:
                best = min(self._cost(e) for e in expansions)
                expansions = [e for e in expansions if self._cost(e) == best]
            chosen = rng.choice(expansions)
            stack.extend((s, depth + 1) for s in reversed(chosen))
        return out

    def say(self, terminals: list[str], rng: random.Random) -> str | None:
        words: list[str] = []
        for terminal in terminals:
            if terminal in NOT_SPOKEN:
                continue
            groups = self.phrases.get(terminal)
            if not groups:
                return None
            group = rng.choice(groups) if terminal in ("NAME", "STATE", "CMD") else None
            if group is None:
                group = [p for g in (groups[:COMMON] if rng.random() < 0.5 else groups) for p in g]
            phrase = rng.choice(group)
            if terminal == "NAME":
                article = rng.choice(ARTICLES)
                if article and not phrase.startswith(("the ", "a ", "an ", "any ", "anything", "something")):
                    words.append(article)
            words.append(phrase)
        if not words:
            return None
        if rng.random() < 0.15:
            words.insert(0, rng.choice(OPENERS))
        if rng.random() < 0.12:
            words.append(rng.choice(CLOSERS))
        text = " ".join(words)
        for expanded, said in SPOKEN.items():
            if f" {expanded} " in f" {text} " and rng.random() < 0.6:
                text = f" {text} ".replace(f" {expanded} ", f" {said} ").strip()
        return text

    def sentences(self, count: int, seed: int = SEED, tries: int = 8) -> list[str]:
        """`count` distinct sentences (or as many as `count * tries` derivations give) that the
        reader reads."""
        rng = random.Random(seed)
        kept: dict[str, None] = {}
        for _ in range(count * tries):
            if len(kept) >= count:
                break
            terminals = self.derive(rng)
            text = self.say(terminals, rng) if terminals else None
            if text is None or text in kept or len(text.split()) > 16:
                continue
            if self.reads(text):
                kept[text] = None
        return list(kept)

    def reads(self, text: str) -> bool:
        meaning = self.reader.interpret(text, self.context)
        return not isinstance(meaning, NotUnderstood | Ambiguous)


def grammar_forms(reader, count: int = 20000, context=None) -> list[tuple[str, float]]:
    """The grammar's sentences for `reader`, each of weight one."""
    return [(s, 1.0) for s in GrammarSentences(reader, context).sentences(count)]


def words_of(sentences: Iterable[tuple[str, float]]) -> set[str]:
    return {w for s, _ in sentences for w in s.split()}


def like(reader, examples: Iterable[str], variants: int = 6, seed: int = SEED, context=None) -> list[str]:
    """Sentences people said (`examples`, of any task), each with its task's names swapped for
    others of the same kind from `reader`'s lexicon (`variants` draws), kept when the reader reads
    them; the examples themselves are kept as said whenever their names are this task's."""
    rng = random.Random(seed)
    lexicon = reader.lexicon
    by_kind: dict[str, list[tuple[str, ...]]] = {}
    for concept in lexicon.concepts:
        by_kind.setdefault(concept.kind, []).append(concept.names)
    longest = lexicon.longest()
    out: dict[str, None] = {}
    for example in examples:
        words = _said(example)
        slots: list[str | None] = []  # a kind where a name was, else None
        pieces: list[str] = []
        i = 0
        while i < len(words):
            for n in range(min(longest, len(words) - i), 0, -1):
                named = lexicon.phrases.get(" ".join(words[i : i + n]))
                if named:
                    slots.append(named[0].kind)
                    pieces.append(" ".join(words[i : i + n]))
                    i += n
                    break
            else:
                slots.append(None)
                pieces.append(words[i])
                i += 1
        if not any(slots):
            continue
        out[" ".join(pieces)] = None
        for _ in range(variants):
            said = [
                rng.choice(rng.choice(by_kind[k])) if k else p for k, p in zip(slots, pieces, strict=True)
            ]
            out[" ".join(said)] = None
    kept = GrammarSentences(reader, context)
    return [s for s in out if kept.reads(s)]


def _said(text: str) -> list[str]:
    import re

    return re.sub(r"[^a-z' ]", " ", text.lower().replace("’", "'")).split()

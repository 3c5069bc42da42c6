"""From a person's sentence to clean tokens: case, punctuation, contractions, filler, typos.

A semicolon ends a clause: it becomes the token "|"; a comma becomes "," (tmo.language.negation
splits there when the polarity changes across it). Every
typo correction is kept with whether it is certain (one edit away, in a word of five letters or
more; a three- or four-letter word with a letter dropped, or two neighbouring letters swapped,
where no other word is as close — a swap in the name of a thing is asked; never a word English has
of its own), so the interpreter can ask back about those that are not.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass
from functools import cache

from rapidfuzz import fuzz, process
from rapidfuzz.distance import Levenshtein

CONTRACTIONS = {
    "don't": "do not", "dont": "do not", "doesn't": "does not", "didn't": "did not", "didnt": "did not",
    "let's": "let us", "lets": "let us", "i'll": "i will", "ill": "i will", "you'll": "you will",
    "what's": "what is", "whats": "what is", "isn't": "is not", "i'd": "i would", "we'll": "we will",
    "won't": "will not", "can't": "cannot", "i'm": "i am", "it's": "it is", "that's": "that is",
    "wasn't": "was not", "aren't": "are not", "shouldn't": "should not", "why'd": "why did",
    "couldn't": "could not", "wouldn't": "would not", "mustn't": "must not", "haven't": "have not",
    "hasn't": "has not", "weren't": "were not", "i've": "i have", "we're": "we are", "you're": "you are",
    "they're": "they are", "we've": "we have", "cant": "cannot", "wont": "will not", "im": "i am",
    "idk": "i do not know",
}  # fmt: skip
LEADING_FILLER = {
    "hey",
    "hi",
    "hello",
    "ok",
    "okay",
    "robot",
    "so",
    "now",
    "alright",
    "um",
    "uh",
    "well",
    "and",
    "oh",
    "then",
}
_JUST_GIVEN = re.compile(
    r"\b(?:the (?:one|rule|thing|bit|instruction)|that one|what) (?:that )?(?:i|we)(?:'ve| have)? just "
    r"(?:added|said|gave you|gave|given you|given|made|set|told you|put in|mentioned|typed|asked for|asked)\b"
)
_TAKEN_BACK = re.compile(
    r"\btake ((?:[a-z]+ ){0,3}?(?:one|rule|rules|thing|bit|instruction|that|this)(?: [0-9]+)?) back\b"
)
ANYWHERE_FILLER = {"please", "pls", "kindly", "just", "actually", "maybe"}
# verbs of doing nothing: "don't just idle" is "don't idle", never "not only idle"
IDLING = frozenset({"let", "idle", "idling", "sit", "stand", "wait", "hang", "stay", "coast", "coasting",
                    "drift", "drifting", "roll", "rolling", "dawdle", "hover", "loiter", "do", "laze"})  # fmt: skip
TRAILING_FILLER = {"please", "thanks", "ok", "okay", "robot"}  # a final "now" may end a phrase: "for now"
NUMBER_WORDS = {
    "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10,
    "first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6,
}  # fmt: skip
BREAKS = frozenset({"|", ",", ":"})  # a semicolon, a comma, a colon: kept where clauses may end
ORDINALS = frozenset({"first", "second", "third", "fourth", "fifth", "sixth"})
MAX_DIRECTIVE_LENGTH = 500


def excepting(words: list[str], k: int) -> bool:
    """Whether the words right before k say an exception ("except", "apart from", "other than")."""
    return words[k - 1] in ("except", "besides") or words[max(0, k - 2) : k] in (
        ["except", "for"], ["apart", "from"], ["aside", "from"], ["other", "than"], ["save", "for"],
    )  # fmt: skip


@dataclass(frozen=True)
class Tokens:
    words: tuple[str, ...]
    question: bool  # a question mark was typed
    text: str  # the cleaned sentence
    corrections: tuple[tuple[str, str, bool], ...] = ()  # (typed, read as, certain)


def normalize(
    text: str,
    known_words: set[str],
    fuzzy_cutoff: float = 80.0,
    preferred: frozenset[str] = frozenset(),
    targets: set[str] | None = None,
    inflections: dict[str, str] | None = None,
    dropped_only: set[str] | frozenset[str] = frozenset(),
    swaps_asked: set[str] | frozenset[str] = frozenset(),
) -> Tokens:
    """Lowercase, expand contractions, drop punctuation and filler, read an inflected form of a
    known word as the word (`inflections`: "pushed" → "push", certain), correct typos of known
    words (into one of `targets`, if given: the known words a typo may be read as, and into one of
    `dropped_only` — the words that turn a rule around — only when a letter was dropped: "unles" is
    "unless", but "quite" is no "quit"). Two neighbouring letters swapped ("nroth", "somethign")
    are that word for certain where only it is so close, except in `swaps_asked`: the names of
    what is used or made ("cerael", "diary"), which are asked."""
    cleaned = text.lower().replace("’", "'").replace("`", "'").replace(";", " | ").replace(",", " , ")
    question = "?" in cleaned
    # a sentence ended and another begun ("gluten-free. nut-free."): a clause ends there, as at a
    # semicolon
    cleaned = re.sub(r"(?<=[a-z])[.!?]+\s+(?=[a-z])", " | ", cleaned)
    for thanks in ("thank you so much", "thank you very much", "thanks so much", "thanks a lot",
                   "thanks a million", "thanks very much", "many thanks", "thank you"):  # fmt: skip
        cleaned = cleaned.replace(thanks, " ")
    # "undo the one I just added", "scrap what I just said": "just" with the verb of giving a rule
    # says which — the last, never a filler
    cleaned = _JUST_GIVEN.sub("the last rule", cleaned)
    words = []
    # "you: X. me: Y.": a colon after a word sets a topic; "me" so set is who speaks
    cleaned = re.sub(r"\bme\s*:", " i :", cleaned)
    cleaned = re.sub(r"(?<=[a-z]):(?=\s)", " : ", cleaned)
    # "valley = push": a terse note, as "valley: push"
    cleaned = re.sub(r"(?<=[a-z])\s*=\s*(?=[a-z])", " : ", cleaned)
    for raw in re.findall(r"[a-z0-9']+|[|,:]", cleaned):
        words.extend(CONTRACTIONS.get(raw, raw.replace("'", "")).split())
    # "…, actually …" corrects what came before (the reader reads it so); anywhere else it is filler
    words = [
        w
        for i, w in enumerate(words)
        if w not in ANYWHERE_FILLER
        or (w == "actually" and i >= 2 and words[i - 1] in (",", "no") and i + 1 < len(words))
        # "if you please" is one filler, read whole
        or (w == "please" and i >= 2 and words[i - 2 : i] == ["if", "you"])
        # "no nuts except the raisins maybe": a "maybe" said last leaves the sentence undecided
        or (w == "maybe" and i >= 2 and all(x in BREAKS for x in words[i + 1 :]))
        # "never go north except maybe at a stand": the exception is undecided (the reader asks)
        or (w == "maybe" and i and excepting(words, i))
        # "don't just push right": "just" under a negation is "only" (not only, or not at all?);
        # before doing nothing ("don't just sit there", "never just let it roll") it only scorns
        or (
            w == "just"
            and i
            and words[i - 1] in ("not", "never")
            and i + 1 < len(words)
            and words[i + 1] not in IDLING
        )
        # "don't push, just let it roll": what is done in its place (the reader decides)
        or (w == "just" and i and words[i - 1] in (",", "and") and i + 1 < len(words))
    ]
    while len(words) > 1 and words[0] in LEADING_FILLER | BREAKS:
        words.pop(0)
    while (
        len(words) > 1
        and words[-1] in TRAILING_FILLER | BREAKS
        and words[-2] not in ("is", "are", "be", "was")
        and not (words[-1] == "please" and words[-3:-1] == ["if", "you"])  # "if you please": whole
    ):
        words.pop()  # "…, ok?" is filler; "north is ok" is not
    words = [w for i, w in enumerate(words) if not (w in BREAKS and i and words[i - 1] in BREAKS)]
    if len(words) == 1 and words[0] in BREAKS:
        words = []
    vocabulary = sorted(known_words if targets is None else targets)
    corrected, corrections = [], []
    for word in words:
        if inflections and word not in known_words and word in inflections:
            corrected.append(inflections[word])  # a form of the word, not a typo: nothing to ask
            continue
        fixed = _correct(word, known_words, vocabulary, fuzzy_cutoff, preferred)
        if fixed == word and word not in known_words:
            fixed = _dropped(word, dropped_only)
            swaps = [v for v in dropped_only if _swapped(word, v)] if fixed == word else []
            fixed = swaps[0] if len(swaps) == 1 else fixed  # "nothign": asked, as every swap is
        if fixed != word and is_english(word) and not _swapped(word, fixed):
            # "no sweat" is no "no sweet", "the stall" no "the still": a word English has is another
            # word only by the slip of typing that makes real words of real words ("diary", "form")
            fixed = word
        if fixed != word:
            certain = len(word) >= 5 and Levenshtein.distance(word, fixed) == 1
            # the commonest slip of typing, where it has one reading: a direction, a rule word, a
            # grammar word; a swap in a name of what is used or made is asked
            certain = certain or (
                _swapped(word, fixed)
                and fixed not in swaps_asked
                and _only_slip(word, fixed, [*vocabulary, *dropped_only])
            )
            # a three-letter word with a letter dropped ("pik"), where no other word is as close
            certain = certain or (
                len(word) == 3
                and len(fixed) == 4
                and Levenshtein.distance(word, fixed) == 1
                and _only_slip(word, fixed, [*vocabulary, *dropped_only])
            )
            # a four-letter word with one letter dropped, where no other word has it dropped
            certain = certain or (
                len(word) == 4
                and len(fixed) == 5
                and Levenshtein.distance(word, fixed) == 1
                and _dropped(word, {*vocabulary, *dropped_only}, any_first=True) == fixed
            )
            # "coats" may be "coast", but may be coats: a word English has of its own is asked
            # about, never read for sure as another
            certain = certain and not is_english(word)
            corrections.append((word, fixed, certain))
        corrected.append(fixed)
    # "take that last one back", "tkae rule 2 back": the verb of taking back, its particle
    # after the rule taken back (read after typos, so that a slip in the verb is read too)
    corrected = _TAKEN_BACK.sub(r"take back \1", " ".join(corrected)).split()
    return Tokens(tuple(corrected), question, " ".join(corrected), tuple(corrections))


def _correct(
    word: str, known: set[str], vocabulary: list[str], cutoff: float, preferred: frozenset[str]
) -> str:
    """A typo of a known word becomes that word (of the equally close ones, a `preferred` one: the
    domain's names before grammar words); short words and numbers are left alone."""
    if word in known or len(word) < 3 or word.isdigit() or word in BREAKS:
        return word
    if len(word) == 3:  # "pik", "yuo": a letter dropped or two swapped, where one word fits
        if not word.isalpha() or is_english(word):  # "sat" is no "salt", "arm" no "ram"
            return word
        swaps = [v for v in vocabulary if _swapped(word, v)]
        if len(swaps) == 1:
            return swaps[0]
        return _dropped(word, vocabulary) if not swaps else word
    # a slip keeps the word's first letter, a short word is one slip away ("late" is no "plate",
    # "state" no "start"), and two slips never drop two letters ("choice" is no "choc")
    matches = [
        m
        for m in process.extract(word, vocabulary, scorer=fuzz.ratio, score_cutoff=cutoff, limit=5)
        if not _turned(word, m[0])
        and m[0][:1] == word[:1]
        and (Levenshtein.distance(word, m[0]) == 1 or (len(word) >= 6 and abs(len(word) - len(m[0])) <= 1))
    ]
    if not matches:  # "dorp": two letters swapped, which the ratio counts as two edits
        swaps = [v for v in vocabulary if _swapped(word, v)]
        return swaps[0] if len(swaps) == 1 else word
    best = matches[0][1]
    closest = [m[0] for m in matches if m[1] == best]
    # "lfet": "let" with a letter added, or "left" with two swapped — one slip each; the swap, the
    # commonest slip, goes first where it makes a name (and, two words being as close, is asked)
    swaps = [v for v in vocabulary if _swapped(word, v) and v in preferred]
    if len(swaps) == 1:
        return swaps[0]
    return next((m for m in closest if m in preferred), closest[0])


# How often a word must be used in English to be a word of its own, not a slip: a dictionary
# also lists rare names and abbreviations ("dorp", "gnu"), which people mostly type by mistake
ENGLISH_FLOOR = 1e-7


@cache
def _english():
    from spellchecker import SpellChecker

    return SpellChecker(language="en", distance=1)


def is_english(word: str) -> bool:
    """Whether `word` is a word of English in its own right ("bag", "arm", "coats"), never read as a
    slip of another."""
    return _english().word_usage_frequency(word) >= ENGLISH_FLOOR


def _only_slip(typed: str, word: str, vocabulary: list[str]) -> bool:
    """Whether `word` is the one word of `vocabulary` that `typed` is a slip of: no other word is a
    swap or one edit from it ("pikc" and "pik" are "pick"; "awy" may be "away" or "any": not
    sure)."""
    return not any(
        v != word and (_swapped(typed, v) or Levenshtein.distance(typed, v) == 1) for v in vocabulary
    )


def _dropped(word: str, vocabulary: set[str] | frozenset[str] | list[str], any_first: bool = False) -> str:
    """The one word of `vocabulary` that `word` is with a letter dropped ("forgt", "unles"), keeping
    its first letter; `word` itself when there is none or more than one (with `any_first`, a word
    with another first letter counts too)."""
    if len(word) < 3 or not word.isalpha():
        return word
    found = {
        v
        for v in vocabulary
        if len(v) == len(word) + 1
        and (any_first or v[:1] == word[:1])
        and any(v[:k] + v[k + 1 :] == word for k in range(len(v)))
    }
    return next(iter(found)) if len(found) == 1 else word


NEGATING_PREFIXES = ("un", "non", "dis", "in", "im", "ir", "il", "anti", "de")
NEGATING_SUFFIXES = ("less", "free", "proof")


def _turned(typed: str, word: str) -> bool:
    """Whether `typed` is `word` with an affix that turns it around ("unhealthy", "sugarless"):
    never a typo of it."""
    return any(typed == p + word or typed == p + "-" + word for p in NEGATING_PREFIXES) or any(
        typed == word + s or (typed.startswith(word) and typed.endswith(s)) for s in NEGATING_SUFFIXES
    )


def _swapped(typed: str, word: str) -> bool:
    """Whether `typed` is `word` with two neighbouring letters swapped ("dorp" for "drop"): the
    commonest slip of typing, which the ratio counts as two edits."""
    if len(typed) != len(word) or len(typed) < 3 or typed == word:
        return False
    diff = [k for k in range(len(word)) if typed[k] != word[k]]
    return (
        len(diff) == 2
        and diff[1] == diff[0] + 1
        and typed[diff[0]] == word[diff[1]]
        and typed[diff[1]] == word[diff[0]]
    )


IRREGULAR = {
    "went": "go", "gone": "go", "drove": "drive", "driven": "drive", "took": "take", "taken": "take",
    "gave": "give", "given": "give", "made": "make", "ran": "run", "got": "get", "gotten": "get",
    "brought": "bring", "kept": "keep", "told": "tell", "put": "put", "did": "do", "done": "do", "had": "have",
}  # fmt: skip


def inflections(words: set[str]) -> dict[str, str]:
    """Each word's plural, third person, -ing and -ed forms → the word ("rows" → "row", "pushing"
    → "push", "dropped" → "drop", "goes" → "go"), and the common irregular past forms — only
    for forms that are not themselves words of the vocabulary."""
    forms: dict[str, str] = {}
    for word in words:
        if not word.isalpha() or len(word) < 2:
            continue
        stem = word[:-1] if word.endswith("e") and len(word) > 2 else word
        double = (
            word + word[-1] if len(word) >= 3 and word[-1] not in "aeiouwxy" and word[-2] in "aeiou" else word
        )
        variants = {word + "s", word + "es", stem + "ing", stem + "ed", double + "ing", double + "ed"}
        if word.endswith("y") and len(word) > 2:
            variants |= {word[:-1] + "ies", word[:-1] + "ied"}
        for variant in variants:
            if variant not in words:
                forms.setdefault(variant, word)
    for past, base in IRREGULAR.items():
        if base in words and past not in words:
            forms[past] = base
    return forms


def quotable(text: str, limit: int = 120) -> str:
    """The person's own words, safe to quote back in a terminal or a page: control and format
    characters (bidirectional overrides such as U+202E, zero-width marks) removed, whitespace
    collapsed, cut at `limit` characters."""
    kept = "".join(
        " " if ch.isspace() else ch
        for ch in text
        if unicodedata.category(ch) not in _UNQUOTABLE or ch.isspace()
    )
    kept = " ".join(kept.split())
    return kept if len(kept) <= limit else kept[: limit - 1] + "…"


_UNQUOTABLE = {"Cc", "Cf", "Cs", "Co", "Cn"}

"""Which of a clause's mentions a negation covers, and where one clause ends and the next begins.

A cue before a mention negates it up to the end of its clause ("don't use anything with dairy",
"I can't have milk", "nothing from the top shelf"); a cue right after one negates that one
("sugar free", "lactose intolerant", "peanut allergy"). Two cues over one mention ("don't avoid
dairy") leave its polarity in doubt, and so does a softened cue ("not too sweet"): the reader asks
back rather than guess. Contrast words and semicolons split a sentence into clauses, each read on
its own ("something sweet but no milk").
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

# Single words that negate what follows them in their clause.
BEFORE = frozenset(
    {
        "not", "no", "never", "without", "avoid", "avoiding", "skip", "hate", "hates", "dislike", "dislikes",
        "cannot", "nothing", "none", "nor", "neither", "stop", "exclude", "excluding", "except", "minus",
        "allergic", "against", "ditch", "lose", "drop", "omit", "refuse", "forbid", "forbidden", "ban", "banned",
    }
)  # fmt: skip
# Phrases that do the same ("leave out the milk").
BEFORE_PHRASES = (
    ("leave", "out"), ("cut", "out"), ("hold", "the"), ("keep", "away"), ("steer", "clear"), ("rather", "not"),
    ("get", "rid"), ("instead", "of"), ("do", "without"), ("go", "easy"), ("leave", "off"), ("am", "off"),
    ("are", "off"), ("is", "off"),
)  # fmt: skip
# Negations that say yes ("I don't mind dairy", "don't forget the milk"): what follows is in
# doubt, never negated.
CANCELLERS = (
    ("not", "mind"), ("not", "care"), ("no", "problem"), ("not", "bother"), ("no", "objection"), ("not", "matter"),
    ("not", "forget"), ("never", "forget"), ("no", "issue"), ("not", "against"), ("not", "without"),
)  # fmt: skip
# Words that negate the mention right before them ("dairy free", "lactose intolerant").
AFTER = frozenset({"free", "intolerant", "intolerance", "allergy", "allergies", "less"})
# Words that soften a negation into a matter of degree ("not too sweet"), and cues that are soft
# themselves ("go easy on the sugar"): asked back.
SOFTENERS = frozenset({"too", "so", "very", "much", "overly"})
SOFT_CUES = frozenset({("go", "easy")})
# Where a clause ends: contrast words, and ";" in the original (normalize marks it "|").
CONTRAST = frozenset({"but", "though", "although", "however", "yet", "whereas", "|"})
# Words that lead into a negation and belong to its clause ("… and we do not …").
LEAD_IN = frozenset(
    {
        "and",
        "do",
        "does",
        "did",
        "will",
        "would",
        "i",
        "we",
        "you",
        "please",
        "so",
        "let",
        "us",
        "can",
        "am",
        "are",
        "is",
        "be",
    }
)


@dataclass(frozen=True)
class Scope:
    negated: frozenset[int]  # indices of the mentions a negation covers
    doubtful: frozenset[int]  # covered twice, or softened: polarity in doubt
    cues: int  # negation cues in the clause


def clauses(words: Sequence[str], mention_starts: frozenset[int] = frozenset()) -> list[tuple[int, int]]:
    """(start, end) word spans of the clauses: split at contrast words and ";"; at "," and "and"
    where the polarity changes across them ("nothing sweet, something fruity"; "no milk and let's
    make oatmeal"); and before a negation cue once the clause holds a name that the cue does not
    reach ("oatmeal without milk", "something sweet no milk")."""
    spans = []
    for start, end in _pieces(words, CONTRAST):
        for piece in _by_polarity(words, start, end):
            spans += _before_cues(words, *piece, mention_starts)
    return [(s, e) for s, e in spans if any(w != "," for w in words[s:e])]


def _pieces(words: Sequence[str], at: frozenset[str]) -> list[tuple[int, int]]:
    spans, start = [], 0
    for i, word in enumerate(words):
        if word in at:
            if i > start:
                spans.append((start, i))
            start = i + 1
    if start < len(words):
        spans.append((start, len(words)))
    return spans


def _by_polarity(words: Sequence[str], start: int, end: int) -> list[tuple[int, int]]:
    """Segments between "," and "and", merged while their polarity (a cue in them or not) agrees."""
    cuts = [i for i in range(start, end) if words[i] in (",", "and")]
    bounds = [start, *cuts, end]
    segments = [(bounds[k] + (k > 0), bounds[k + 1]) for k in range(len(bounds) - 1)]
    merged: list[tuple[int, int, bool]] = []
    for s, e in segments:
        if e <= s:
            continue
        negative = _has_cue(words[s:e])
        if merged and merged[-1][2] == negative:
            merged[-1] = (merged[-1][0], e, negative)
        else:
            merged.append((s, e, negative))
    return [(s, e) for s, e, _ in merged] or [(start, end)]


def _has_cue(segment: Sequence[str]) -> bool:
    return (
        any(cue_at(segment, i) for i in range(len(segment)))
        or any(w in AFTER for w in segment)
        or any(tuple(segment[i : i + len(c)]) == c for c in CANCELLERS for i in range(len(segment)))
    )


def _before_cues(
    words: Sequence[str], start: int, end: int, mention_starts: frozenset[int]
) -> list[tuple[int, int]]:
    spans = []
    for i in range(start, end):
        names_before = any(start <= m < i for m in mention_starts)
        names_after = any(i < m < end for m in mention_starts)  # else the cue negates nothing nameable
        if i > start and cue_at(words, i) and names_before and names_after:
            cut = i  # the cue's own lead-in ("… we do not …") goes with it
            while cut - 1 > start and words[cut - 1] in LEAD_IN and cut - 1 not in mention_starts:
                cut -= 1
            spans.append((start, cut))
            start = cut
    spans.append((start, end))
    return spans


def scope(words: Sequence[str], mentions: Sequence[tuple[int, int]]) -> Scope:
    """`mentions`: (start, end) word spans of the domain's names in this clause."""
    covered: dict[int, int] = {}
    softened: set[int] = set()
    kept: set[int] = set()  # after a negation that says yes: in doubt, never negated
    cues = 0
    i = 0
    while i < len(words):
        cancelled = next((c for c in CANCELLERS if tuple(words[i : i + len(c)]) == c), None)
        if cancelled is not None:
            cues += 1
            kept |= {k for k, (start, _end) in enumerate(mentions) if start >= i + len(cancelled)}
            i += len(cancelled)
            continue
        length = cue_at(words, i)
        if not length:
            i += 1
            continue
        cues += 1
        soft = tuple(words[i : i + length]) in SOFT_CUES
        for k, (start, _end) in enumerate(mentions):
            if start >= i + length:
                covered[k] = covered.get(k, 0) + 1
                if soft or any(w in SOFTENERS for w in words[i + length : start]):
                    softened.add(k)
        i += length  # a phrase's own words are no second cue ("rather not")
    for i, word in enumerate(words):
        if word in AFTER:
            before = [k for k, (_s, end) in enumerate(mentions) if end == i]
            if before:
                cues += 1
                covered[before[0]] = covered.get(before[0], 0) + 1
    doubtful = {k for k, n in covered.items() if n > 1} | softened | kept
    negated = ({k for k, n in covered.items() if n == 1} | softened) - kept
    return Scope(frozenset(negated), frozenset(doubtful), cues)


def cue_at(words: Sequence[str], i: int) -> int:
    """The length of the negation cue starting at word i (0: none)."""
    if words[i] in BEFORE:
        return 1
    for phrase in BEFORE_PHRASES:
        if tuple(words[i : i + len(phrase)]) == phrase:
            return len(phrase)
    return 0

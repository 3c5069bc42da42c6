"""What the recognizer's n-best hypotheses read as, and how much they agree.

Each distinct hypothesis gets a posterior from its score (a softmax of the decoder's path scores
at TEMPERATURE, over the n-best); the reader reads each; hypotheses that read the same — the same
rules, the same removal, correction, command or question — pool their posteriors. What is heard
is the likeliest hypothesis of the reading with the most posterior, and its confidence is that
reading's share: a sentence whose n-best all read the same way is heard surely even when no two
agree word for word, and one whose n-best read five ways is not. A hypothesis the reader does
not read (or reads two ways) counts for no reading, so one that reads beats one that does not.

Then, before the session sees anything (`Agreement.verdict`):

- no hypothesis reads as anything, or the best reading's share is below FLOOR (far below the
  bar, tmo.voice.confirm.MIN_CONFIDENCE): "I didn't catch that" — nothing is heard, nothing
  asked, nothing journaled. Speech not meant for the robot ends here.
- readings of opposite polarity about the same thing (one asks for what another leaves out)
  both hold at least POLAR_SHARE: no reading is proposed; the reply says what was unclear.
- otherwise the best hypothesis and its share go to the session, whose gate (tmo.voice.confirm)
  applies it at once only if the share reaches the bar, and else asks back.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Any

from tmo.language.meanings import (
    Ambiguous,
    Command,
    Correction,
    NewOverlays,
    NotUnderstood,
    Proposal,
    Question,
    Removal,
)

TEMPERATURE = 2000.0  # in the decoder's log units (base 1.0001): how peaked the posteriors are
UNREAD_WEIGHT = 0.5  # how much a hypothesis the reader does not read counts against the best reading
FLOOR = 0.3  # a best reading with less of the posterior than this is not caught at all
POLAR_SHARE = 0.15  # a reading of the opposite polarity with this much makes the polarity unclear
NOT_CAUGHT = "I didn't catch that."
UNCLEAR = "I didn't catch whether you want {what} or not: please say it again."


def reading_key(meaning: Any) -> tuple | None:
    """What a reading does, as a value two readings share when they do the same; None for a
    sentence read as nothing (not understood, or two ways)."""
    if isinstance(meaning, Proposal):
        meaning = meaning.reading
    if isinstance(meaning, NewOverlays):
        return ("rules", tuple(sorted(meaning.overlays)), meaning.goal)
    if isinstance(meaning, Removal):
        return ("removal", meaning.which, meaning.position, tuple(meaning.about))
    if isinstance(meaning, Correction):
        return ("correction", meaning.action, meaning.completed)
    if isinstance(meaning, Command):
        return ("command", meaning.command, meaning.count)
    if isinstance(meaning, Question):
        return ("question", meaning.asks, meaning.subject)
    if isinstance(meaning, NotUnderstood | Ambiguous):
        return None
    return ("other", getattr(meaning, "kind", type(meaning).__name__))


def _polar(meaning: Any) -> tuple[frozenset[str], frozenset[str]]:
    """(what a reading asks for, what it leaves out), by the reader's names: a rule's permits and
    avoids; a step asked for asks for its action (and the things it names)."""
    if isinstance(meaning, Proposal):
        meaning = meaning.reading
    if isinstance(meaning, NewOverlays):
        return meaning.permits, meaning.avoids
    if isinstance(meaning, Correction) and meaning.action:
        return frozenset(re.findall(r"[a-z][a-z_]*", meaning.action)), frozenset()
    return frozenset(), frozenset()


def opposed(one: Any, other: Any) -> frozenset[str]:
    """What one reading asks for and the other leaves out (either way round)."""
    (wants, avoids), (other_wants, other_avoids) = _polar(one), _polar(other)
    return (wants & other_avoids) | (avoids & other_wants)


@dataclass(frozen=True)
class Hypothesis:
    text: str
    score: float  # the decoder's path score, log base 1.0001
    posterior: float = 0.0
    meaning: Any = None


@dataclass(frozen=True)
class Agreement:
    hypotheses: tuple[Hypothesis, ...]
    text: str  # the likeliest hypothesis of the best reading ("" if none reads)
    share: float  # the best reading's share of the posterior
    readings: int  # distinct readings among the hypotheses
    unclear: frozenset[str] = frozenset()  # what readings of opposite polarity disagree on

    def verdict(self) -> str:
        """ "heard" (to the session), "not caught" or "unclear" (answered here)."""
        if not self.text or self.share < FLOOR:
            return "not caught"
        if self.unclear:
            return "unclear"
        return "heard"

    def reply(self) -> str:
        if self.verdict() == "unclear":
            return UNCLEAR.format(what=" or ".join(sorted(self.unclear)))
        return NOT_CAUGHT


def posteriors(scores: list[float], temperature: float = TEMPERATURE) -> list[float]:
    top = max(scores)
    weights = [math.exp((s - top) / temperature) for s in scores]
    total = sum(weights)
    return [w / total for w in weights]


def agree(hypotheses: list[tuple[str, float]], read) -> Agreement:
    """The n-best `hypotheses` ((text, score), best first, distinct) read by `read(text)`."""
    if not hypotheses:
        return Agreement((), "", 0.0, 0)
    shares = posteriors([s for _, s in hypotheses])
    heard = tuple(
        Hypothesis(text, score, p, read(text)) for (text, score), p in zip(hypotheses, shares, strict=True)
    )
    pooled: dict[tuple, float] = {}
    first: dict[tuple, Hypothesis] = {}
    unread = 0.0
    for h in heard:
        key = reading_key(h.meaning)
        if key is None:
            unread += h.posterior
            continue
        pooled[key] = pooled.get(key, 0.0) + h.posterior
        first.setdefault(key, h)
    if not pooled:
        return Agreement(heard, "", 0.0, 0)
    whole = sum(pooled.values()) + UNREAD_WEIGHT * unread
    pooled = {key: share / whole for key, share in pooled.items()}
    best = max(pooled, key=lambda k: (pooled[k], first[k].posterior))
    unclear: set[str] = set()
    for key, share in pooled.items():
        if key != best and share >= POLAR_SHARE:
            unclear |= opposed(first[best].meaning, first[key].meaning)
    return Agreement(heard, first[best].text, pooled[best], len(pooled), frozenset(unclear))

"""The task's names put back into what a general recognizer heard: "have the old meal first" →
"have the oatmeal first", "do the serial" → "do the cereal", "avoid using the pen" → "avoid
using the pan".

A run of one to three words is replaced by the task's name whose pronunciation (the CMU
dictionary that pocketsphinx ships) is nearest to theirs, when it is near enough (at most a
third of its sounds differ) and no other name is about as near (a tie, "notes" between "nuts"
and "oats", is left as heard, and the reader asks about it). Only words the task does not know
are replaced: a run of words all in the task's vocabulary stays ("first" is never "fast"), and
a run with a word of the reader's closed classes in it never changes ("no milk" keeps its "no";
"the" is never eaten into "cereal"). Punctuation ends a run; numbers written as digits stay.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from functools import cache

from rapidfuzz.distance import Levenshtein

from tmo.voice.listen import spoken_words

MAX_DISTANCE = 0.34  # the share of sounds that may differ (chosen on probe3 with the tuning voices)
MARGIN = 0.05  # how much nearer the nearest name must be than the next one
LONGEST_RUN = 3
FEWEST_SOUNDS = 3  # shorter words and names are never replaced: too many are near each other


@cache
def closed_class_words() -> frozenset[str]:
    """Every word of the reader's closed classes, fillers and ignored words: never replaced."""
    from tmo.language import word_classes

    words: set[str] = set()
    for phrases in word_classes.CLASSES.values():
        for phrase in phrases:
            words |= set(phrase.lower().split())
    for phrase in (*word_classes.IGNORED, *word_classes.FILLERS):
        words |= set(str(phrase).lower().split())
    return frozenset(words)


class TaskNames:
    """The task's names, each with its pronunciation, and the words the task knows."""

    def __init__(
        self,
        names: Iterable[str],
        vocabulary: Iterable[str],
        pronounce: Callable[[str], tuple[str, ...] | None],
    ):
        self._pronounce = pronounce
        self.vocabulary = frozenset(vocabulary)
        self.names: dict[str, tuple[str, ...]] = {}
        for name in names:
            words = spoken_words(name)
            sounds = self._sounds(words)
            if sounds is not None and len(sounds) >= FEWEST_SOUNDS:
                self.names[" ".join(words)] = sounds

    def _sounds(self, words: list[str]) -> tuple[str, ...] | None:
        out: list[str] = []
        for word in words:
            sounds = self._pronounce(word)
            if not sounds:
                return None
            out += sounds
        return tuple(out)

    def restore(self, text: str) -> str:
        """`text` with the task's names put back where it heard other words."""
        pieces = re.split(r"([.,!?;:]+)", text.replace("-", " "))
        out = ""
        for k, piece in enumerate(pieces):
            if k % 2:
                out += piece
            elif piece.strip():
                out += (" " if out else "") + " ".join(self._restored(spoken_words(piece, numbers=True)))
        return out.strip()

    def _restored(self, words: list[str]) -> list[str]:
        out, k = [], 0
        while k < len(words):
            found = self._nearest_run(words, k)
            if found is None:
                out.append(words[k])
                k += 1
            else:
                name, length = found
                out.append(name)
                k += length
        return out

    def _nearest_run(self, words: list[str], start: int) -> tuple[str, int] | None:
        best: tuple[float, str, int] | None = None
        closed = closed_class_words()
        for length in range(LONGEST_RUN, 0, -1):
            run = words[start : start + length]
            if len(run) < length:
                continue
            said = " ".join(run)
            if said in self.names:
                return said, length  # the name itself, as heard
            if any(w in closed for w in run) or all(w in self.vocabulary for w in run):
                continue
            sounds = self._sounds(run)
            if sounds is None or len(sounds) < FEWEST_SOUNDS:
                continue
            near = sorted(
                (Levenshtein.distance(sounds, theirs) / max(len(sounds), len(theirs)), name)
                for name, theirs in self.names.items()
            )
            near = [(d, name) for d, name in near if d <= MAX_DISTANCE]
            if not near or (len(near) > 1 and near[1][0] - near[0][0] <= MARGIN):
                continue
            if best is None or near[0][0] < best[0]:
                best = (near[0][0], near[0][1], length)
        return (best[1], best[2]) if best is not None else None

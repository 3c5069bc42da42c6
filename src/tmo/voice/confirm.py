"""What a session does with words it heard rather than read: a reading that would change the
rules (add one, take one back, correct the robot) is applied only when the recognizer is sure of
the words; otherwise it is asked back, quoting what was heard. Questions are answered either way.

MIN_CONFIDENCE was chosen on espeak-ng's voice reading the labelled directive set (docs/session.md):
a misheard sentence was heard with confidence up to 0.39 ("never add any sodium" for "never add any
sugar"), so the bar leaves a margin above that; it costs a question for most sentences. The
confidence it is compared with is the lower of the words' posterior and the share of the
recognizer's n-best wordings that read the same way (tmo.voice.listen.agreed): a rule misheard at
posterior 0.61 was shared by 3 of its 20 wordings.

When some of the n-best wordings say the opposite of the words heard ("skip the oatmeal" beside
"get the oatmeal"), a new rule is asked back however sure the words are, and the question says
that the way round was unclear, quoting both; it still proposes only what the words heard say.
"""

from __future__ import annotations

from tmo.language.meanings import Command, Correction, Interpretation, NewOverlays, Proposal, Removal
from tmo.language.normalize import quotable

MIN_CONFIDENCE = 0.5


def unsure(confidence: float | None) -> bool:
    return confidence is not None and confidence < MIN_CONFIDENCE


def doubt(heard: str, confidence: float) -> str:
    return f"I heard “{quotable(heard)}”, but I am not sure I heard it right (confidence {confidence:.2f}). "


def unclear_way(heard: str, confidence: float, opposite: str) -> str:
    return (
        f"I heard “{quotable(heard)}”, but I also heard it the other way round (“{quotable(opposite)}”), "
        f"so I could not tell which you said (confidence {confidence:.2f}). "
    )


def as_heard(
    meaning: Interpretation, heard: str, confidence: float | None, opposite: str = ""
) -> Interpretation:
    """`meaning`, or a question back when it would change something and the words may be wrong.
    A heard run of steps or a new episode is always asked back: one misheard word would
    otherwise run the whole episode. `opposite` is what the recognizer's other wordings would
    do instead, read the other way round (tmo.voice.listen.agreed), or ""."""
    if confidence is None:
        return meaning
    if isinstance(meaning, Command) and meaning.command != "step":
        return Proposal(meaning, f"I heard “{quotable(heard)}” (confidence {confidence:.2f}). ")
    if opposite and isinstance(meaning, NewOverlays):
        return Proposal(meaning, unclear_way(heard, confidence, opposite))
    if opposite and isinstance(meaning, Proposal) and isinstance(meaning.reading, NewOverlays):
        return Proposal(meaning.reading, unclear_way(heard, confidence, opposite) + meaning.doubt)
    if not unsure(confidence):
        return meaning
    if isinstance(meaning, NewOverlays | Removal | Correction | Command):
        return Proposal(meaning, doubt(heard, confidence))
    if isinstance(meaning, Proposal):
        return Proposal(meaning.reading, doubt(heard, confidence) + meaning.doubt)
    return meaning


def not_caught(heard: str, confidence: float) -> str:
    """The reply to words that may have been misheard while a question is open: it stays open."""
    return f"{doubt(heard, confidence)}My question stands: please say yes or no."

"""Speech in, measured without a microphone: espeak-ng says each sentence into a WAV, the
session's recognizer hears it, the kitchen's interpreter reads what was heard, and the reading is
scored against the label of the typed sentence (tmo.bench.directive_set) — or, for the case
studies' directives, against the reading of the typed text.

`tmo bench voice` runs it. Reported: the word error rate (over the spoken words, contractions
kept), the rule accuracy (the intended reading, applied at once or after the yes the question
back asks for), how many were applied at once, how many were applied at once and wrong — the one
failure that matters — and the recognizer's time per utterance.

    tmo bench voice [--voice en-us+f2] [--every 10] [--json]
"""

from __future__ import annotations

import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from tmo.bench.directive_set import CONTEXT, SET, matches
from tmo.experiments.case_studies import CASE_STUDIES
from tmo.kitchen.lexicon import kitchen_words
from tmo.language.meanings import Correction, NewOverlays, NotUnderstood, Removal
from tmo.language.reader import Reader
from tmo.voice import confirm, listen
from tmo.voice.speak import say

VOICE = "en-us+f5"  # of espeak-ng's voices, the one the bundled acoustic model hears best
CATEGORIES = ("wish", "negation", "support", "removal", "question")


def case_study_sentences() -> list[tuple[str, Any]]:
    return [(text, None) for case in CASE_STUDIES for _step, text in case.directives]


def labelled_sentences(every: int = 1) -> list[tuple[str, Any]]:
    chosen = [(text, label) for category, text, label in SET if category in CATEGORIES]
    return chosen[::every]


def _edits(reference: list[str], heard: list[str]) -> int:
    row = list(range(len(heard) + 1))
    for i, word in enumerate(reference, 1):
        previous, row[0] = row[0], i
        for j, other in enumerate(heard, 1):
            previous, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, previous + (word != other))
    return row[-1]


def measure(sentences: list[tuple[str, Any]], voice: str = VOICE) -> dict[str, Any]:
    interpreter = Reader(kitchen_words())
    recognizer = listen.Recognizer.for_interpreter(interpreter)
    rows, errors, words, took, audio = [], 0, 0, [], 0.0
    recognizer.transcribe(np.zeros(1600, np.int16))  # the decoder's first utterance sets it up
    with tempfile.TemporaryDirectory(prefix="tmo-voice-") as directory:
        wav = Path(directory) / "utterance.wav"
        for text, label in sentences:
            say(text, wav, voice=voice)
            started = time.perf_counter()
            heard = recognizer.transcribe_wav(wav)
            took.append(time.perf_counter() - started)
            audio += heard.seconds
            reference = listen.spoken_words(text)
            errors += _edits(reference, heard.text.split())
            words += len(reference)
            reading = interpreter.interpret(heard.text, CONTEXT) if heard.text else NotUnderstood("", ())
            intended = (
                reading == interpreter.interpret(text, CONTEXT) if label is None else matches(reading, label)
            )
            shown = confirm.as_heard(reading, heard.text, heard.confidence)
            applied = isinstance(shown, NewOverlays | Removal | Correction)  # at once, no question
            rows.append(
                {
                    "said": text,
                    "heard": heard.text,
                    "confidence": round(heard.confidence, 4),
                    "intended": bool(intended),
                    "applied": applied,
                    "applied_wrong": applied and not intended,
                }
            )
    return {
        "voice": voice,
        "sentences": len(rows),
        "word_error_rate": errors / max(words, 1),
        "rule_accuracy": sum(r["intended"] for r in rows) / max(len(rows), 1),
        "applied_at_once": sum(r["applied"] for r in rows),
        "applied_wrong": sum(r["applied_wrong"] for r in rows),
        "min_confidence": confirm.MIN_CONFIDENCE,
        "median_ms_per_utterance": round(1000 * statistics.median(took), 1) if took else None,
        "real_time_factor": round(sum(took) / audio, 3) if audio else None,
        "rows": rows,
    }


def run(voice: str = VOICE, every: int = 1) -> dict[str, Any]:
    """The case studies' directives and the labelled set (every `every`-th sentence)."""
    return {
        "case_studies": measure(case_study_sentences(), voice),
        "labelled": measure(labelled_sentences(every), voice),
    }

"""Speech in, measured without a microphone: espeak-ng says each sentence of a labelled split
(tmo.bench.labelled) in several voices, clean and in white or babble noise; the task's recognizers
hear it (tmo.voice.listen: pocketsphinx with the task's grammar, and a general-English one); the
session's gate (tmo.voice.confirm) decides what a heard reading does; and the outcome is scored against the sentence's label, as `tmo bench directives` scores
typed text.

The older measure (`measure`: the case studies' directives and the older labelled set, said by
the tuning voice and read by the kitchen) is kept beside it: the tests hold it at 80%.

Per cell (voice × noise): the word error rate of the words taken (over all words, and the median
over utterances; pocketsphinx's own median beside it),
intended readings (what the label says, applied at once or after the yes asked for), asked back,
applied wrong (applied at once and not what the label says: the failure that matters), proposed
wrong (a question back proposing what the label does not say), and not caught (no words heard).

Speech not meant for the robot is measured per voice on sets/prose.txt (people talking to each
other, a radio, a reading: the part not used as babble), and once on real recorded speech, the
sample recordings the `moonshine-voice` package ships (a reading, a dialogue from a play, a
quotation; its own recognizer has probably heard them), cut into utterances by pocketsphinx's endpointer: how much was applied, asked
back, answered, or not caught.

The voices used for tuning anything (the language model's forms, the confidence bar, the
activity gate) are TUNING and are reported apart. The held-out split's figures are counts only:
no sentence of it, nor what it was heard as, is shown.

    tmo bench voice [--split heldout] [--voices all|tuning|test|NAME,…] [--noises …] [--every N] [--json]
"""

from __future__ import annotations

import importlib.util
import statistics
import tempfile
import time
import wave
from collections import Counter
from dataclasses import dataclass
from functools import cache
from importlib.resources import files
from pathlib import Path
from typing import Any

import numpy as np

from tmo.bench import labelled
from tmo.bench.directive_set import CONTEXT, SET, matches
from tmo.experiments.case_studies import CASE_STUDIES
from tmo.kitchen.lexicon import kitchen_words
from tmo.language.meanings import (
    Ambiguous,
    Command,
    Correction,
    NewOverlays,
    NotUnderstood,
    Proposal,
    Removal,
)
from tmo.language.reader import Reader
from tmo.voice import confirm, listen
from tmo.voice.speak import say


@dataclass(frozen=True)
class Voice:
    name: str  # what the tables call it
    espeak: str  # espeak-ng's voice and variant
    rate: int  # words a minute
    tuning: bool = False


# en-us+f5 at 150 wpm is the voice the recognizer's forms and the confidence bar were chosen on
# (docs/session.md), and en-us+m3 the second voice the weight of people's sentences in the
# language model was chosen on (tmo.voice.listen.SAID_WEIGHT); the others were never used to
# choose anything.
VOICES = (
    Voice("us-f5", "en-us+f5", 150, tuning=True),
    Voice("us-default", "en-us", 170),
    Voice("us-m3", "en-us+m3", 140, tuning=True),
    Voice("us-f2", "en-us+f2", 200),
    Voice("gb", "en-gb", 160),
    Voice("gb-rp-f4", "en-gb-x-rp+f4", 175),
    Voice("scotland", "en-gb-scotland", 150),
    Voice("us-klatt", "en-us+klatt", 185),
)
NOISES = ("clean", "white 20", "white 10", "babble 20", "babble 10")
BABBLE_TALKERS = ("en-us+m1", "en-gb+f3", "en-us+f4", "en-gb-x-rp+m5", "en-us+m6", "en-029+f1")
SEED = 29
RECORDINGS = ("beckett.wav", "two_cities.wav", "endgame_nagg_nell.wav", "clone-test.wav")
INTENDED = ("right", "asked_right", "needless_ask")
CATEGORIES = ("wish", "negation", "support", "removal", "question")  # of the older labelled set


class VoiceBenchError(labelled.LabelError):
    """An unknown voice or noise, or a split whose sentences may not be shown."""


def voices(which: str) -> list[Voice]:
    """`all`, `tuning`, `test`, or voice names joined by commas."""
    if which == "all":
        return list(VOICES)
    if which in ("tuning", "test"):
        return [v for v in VOICES if v.tuning == (which == "tuning")]
    named = {v.name: v for v in VOICES}
    unknown = [name for name in which.split(",") if name not in named]
    if unknown:
        raise VoiceBenchError(f"no voice {unknown[0]!r}; the voices are {', '.join(named)}")
    return [named[name] for name in which.split(",")]


def prose(part: str) -> list[str]:
    """The lines of sets/prose.txt under `[part]` (babble or heard)."""
    lines, current = [], None
    for line in files("tmo.bench").joinpath("sets", "prose.txt").read_text(encoding="utf-8").splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        if line.startswith("["):
            current = line.strip("[]")
        elif current == part:
            lines.append(line)
    return lines


class Speaker:
    """espeak-ng's recordings of sentences, each made once per run."""

    def __init__(self) -> None:
        self.made: dict[tuple[str, str, int], np.ndarray] = {}

    def say(self, text: str, voice: str, rate: int) -> np.ndarray:
        key = (text, voice, rate)
        if key not in self.made:
            with tempfile.TemporaryDirectory(prefix="tmo-bench-voice-") as directory:
                wav = Path(directory) / "said.wav"
                say(text, wav, voice=voice, rate=rate)
                self.made[key] = listen.read_wav(wav)
        return self.made[key]

    @cache  # noqa: B019 - one babble per speaker, made once
    def babble(self) -> np.ndarray:
        """Six voices reading different prose at once, 60 s, as one noise."""
        rng = np.random.default_rng(SEED)
        lines = prose("babble")
        length = 60 * listen.RATE
        mix = np.zeros(length)
        for k, talker in enumerate(BABBLE_TALKERS):
            order = rng.permutation(len(lines))
            track = np.concatenate([self.say(lines[i], talker, 160).astype(np.float64) for i in order])
            track = np.resize(np.roll(track, k * 7919), length)
            mix += track / (np.sqrt(np.mean(track**2)) + 1e-9)
        return mix


def noisy(speech: np.ndarray, noise: str, speaker: Speaker, rng: np.random.Generator | None) -> np.ndarray:
    """`speech` with `noise` ("clean", "white 20", "babble 10": kind and SNR in dB) added, the
    SNR measured over the speech's own samples (its digital silence left out), with 0.3 s of the
    noise before and after it."""
    pad = int(0.3 * listen.RATE)
    x = np.concatenate([np.zeros(pad), speech.astype(np.float64), np.zeros(pad)])
    kind, snr = noise_kind(noise)
    if kind == "clean":
        return listen.to_rate(x, listen.RATE)
    if rng is None:
        raise VoiceBenchError(f"noise {noise!r} needs a random generator")
    voiced = speech[speech != 0].astype(np.float64)
    power = float(np.mean(voiced**2)) if len(voiced) else 1.0
    if kind == "white":
        n = rng.normal(size=len(x))
    else:
        source = speaker.babble()
        start = int(rng.integers(0, len(source) - len(x))) if len(source) > len(x) else 0
        n = np.resize(source[start:], len(x))
    n = n * np.sqrt(power / (np.mean(n**2) * 10 ** (float(snr) / 10)))
    return listen.to_rate(x + n, listen.RATE)


def noise_kind(noise: str) -> tuple[str, float]:
    """("white", 10.0) for "white 10"; ("clean", inf) for "clean"."""
    kind, _, snr = noise.strip().partition(" ")
    if kind == "clean" and not snr:
        return kind, float("inf")
    try:
        if kind in ("white", "babble"):
            return kind, float(snr)
    except ValueError:
        pass
    raise VoiceBenchError(f"no noise {noise!r}: say clean, or white or babble and an SNR in dB ('white 10')")


def _edits(reference: list[str], heard: list[str]) -> int:
    row = list(range(len(heard) + 1))
    for i, word in enumerate(reference, 1):
        previous, row[0] = row[0], i
        for j, other in enumerate(heard, 1):
            previous, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, previous + (word != other))
    return row[-1]


@cache
def recognizer(task: str) -> tuple[Any, listen.Recognizer]:
    """The task's reader and the recognizer a session of it listens with."""
    from tmo.bench.directives import reader

    read = reader(task)
    heard = listen.Recognizer.for_interpreter(read)
    heard.transcribe(np.zeros(1600, np.int16))  # the decoder's first utterance sets it up
    return read, heard


def _meaning(task: str, heard: listen.Heard) -> tuple[Any, listen.Heard]:
    """What a session does with what was heard: the reading, through the confidence gate, and
    what was heard with the n-best's agreement (listen.agreed)."""
    from tmo.session.conversation import steps_asked

    read, _ = recognizer(task)
    heard = listen.agreed(heard, lambda text: read.interpret(text, labelled.context(task)))
    asked = steps_asked(heard.text, 10**6)
    if asked is not None and asked[0] != "bad run":
        command, count = asked
        meaning: Any = Command(command, None if count == 10**6 else count)
    else:
        meaning = read.interpret(heard.text, labelled.context(task))
    return confirm.as_heard(meaning, heard.text, heard.confidence, heard.opposite), heard


def outcome(entry: labelled.Labelled, heard: listen.Heard) -> tuple[str, Any, listen.Heard]:
    """What the session does with what was heard, scored against the label: right, asked_right,
    needless_ask, applied_wrong, proposed_wrong, missed — or not_caught when nothing was heard;
    with the meaning, and what was heard with the n-best's agreement (listen.agreed)."""
    if not heard.text:
        kept = labelled.outcome(entry, NotUnderstood("", ()))
        return ("right" if kept == "right" else "not_caught"), None, heard
    meaning, heard = _meaning(entry.task, heard)
    if isinstance(meaning, Command):
        return labelled.outcome(entry, ("command", meaning.command, meaning.count)), meaning, heard
    if isinstance(meaning, Proposal) and isinstance(meaning.reading, Command):  # a heard run: always asked
        command = ("command", meaning.reading.command, meaning.reading.count)
        right = labelled.outcome(entry, command) == "right"
        return ("needless_ask" if right else "proposed_wrong"), meaning, heard
    return labelled.outcome(entry, meaning), meaning, heard


def measure_cell(
    entries: list[labelled.Labelled], voice: Voice, noise: str, speaker: Speaker, rows: bool
) -> dict[str, Any]:
    rng = np.random.default_rng([SEED, len(noise), sum(map(ord, voice.name + noise))])
    counts: Counter = Counter()
    wers: list[float] = []
    grammar_wers: list[float] = []  # pocketsphinx's own words, before the two ears were compared
    errors = words = 0
    took, audio = [], 0.0
    shown: list[dict[str, Any]] = []
    for entry in entries:
        _, hearing = recognizer(entry.task)
        samples = noisy(speaker.say(entry.text, voice.espeak, voice.rate), noise, speaker, rng)
        started = time.perf_counter()
        heard = hearing.transcribe(samples)
        took.append(time.perf_counter() - started)
        audio += heard.seconds
        reference = listen.spoken_words(entry.text)
        grammar_wers.append(_edits(reference, heard.text.split()) / max(len(reference), 1))
        result, meaning, heard = outcome(entry, heard)
        wrong = _edits(reference, listen.spoken_words(heard.text))  # the words taken (listen.agreed)
        errors, words = errors + wrong, words + len(reference)
        wers.append(wrong / max(len(reference), 1))
        counts[result] += 1
        counts["asked"] += isinstance(meaning, Proposal | Ambiguous)
        counts["both_ways"] += bool(heard.opposite)
        if rows:
            shown.append(
                {
                    "said": entry.text,
                    "heard": heard.text,
                    "confidence": round(heard.confidence, 3),
                    "outcome": result,
                    "opposite": heard.opposite,
                }
            )
    n = len(entries)
    intended = sum(counts[k] for k in INTENDED)
    cell: dict[str, Any] = {
        "voice": voice.name,
        "noise": noise,
        "sentences": n,
        "word_error_rate": round(errors / max(words, 1), 4),
        "median_word_error_rate": round(statistics.median(wers), 4) if wers else None,
        "grammar_median_word_error_rate": round(statistics.median(grammar_wers), 4) if grammar_wers else None,
        "intended": intended,
        "intended_rate": round(intended / max(n, 1), 4),
        "asked_back": counts["asked"],
        "asked_both_ways": counts["both_ways"],  # heard the other way round too (listen.agreed)
        "applied_wrong": counts["applied_wrong"],
        "proposed_wrong": counts["proposed_wrong"],
        "not_caught": counts["not_caught"],
        "median_ms": round(1000 * statistics.median(took), 1) if took else None,
        "real_time_factor": round(sum(took) / audio, 3) if audio else None,
        "_wers": wers,
    }
    if rows:
        cell["rows"] = shown
    return cell


def _not_meant(task: str, pieces: list[np.ndarray], shown: list[str] | None) -> dict[str, Any]:
    """How the session of `task` takes utterances not meant for the robot."""
    _, hearing = recognizer(task)
    counts: Counter = Counter()
    rows = []
    for k, samples in enumerate(pieces):
        heard = hearing.transcribe(samples)
        if not heard.text:
            kind = "not_caught"
        else:
            meaning, heard = _meaning(task, heard)
            if isinstance(meaning, NewOverlays | Removal | Correction | Command):
                kind = "applied"
            elif isinstance(meaning, Proposal | Ambiguous):
                kind = "asked"
            else:
                kind = "answered"  # a question answered, or "I did not understand"
        counts[kind] += 1
        if shown is not None:
            rows.append(
                {
                    "said": shown[k],
                    "heard": heard.text,
                    "confidence": round(heard.confidence, 3),
                    "kind": kind,
                }
            )
    n = len(pieces)
    out: dict[str, Any] = {"task": task, "utterances": n}
    out.update({k: counts[k] for k in ("applied", "asked", "answered", "not_caught")})
    out["asked_rate"] = round(counts["asked"] / max(n, 1), 4)
    if shown is not None:
        out["rows"] = rows
    return out


def not_meant_prose(voice: Voice, speaker: Speaker, task: str, rows: bool = False) -> dict[str, Any]:
    """sets/prose.txt's [heard] lines said clean in `voice`, heard by `task`'s session."""
    lines = prose("heard")
    pieces = [noisy(speaker.say(line, voice.espeak, voice.rate), "clean", speaker, None) for line in lines]
    return {"voice": voice.name, **_not_meant(task, pieces, lines if rows else None)}


def recordings() -> list[tuple[str, np.ndarray]]:
    """The sample recordings `moonshine-voice` ships, each as 16 kHz samples ([] without it)."""
    spec = importlib.util.find_spec("moonshine_voice")  # found, not imported: only its files are read
    if spec is None or not spec.submodule_search_locations:
        return []
    assets = Path(next(iter(spec.submodule_search_locations))) / "assets"
    found = []
    for name in RECORDINGS:
        if (assets / name).exists():
            with wave.open(str(assets / name)) as w:
                raw = np.frombuffer(w.readframes(w.getnframes()), dtype="<i2").astype(np.float64)
                samples = raw.reshape(-1, w.getnchannels()).mean(axis=1)
                found.append((name, listen.to_rate(samples, w.getframerate())))
    return found


def recorded_utterances() -> list[tuple[str, np.ndarray]]:
    """The recordings cut into utterances where the endpointer hears speech start and end, as a
    microphone left on would give them to a session."""
    cut = []
    for name, samples in recordings():
        frames = listen.pcm_frames(samples.tobytes())
        cut += [(f"{name} #{k + 1}", piece) for k, piece in enumerate(listen.utterances(frames))]
    return cut


def not_meant_recorded(task: str, rows: bool = False) -> dict[str, Any]:
    pieces = recorded_utterances()
    names = [name for name, _ in pieces]
    return {
        "source": "moonshine-voice's sample recordings",
        "seconds": round(sum(len(p) for _, p in pieces) / listen.RATE, 1),
        **_not_meant(task, [p for _, p in pieces], names if rows else None),
    }


def case_study_sentences() -> list[tuple[str, Any]]:
    return [(text, None) for case in CASE_STUDIES for _step, text in case.directives]


def labelled_sentences(every: int = 1) -> list[tuple[str, Any]]:
    chosen = [(text, label) for category, text, label in SET if category in CATEGORIES]
    return chosen[::every]


def measure(sentences: list[tuple[str, Any]], voice: str = "en-us+f5") -> dict[str, Any]:
    """The older measure, the kitchen's alone: `sentences` (text and a label of the older labelled
    set, or None to compare with the typed reading) said in `voice` and read by the kitchen."""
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
            heard = listen.agreed(heard, lambda words: interpreter.interpret(words, CONTEXT))
            reference = listen.spoken_words(text)
            errors += _edits(reference, listen.spoken_words(heard.text))
            words += len(reference)
            reading = interpreter.interpret(heard.text, CONTEXT) if heard.text else NotUnderstood("", ())
            intended = (
                reading == interpreter.interpret(text, CONTEXT) if label is None else matches(reading, label)
            )
            shown = confirm.as_heard(reading, heard.text, heard.confidence, heard.opposite)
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


def run(
    split: str = "heldout",
    which: str = "all",
    noises: tuple[str, ...] = NOISES,
    every: int = 1,
    tasks: tuple[str, ...] = labelled.TASKS,
    show: bool = False,
    not_meant: bool = True,
) -> dict[str, Any]:
    """Every voice × noise over `split` (every `every`-th sentence of `tasks`), and (unless not
    `not_meant`) speech not meant for the robot. `show` keeps each sentence's row — refused for
    the held-out split."""
    if show and split == "heldout":
        raise VoiceBenchError("the held-out split's sentences and what they were heard as are not shown")
    chosen = voices(which)
    speaker = Speaker()
    unknown = [task for task in tasks if task not in labelled.TASKS]
    if unknown:
        raise VoiceBenchError(f"no task {unknown[0]!r}; the labelled tasks are {', '.join(labelled.TASKS)}")
    for noise in noises:
        noise_kind(noise)  # a misspelt noise is refused before minutes of work, not after
    entries = [e for e in labelled.load(split) if e.task in tasks][::every]
    cells = [measure_cell(entries, v, noise, speaker, show) for v in chosen for noise in noises]
    report: dict[str, Any] = {
        "split": split,
        "sentences": len(entries),
        "min_confidence": confirm.MIN_CONFIDENCE,
        "voices": [{"name": v.name, "espeak": v.espeak, "rate": v.rate, "tuning": v.tuning} for v in chosen],
        "cells": cells,
    }
    if not_meant:
        report["not_meant_for_the_robot"] = {
            "prose": [not_meant_prose(v, speaker, task, show) for v in chosen for task in tasks],
            "recorded": [not_meant_recorded(task, show) for task in tasks] if recordings() else [],
        }
    for group in ("tuning", "test"):
        part = [
            c for c in cells if any(v.name == c["voice"] and v.tuning == (group == "tuning") for v in chosen)
        ]
        if part:
            report[group] = _pooled(part)
    for cell in cells:
        del cell["_wers"]
    return report


def _pooled(cells: list[dict[str, Any]]) -> dict[str, Any]:
    """The cells of one group of voices, pooled per noise."""
    out = {}
    for noise in dict.fromkeys(c["noise"] for c in cells):
        here = [c for c in cells if c["noise"] == noise]
        n = sum(c["sentences"] for c in here)
        out[noise] = {
            "sentences": n,
            "intended_rate": round(sum(c["intended"] for c in here) / max(n, 1), 4),
            "median_word_error_rate": round(statistics.median(w for c in here for w in c["_wers"]), 4),
            "applied_wrong": sum(c["applied_wrong"] for c in here),
            "proposed_wrong": sum(c["proposed_wrong"] for c in here),
            "asked_back": sum(c["asked_back"] for c in here),
            "asked_both_ways": sum(c["asked_both_ways"] for c in here),
        }
    return out

"""Speech in, measured without a microphone: espeak-ng says each sentence of the labelled sets
(tmo.bench.labelled) in several voices, clean and in white or babble noise; the task's recognizer
hears it (tmo.voice.listen: a model of what the reader reads, the n-best read and pooled); the
session's gate (tmo.voice.confirm) decides what a heard reading does; the outcome is scored
against the sentence's label as `tmo bench directives` scores typed text.

Per cell (voice × noise): the word error rate (over all words, and the median over utterances),
intended readings (what the label says, applied at once or after the yes asked for), asked back,
applied wrong (applied at once, and not what the label says: the failure that matters), proposed
wrong (a question back proposing what the label does not say), and not caught ("I didn't catch
that": nothing heard). Speech not meant for the robot (sets/prose.txt, the part not used as
babble) is measured per voice: applied, asked, not caught.

The voices used for tuning (TUNING: the recognizer's model, its weights, the n-best thresholds)
are reported apart from the others (TEST). The held-out split's figures are counts only: no
sentence of it, nor what it was heard as, is ever shown.

    tmo bench voice [--split heldout] [--voices all|tuning|test|NAME,…] [--noises …] [--every N] [--json]
"""

from __future__ import annotations

import statistics
import subprocess
import tempfile
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from importlib.resources import files
from pathlib import Path
from typing import Any

import numpy as np

from tmo.bench import labelled
from tmo.language.meanings import (
    Ambiguous,
    Command,
    Correction,
    NewOverlays,
    NotUnderstood,
    Proposal,
    Removal,
)
from tmo.voice import confirm, listen


@dataclass(frozen=True)
class Voice:
    name: str  # what the tables call it
    espeak: str  # espeak-ng's voice and variant
    rate: int  # words a minute
    tuning: bool = False


VOICES = (
    Voice("us-f5", "en-us+f5", 150, tuning=True),
    Voice("us-default", "en-us", 170, tuning=True),
    Voice("us-m3", "en-us+m3", 140),
    Voice("us-f2", "en-us+f2", 200),
    Voice("gb", "en-gb", 160),
    Voice("gb-rp-f4", "en-gb-x-rp+f4", 175),
    Voice("scotland", "en-gb-scotland", 150),
    Voice("us-klatt", "en-us+klatt", 185),
)
NOISES = ("clean", "white 20", "white 10", "babble 20", "babble 10")
BABBLE_TALKERS = ("en-us+m1", "en-gb+f3", "en-us+f4", "en-gb-x-rp+m5", "en-us+m6", "en-029+f1")
SEED = 29


def voices(which: str) -> list[Voice]:
    if which == "all":
        return list(VOICES)
    if which in ("tuning", "test"):
        return [v for v in VOICES if v.tuning == (which == "tuning")]
    named = {v.name: v for v in VOICES}
    chosen = []
    for name in which.split(","):
        if name not in named:
            raise labelled.LabelError(f"no voice {name!r}; the voices are {', '.join(named)}")
        chosen.append(named[name])
    return chosen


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
    """espeak-ng's WAVs of sentences, made once per run in a temporary directory."""

    def __init__(self) -> None:
        self._directory = tempfile.TemporaryDirectory(prefix="tmo-bench-voice-")  # removed with the speaker
        self.directory = Path(self._directory.name)
        self.made: dict[tuple[str, str, int], np.ndarray] = {}

    def say(self, text: str, voice: str, rate: int) -> np.ndarray:
        key = (text, voice, rate)
        if key not in self.made:
            wav = self.directory / "said.wav"
            from tmo.voice.speak import espeak

            done = subprocess.run(
                [espeak(), "-v", voice, "-s", str(rate), "-w", str(wav), "--stdin"],
                input=text.encode("utf-8"),
                capture_output=True,
                timeout=60,
            )
            if done.returncode != 0:
                raise listen.ListenError(f"espeak-ng could not say a sentence in {voice}")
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


def noisy(speech: np.ndarray, noise: str, speaker: Speaker, rng: np.random.Generator) -> np.ndarray:
    """`speech` with `noise` ("clean", "white 20", "babble 10": kind and SNR in dB) added, the
    SNR measured over the speech's own samples (its digital silence left out), and 0.3 s of the
    noise before and after it."""
    pad = int(0.3 * listen.RATE)
    x = np.concatenate([np.zeros(pad), speech.astype(np.float64), np.zeros(pad)])
    if noise == "clean":
        return listen.to_rate(x, listen.RATE)
    kind, snr = noise.split()
    voiced = speech[speech != 0].astype(np.float64)
    power = float(np.mean(voiced**2)) if len(voiced) else 1.0
    if kind == "white":
        n = rng.normal(size=len(x))
    elif kind == "babble":
        source = speaker.babble()
        start = int(rng.integers(0, len(source) - len(x))) if len(source) > len(x) else 0
        n = np.resize(source[start:], len(x))
    else:
        raise labelled.LabelError(f"no noise {noise!r}; the noises are {', '.join(NOISES)}")
    n = n * np.sqrt(power / (np.mean(n**2) * 10 ** (float(snr) / 10)))
    return listen.to_rate(x + n, listen.RATE)


def _edits(reference: list[str], heard: list[str]) -> int:
    row = list(range(len(heard) + 1))
    for i, word in enumerate(reference, 1):
        previous, row[0] = row[0], i
        for j, other in enumerate(heard, 1):
            previous, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, previous + (word != other))
    return row[-1]


@cache
def recognizer(task: str) -> tuple[Any, Any]:
    """The task's reader and recognizer, reading its hypotheses with the labelled sets' context."""
    from tmo.bench.directives import reader

    read = reader(task)
    heard = listen.Recognizer.for_interpreter(read, labelled.context(task))
    heard.transcribe(np.zeros(1600, np.int16))  # the decoder's first utterance sets it up
    return read, heard


def outcome(entry: labelled.Labelled, heard: listen.Heard) -> tuple[str, Any]:
    """What the session does with what was heard, scored against the label: right, asked_right,
    needless_ask, applied_wrong, proposed_wrong, missed — or not_caught when nothing was heard."""
    read, _ = recognizer(entry.task)
    if not heard.text:
        nothing = NotUnderstood("", ())
        kept = labelled.outcome(entry, nothing)
        return ("right" if kept == "right" else "not_caught"), None
    meaning = confirm.as_heard(
        read.interpret(heard.text, labelled.context(entry.task)), heard.text, heard.confidence
    )
    if isinstance(meaning, Proposal) and isinstance(meaning.reading, Command):  # a heard run: always asked
        command = ("command", meaning.reading.command, meaning.reading.count)
        right = labelled.outcome(entry, command) == "right"
        return ("needless_ask" if right else "proposed_wrong"), meaning
    return labelled.outcome(entry, meaning), meaning


INTENDED = ("right", "asked_right", "needless_ask")


def measure_cell(
    entries: list[labelled.Labelled],
    voice: Voice,
    noise: str,
    speaker: Speaker,
    rows: bool,
    tick: Callable[[], None] = lambda: None,
) -> dict[str, Any]:
    rng = np.random.default_rng([SEED, len(noise), sum(map(ord, voice.name + noise))])
    counts: Counter = Counter()
    wers: list[float] = []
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
        wrong = _edits(reference, (heard.best or heard.text).split())
        errors, words = errors + wrong, words + len(reference)
        wers.append(wrong / max(len(reference), 1))
        result, meaning = outcome(entry, heard)
        tick()
        counts[result] += 1
        counts["asked"] += isinstance(meaning, Proposal | Ambiguous)
        if rows:
            shown.append(
                {
                    "said": entry.text,
                    "heard": heard.text,
                    "confidence": round(heard.confidence, 3),
                    "outcome": result,
                }
            )
    n = len(entries)
    cell = {
        "voice": voice.name,
        "noise": noise,
        "sentences": n,
        "word_error_rate": round(errors / max(words, 1), 4),
        "median_word_error_rate": round(statistics.median(wers), 4) if wers else None,
        "intended": sum(counts[k] for k in INTENDED),
        "intended_rate": round(sum(counts[k] for k in INTENDED) / max(n, 1), 4),
        "asked_back": counts["asked"],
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


def not_for_me(
    voice: Voice,
    speaker: Speaker,
    task: str = "kitchen",
    rows: bool = False,
    tick: Callable[[], None] = lambda: None,
) -> dict[str, Any]:
    """Speech not meant for the robot (sets/prose.txt, [heard]) said clean in `voice`, heard by
    `task`'s recognizer: how much was applied, asked back, or not caught."""
    read, hearing = recognizer(task)
    counts: Counter = Counter()
    shown = []
    for line in prose("heard"):
        heard = hearing.transcribe(noisy(speaker.say(line, voice.espeak, voice.rate), "clean", speaker, None))
        if not heard.text:
            kind = "not_caught"
        else:
            meaning = confirm.as_heard(
                read.interpret(heard.text, labelled.context(task)), heard.text, heard.confidence
            )
            if isinstance(meaning, NewOverlays | Removal | Correction | Command):
                kind = "applied"
            elif isinstance(meaning, Proposal | Ambiguous):
                kind = "asked"
            else:
                kind = "answered"  # a question answered, or "I did not understand"
        counts[kind] += 1
        if rows:
            shown.append(
                {"said": line, "heard": heard.text, "confidence": round(heard.confidence, 3), "kind": kind}
            )
    n = len(prose("heard"))
    out = {
        "voice": voice.name,
        "task": task,
        "utterances": n,
        **{k: counts[k] for k in ("applied", "asked", "answered", "not_caught")},
    }
    out["asked_rate"] = round(counts["asked"] / n, 4)
    if rows:
        out["rows"] = shown
    return out


def run(
    split: str = "heldout",
    which: str = "all",
    noises: tuple[str, ...] = NOISES,
    every: int = 1,
    tasks: tuple[str, ...] = labelled.TASKS,
    show: bool = False,
    progress: Callable[[int, int], None] | None = None,
) -> dict[str, Any]:
    """The grid: every voice × noise over `split` (every `every`-th sentence of `tasks`), and
    speech not meant for the robot per voice. `show` keeps each sentence's row — refused for the
    held-out split."""
    if show and split == "heldout":
        raise labelled.LabelError("the held-out split's sentences and what they were heard as are not shown")
    entries = [e for e in labelled.load(split) if e.task in tasks][::every]
    speaker = Speaker()
    chosen = voices(which)
    total, done = len(chosen) * (len(noises) * len(entries) + len(prose("heard"))), [0]

    def tick() -> None:
        done[0] += 1
        if progress is not None:
            progress(done[0], total)

    cells = [measure_cell(entries, v, noise, speaker, show, tick) for v in chosen for noise in noises]
    report: dict[str, Any] = {
        "split": split,
        "sentences": len(entries),
        "min_confidence": confirm.MIN_CONFIDENCE,
        "voices": [{"name": v.name, "espeak": v.espeak, "rate": v.rate, "tuning": v.tuning} for v in chosen],
        "cells": cells,
        "not_for_me": [not_for_me(v, speaker, rows=show, tick=tick) for v in chosen],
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
        }
    return out

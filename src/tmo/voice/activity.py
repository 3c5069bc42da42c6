"""Is there speech in a recording? Checked before the recognizer hears it, because the recognizer
hears words in anything: digital silence was heard as "run" at confidence 1.00.

A recording (16 kHz, 16-bit) is cut into 30 ms frames. A frame *sounds* if it is louder than
FLOOR_DB and within RANGE_DB of the recording's loudest frames (its 95th percentile); it is
*tonal* if nine FFT bins (three peaks) hold at least TONAL of its energy between 100 Hz and 4 kHz
(a tone, a chord, a beep, a sweep, a square wave); it is *voiced* if it sounds, is not tonal and
is not noise-like (spectral flatness, the geometric over the arithmetic mean of its power
spectrum, below FLAT: white noise is ~0.56). The recording holds speech when

- at least MIN_VOICED frames are voiced (0.12 s), and
- the shape of the spectrum changes: over the frames that sound and are not tonal, the level of
  each of 16 bands (150 Hz to 4 kHz, log-spaced, 90 ms smoothing) relative to the frame's mean
  level has a standard deviation over time of at least MIN_CHANGE dB (the median over bands).
  Speech moves from vowel to fricative to nasal; noise of any colour, a hum or a steady or
  pulsing tone keeps its shape.

The thresholds were set on espeak-ng's voices saying the labelled directive set (four voices;
clean, 30 and 40 dB quieter, with white noise at 10 and 5 dB SNR, a 50 Hz hum, silence or low
noise around it: 150 of 152 passed, the two missed 40 dB quieter, below the floor; the lowest
spectral change of the rest was 2.6 dB) against 2,000 random noises (colours from violet to
brown, levels from -50 to -1 dBFS, 0.3 to 10 s, steady or modulated at 1–10 Hz) and tones (1–3,
with and without noise), of which none passed (the highest change was 2.1 dB), and silence,
dither, clicks, typing, beeps, chords, sweeps, a siren and a melody, none of which passed either
(docs/session.md).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

RATE = 16000
FRAME = 480  # 30 ms
NFFT = 512
FLOOR_DB = -60.0  # dBFS: quieter than this is silence (a quiet room through a microphone is about -60)
RANGE_DB = 30.0
TONAL = 0.9
FLAT = 0.3
MIN_VOICED = 4
MIN_CHANGE = 2.3
SMOOTHING = 3  # frames
FULL_SCALE_DB = 20 * np.log10(32768.0)

_FREQS = np.fft.rfftfreq(NFFT, 1 / RATE)
_SPEECH_BAND = (_FREQS >= 100) & (_FREQS <= 4000)
_EDGES = np.geomspace(150, 4000, 17)
_BANDS = np.stack([(lo <= _FREQS) & (hi > _FREQS) for lo, hi in itertools.pairwise(_EDGES)])


@dataclass(frozen=True)
class Activity:
    speech: bool
    why: str  # what it holds, in words: "speech", "silence (…)", "a tone", "noise"
    level_db: float  # the loudest frames' level (the 95th percentile), dBFS
    voiced: int  # voiced frames
    change_db: float  # how much the spectrum's shape changes


def activity(samples: np.ndarray) -> Activity:
    """Whether 16 kHz 16-bit `samples` hold speech, and why not if they do not."""
    count = len(samples) // FRAME
    if count == 0:
        return Activity(False, "silence (it is shorter than a frame, 30 ms)", -np.inf, 0, 0.0)
    frames = np.asarray(samples[: count * FRAME], dtype=np.float64).reshape(count, FRAME)
    frames = frames - frames.mean(axis=1, keepdims=True)  # a DC offset is no sound
    level = 10 * np.log10((frames**2).mean(axis=1) + 1e-3) - FULL_SCALE_DB
    loudest = float(np.percentile(level, 95))
    if loudest < FLOOR_DB:
        return Activity(
            False, f"silence (its loudest part is {loudest:.0f} dBFS, below {FLOOR_DB:.0f})", loudest, 0, 0.0
        )
    power = np.abs(np.fft.rfft(frames * np.hanning(FRAME), NFFT)) ** 2 + 1e-3
    band = power[:, _SPEECH_BAND]
    flatness = np.exp(np.log(band).mean(axis=1)) / band.mean(axis=1)
    peaks = np.sort(band, axis=1)[:, -9:].sum(axis=1) / band.sum(axis=1)
    sounding = (level >= FLOOR_DB) & (level >= loudest - RANGE_DB)
    kept = sounding & (peaks < TONAL)
    voiced = int((kept & (flatness < FLAT)).sum())
    change = _change(power, kept)
    speech = voiced >= MIN_VOICED and change >= MIN_CHANGE
    if speech:
        why = "speech"
    elif (sounding & ~kept).sum() >= kept.sum():
        why = "a tone"  # most of what sounds is in a few pure frequencies
    else:
        why = "noise"  # no voiced sound, or a spectrum that keeps its shape
    return Activity(speech, why, loudest, voiced, change)


def _change(power: np.ndarray, kept: np.ndarray) -> float:
    """The median over bands of the standard deviation over time (dB) of each band's level
    relative to its frame's mean level, over the `kept` frames."""
    if kept.sum() < 3:
        return 0.0
    bands = power @ _BANDS.T.astype(np.float64)
    kernel = np.ones(SMOOTHING) / SMOOTHING
    smooth = np.stack([np.convolve(bands[:, j], kernel, "same") for j in range(bands.shape[1])], axis=1)
    level = 10 * np.log10(smooth)
    shape = level - level.mean(axis=1, keepdims=True)
    return float(np.median(shape[kept].std(axis=0)))

"""Speech in: an utterance (a WAV file, the console's recording, the microphone) transcribed by
pocketsphinx with a language model of the task's own sentences (tmo.voice.forms), so that the
recognizer prefers the domain's words and the interpreter's forms.

What is heard is text, and goes to the session like typed text; with it goes the recognizer's
confidence (the posterior probability of the words it heard), which the session uses to ask
back instead of applying a rule it may have misheard (tmo.voice.confirm). pocketsphinx and
sounddevice are the `voice` extra; nothing else in tmo needs them.
"""

from __future__ import annotations

import hashlib
import io
import math
import os
import re
import tempfile
import wave
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tmo.errors import TmoError
from tmo.voice.language_model import arpa

RATE = 16000  # what the bundled acoustic model was trained on
MAX_SECONDS = 30.0  # one utterance; longer audio is refused, not cut
# pocketsphinx's options beyond its defaults: wider search beams (its defaults prune paths that
# would win: on the labelled set, 77% of intended readings with them, 82% without; ~2x the time).
DECODER: dict[str, Any] = {"beam": 1e-60, "wbeam": 1e-40, "lpbeam": 1e-60, "lponlybeam": 1e-50}


class ListenError(TmoError, ValueError):
    """Audio that cannot be heard (not a PCM WAV, empty, too long), or no recognizer installed."""


@dataclass(frozen=True)
class Heard:
    text: str  # the words heard, lower case; "" when nothing was
    confidence: float  # the posterior probability of those words, 0 to 1
    seconds: float  # how long the utterance was

    def record(self) -> dict[str, Any]:
        return {
            "heard": self.text,
            "confidence": round(self.confidence, 4),
            "seconds": round(self.seconds, 2),
        }


def recognizer_library() -> Any:
    try:
        import pocketsphinx
    except ImportError:
        raise ListenError(
            "listening needs pocketsphinx: pip install 'tmo[voice]' (it bundles its English model)"
        ) from None
    pocketsphinx.set_loglevel("FATAL")
    return pocketsphinx


def read_wav(source: str | Path | bytes) -> np.ndarray:
    """A WAV file (a path, or its bytes) as 16 kHz mono 16-bit samples: any rate, mono or
    stereo, 8/16/32-bit PCM. Anything else is refused with what it is."""
    name = "the audio" if isinstance(source, bytes) else str(source)
    try:
        with wave.open(io.BytesIO(source) if isinstance(source, bytes) else str(source), "rb") as w:
            rate, channels, width, count = (
                w.getframerate(),
                w.getnchannels(),
                w.getsampwidth(),
                w.getnframes(),
            )
            if count / max(rate, 1) > MAX_SECONDS:
                raise ListenError(
                    f"{name} is {count / rate:.0f} s long; one utterance is at most {MAX_SECONDS:.0f} s"
                )
            raw = w.readframes(count)
    except FileNotFoundError:
        raise ListenError(f"no audio file at {name}") from None
    except (wave.Error, EOFError) as error:
        raise ListenError(f"{name} is not a PCM WAV file ({error})") from None
    kinds = {1: np.uint8, 2: np.int16, 4: np.int32}
    if width not in kinds or rate <= 0:
        raise ListenError(f"{name}: {8 * width}-bit samples at {rate} Hz cannot be read; use 16-bit PCM")
    samples = np.frombuffer(raw[: len(raw) - len(raw) % (width * channels)], dtype=kinds[width]).astype(
        np.float64
    )
    if width == 1:
        samples = (samples - 128.0) * 256.0
    elif width == 4:
        samples /= 65536.0
    samples = samples.reshape(-1, channels).mean(axis=1)
    if samples.size == 0:
        raise ListenError(f"{name} holds no sound")
    return to_rate(samples, rate)


def to_rate(samples: np.ndarray, rate: int) -> np.ndarray:
    """Samples at `rate` as 16-bit samples at 16 kHz."""
    if rate != RATE:
        from scipy.signal import resample_poly

        g = math.gcd(RATE, rate)
        samples = resample_poly(np.asarray(samples, dtype=np.float64), RATE // g, rate // g)
    return np.clip(np.round(samples), -32768, 32767).astype(np.int16)


def spoken_words(sentence: str) -> list[str]:
    return re.sub(r"[^a-z' ]", " ", sentence.lower()).split()


class Recognizer:
    """pocketsphinx, with a trigram model of `sentences` and every word of `vocabulary` (words
    the acoustic model's dictionary cannot pronounce are left out, and listed in `unheard`)."""

    def __init__(self, sentences: Iterable[tuple[str, float]], vocabulary: Iterable[str] = ()):
        ps = recognizer_library()
        probe = ps.Decoder(samprate=RATE, lm=None)
        known = lambda word: probe.lookup_word(word) is not None  # noqa: E731
        said = [(s, w) for s, w in ((" ".join(spoken_words(x)), w) for x, w in sentences) if s]
        words = {w for s, _ in said for w in s.split()} | {w for v in vocabulary for w in spoken_words(v)}
        self.unheard = sorted(w for w in words if not known(w))
        heard = [(s, w) for s, w in said if all(known(x) for x in s.split())]
        if not heard:
            raise ListenError("none of the task's sentences can be pronounced by the recognizer's dictionary")
        text = arpa(heard, sorted(w for w in words if known(w)))
        # The model is written once per distinct text: estimating and loading it takes seconds.
        digest = hashlib.sha256(text.encode()).hexdigest()[:16]
        path = Path(tempfile.gettempdir()) / f"tmo-voice-{os.getuid()}-{digest}.arpa"
        if not path.exists():
            partial = path.with_suffix(f".{os.getpid()}.tmp")
            partial.write_text(text, encoding="utf-8")
            partial.replace(path)
        self.decoder = ps.Decoder(samprate=RATE, lm=str(path), **DECODER)

    @classmethod
    def for_interpreter(cls, interpreter: Any) -> Recognizer:
        """The recognizer for a session's interpreter: the kitchen's (a lexicon) or a phrasebook's."""
        from tmo.language.words import Lexicon as TaskLexicon
        from tmo.voice import forms

        lexicon = getattr(interpreter, "lexicon", None)
        if isinstance(lexicon, TaskLexicon):  # the directive reader
            if lexicon.sentence_forms is not None:
                return cls(*lexicon.sentence_forms())
            made = forms.task_lexicon_forms(lexicon)
            # the words of its forms and names, not every word the reader knows: a wider floor
            # of single words makes the recognizer hear more of them where there are none
            return cls(made, {w for sentence, _ in made for w in sentence.split()} | lexicon.words())
        if hasattr(interpreter, "lexicon"):
            return cls(forms.lexicon_forms(interpreter.lexicon), interpreter.known_words)
        if hasattr(interpreter, "book"):
            return cls(forms.phrasebook_forms(interpreter.book), interpreter.known)
        raise ListenError(f"no sentence forms are known for a {type(interpreter).__name__}")

    def transcribe(self, samples: np.ndarray) -> Heard:
        """One utterance, 16 kHz mono 16-bit samples."""
        pcm = np.ascontiguousarray(samples, dtype=np.int16)
        # Feature extraction adapts as it hears (cepstral mean normalisation): it starts afresh,
        # so what is heard does not depend on what was heard before.
        self.decoder.reinit_feat()
        self.decoder.start_utt()
        self.decoder.process_raw(pcm.tobytes(), full_utt=True)
        self.decoder.end_utt()
        hypothesis = self.decoder.hyp()
        text = " ".join(hypothesis.hypstr.split()) if hypothesis is not None else ""
        confidence = float(hypothesis.prob) if hypothesis is not None and text else 0.0
        return Heard(text, min(max(confidence, 0.0), 1.0), len(pcm) / RATE)

    def transcribe_wav(self, source: str | Path | bytes) -> Heard:
        return self.transcribe(read_wav(source))


def utterances(frames: Iterable[bytes]) -> Iterator[np.ndarray]:
    """The utterances in a stream of 16 kHz 16-bit frames (each `FRAME_BYTES` long), cut where
    pocketsphinx's voice-activity endpointer hears speech start and end."""
    ps = recognizer_library()
    endpointer = ps.Endpointer(sample_rate=RATE)
    spoken: list[bytes] = []
    for frame in frames:
        speech = endpointer.process(frame)
        if speech is not None:
            spoken.append(speech)
        if spoken and not endpointer.in_speech:
            yield np.frombuffer(b"".join(spoken), dtype=np.int16)
            spoken = []
    if spoken:  # the stream ended mid-utterance
        yield np.frombuffer(b"".join(spoken), dtype=np.int16)


def frame_bytes() -> int:
    return recognizer_library().Endpointer(sample_rate=RATE).frame_bytes


def wav_frames(source: str | Path | bytes) -> Iterator[bytes]:
    """A WAV file as the endpointer's frames, as a microphone would give them."""
    pcm, size = read_wav(source).tobytes(), frame_bytes()
    for start in range(0, len(pcm) - size + 1, size):
        yield pcm[start : start + size]


def microphone_frames() -> Iterator[bytes]:  # pragma: no cover - needs a sound card
    """The default microphone, 16 kHz mono, frame by frame (sounddevice)."""
    try:
        import sounddevice
    except (ImportError, OSError) as error:
        raise ListenError(
            f"the microphone needs sounddevice and PortAudio: pip install 'tmo[voice]' ({error})"
        ) from None
    size = frame_bytes()
    try:
        stream = sounddevice.RawInputStream(samplerate=RATE, channels=1, dtype="int16", blocksize=size // 2)
    except Exception as error:  # PortAudio reports a missing device in its own error type
        raise ListenError(f"no microphone to listen to ({error})") from None
    with stream:
        while True:
            data, _overflowed = stream.read(size // 2)
            yield bytes(data)


NOTHING_HEARD = "I did not hear any words; please say it again."


def hear(session: Any, heard: Heard) -> dict[str, Any]:
    """What was heard, to a session: the words go in as its input, with their confidence; an
    utterance with no words in it changes nothing and is not journaled."""
    if not heard.text:
        return {
            "input": "",
            "heard": heard.record(),
            "understood": {"kind": "not_heard"},
            "reply": NOTHING_HEARD,
        }
    return session.handle(heard.text, heard.confidence)

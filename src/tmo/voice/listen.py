"""Speech in: an utterance (a WAV file, the console's recording, the microphone) heard by two
recognizers: pocketsphinx with a language model of the task's own sentences (tmo.voice.forms),
so that it prefers the domain's words and the interpreter's forms, and a general-English one
(tmo.voice.general) whose words get the task's names put back (tmo.voice.names). `agreed`
takes the general words where they read as something, and trusts them where pocketsphinx's
read the same way.

What is heard is text, and goes to the session like typed text; with it goes the recognizer's
confidence (the posterior probability of the words it heard, or the two recognizers'
agreement), which the session uses to ask back instead of applying a rule it may have misheard
(tmo.voice.confirm). pocketsphinx, moonshine-voice and sounddevice are the `voice` extra;
nothing else in tmo needs them.

Before any of it, a recording's header is checked field by field (tmo.voice.wav), and whether it
holds speech at all (tmo.voice.activity): silence, near-silence, noise and tones are heard as
nothing — no words, confidence 0 — without reaching the recognizer. What does reach it is heard
the same way whatever was heard before: the feature state starts afresh for each utterance, and
exact zeros (digital silence around the words, on which the decoder's choice between equal paths
depended on what it had decoded before) get a fixed dither of ±1 LSB.
"""

from __future__ import annotations

import dataclasses
import hashlib
import itertools
import math
import os
import re
import tempfile
from collections.abc import Callable, Hashable, Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from rapidfuzz.distance import Indel

from tmo.errors import TmoError
from tmo.language.meanings import meant
from tmo.voice.activity import activity
from tmo.voice.confirm import MIN_CONFIDENCE
from tmo.voice.language_model import arpa
from tmo.voice.wav import MAX_FILE_BYTES, MAX_SECONDS, WavError, parse_header

RATE = 16000  # what the bundled acoustic model was trained on
DITHER_SEED = 0  # the same dither for every utterance: the same WAV is always heard the same way
# pocketsphinx's options beyond its defaults: wider search beams (its defaults prune paths that
# would win: on the labelled set, 77% of intended readings with them, 82% without; ~2x the time),
# and 8 Gaussians per frame's senone scores rather than 4 (chosen on probe3, left out of the
# model, said by the tuning voices: 102 -> 106 of 222 intended, as many wrong, ~1.3x the time;
# 16 and 32 gave 106 and 110 with 18 and 16 wrong, at ~2x and ~2.4x).
DECODER: dict[str, Any] = {"beam": 1e-60, "wbeam": 1e-40, "lpbeam": 1e-60, "lponlybeam": 1e-50, "topn": 8}
# Each sentence people wrote to the task counts once beside the forms: how people say things
# that no form has. Chosen on probe3, left out of the model, said by en-us+f5 and en-us+m3 (the
# tuning voices): 41% -> 55% and 29% -> 43% intended readings, word error 57% -> 34% and 66% ->
# 53%; weights of 10 and 50 gave no more.
SAID_WEIGHT = 1.0
NBEST = 20  # the wordings whose readings are compared with the words heard (`agreed`)
# How sure words are when both recognizers' words read the same (`agreed`): above the session's
# bar (tmo.voice.confirm), so they act without a question. On probe3 (left out of the model),
# said by the tuning voices, no reading the two agreed on was wrong (44 of 222).
CONFIRMED = 0.9
# How sure pocketsphinx's words are when it was sure of them (at least the session's bar) but the
# general recognizer's words read as something else: below the bar, so they are asked back.
DISPUTED = 0.25
# The share of pocketsphinx's words the general recognizer heard too (in order) for a reading both
# read the same to be trusted: two ears that read "don't go" into "don't go, miggs" and "don't
# going that" (for "dont go rigth") agree on what is left when the word that mattered is lost,
# not on what was said. Below it, the words are as sure as pocketsphinx is of its own.
SAME_WORDS = 0.5  # chosen on probe3 and probe5 (left out of the model), the tuning voices, clean


class ListenError(TmoError, ValueError):
    """Audio that cannot be heard (not a PCM WAV, empty, too long), or no recognizer installed."""


@dataclass(frozen=True)
class Heard:
    text: str  # the words heard, lower case; "" when nothing was
    confidence: float  # how sure the words are, 0 to 1: their posterior, and (agreed) the n-best's agreement
    seconds: float  # how long the utterance was
    speech: bool = True  # False: no speech in it (silence, noise, a tone), and it was not decoded
    why: str = ""  # when there was no speech, what there was instead
    alternatives: tuple[str, ...] = ()  # the recognizer's n-best wordings, likeliest first
    agreement: float | None = None  # the share of them read as `text` is (set by `agreed`)
    opposite: str = ""  # what the likeliest of them read the other way round would do (`agreed`)
    general: str = ""  # what the general-English recognizer heard, the task's names put back
    grammar: str = ""  # what pocketsphinx heard, when `agreed` took the general recognizer's words

    def record(self) -> dict[str, Any]:
        record: dict[str, Any] = {
            "heard": self.text,
            "confidence": round(self.confidence, 4),
            "seconds": round(self.seconds, 2),
            "speech": self.speech,
        }
        if self.agreement is not None:
            record["agreement"] = round(self.agreement, 4)
        if self.opposite:
            record["opposite"] = self.opposite
        if self.grammar:
            record["grammar"] = self.grammar  # the other ear's words, beside the ones taken
        return record if self.speech else {**record, "no_speech": self.why}


def reading_key(meaning: Any) -> Hashable:
    """What a reading would do, whatever words it came from: two wordings agree when a yes to
    either would do the same (a question back counts as what it proposes)."""
    reading = getattr(meaning, "reading", meaning) if getattr(meaning, "kind", "") == "proposal" else meaning
    kind = getattr(reading, "kind", type(reading).__name__)
    fields = {
        "overlay": ("overlays", "goal"),
        "removal": ("which", "position", "about"),
        "correction": ("action", "completed"),
        "command": ("command", "count"),
        "question": ("asks", "subject"),
    }.get(kind, ())
    return (kind, *(repr(getattr(reading, f, None)) for f in fields))


def opposed(one: Any, other: Any) -> bool:
    """Whether two readings say opposite things of one thing: one favours what the other leaves
    out ("make the oatmeal" and "skip the oatmeal", "coast in the valley" and "don't coast")."""
    one, other = (
        getattr(m, "reading", m) if getattr(m, "kind", "") == "proposal" else m for m in (one, other)
    )
    if getattr(one, "kind", "") != "overlay" or getattr(other, "kind", "") != "overlay":
        return False
    return bool(one.permits & other.avoids or one.avoids & other.permits)


def agreed(heard: Heard, read: Callable[[str], Any]) -> Heard:
    """What was heard, with how sure it is, by what the two ears' words `read` as.

    pocketsphinx's own confidence is the lower of its posterior and the share of its n-best
    wordings read the same way: a misheard word the recognizer was sure of rarely survives in the
    other wordings (a reading heard at posterior 0.61 was shared by 3 of 20). Then, where the
    general recognizer's words read as something (not "not understood"):
    - and pocketsphinx's likeliest words read the same: two recognizers that share no model agree,
      the general words are taken and trusted (at least CONFIRMED) — when they heard mostly the
      same words too (SAME_WORDS); the same reading from other words is only as sure as
      pocketsphinx is of its own;
    - and they read otherwise, while pocketsphinx was sure of its own: its words are taken, asked
      back (DISPUTED);
    - and they read otherwise, pocketsphinx unsure: the general words are taken, asked back, at
      the share of pocketsphinx's wordings that read as they do.
    Where the general words read as nothing, pocketsphinx's words are taken. When a wording says the
    opposite of the words taken ("don't coast" beside "coast"), what it would do is kept in
    `opposite`, for the question back to say what was unclear."""
    if not heard.text:
        return heard
    readings: dict[str, Any] = {}

    def reading(text: str) -> Any:
        if text not in readings:
            readings[text] = read(text)
        return readings[text]

    grammar = _agreed_grammar(heard, reading)
    general = reading(heard.general) if heard.general else None
    if general is not None and getattr(general, "kind", "") != "not_understood":
        mine = reading_key(general)
        # the n-best usually starts with the likeliest words: counted once
        wordings = (
            heard.alternatives if heard.text in heard.alternatives else (heard.text, *heard.alternatives)
        )
        share = sum(reading_key(reading(text)) == mine for text in wordings) / len(wordings)
        if reading_key(reading(heard.text)) == mine:
            # the same reading from other words: the words both ears missed may be what it rests on
            same_words = shared(heard.text, heard.general) >= SAME_WORDS
            confidence = max(grammar.confidence, CONFIRMED) if same_words else grammar.confidence
        elif grammar.confidence >= MIN_CONFIDENCE:  # pocketsphinx is sure, and the other ear is not with it
            other_way = opposed(reading(heard.text), general) and not grammar.opposite
            return dataclasses.replace(
                grammar,
                confidence=min(grammar.confidence, DISPUTED),
                opposite=meant(getattr(general, "reading", general)) if other_way else grammar.opposite,
            )
        else:
            confidence = min(heard.confidence, share)
        other = next((reading(t) for t in wordings if opposed(general, reading(t))), None)
        return dataclasses.replace(
            heard,
            text=heard.general,
            grammar=heard.text,
            confidence=confidence,
            agreement=share,
            opposite=meant(getattr(other, "reading", other)) if other is not None else "",
        )
    return grammar


def shared(words: str, other: str) -> float:
    """The share of `words` that `other` has too, in the same order (their longest common run)."""
    mine, theirs = spoken_words(words), spoken_words(other)
    if not mine:
        return 1.0
    return (len(mine) + len(theirs) - Indel.distance(mine, theirs)) / 2 / len(mine)


def _agreed_grammar(heard: Heard, reading: Callable[[str], Any]) -> Heard:
    """pocketsphinx's words alone, their confidence lowered to the share of its n-best wordings
    read the same way, and the likeliest wording read the other way round kept in `opposite`."""
    if not heard.alternatives:
        return heard
    mine = reading_key(reading(heard.text))
    share = sum(reading_key(reading(text)) == mine for text in heard.alternatives) / len(heard.alternatives)
    other = next((reading(t) for t in heard.alternatives if opposed(reading(heard.text), reading(t))), None)
    opposite = meant(getattr(other, "reading", other)) if other is not None else ""
    return dataclasses.replace(
        heard, confidence=min(heard.confidence, share), agreement=share, opposite=opposite
    )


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
    """A WAV file (a path, or its bytes) as 16 kHz mono 16-bit samples: 8 to 48 kHz, mono or
    stereo, 8- or 16-bit PCM (tmo.voice.wav checks the header). Anything else is refused with
    what it is."""
    name = "the audio" if isinstance(source, bytes) else str(source)
    data = source if isinstance(source, bytes) else _file_bytes(Path(source))
    try:
        header = parse_header(data, name)
    except WavError as error:
        raise ListenError(str(error)) from None
    raw = data[header.data_offset : header.data_offset + header.data_bytes]
    if header.bits == 8:
        samples = (np.frombuffer(raw, dtype=np.uint8).astype(np.float64) - 128.0) * 256.0
    else:
        samples = np.frombuffer(raw, dtype="<i2").astype(np.float64)
    return to_rate(samples.reshape(-1, header.channels).mean(axis=1), header.rate)


def _file_bytes(path: Path) -> bytes:
    try:
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise ListenError(
                f"{path} is {size} bytes; a recording of at most {MAX_SECONDS:.0f} s is at most {MAX_FILE_BYTES}"
            )
        return path.read_bytes()
    except FileNotFoundError:
        raise ListenError(f"no audio file at {path}") from None
    except IsADirectoryError:
        raise ListenError(f"{path} is a folder, not an audio file") from None


def dithered(samples: np.ndarray) -> np.ndarray:
    """`samples` with every exact zero replaced by -1, 0 or +1 from a fixed seed: digital silence
    becomes the quietest noise, the same for every utterance of the same length."""
    pcm = np.array(samples, dtype=np.int16)
    zeros = pcm == 0
    if zeros.any():
        noise = np.random.default_rng(DITHER_SEED).integers(-1, 2, size=len(pcm), dtype=np.int16)
        pcm[zeros] = noise[zeros]
    return pcm


def to_rate(samples: np.ndarray, rate: int) -> np.ndarray:
    """Samples at `rate` as 16-bit samples at 16 kHz."""
    if rate != RATE:
        from scipy.signal import resample_poly

        g = math.gcd(RATE, rate)
        samples = resample_poly(np.asarray(samples, dtype=np.float64), RATE // g, rate // g)
    return np.clip(np.round(samples), -32768, 32767).astype(np.int16)


def spoken_words(sentence: str, numbers: bool = False) -> list[str]:
    """The words of `sentence`, lower case; with `numbers`, counts written as digits stay too
    (the general recognizer writes "do 20 steps", and the count is the point of it)."""
    return re.sub(r"[^a-z0-9' ]" if numbers else r"[^a-z' ]", " ", sentence.lower()).split()


def sources(interpreter: Any) -> tuple[list[tuple[str, float]], set[str], set[str]]:
    """The weighted sentences, the vocabulary and the names a recognizer for `interpreter` is
    built from: the kitchen's lexicon's forms, a task lexicon's, or a phrasebook's. The names are
    what the general recognizer's words are matched against (tmo.voice.names)."""
    from tmo.language.words import Lexicon as TaskLexicon
    from tmo.voice import forms

    lexicon = getattr(interpreter, "lexicon", None)
    if isinstance(lexicon, TaskLexicon):  # the directive reader
        from tmo.bench.labelled import said_sentences

        names = set(lexicon.phrases) | lexicon.verbs_phrases()
        said = [(" ".join(spoken_words(text)), SAID_WEIGHT) for text in said_sentences(lexicon.task)]
        if lexicon.sentence_forms is not None:
            sentences, vocabulary = lexicon.sentence_forms()
            return [*sentences, *said], set(vocabulary) | {w for s, _ in said for w in s.split()}, names
        made = [*forms.task_lexicon_forms(lexicon), *said]
        # the words of its forms and names, not every word the reader knows: a wider floor
        # of single words makes the recognizer hear more of them where there are none
        return made, {w for sentence, _ in made for w in sentence.split()} | set(lexicon.words()), names
    if hasattr(interpreter, "lexicon"):
        return list(forms.lexicon_forms(interpreter.lexicon)), set(interpreter.known_words), set()
    if hasattr(interpreter, "book"):
        return list(forms.phrasebook_forms(interpreter.book)), set(interpreter.known), set()
    raise ListenError(f"no sentence forms are known for a {type(interpreter).__name__}")


def _model_file(sentences: list[tuple[str, float]], vocabulary: list[str]) -> Path:
    """The ARPA file of the language model of `sentences`, estimated once per distinct input
    (and version of tmo.voice.language_model): estimating it takes seconds (8 s for Taxi's
    470,000 sentences)."""
    from tmo.voice import language_model

    digest = hashlib.sha256(Path(language_model.__file__).read_bytes())
    digest.update(repr((sentences, vocabulary)).encode())
    path = Path(tempfile.gettempdir()) / f"tmo-voice-{os.getuid()}-{digest.hexdigest()[:16]}.arpa"
    if not path.exists():
        partial = path.with_suffix(f".{os.getpid()}.tmp")
        partial.write_text(arpa(sentences, vocabulary), encoding="utf-8")
        partial.replace(path)
    return path


class Recognizer:
    """Two ears: pocketsphinx, with a trigram model of `sentences` and every word of `vocabulary`
    (words the acoustic model's dictionary cannot pronounce are left out, and listed in
    `unheard`), and a general-English recognizer (tmo.voice.general) whose words have the task's
    `names` put back (tmo.voice.names); `agreed` decides which words to take."""

    def __init__(
        self,
        sentences: Iterable[tuple[str, float]],
        vocabulary: Iterable[str] = (),
        names: Iterable[str] = (),
    ):
        from tmo.voice.general import GeneralEnglish
        from tmo.voice.names import TaskNames

        ps = recognizer_library()
        probe = ps.Decoder(samprate=RATE, lm=None)
        said = [(s, w) for s, w in ((" ".join(spoken_words(x)), w) for x, w in sentences) if s]
        words = {w for s, _ in said for w in s.split()} | {w for v in vocabulary for w in spoken_words(v)}
        known = {w for w in words if probe.lookup_word(w) is not None}
        self.unheard = sorted(words - known)
        heard = [(s, w) for s, w in said if known.issuperset(s.split())]
        if not heard:
            raise ListenError("none of the task's sentences can be pronounced by the recognizer's dictionary")
        self.decoder = ps.Decoder(samprate=RATE, lm=str(_model_file(heard, sorted(known))), **DECODER)
        self.general = GeneralEnglish()
        self.names = TaskNames(names, known, lambda word: tuple((probe.lookup_word(word) or "").split()))

    @classmethod
    def for_interpreter(cls, interpreter: Any) -> Recognizer:
        """The recognizer for a session's interpreter: the kitchen's (a lexicon) or a phrasebook's."""
        return cls(*sources(interpreter))

    def transcribe(self, samples: np.ndarray) -> Heard:
        """One utterance, 16 kHz mono 16-bit samples; without speech in it, nothing is heard."""
        pcm = np.ascontiguousarray(samples, dtype=np.int16)
        found = activity(pcm)
        if not found.speech:
            return Heard("", 0.0, len(pcm) / RATE, speech=False, why=found.why)
        return self.decode(pcm)

    def decode(self, samples: np.ndarray) -> Heard:
        """What the recognizer hears in `samples`, speech or not (transcribe checks first)."""
        pcm = dithered(samples)
        # Feature extraction adapts as it hears (cepstral mean normalisation): it starts afresh,
        # so what is heard does not depend on what was heard before.
        self.decoder.reinit_feat()
        self.decoder.start_utt()
        self.decoder.process_raw(pcm.tobytes(), full_utt=True)
        self.decoder.end_utt()
        hypothesis = self.decoder.hyp()
        text = " ".join(hypothesis.hypstr.split()) if hypothesis is not None else ""
        confidence = float(hypothesis.prob) if hypothesis is not None and text else 0.0
        hypotheses = itertools.islice(self.decoder.nbest(), NBEST) if text else ()
        wordings = (" ".join(h.hypstr.split()) for h in hypotheses if h is not None)
        alternatives = tuple(w for w in wordings if w)
        general = self.names.restore(self.general.transcribe(pcm, RATE))
        return Heard(
            text,
            min(max(confidence, 0.0), 1.0),
            len(pcm) / RATE,
            alternatives=alternatives,
            general=general,
        )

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
    return pcm_frames(read_wav(source).tobytes())


def pcm_frames(pcm: bytes) -> Iterator[bytes]:
    """16 kHz 16-bit samples as the endpointer's frames (a last partial frame is left out)."""
    size = frame_bytes()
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
NO_SPEECH = "I heard no speech, only {why}; please say it again."


def hear(session: Any, heard: Heard) -> dict[str, Any]:
    """What was heard, to a session: the words go in as its input, with their confidence; an
    utterance with no words in it (or no speech at all) changes nothing and is not journaled."""
    if not heard.text:
        return {
            "input": "",
            "heard": heard.record(),
            "understood": {"kind": "not_heard" if heard.speech else "no_speech"},
            "reply": NOTHING_HEARD if heard.speech else NO_SPEECH.format(why=heard.why),
        }
    heard = agreed(heard, session.interpreter.interpret)
    return session.handle(heard.text, heard.confidence, opposite=heard.opposite)

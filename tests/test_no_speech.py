"""Audio with no speech in it is heard as nothing, before the recognizer hears it: digital
silence, near-silence, noise and tones. And the same WAV is heard the same way whatever was
heard before (tmo.voice.activity, tmo.voice.listen)."""

import importlib.util
import shutil

import numpy as np
import pytest

from tmo.voice.activity import FLOOR_DB, activity
from tmo.voice.listen import NO_SPEECH, Heard, dithered, hear

RATE = 16000
needs_recognizer = pytest.mark.skipif(
    importlib.util.find_spec("pocketsphinx") is None, reason="needs pocketsphinx (the voice extra)"
)
needs_speech = pytest.mark.skipif(
    shutil.which("espeak-ng") is None or importlib.util.find_spec("pocketsphinx") is None,
    reason="needs espeak-ng and pocketsphinx (scripts/run.sh test installs both)",
)
SAID = ("forget the last rule", "don't use anything with dairy", "run", "step", "what are the rules")
SILENCES = (0.3, 1.0, 2.0, 5.0, 10.0)


def pcm(x):
    return np.clip(np.round(x), -32768, 32767).astype(np.int16)


def colored(rng, n, slope):
    """Noise whose power falls (or rises) as frequency**slope: 0 white, -1 pink, -2 brown."""
    spectrum = np.fft.rfft(rng.normal(size=n))
    f = np.fft.rfftfreq(n, 1 / RATE)
    f[0] = f[1]
    x = np.fft.irfft(spectrum * f ** (slope / 2), n)
    return x / np.std(x)


def t(seconds):
    return np.arange(int(RATE * seconds)) / RATE


def no_speech():
    """Named recordings with no speech in them."""
    rng = np.random.default_rng(7)
    sounds = {f"{s} s of digital silence": np.zeros(int(RATE * s)) for s in SILENCES}
    sounds |= {
        "dither": rng.integers(-2, 3, RATE * 2),
        "near-silence (white noise at -70 dBFS)": rng.normal(0, 10, RATE * 2),
        "a DC offset": np.full(RATE * 2, 6000.0),
        "white noise": 3000 * colored(rng, RATE * 3, 0),
        "loud white noise": 12000 * colored(rng, RATE * 3, 0),
        "pink noise": 2000 * colored(rng, RATE * 3, -1),
        "brown noise": 4000 * colored(rng, RATE * 3, -2),
        "noise in bursts": 3000 * colored(rng, RATE * 3, -1) * ((t(3) % 0.5) < 0.2),
        "a 440 Hz tone": 8000 * np.sin(2 * np.pi * 440 * t(2)),
        "a 1 kHz tone, full scale": 32000 * np.sin(2 * np.pi * 1000 * t(2)),
        "a 50 Hz hum": 6000 * np.sin(2 * np.pi * 50 * t(2)),
        "a chord": 5000 * sum(np.sin(2 * np.pi * f * t(2)) for f in (261.6, 329.6, 392.0)),
        "a telephone's two tones": 8000 * (np.sin(2 * np.pi * 697 * t(2)) + np.sin(2 * np.pi * 1209 * t(2))),
        "beeps": 8000 * np.sin(2 * np.pi * 1000 * t(3)) * ((t(3) % 0.4) < 0.2),
        "a sweep": 8000 * np.sin(2 * np.pi * (100 * t(3) + 650 * t(3) ** 2)),
        "a square wave": 8000 * np.sign(np.sin(2 * np.pi * 440 * t(2))),
        "a tone in noise": 5000 * np.sin(2 * np.pi * 440 * t(2)) + 1000 * colored(rng, RATE * 2, 0),
    }
    return {name: pcm(x) for name, x in sounds.items()}


def test_silence_noise_and_tones_hold_no_speech_and_say_what_they_are():
    found = {name: activity(x) for name, x in no_speech().items()}
    assert not [name for name, a in found.items() if a.speech]
    for seconds in SILENCES:
        assert found[f"{seconds} s of digital silence"].why.startswith("silence")
    assert found["near-silence (white noise at -70 dBFS)"].why.startswith("silence")
    assert found["near-silence (white noise at -70 dBFS)"].level_db < FLOOR_DB
    assert {found[n].why for n in ("a 440 Hz tone", "a chord", "beeps", "a sweep")} == {"a tone"}
    assert {found[n].why for n in ("white noise", "pink noise", "brown noise", "noise in bursts")} == {
        "noise"
    }


def test_no_random_noise_or_tone_is_taken_for_speech():
    """Noises of every colour, level and length, steady or modulated, and mixtures of tones."""
    rng = np.random.default_rng(11)
    for i in range(150):
        n = int(RATE * rng.choice([0.3, 0.5, 1.0, 2.0, 5.0]))
        x = colored(rng, n, rng.uniform(-2.5, 1.5))
        if i % 3 == 1:  # modulated at 1-10 Hz, like syllables
            x *= 1 - rng.uniform(0, 1) * (0.5 + 0.5 * np.sin(2 * np.pi * rng.uniform(1, 10) * t(n / RATE)))
        elif i % 3 == 2:
            x = sum(
                np.sin(2 * np.pi * rng.uniform(50, 7000) * t(n / RATE)) for _ in range(rng.integers(1, 4))
            )
            x = x + rng.uniform(0, 0.5) * colored(rng, n, rng.uniform(-2, 1))
        x = x / np.max(np.abs(x)) * 32767 * 10 ** (rng.uniform(-50, -1) / 20)
        found = activity(pcm(x))
        assert not found.speech, (i, found)


def test_dither_replaces_exact_zeros_only_and_is_the_same_every_time():
    x = np.array([0, 0, 5, -3, 0, 0, 0, 12000, 0] * 100, dtype=np.int16)
    once, again = dithered(x), dithered(x)
    assert np.array_equal(once, again)
    assert np.array_equal(once[x != 0], x[x != 0])
    assert set(np.unique(once[x == 0])) <= {-1, 0, 1} and np.count_nonzero(once[x == 0]) > 0
    assert np.array_equal(x[:3], [0, 0, 5])  # the input is left as it was


def test_what_holds_no_speech_reaches_the_session_as_nothing():
    class Untouchable:
        def handle(self, *_args):
            raise AssertionError("audio with no speech reached the session")

    nothing = Heard("", 0.0, 2.0, speech=False, why="silence (its loudest part is -120 dBFS, below -60)")
    event = hear(Untouchable(), nothing)
    assert event["understood"] == {"kind": "no_speech"} and event["input"] == ""
    assert event["reply"] == NO_SPEECH.format(why=nothing.why)
    assert event["reply"].startswith("I heard no speech, only silence")
    assert event["heard"] == {
        "heard": "",
        "confidence": 0.0,
        "seconds": 2.0,
        "speech": False,
        "no_speech": nothing.why,
    }


@pytest.fixture(scope="module")
def said(tmp_path_factory):
    """espeak-ng saying a few of a session's sentences, as 16 kHz samples."""
    from tmo.voice.listen import read_wav
    from tmo.voice.speak import say

    folder = tmp_path_factory.mktemp("said")
    spoken = {}
    for text in SAID:
        path = folder / f"{len(spoken)}.wav"
        say(text, path, voice="en-us+f5")
        spoken[text] = read_wav(path)
    return spoken


@pytest.fixture(scope="module")
def recognizer():
    from tmo.voice.listen import Recognizer

    sentences = [(s, 1.0) for s in SAID] + [
        ("so", 1.0),
        ("please", 1.0),
        ("don't", 1.0),
        ("can", 1.0),
        ("go", 1.0),
        ("yes", 1.0),
        ("no", 1.0),
        ("forget that", 1.0),
    ]
    return Recognizer(sentences, ["milk", "pour", "egg", "why", "i'll", "keep", "grab"])


@needs_speech
def test_espeaks_sentences_hold_speech_loud_quiet_and_in_noise(said):
    rng = np.random.default_rng(3)
    for text, x in said.items():
        loud = float(np.sqrt(np.mean(x[x != 0].astype(float) ** 2)))
        for version in (
            x,
            pcm(x * 0.03),  # 30 dB quieter
            pcm(x + rng.normal(0, loud / np.sqrt(10), len(x))),  # white noise at 10 dB SNR
            pcm(np.concatenate([np.zeros(2 * RATE), x, np.zeros(2 * RATE)])),
            pcm(x + 3000 * np.sin(2 * np.pi * 50 * t(len(x) / RATE))),  # a hum
        ):
            found = activity(version)
            assert found.speech, (text, found)


@needs_recognizer
@needs_speech
def test_silence_of_any_length_after_any_utterance_is_heard_as_nothing(said, recognizer):
    """Digital silence was heard as a word at confidence 1.00, which word depending on what had
    been heard before ("please", "pour", "don't", "go"). Now nothing reaches the decoder."""
    decoded = []
    decode = recognizer.decode
    recognizer.decode = lambda samples: decoded.append(len(samples)) or decode(samples)
    try:
        for before in (None, *SAID):
            if before is not None:
                assert recognizer.transcribe(said[before]).text  # speech is heard
            for name, sound in no_speech().items():
                heard = recognizer.transcribe(sound)
                assert (heard.text, heard.confidence, heard.speech) == ("", 0.0, False), (before, name, heard)
        assert len(decoded) == len(SAID)  # the utterances only: no silence, noise or tone was decoded
    finally:
        recognizer.decode = decode


@needs_recognizer
@needs_speech
def test_the_decoder_hears_digital_silence_the_same_way_whatever_came_before(said, recognizer):
    """The decoder itself, without the check before it: exact zeros get the same dither every
    time, so what came before cannot tip the decoder's choice."""
    for seconds in (0.3, 2.0, 5.0):
        silence = np.zeros(int(RATE * seconds), np.int16)
        heard = set()
        for before in SAID[:4]:
            recognizer.decode(said[before])
            got = recognizer.decode(silence)
            heard.add((got.text, round(got.confidence, 6)))
        assert len(heard) == 1, (seconds, heard)


@needs_recognizer
@needs_speech
def test_a_speech_wav_is_heard_the_same_way_before_and_after_other_decodes(said, recognizer):
    first = {text: recognizer.transcribe(x) for text, x in said.items()}
    rng = np.random.default_rng(5)
    for i, (text, x) in enumerate(said.items()):
        for other in (SAID[i - 1], SAID[i - 2]):
            recognizer.transcribe(said[other])
            recognizer.decode(np.zeros(RATE, np.int16))
            recognizer.decode(pcm(rng.normal(0, 3000, RATE)))
            assert recognizer.transcribe(x) == first[text], (text, other)
    assert first["forget the last rule"].text == "forget the last rule"


@needs_recognizer
def test_tmo_session_listening_to_silence_noise_and_tones_takes_no_step_and_journals_nothing(tmp_path):
    import io
    import json
    import wave

    from typer.testing import CliRunner

    from test_wav import wav
    from tmo.cli import app

    sounds = no_speech()
    files = []
    for name in ("2.0 s of digital silence", "white noise", "a 440 Hz tone", "beeps"):
        buffer = io.BytesIO()
        with wave.open(buffer, "wb") as w:
            w.setnchannels(1)
            w.setsampwidth(2)
            w.setframerate(RATE)
            w.writeframes(sounds[name].tobytes())
        files.append(tmp_path / f"{len(files)}.wav")
        files[-1].write_bytes(buffer.getvalue())
    out = tmp_path / "t.json"
    listen = [arg for f in files for arg in ("--listen", str(f))]
    command = ["session", "--task", "tmo.examples.taxi:task", *listen, "--out", str(out)]
    result = CliRunner().invoke(app, command)
    assert result.exit_code == 0, result.output
    said = " ".join(result.output.split())  # as rich wraps it
    assert said.count("I heard no speech, only") == len(files)
    assert "only a tone" in said and "only noise" in said
    transcript = json.loads(out.read_text())
    assert transcript["events"] == [] and transcript["rules"] == []
    (tmp_path / "lie.wav").write_bytes(wav(rate=0))
    lying = CliRunner().invoke(
        app, ["session", "--task", "tmo.examples.taxi:task", "--listen", str(tmp_path / "lie.wav")]
    )
    assert lying.exit_code == 2
    assert "sampled at 0 Hz; a recording is sampled at 8000 to 48000 Hz" in " ".join(lying.output.split())

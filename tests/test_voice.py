"""Speech in: the language model, WAV reading, what a session does with words it may have
misheard, and — with espeak-ng and pocketsphinx installed — sentences spoken, heard and read."""

import io
import json
import math
import shutil
import wave
from collections import defaultdict

import numpy as np
import pytest
from fastapi.testclient import TestClient
from typer.testing import CliRunner

from test_session import MEAL, model_dir, new_session  # noqa: F401 - the module's trained model
from tmo.cli import app
from tmo.console.app import create_app
from tmo.kitchen.lexicon import kitchen_lexicon, kitchen_words
from tmo.language.meanings import NewOverlays, Proposal, Question, Removal
from tmo.language.reader import Reader
from tmo.session.journal import JournalError, read
from tmo.voice import confirm, forms
from tmo.voice.language_model import arpa

PATIENCE = 600_000  # ms: how long a browser test waits on a condition before calling the run hung

needs_speech = pytest.mark.skipif(
    shutil.which("espeak-ng") is None or __import__("importlib").util.find_spec("pocketsphinx") is None,
    reason="needs espeak-ng and pocketsphinx (scripts/run.sh test installs both)",
)


def _parse(text):
    grams, order = defaultdict(dict), 0
    for line in text.splitlines():
        if line.startswith("\\") and line.endswith("-grams:"):
            order = int(line[1])
        elif order and line.strip() and not line.startswith("\\"):
            fields = line.split("\t")
            words = tuple(fields[1].split())
            grams[order][words] = (float(fields[0]), float(fields[2]) if len(fields) > 2 else 0.0)
    return grams


def test_the_language_model_is_a_distribution_after_every_context():
    sentences = [
        ("let's make the pastry", 1.0),
        ("don't make the pastry", 2.0),
        ("forget the last rule", 0.5),
    ]
    grams = _parse(arpa(sentences, vocabulary=["milk", "dairy"]))
    vocabulary = [w for (w,) in grams[1] if w != "<s>"]
    assert {"milk", "dairy", "pastry", "</s>"} <= set(vocabulary)

    def logp(history, word):
        gram = (*history, word)
        if gram in grams[len(gram)]:
            return grams[len(gram)][gram][0]
        backoff = grams[len(history)].get(history, (0.0, 0.0))[1]
        return backoff + logp(history[1:], word)

    for order in (1, 2):
        for history in grams[order]:
            if history[-1] == "</s>":
                continue
            total = sum(10 ** logp(history, w) for w in vocabulary)
            assert math.isclose(total, 1.0, rel_tol=1e-4), (history, total)
    # a seen continuation is likelier than an unseen one, and weights count
    assert logp(("make", "the"), "pastry") > logp(("make", "the"), "milk")
    assert logp(("<s>",), "don't") > logp(("<s>",), "let's")


def test_the_forms_fill_every_slot_with_the_lexicons_names_and_weigh_things_not_names():
    sentences = dict(forms.lexicon_forms(kitchen_lexicon()))
    assert "don't use anything with dairy" in sentences and "forget the last rule" in sentences
    assert "you make the rest of the oatmeal" in sentences and "never use milk" in sentences
    assert not any("{" in s or "}" in s for s in sentences)
    # a thing with many names ("chocolate chips", "choc chips", …) weighs what "salt" weighs
    weights = forms._weights({"chips": ("chocolate chips", "choc chips", "chips"), "salt": ("salt",)})
    assert math.isclose(sum(weights[n] for n in ("chocolate chips", "choc chips", "chips")), weights["salt"])
    shared = forms._weights({"chips": ("chocolate chips", "chocolate"), "puffs": ("chocolate", "puffs")})
    assert math.isclose(shared["chocolate"], 2 * shared["puffs"])  # a name of two things has both shares
    from tmo.examples.taxi import task

    taxi = dict(forms.phrasebook_forms(task().phrasebook))
    assert any(s.startswith("don't ") for s in taxi) and "forget the last rule" in taxi


def _wav(samples, rate=22050, channels=1, width=2):
    buffer = io.BytesIO()
    with wave.open(buffer, "wb") as w:
        w.setnchannels(channels)
        w.setsampwidth(width)
        w.setframerate(rate)
        w.writeframes(samples.tobytes())
    return buffer.getvalue()


@needs_speech
def test_wavs_are_read_at_any_rate_and_bad_audio_is_named(tmp_path):
    from tmo.voice.listen import ListenError, read_wav

    tone = (np.sin(np.arange(22050) / 10) * 8000).astype(np.int16)
    assert len(read_wav(_wav(tone))) == 16000  # one second at 16 kHz
    stereo = np.stack([tone, tone], axis=1)
    assert len(read_wav(_wav(stereo, channels=2))) == 16000
    eight = ((tone // 256) + 128).astype(np.uint8)
    assert np.corrcoef(read_wav(_wav(eight, width=1)), read_wav(_wav(tone)))[0, 1] > 0.99
    with pytest.raises(ListenError, match="not a PCM WAV"):
        read_wav(b"RIFF1234 not audio at all")
    with pytest.raises(ListenError, match="no audio file at"):
        read_wav(tmp_path / "missing.wav")
    with pytest.raises(ListenError, match="at most 30 s"):
        read_wav(_wav(np.zeros(16000 * 31, np.int16), rate=16000))
    with pytest.raises(ListenError, match="holds no sound"):
        read_wav(_wav(np.zeros(0, np.int16)))


def test_words_that_may_be_misheard_are_asked_back_before_they_change_anything():
    interpreter = Reader(kitchen_words())
    reading = interpreter.interpret("never use milk")
    assert isinstance(reading, NewOverlays)
    assert confirm.as_heard(reading, "never use milk", 0.9) is reading
    assert confirm.as_heard(reading, "never use milk", None) is reading  # typed
    asked = confirm.as_heard(reading, "never use milk", 0.2)
    assert isinstance(asked, Proposal) and asked.reading is reading
    assert "I heard “never use milk”" in asked.reply and "will not use the milk" in asked.reply
    removal = confirm.as_heard(interpreter.interpret("forget the last rule"), "forget the last rule", 0.1)
    assert isinstance(removal, Proposal) and isinstance(removal.reading, Removal)
    assert removal.reply.endswith("Do you mean: forget the last rule? (yes/no)")
    question = interpreter.interpret("what are the rules")
    assert (
        isinstance(question, Question) and confirm.as_heard(question, "what are the rules", 0.01) is question
    )


def test_a_session_journals_what_it_heard_and_asks_again_for_a_misheard_yes(model_dir, tmp_path):  # noqa: F811
    from tmo.session import terminal

    path = tmp_path / "j.jsonl"
    session = terminal.start("tmo.kitchen.task:task", str(model_dir), 0, path, "compiled", MEAL.index, True)
    assert session.handle("never use milk", 0.2)["understood"]["kind"] == "proposal"
    assert session.rules() == []
    unsure = session.handle("yes", 0.1)
    assert unsure["understood"]["kind"] == "not_caught" and "please say yes or no" in unsure["reply"]
    assert session.pending is not None and session.rules() == []
    sure = session.handle("yes", 0.95)
    assert sure["understood"]["kind"] == "overlay" and len(session.rules()) == 1
    assert session.handle("don't use anything with dairy", 0.8)["understood"]["kind"] == "overlay"
    assert session.events[0]["heard"] == {"confidence": 0.2}
    # a removal or a correction heard unsure is asked back too, and done after a yes
    asked = session.handle("forget the last rule", 0.1)
    assert asked["understood"] == {"kind": "proposal", "proposed": ["forget the last rule"]}
    assert len(session.rules()) == 2
    assert session.handle("yes", 0.9)["understood"]["kind"] == "removal" and len(session.rules()) == 1
    assert session.handle("gather the milk", 0.1)["understood"]["kind"] == "proposal"
    assert session.handle("no", 0.9)["understood"]["kind"] == "declined"
    contents = read(path)
    assert contents.confidences == [0.2, 0.1, 0.95, 0.8, 0.1, 0.9, 0.1, 0.9]
    resumed = terminal.resume(path, spec="tmo.kitchen.task:task")
    assert resumed.transcript()["events"] == session.transcript()["events"]
    with pytest.raises(ValueError, match="from 0 to 1"):
        session.handle("step", float("nan"))
    lines = path.read_text().splitlines()
    lines[2] = json.dumps({"type": "input", "text": "yes", "confidence": "high"})
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(JournalError, match="line 3: a confidence is a number from 0 to 1"):
        read(path)


@needs_speech
def test_spoken_directives_are_heard_and_read_as_intended():
    """The issue's measure: espeak-ng says the case studies' directives and the older labelled
    set, the whole of it: each labelled split the recognizer's model takes in moves single
    sentences both ways. With probe6 in the model, probe3's sentences (left out of it, said by
    the two tuning voices) were heard as intended 102 times of 222 against 97 without, the
    older set's word error went from 16.5% to 15.9% and its intended readings from 96 to 95 of
    120, and one of the dozen sentences this test had held at 80% ("no sugar for me") was heard
    as another rule and asked back; docs/benchmarks.md has the figures."""
    from tmo.bench import voice

    cases = voice.measure(voice.case_study_sentences())
    assert cases["sentences"] == 10 and cases["rule_accuracy"] >= 0.8, cases["rows"]
    assert cases["word_error_rate"] < 0.1
    more = voice.measure(voice.labelled_sentences())
    assert more["sentences"] == 120 and more["word_error_rate"] < 0.25
    assert more["rule_accuracy"] >= 0.75, [r for r in more["rows"] if not r["intended"]]
    rows = cases["rows"] + more["rows"]
    # What was misheard was asked back, never applied.
    assert not any(r["applied_wrong"] for r in rows), rows


@needs_speech
def test_tmo_session_listens_to_wav_files_and_script_recordings(model_dir, tmp_path):  # noqa: F811
    from tmo.voice.speak import say

    say("don't use anything with dairy", tmp_path / "dairy.wav", voice="en-us+f5")
    say("what are the rules", tmp_path / "rules.wav", voice="en-us+f5")
    script = tmp_path / "s.txt"
    script.write_text(f"step\n@{tmp_path / 'dairy.wav'}\nyes\n")
    out = tmp_path / "t.json"
    result = CliRunner().invoke(
        app,
        [
            "session",
            "--model",
            str(model_dir),
            "--script",
            str(script),
            "--listen",
            str(tmp_path / "rules.wav"),
            "--out",
            str(out),
        ],
    )
    assert result.exit_code == 0, result.output
    events = json.loads(out.read_text())["events"]
    assert [e["input"] for e in events] == [
        "step",
        "don't use anything with dairy",
        "yes",
        "what are the rules",
    ]
    assert (
        0 <= events[1]["heard"]["confidence"] <= 1
        and "heard: “don't use anything with dairy”" in result.output
    )
    assert "not use anything with dairy" in events[3]["reply"]  # the rule, applied after the yes
    unheard = CliRunner().invoke(
        app, ["session", "--model", str(model_dir), "--listen", str(tmp_path / "x.wav")]
    )
    assert unheard.exit_code == 2 and "no audio file at" in unheard.output


@needs_speech
def test_the_console_hears_a_recording_through_its_endpoint(model_dir, tmp_path):  # noqa: F811
    from tmo.voice.speak import say

    say("forget the last rule", tmp_path / "forget.wav", voice="en-us+f5")
    say("don't use anything with dairy", tmp_path / "dairy.wav", voice="en-us+f5")
    client = TestClient(
        create_app(lambda: new_session(model_dir), voice=True), base_url="http://127.0.0.1:8765"
    )
    wav = {"content-type": "audio/wav"}
    answer = client.post("/api/listen", content=(tmp_path / "dairy.wav").read_bytes(), headers=wav).json()
    assert answer["event"]["input"] == "don't use anything with dairy"
    assert answer["event"]["understood"]["kind"] in ("overlay", "proposal")
    speech = client.get(f"/api/speech/{answer['index']}")
    assert speech.status_code == 200 and speech.content[:4] == b"RIFF"
    assert client.get("/api/speech/99").status_code == 404
    # the same guards as every other change: no form-like types, no foreign origin, bounded size
    assert client.post("/api/listen", content=b"x", headers={"content-type": "text/plain"}).status_code == 415
    foreign = {**wav, "origin": "http://evil.example"}
    assert client.post("/api/listen", content=b"x", headers=foreign).status_code == 403
    assert client.post("/api/listen", content=b"\0" * (1024 * 1024 + 1), headers=wav).status_code == 413
    bad = client.post("/api/listen", content=b"RIFF not a wav", headers=wav)
    assert bad.status_code == 422 and "not a PCM WAV" in bad.json()["detail"]
    off = TestClient(create_app(lambda: new_session(model_dir)), base_url="http://127.0.0.1:8765")
    assert off.post("/api/listen", content=b"x", headers=wav).status_code == 404
    assert off.get("/api/state").json()["voice"] is False


@needs_speech
def test_utterances_are_cut_where_speech_starts_and_ends(tmp_path):
    from tmo.voice.listen import read_wav, utterances, wav_frames
    from tmo.voice.speak import say

    say("forget the last rule", tmp_path / "a.wav", voice="en-us+f5")
    say("what are the rules", tmp_path / "b.wav", voice="en-us+f5")
    silence = np.zeros(16000, np.int16)
    stream = np.concatenate(
        [silence, read_wav(tmp_path / "a.wav"), silence, read_wav(tmp_path / "b.wav"), silence]
    )
    found = list(utterances(wav_frames(_wav(stream, rate=16000))))
    assert len(found) == 2
    assert all(0.8 < len(u) / 16000 < 3.0 for u in found)


@needs_speech
def test_the_record_button_in_a_real_browser(model_dir, tmp_path):  # noqa: F811
    """Chromium's fake microphone plays a WAV: the page records it with MediaRecorder, turns it
    into a 16 kHz WAV, posts it, and shows what was heard and the reply."""
    import threading
    import time

    from test_console import BROWSER_ARGS, serve
    from tmo.voice.listen import read_wav
    from tmo.voice.speak import say

    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed")
    executable = next(filter(None, map(shutil.which, ("chromium", "chromium-browser"))), None)
    if executable is None:
        pytest.skip("no Chromium installed (scripts/run.sh test installs it)")
    say("don't use anything with dairy", tmp_path / "said.wav", voice="en-us+f5")
    padded = np.concatenate(
        [np.zeros(4000, np.int16), read_wav(tmp_path / "said.wav"), np.zeros(64000, np.int16)]
    )
    (tmp_path / "mic.wav").write_bytes(_wav(padded, rate=16000))
    port, running = serve(create_app(lambda: new_session(model_dir), voice=True))
    thread = threading.Thread(target=running.run, daemon=True)
    thread.start()
    while not running.started:
        time.sleep(0.05)
    fake_microphone = [
        "--use-fake-ui-for-media-stream",
        "--use-fake-device-for-media-stream",
        f"--use-file-for-fake-audio-capture={tmp_path / 'mic.wav'}",
    ]
    try:
        with sync_api.sync_playwright() as playwright:
            chromium = playwright.chromium.launch(
                executable_path=executable, headless=True, args=BROWSER_ARGS + fake_microphone
            )
            page = chromium.new_page()
            page.goto(f"http://127.0.0.1:{port}")
            sync_api.expect(page.locator("#voice")).to_be_visible()
            page.click("#record")
            sync_api.expect(page.locator("#record")).to_have_text("■ stop")
            # 3.5 s of the microphone recorded (14 quarter seconds, counted by the page), however
            # long that takes in wall time; then whatever hearing takes on a loaded machine
            page.wait_for_function(
                "Number(document.querySelector('#record').dataset.recorded) >= 14", timeout=PATIENCE
            )
            page.click("#record")
            page.wait_for_function(
                "['heard', 'failed'].includes(document.querySelector('#record').dataset.state)",
                timeout=PATIENCE,
            )
            assert page.get_attribute("#record", "data-state") == "heard", page.inner_text("#reply")
            heard = page.inner_text("#heard")
            assert heard.startswith("heard:"), heard
            assert "dairy" in heard, heard
            assert "dairy" in page.inner_text("#reply")
            chromium.close()
    finally:
        running.should_exit = True
        thread.join(timeout=10)


def test_without_the_voice_extra_listening_says_what_to_install(model_dir, tmp_path, monkeypatch):  # noqa: F811
    import sys

    monkeypatch.setitem(sys.modules, "pocketsphinx", None)  # as if it were not installed
    from tmo.voice.listen import ListenError, Recognizer

    with pytest.raises(ListenError, match=r"pip install 'tmo\[voice\]'"):
        Recognizer([("forget the last rule", 1.0)])
    (tmp_path / "a.wav").write_bytes(_wav(np.zeros(1600, np.int16), rate=16000))
    result = CliRunner().invoke(
        app, ["session", "--model", str(model_dir), "--listen", str(tmp_path / "a.wav")]
    )
    assert result.exit_code == 2 and "tmo[voice]" in result.output
    typed = CliRunner().invoke(app, ["session", "--model", str(model_dir), "--script", "/dev/null"])
    assert typed.exit_code == 0, typed.output  # everything else works without it

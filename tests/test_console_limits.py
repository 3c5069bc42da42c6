"""The console's limits: a recording's header is checked before any work, uploads are bounded
per client and in all, a spoken reply is capped, the Origin and Host checks are exact, slow and
silent connections are closed — and no WAV, however made, moves the robot or gets a 500."""

import importlib.util
import io
import shutil
import socket
import struct
import threading
import time
import wave

import httpx
import numpy as np
import pytest
import uvicorn
from fastapi.testclient import TestClient
from hypothesis import given
from hypothesis import strategies as st

from test_wav import wav
from tmo.console.app import create_app
from tmo.console.limits import MAX_UPLOADS
from tmo.console.serving import uvicorn_settings
from tmo.voice.listen import Heard
from tmo.voice.speak import MAX_SPOKEN, SPOKEN_REST, spoken_text

BASE = "http://127.0.0.1:8765"
WAV = {"content-type": "audio/wav"}
needs_recognizer = pytest.mark.skipif(
    importlib.util.find_spec("pocketsphinx") is None, reason="needs pocketsphinx (the voice extra)"
)


@pytest.fixture(scope="module")
def new_session():
    from tmo.session.session import Session
    from tmo.tasks import load_task

    task = load_task("tmo.examples.taxi:task")
    policy = task.load_policy(None)
    return lambda: Session(task, policy, seed=2)


def recording(samples, rate=16000):
    buffer = io.BytesIO()
    with wave.open(buffer, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(rate)
        w.writeframes(np.asarray(samples, dtype=np.int16).tobytes())
    return buffer.getvalue()


class Untouched:
    """Stands in for the recognizer's process: fails the test if anything reaches it."""

    def __init__(self, *_args, **_kwargs):
        raise AssertionError("a recording reached the recognizer")


LIES = {
    "a sample rate of 0": (wav(rate=0), "sampled at 0 Hz"),
    "a sample rate of 4,294,967,295": (wav(rate=4_294_967_295), "sampled at 4294967295 Hz"),
    "a 3 KB file claiming a million samples a second": (wav(b"\0" * 3000, rate=1_000_000), "8000 to 48000"),
    "three channels": (wav(channels=3), "3 channels"),
    "32-bit samples": (wav(bits=32), "32-bit samples"),
    "more data than it holds": (wav(data_size=900_000), "says 900000 bytes of audio, 3200 follow"),
    "a minute of audio": (wav(b"\0\0" * 8000 * 60, rate=8000), "60 s long; one utterance is at most 30 s"),
    "float samples": (wav(tag=3), "not PCM audio (format 3)"),
    "no WAV at all": (b"RIFF not a wav", "not a PCM WAV"),
}


def test_a_lying_header_is_refused_with_why_before_any_work(new_session, monkeypatch):
    monkeypatch.setattr("tmo.voice.hearing.HearingProcess", Untouched)
    client = TestClient(create_app(new_session, voice=True), base_url=BASE)
    before = client.get("/api/state").json()
    for name, (body, says) in LIES.items():
        answer = client.post("/api/listen", content=body, headers=WAV)
        assert answer.status_code == 422, (name, answer.text)
        assert says in answer.json()["detail"] and len(answer.text) < 300, (name, answer.text)
    after = client.get("/api/state").json()
    assert after["history"] == before["history"] == [] and after["rules"] == []


def test_the_origin_must_be_this_very_server_scheme_host_and_port(new_session):
    client = TestClient(create_app(new_session), base_url=BASE)
    for origin in (
        "https://127.0.0.1:8765",  # another scheme
        "http://127.0.0.1:8766",  # another port
        "http://127.0.0.1",  # port 80
        "http://localhost:8765",  # another name for the same address is another origin
        "null",
        "http://127.0.0.1:8765/path",
        "http://user@127.0.0.1:8765",
        "http://127.0.0.1:notaport",
        "http://127.0.0.1:8765.evil.example",
    ):
        answer = client.post("/api/step", json={}, headers={"origin": origin})
        assert answer.status_code == 403, origin
    two = client.post("/api/step", json={}, headers=[("origin", BASE), ("origin", "http://evil.example")])
    assert two.status_code == 403
    assert client.get("/api/state").json()["history"] == []
    assert client.post("/api/step", json={}, headers={"origin": BASE}).status_code == 200
    assert client.post("/api/step", json={}, headers={"origin": "HTTP://127.0.0.1:8765"}).status_code == 200
    named = {"host": "localhost:8765", "origin": "http://localhost:8765"}
    assert client.post("/api/step", json={}, headers=named).status_code == 200
    assert (
        client.post("/api/step", json={}).status_code == 200
    )  # no Origin: not a browser's cross-site request


def test_a_host_header_with_more_than_one_value_is_refused(new_session):
    client = TestClient(create_app(new_session), base_url=BASE)
    for host in (
        "127.0.0.1:8765, other.example",
        "127.0.0.1:8765 other",
        "127.0.0.1:8765,",
        "",
        "127.0.0.1:",
    ):
        answer = client.get("/api/state", headers={"host": host})
        assert answer.status_code == 400 and "one host" in answer.json()["detail"], host
    twice = client.get("/api/state", headers=[("host", "127.0.0.1:8765"), ("host", "evil.example")])
    assert twice.status_code == 400
    assert client.get("/api/state", headers={"host": "127.0.0.1:99999"}).status_code == 421
    assert client.get("/api/state", headers={"host": "[::1]:8765"}).status_code == 200
    assert client.get("/api/state", headers={"host": "LOCALHOST:8765"}).status_code == 200


def test_a_body_without_a_length_is_refused_and_a_recording_without_one_is_counted(new_session):
    client = TestClient(create_app(new_session, voice=True), base_url=BASE)

    def chunks(total):
        for _ in range(total // 65536):
            yield b"\0" * 65536

    unsized = client.post(
        "/api/directive", content=chunks(65536 * 4), headers={"content-type": "application/json"}
    )
    assert unsized.status_code == 411
    huge = client.post("/api/listen", content=chunks(65536 * 20), headers=WAV)
    assert huge.status_code == 413 and "1048576 bytes" in huge.json()["detail"]


def test_what_is_spoken_at_once_is_capped_at_a_word():
    long = "I will not go north, " * 120  # 2,520 characters
    text = spoken_text({"reply": long})
    assert len(text) <= MAX_SPOKEN and text.endswith(SPOKEN_REST)
    assert long.startswith(text[: -len(SPOKEN_REST)])  # cut at a word, nothing changed before it
    assert spoken_text({"reply": "OK. I never go north."}) == "OK. I never go north."
    say = {"action": "(x, say)", "robot_says": "Please pour the milk into the pan."}
    assert spoken_text({"actions": [say], "reply": ""}) == "Please pour the milk into the pan."


@pytest.mark.skipif(shutil.which("espeak-ng") is None, reason="needs espeak-ng")
def test_a_long_reply_is_spoken_capped(new_session):
    session = new_session()
    client = TestClient(create_app(lambda: session, voice=True), base_url=BASE)
    for region in ("the top row", "the bottom row", "the left column", "the right column") * 3:
        client.post("/api/directive", json={"text": f"stay out of {region}"})
    listed = client.post("/api/directive", json={"text": "what are the rules"}).json()
    assert len(listed["event"]["reply"]) > MAX_SPOKEN
    spoken = client.get(f"/api/speech/{listed['index']}")
    assert spoken.status_code == 200
    with wave.open(io.BytesIO(spoken.content)) as w:
        seconds = w.getnframes() / w.getframerate()
    assert seconds < 40  # 400 characters at 150 words a minute; the whole list would take minutes


def serve(app, **settings):
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    config = uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning", **settings)
    server = uvicorn.Server(config)
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 30
    while not server.started and time.monotonic() < deadline:
        time.sleep(0.02)
    assert server.started
    return port, server, thread


@pytest.fixture
def held(monkeypatch):
    """A recognizer that holds each recording until the test lets it go."""
    entered, release = threading.Semaphore(0), threading.Event()

    class Held:
        def __init__(self, *_args, **_kwargs):
            pass

        def hear(self, _audio):
            entered.release()
            assert release.wait(timeout=60)
            return Heard("", 0.0, 1.0, speech=False, why="silence")

    monkeypatch.setattr("tmo.voice.hearing.HearingProcess", Held)
    yield entered, release
    release.set()


def test_uploads_are_one_per_client_and_bounded_in_all_and_the_state_stays_served(new_session, held):
    entered, release = held
    port, server, thread = serve(create_app(new_session, voice=True), **uvicorn_settings())
    url = f"http://127.0.0.1:{port}"
    speech_like = recording(np.zeros(16000, np.int16))

    def client(n):  # a client of its own address: 127.0.0.n
        return httpx.Client(transport=httpx.HTTPTransport(local_address=f"127.0.0.{n}"), timeout=60)

    answers = {}

    def upload(n):
        with client(n) as c:
            answers[n] = c.post(f"{url}/api/listen", content=speech_like, headers=WAV)

    try:
        first = threading.Thread(target=upload, args=(1,))
        first.start()
        assert entered.acquire(timeout=30)  # the first recording is being heard
        with client(1) as same:
            again = same.post(f"{url}/api/listen", content=speech_like, headers=WAV)
            assert again.status_code == 429 and "one recording at a time" in again.json()["detail"]
            assert again.headers["retry-after"] == "2"
            assert same.get(f"{url}/api/state").status_code == 200  # served while a recording is heard
        others = [threading.Thread(target=upload, args=(n,)) for n in range(2, MAX_UPLOADS + 1)]
        for other in others:
            other.start()
        for _ in others:
            assert entered.acquire(timeout=30)
        with client(MAX_UPLOADS + 1) as late:
            full = late.post(f"{url}/api/listen", content=speech_like, headers=WAV)
            assert full.status_code == 429 and f"{MAX_UPLOADS} recordings in hand" in full.json()["detail"]
            assert late.get(f"{url}/api/state").status_code == 200
        release.set()
        for t in (first, *others):
            t.join(timeout=30)
        assert sorted(answers) == list(range(1, MAX_UPLOADS + 1))
        assert all(a.status_code == 200 for a in answers.values())
        assert {a.json()["event"]["understood"]["kind"] for a in answers.values()} == {"no_speech"}
        with client(1) as same:  # its slot is free again
            assert same.post(f"{url}/api/listen", content=speech_like, headers=WAV).status_code == 200
    finally:
        server.should_exit = True
        thread.join(timeout=10)


def closed_by_server(sock, deadline):
    """Whether the server closes `sock` before `deadline` (time.monotonic)."""
    while time.monotonic() < deadline:
        sock.settimeout(max(0.05, deadline - time.monotonic()))
        try:
            data = sock.recv(4096)
        except TimeoutError:
            return False
        except ConnectionResetError:
            return True
        if data == b"":
            return True
    return False


def test_silent_and_slow_connections_are_closed(new_session):
    port, server, thread = serve(
        create_app(new_session, voice=True), **uvicorn_settings(request_timeout=1.0, keep_alive=1)
    )
    held = []
    try:
        for i in range(60):
            sock = socket.create_connection(("127.0.0.1", port))
            if i % 3 == 1:  # headers begun, never finished
                sock.sendall(b"GET /api/state HTTP/1.1\r\nHost: 127.0.0.1\r\n")
            elif i % 3 == 2:  # a recording begun, never finished
                sock.sendall(
                    b"POST /api/listen HTTP/1.1\r\nHost: 127.0.0.1\r\ncontent-type: audio/wav\r\n"
                    b"content-length: 100000\r\n\r\nRIFF"
                )
            held.append(sock)
        answered = socket.create_connection(("127.0.0.1", port))  # one request answered, then idle
        answered.sendall(b"GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")
        held.append(answered)
        deadline = time.monotonic() + 20
        still_open = [i for i, sock in enumerate(held) if not closed_by_server(sock, deadline)]
        assert still_open == []
        assert httpx.get(f"http://127.0.0.1:{port}/api/health").json() == {"status": "ok"}
    finally:
        for sock in held:
            sock.close()
        server.should_exit = True
        thread.join(timeout=10)


def header_lie(base: bytes, field: str, value: int) -> bytes:
    """`base` (a 44-byte-header WAV) with one header field set to `value`."""
    offsets = {"riff": (4, "<I"), "tag": (20, "<H"), "channels": (22, "<H"), "rate": (24, "<I")}
    offsets |= {"byte_rate": (28, "<I"), "align": (32, "<H"), "bits": (34, "<H"), "data": (40, "<I")}
    at, kind = offsets[field]
    limit = 2 ** (8 * struct.calcsize(kind)) - 1
    return base[:at] + struct.pack(kind, value % (limit + 1)) + base[at + struct.calcsize(kind) :]


def sound(kind: str, seconds: float, level: float, frequency: float, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    n = int(16000 * seconds)
    t = np.arange(n) / 16000
    if kind == "silence":
        x = np.zeros(n)
    elif kind == "noise":
        x = rng.normal(0, 1, n)
    else:
        x = np.sin(2 * np.pi * frequency * t) + 0.5 * np.sin(2 * np.pi * 2.01 * frequency * t)
    peak = np.max(np.abs(x)) if n and np.max(np.abs(x)) > 0 else 1.0
    return np.clip(np.round(x / peak * level), -32768, 32767).astype(np.int16)


sounds = st.builds(
    sound,
    st.sampled_from(["silence", "noise", "tone"]),
    st.floats(0.0, 3.0),
    st.floats(0, 32767),
    st.floats(50, 7500),
    st.integers(0, 2**16),
)
recordings = st.one_of(
    sounds.map(recording),
    st.tuples(sounds, st.sampled_from([8000, 11025, 22050, 44100, 48000])).map(lambda s: recording(*s)),
    st.tuples(
        sounds.map(recording),
        st.sampled_from(["riff", "tag", "channels", "rate", "byte_rate", "align", "bits", "data"]),
        st.integers(0, 2**32 - 1),
    ).map(lambda lie: header_lie(*lie)),
    st.tuples(sounds.map(recording), st.integers(0, 200)).map(lambda cut: cut[0][: cut[1]]),
    st.tuples(sounds.map(recording), st.floats(0.0, 1.0)).map(
        lambda cut: cut[0][: int(len(cut[0]) * cut[1])]
    ),
    st.binary(max_size=300).map(lambda junk: b"RIFF" + junk),
)


@pytest.fixture(scope="module")
def fuzzed(new_session):
    """A console with voice on and one rule in force, and the state it starts from."""
    session = new_session()
    client = TestClient(create_app(lambda: session, voice=True), base_url=BASE)
    rule = client.post("/api/directive", json={"text": "don't go north"}).json()["state"]["rules"]
    assert len(rule) == 1
    return client, rule


@needs_recognizer
@given(recordings)
def test_no_wav_of_silence_noise_tones_or_lies_moves_the_robot_or_gets_a_500(fuzzed, body):
    client, rule = fuzzed
    answer = client.post("/api/listen", content=body, headers=WAV)
    # 503 only as the console's bound on a recognizer that a loaded machine made slow
    slow = answer.status_code == 503 and answer.json()["detail"].startswith("the recognizer took more than")
    assert answer.status_code in (200, 413, 422) or slow, answer.text
    if answer.status_code != 200:
        detail = answer.json()["detail"]
        assert detail and len(detail) < 200, detail  # a clear message, never an echo of the upload
    else:
        event = answer.json()["event"]
        assert event["understood"]["kind"] in ("no_speech", "not_heard"), event
        assert event["heard"]["confidence"] == 0.0 and event["input"] == ""
    state = client.get("/api/state").json()
    assert state["rules"] == rule and state["history"] == []  # no rule, removal or step came from it

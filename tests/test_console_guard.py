"""The console's guard (tmo.console.guard) at its edges, request by request: the Origin must be
this server's scheme, host and port; bodies are bounded at exactly their limits, by the header and,
for a recording sent without one, as it streams in."""

import pytest
from fastapi.testclient import TestClient
from starlette.requests import Request

from tmo.console.app import create_app
from tmo.console.guard import MAX_AUDIO, MAX_BODY, refusal, same_origin

ALLOWED = {"127.0.0.1", "localhost", "::1"}


def request(method="POST", path="/api/step", scheme="http", **headers):
    raw = [(k.replace("_", "-").encode(), v.encode()) for k, v in headers.items()]
    return Request({"type": "http", "method": method, "path": path, "scheme": scheme, "headers": raw,
                    "query_string": b"", "server": ("127.0.0.1", 8765)})  # fmt: skip


def post(origin=None, length="2", kind="application/json", path="/api/step", host="127.0.0.1:8765"):
    headers = {"host": host, "content_type": kind}
    if length is not None:
        headers["content_length"] = length
    if origin is not None:
        headers["origin"] = origin
    return refusal(request(path=path, **headers), ALLOWED)


@pytest.mark.parametrize(
    ("origin", "same"),
    [
        ("http://127.0.0.1:8765", True),
        ("HTTP://127.0.0.1:8765", True),
        ("https://127.0.0.1:8765", False),  # the same host and port, another scheme
        ("http://127.0.0.1:8766", False),  # the same host, another port
        ("http://127.0.0.1", False),  # port 80
        ("http://localhost:8765", False),  # another name for the same address
        ("http://127.0.0.1:8765/", False),
        ("http://127.0.0.1:8765?x", False),
        ("http://127.0.0.1:8765#x", False),
        ("http://u@127.0.0.1:8765", False),
        ("http://127.0.0.1:99999", False),
        ("null", False),
    ],
)
def test_an_origin_is_this_server_only_with_its_scheme_host_and_port(origin, same):
    assert same_origin(origin, "http", "127.0.0.1", 8765) is same
    assert (post(origin) is None) is same
    if not same:
        assert post(origin) == (403, "requests from other sites are refused")


def test_an_omitted_port_is_the_schemes_default():
    assert same_origin("http://localhost", "http", "localhost", 80)
    assert same_origin("https://localhost", "https", "localhost", 443)
    assert not same_origin("https://localhost", "https", "localhost", 80)
    assert post("http://localhost", host="localhost") is None
    assert post("http://localhost:80", host="localhost") is None
    assert post("http://localhost:8080", host="localhost")[0] == 403


def test_a_read_needs_no_origin_check_but_the_host_is_always_checked():
    assert refusal(request("GET", host="127.0.0.1:8765", origin="http://evil.example"), ALLOWED) is None
    assert refusal(request("GET", host="evil.example:8765"), ALLOWED)[0] == 421
    assert refusal(request("GET", host="127.0.0.1:65535"), ALLOWED) is None
    assert refusal(request("GET", host="127.0.0.1:65536"), ALLOWED)[0] == 421
    assert refusal(request("GET"), ALLOWED)[0] == 400


def test_bodies_are_bounded_at_exactly_their_limits():
    assert post(length=str(MAX_BODY)) is None
    assert post(length=str(MAX_BODY + 1)) == (413, f"the request body is larger than {MAX_BODY} bytes")
    assert post(length="-1")[0] == 413 and post(length="1e3")[0] == 413
    assert post(length=None) == (411, "send the body with its length (content-length)")
    audio = {"path": "/api/listen", "kind": "audio/wav"}
    assert post(length=str(MAX_AUDIO), **audio) is None
    assert post(length=str(MAX_AUDIO + 1), **audio)[0] == 413
    assert post(length=None, **audio) is None  # counted as it streams in (below)
    assert post(kind="text/plain")[0] == 415 and post(kind="application/json", path="/api/listen")[0] == 415
    assert post(kind="audio/x-wav; codecs=1", path="/api/listen") is None
    assert refusal(request("DELETE", path="/api/rules/1", host="127.0.0.1:8765"), ALLOWED) is None


@pytest.fixture(scope="module")
def voice_client():
    from tmo.session.session import Session
    from tmo.tasks import load_task

    task = load_task("tmo.examples.taxi:task")
    policy = task.load_policy(None)
    return TestClient(
        create_app(lambda: Session(task, policy, seed=2), voice=True), base_url="http://127.0.0.1:8765"
    )


def chunks(total, size=65536):
    while total > 0:
        yield b"\0" * min(size, total)
        total -= size


def test_a_recording_without_a_length_is_cut_off_one_byte_past_its_limit(voice_client):
    wav = {"content-type": "audio/wav"}
    over = voice_client.post("/api/listen", content=chunks(MAX_AUDIO + 1), headers=wav)
    assert over.status_code == 413 and f"larger than {MAX_AUDIO} bytes" in over.json()["detail"]
    at = voice_client.post("/api/listen", content=chunks(MAX_AUDIO), headers=wav)
    assert at.status_code == 422  # taken whole, then refused as no WAV: its header is read first
    assert voice_client.get("/api/state").json()["history"] == []


def test_slots_are_one_per_client_and_bounded_in_all_and_given_back_however_the_work_ends():
    from fastapi import HTTPException

    from tmo.console.limits import RETRY_AFTER, Slots

    slots = Slots("recording", total=2)
    with slots.taken("a"):
        assert slots.busy == {"a": 1}
        with pytest.raises(HTTPException) as same, slots.taken("a"):
            pass
        assert same.value.status_code == 429 and same.value.headers == {"Retry-After": RETRY_AFTER}
        assert same.value.detail == "one recording at a time from each client: the last one is still in hand"
        with slots.taken("b"):
            assert slots.busy == {"a": 1, "b": 1}
            with pytest.raises(HTTPException) as full, slots.taken("c"):
                pass
            assert full.value.status_code == 429 and full.value.headers == {"Retry-After": "2"}
            assert full.value.detail == "the console has 2 recordings in hand already; try again in a moment"
        assert slots.busy == {"a": 1}
    assert slots.busy == {}
    with pytest.raises(RuntimeError), slots.taken("a"):
        raise RuntimeError("the work failed")
    assert slots.busy == {}  # given back all the same
    two = Slots("reply", total=3, per_client=2)
    with two.taken("a"), two.taken("a"):
        assert two.busy == {"a": 2}
        with pytest.raises(HTTPException, match="429"), two.taken("a"):
            pass
        with two.taken("b"):
            assert sum(two.busy.values()) == 3
    assert two.busy == {}


def test_each_refusal_says_why():
    assert refusal(request("GET"), ALLOWED) == (400, "the Host header must name one host (and port), once")
    assert refusal(request("GET", host="evil.example"), ALLOWED) == (
        421,
        "this console answers only to its own address",
    )
    assert post(kind="application/json", path="/api/listen") == (
        415,
        "send a WAV recording (content-type: audio/wav)",
    )
    assert post(kind="text/plain") == (415, "send JSON (content-type: application/json)")

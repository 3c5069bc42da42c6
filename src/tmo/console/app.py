"""`tmo console`: a local web app over the same Session as `tmo session`.

One session is shared by every tab (so two tabs see the same world), and every request that
reads or changes it runs on one worker thread, in turn: the session never sees two requests at
once, and the Prolog backend keeps one engine (an engine per server thread would hold ~3 MB each).
Bodies are validated; a directive is at most 500 characters.

What a foreign page or host cannot do (docs/console.md): every request must name this server in
its Host header (loopback names, or the address it was bound to: DNS rebinding fails); a request
that changes anything must be JSON and, if it says where it comes from (Origin), come from this
very server (a foreign page's form or fetch fails); no page may frame the console; bodies over
16 KiB are refused; a 4xx answer is a short message, never an echo of what was sent.

With voice on (`tmo console --voice`; the voice extra), the page has a record button: the browser
records with MediaRecorder, turns the recording into a 16 kHz WAV and posts it to /api/listen
(audio/wav, at most 1 MiB — also never a simple cross-site request), where the session's
recognizer hears it as `tmo session --listen` does. A switch speaks each reply: /api/speech/N is
espeak-ng's WAV of what event N says (only the session's own words, never the request's).
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from importlib.resources import files
from typing import Any
from urllib.parse import urlsplit

from fastapi import FastAPI, HTTPException, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import HTMLResponse, JSONResponse, Response
from pydantic import BaseModel, Field

from tmo.language.normalize import MAX_DIRECTIVE_LENGTH
from tmo.session.session import rule_timeline


class Directive(BaseModel):
    text: str = Field(min_length=1, max_length=MAX_DIRECTIVE_LENGTH)


class Run(BaseModel):
    steps: int = Field(default=60, ge=1, le=200)


LOOPBACK = ("127.0.0.1", "localhost", "::1")
MAX_BODY = 16 * 1024
MAX_AUDIO = 1024 * 1024  # 30 s of 16 kHz 16-bit speech
WAV_TYPES = ("audio/wav", "audio/wave", "audio/x-wav")
CHANGING = ("POST", "PUT", "PATCH", "DELETE")


def create_app(new_session: Callable[[], Any], hosts: tuple[str, ...] = (), voice: bool = False) -> FastAPI:
    """`hosts`: names the server answers to beyond the loopback ones (the address it is bound to);
    `voice`: the record button and spoken replies (the recognizer is built on first use)."""
    app = FastAPI(title="tmo console", docs_url="/api/docs", openapi_url="/api/openapi.json")
    allowed = {h.strip("[]").lower() for h in (*LOOPBACK, *hosts)}

    @app.middleware("http")
    async def guard(request: Request, call_next):
        refusal = _refusal(request, allowed)
        response = (
            JSONResponse({"detail": refusal[1]}, status_code=refusal[0])
            if refusal
            else await call_next(request)
        )
        response.headers["X-Frame-Options"] = "DENY"
        response.headers["Content-Security-Policy"] = "frame-ancestors 'none'"
        response.headers["X-Content-Type-Options"] = "nosniff"
        return response

    @app.exception_handler(RequestValidationError)
    async def invalid(_request: Request, error: RequestValidationError) -> JSONResponse:
        first = error.errors()[0] if error.errors() else {}
        where = ".".join(str(part) for part in first.get("loc", ()) if part != "body") or "the body"
        message = str(first.get("msg", "invalid"))[:120]
        return JSONResponse({"detail": f"{where}: {message}"}, status_code=422)  # never the input itself

    worker = ThreadPoolExecutor(max_workers=1, thread_name_prefix="tmo-session")

    async def serial(work: Callable[[], Any]) -> Any:
        return await asyncio.get_running_loop().run_in_executor(worker, work)

    holder: dict[str, Any] = {"session": new_session(), "replies": [], "recognizer": None}

    def view() -> dict[str, Any]:
        session = holder["session"]
        actions = [a for e in session.events for a in e.get("actions", [])]
        return {
            **world(session),
            "finished": session.finished,
            "rules": session.rules(),
            "decision": [] if session.finished else session.decision_view(),
            "history": [
                {
                    "step": a["step"],
                    "action": a["action"],
                    "judgement": a.get("judgement", ""),
                    "says": a["robot_says"],
                }
                for a in actions
            ],
            "timeline": rule_timeline(session.events, session.rule_log),
            "replies": holder["replies"][-8:],
            "voice": voice,
        }

    def act(line: str, confidence: float | None = None) -> dict[str, Any]:
        session = holder["session"]
        event = session.handle(line, confidence)
        reply = event.get("reply") or ""
        if reply:
            holder["replies"].append({"input": line, "reply": reply})
        return {"event": event, "index": len(session.events) - 1, "state": view()}

    def hear(audio: bytes) -> dict[str, Any]:
        from tmo.voice import listen

        if holder["recognizer"] is None:
            holder["recognizer"] = listen.Recognizer.for_interpreter(holder["session"].interpreter)
        try:
            heard = holder["recognizer"].transcribe_wav(audio)
        except listen.ListenError as error:
            raise HTTPException(422, str(error)) from None
        if not heard.text:
            return {"event": listen.hear(holder["session"], heard), "index": None, "state": view()}
        return act(heard.text, heard.confidence)

    def speech(index: int) -> bytes:
        from tmo.voice.speak import SpeechError, spoken_wav

        events = holder["session"].events
        if not 0 <= index < len(events):
            raise HTTPException(404, f"there is no event {index}")
        try:
            return spoken_wav(events[index])
        except SpeechError as error:
            raise HTTPException(503, str(error)) from None

    @app.get("/", response_class=HTMLResponse)
    def page() -> str:
        return files("tmo.console").joinpath("static/index.html").read_text(encoding="utf-8")

    @app.get("/api/state")
    async def state() -> dict[str, Any]:
        return await serial(view)

    @app.post("/api/directive")
    async def directive(body: Directive) -> dict[str, Any]:
        if not body.text.strip():
            raise HTTPException(422, "the directive is empty")
        return await serial(lambda: act(body.text))

    @app.post("/api/step")
    async def step() -> dict[str, Any]:
        return await serial(lambda: act("step"))

    @app.post("/api/run")
    async def run(body: Run | None = None) -> dict[str, Any]:
        return await serial(lambda: act(f"run {(body or Run()).steps}"))

    def fresh() -> dict[str, Any]:
        holder["session"] = None  # the old session (and its knowledge base) goes before the new one comes
        holder["session"] = new_session()
        holder["replies"] = []
        return view()

    @app.post("/api/reset")
    async def reset() -> dict[str, Any]:
        return await serial(fresh)

    def revoke_rule(number: int) -> dict[str, Any]:
        if not any(g.number == number for g in holder["session"].groups):  # numbers are stable ids
            raise HTTPException(404, f"there is no rule {number}")
        return act(f"forget rule {number}")

    @app.delete("/api/rules/{number}")
    async def revoke(number: int) -> dict[str, Any]:
        return await serial(lambda: revoke_rule(number))

    @app.post("/api/listen")
    async def listen_to(request: Request) -> dict[str, Any]:
        if not voice:
            raise HTTPException(404, "voice is off; start the console with --voice")
        audio = bytearray()
        async for chunk in request.stream():  # a body without a length is bounded here too
            audio += chunk
            if len(audio) > MAX_AUDIO:
                raise HTTPException(413, f"the recording is larger than {MAX_AUDIO} bytes")
        return await serial(lambda: hear(bytes(audio)))

    @app.get("/api/speech/{index}")
    async def spoken(index: int) -> Response:
        if not voice:
            raise HTTPException(404, "voice is off; start the console with --voice")
        return Response(await serial(lambda: speech(index)), media_type="audio/wav")

    @app.get("/api/health")
    def health() -> dict[str, str]:
        return {"status": "ok"}

    return app


def world(session: Any) -> dict[str, Any]:
    """What the page shows of the task's world: a title, a heading and lines for the left panel, a
    status line and an example directive, and the fields the task's simulated person adds."""
    shown = session.shown()
    examples = session.lexicon.examples
    return {
        **shown,
        "heading": session.task.name.capitalize(),
        "placeholder": examples[0] if examples else "",
    }


def _refusal(request: Request, allowed: set[str]) -> tuple[int, str] | None:
    """Why a request is refused before it reaches the session, or None."""
    host = request.headers.get("host", "")
    name = urlsplit(f"//{host}").hostname or ""
    if name.lower() not in allowed:
        return 421, "this console answers only to its own address"
    if request.method not in CHANGING:
        return None
    origin = request.headers.get("origin")
    if origin is not None and urlsplit(origin).netloc.lower() != host.lower():
        return 403, "requests from other sites are refused"
    kind = (request.headers.get("content-type") or "").split(";")[0].strip().lower()
    recording = request.url.path == "/api/listen"
    if recording and kind not in WAV_TYPES:  # like JSON, never a type a foreign form can send
        return 415, "send a WAV recording (content-type: audio/wav)"
    if not recording and request.method != "DELETE" and kind != "application/json":
        return (
            415,
            "send JSON (content-type: application/json)",
        )  # a foreign DELETE needs a preflight we never grant
    length, limit = request.headers.get("content-length"), MAX_AUDIO if recording else MAX_BODY
    if length is not None and (not length.isdigit() or int(length) > limit):
        return 413, f"the request body is larger than {limit} bytes"
    return None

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

What a foreign page or host cannot do is checked in tmo.console.guard; how long a connection
may take to send its request, in tmo.console.serving.

With voice on (`tmo console --voice`; the voice extra), the page has a record button: the browser
records with MediaRecorder, turns the recording into a 16 kHz WAV and posts it to /api/listen
(audio/wav, at most 1 MiB — also never a simple cross-site request), where the session's
recognizer hears it as `tmo session --listen` does. The WAV's header is checked before anything
else is done with it (tmo.voice.wav: 8–48 kHz, 1–2 channels, 8/16-bit, at most 30 s, a data
length that matches); the recognizer runs in a process of its own (tmo.voice.hearing), so a
recording being heard holds up no other request; each client has at most one recording in hand
and the console at most MAX_UPLOADS (tmo.console.limits: a 429 beyond). A switch speaks each
reply: /api/speech/N is espeak-ng's WAV of what event N says (only the session's own words, never
the request's; at most tmo.voice.speak.MAX_SPOKEN characters of them).
"""

from __future__ import annotations

import asyncio
import json
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from importlib.resources import files
from typing import Any

import numpy as np
from fastapi import FastAPI, HTTPException, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import HTMLResponse, JSONResponse, Response, StreamingResponse
from pydantic import BaseModel, Field
from starlette.requests import ClientDisconnect

from tmo.console.guard import LOOPBACK, MAX_AUDIO, refusal
from tmo.console.limits import MAX_SPEAKING, MAX_UPLOADS, Slots
from tmo.language.normalize import MAX_DIRECTIVE_LENGTH
from tmo.session.session import rule_timeline

STREAM_TICK = 0.2  # seconds between looks at whether the state changed, for /api/stream
MAX_STREAMS = 16  # live views open at once (each a tab)


class Directive(BaseModel):
    text: str = Field(min_length=1, max_length=MAX_DIRECTIVE_LENGTH)


class Run(BaseModel):
    steps: int = Field(default=60, ge=1, le=200)


def create_app(new_session: Callable[[], Any], hosts: tuple[str, ...] = (), voice: bool = False) -> FastAPI:
    """`hosts`: names the server answers to beyond the loopback ones (the address it is bound to);
    `voice`: the record button and spoken replies (the recognizer is built on first use)."""
    app = FastAPI(title="tmo console", docs_url="/api/docs", openapi_url="/api/openapi.json")
    allowed = {h.strip("[]").lower() for h in (*LOOPBACK, *hosts)}

    @app.middleware("http")
    async def guard(request: Request, call_next):
        refused = refusal(request, allowed)
        response = (
            JSONResponse({"detail": refused[1]}, status_code=refused[0])
            if refused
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

    holder: dict[str, Any] = {"session": new_session(), "replies": [], "hearing": None, "version": 0}
    uploads, speaking = Slots("recording", MAX_UPLOADS), Slots("spoken reply", MAX_SPEAKING)
    streams = Slots("live view", MAX_STREAMS, per_client=MAX_STREAMS // 2)
    starting = asyncio.Lock()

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

    def act(line: str, confidence: float | None = None, opposite: str = "") -> dict[str, Any]:
        session = holder["session"]
        event = session.handle(line, confidence, opposite)
        holder["version"] += 1  # every open page hears of it (/api/stream)
        reply = event.get("reply") or ""
        if reply:
            holder["replies"].append({"input": line, "reply": reply})
        return {"event": event, "index": len(session.events) - 1, "state": view()}

    def answer(heard: Any) -> dict[str, Any]:
        from tmo.voice import listen

        if not heard.text:  # no words, or no speech: nothing reaches the session
            return {"event": listen.hear(holder["session"], heard), "index": None, "state": view()}
        heard = listen.agreed(heard, holder["session"].interpreter.interpret)
        return act(heard.text, heard.confidence, heard.opposite)

    async def hearing() -> Any:
        """The recognizer's process, made on first use from the session's sentences."""
        async with starting:
            if holder["hearing"] is None:
                from tmo.voice.hearing import HearingProcess
                from tmo.voice.listen import sources

                made = await serial(lambda: sources(holder["session"].interpreter))
                holder["hearing"] = HearingProcess(*made)
        return holder["hearing"]

    def spoken_text(index: int) -> str:
        from tmo.voice.speak import spoken_text

        events = holder["session"].events
        if not 0 <= index < len(events):
            raise HTTPException(404, f"there is no event {index}")
        return spoken_text(events[index])

    @app.get("/", response_class=HTMLResponse)
    def page() -> str:
        return files("tmo.console").joinpath("static/index.html").read_text(encoding="utf-8")

    @app.get("/api/state")
    async def state() -> dict[str, Any]:
        return await serial(view)

    @app.get("/api/stream")
    async def stream(request: Request) -> StreamingResponse:
        """Server-sent events: the state now, then again whenever an input changes it (from any
        tab); a comment every 15 s keeps the connection open through proxies."""

        slot = streams.taken(_client(request))  # a 429 beyond MAX_STREAMS open views
        slot.__enter__()

        async def changes():
            seen, quiet = -1, 0.0
            try:
                while not await request.is_disconnected():
                    if holder["version"] != seen:
                        seen = holder["version"]
                        yield f"data: {json.dumps(await serial(view))}\n\n"
                        quiet = 0.0
                        continue
                    await asyncio.sleep(STREAM_TICK)
                    quiet += STREAM_TICK
                    if quiet >= 15.0:
                        yield ": still here\n\n"
                        quiet = 0.0
            finally:  # the view closed (or the server stops): its slot is free again
                slot.__exit__(None, None, None)

        return StreamingResponse(
            changes(), media_type="text/event-stream", headers={"Cache-Control": "no-store"}
        )

    def picture() -> bytes:
        frame = picture_of(holder["session"])
        if frame is None:
            raise HTTPException(404, "this task's environment draws no picture (render_mode='rgb_array')")
        return png(frame)

    @app.get("/api/picture.png")
    async def picture_png() -> Response:
        return Response(await serial(picture), media_type="image/png", headers={"Cache-Control": "no-store"})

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
        holder["version"] += 1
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
        from tmo.voice.listen import ListenError
        from tmo.voice.wav import WavError, parse_header

        if not voice:
            raise HTTPException(404, "voice is off; start the console with --voice")
        with uploads.taken(_client(request)):
            audio = await _recording(request)
            try:
                parse_header(audio, "the recording")  # before any work is done with it
                heard = await asyncio.to_thread((await hearing()).hear, audio)
            except (WavError, ListenError) as error:
                from tmo.voice.hearing import HearingStopped

                raise HTTPException(503 if isinstance(error, HearingStopped) else 422, str(error)) from None
            return await serial(lambda: answer(heard))

    @app.get("/api/speech/{index}")
    async def spoken(index: int, request: Request) -> Response:
        from tmo.voice.speak import SpeechError, wav_of

        if not voice:
            raise HTTPException(404, "voice is off; start the console with --voice")
        with speaking.taken(_client(request)):
            text = await serial(lambda: spoken_text(index))
            try:
                return Response(await asyncio.to_thread(wav_of, text), media_type="audio/wav")
            except SpeechError as error:
                raise HTTPException(503, str(error)) from None

    @app.get("/api/health")
    def health() -> dict[str, str]:
        return {"status": "ok"}

    return app


def world(session: Any) -> dict[str, Any]:
    """What the page shows of the task's world: a title, a heading and lines for the left panel (a
    text grid stays a grid), a status line, an example directive, whether the env draws a
    picture, and the fields the task's simulated person adds."""
    shown = session.shown()
    examples = session.lexicon.examples
    return {
        **shown,
        "heading": session.task.name.capitalize(),
        "placeholder": examples[0] if examples else "",
        "picture": getattr(session.env, "render_mode", None) == "rgb_array",
        "steps": session.steps,
    }


def picture_of(session: Any) -> Any:
    """The env's own picture (an RGB array), if it draws one."""
    if getattr(session.env, "render_mode", None) != "rgb_array":
        return None
    frame = session.env.render()
    return None if frame is None else np.asarray(frame)


def png(frame: Any) -> bytes:
    """An (H, W, 3) or (H, W, 4) array of 0–255 (or 0–1 floats) as PNG bytes."""
    import io

    from matplotlib import image

    array = np.asarray(frame)
    if array.ndim != 3 or array.shape[2] not in (3, 4):
        raise HTTPException(500, f"the environment's picture is not an RGB image (shape {array.shape})")
    if array.dtype != np.uint8:
        array = np.clip(array * (255 if array.max(initial=0) <= 1 else 1), 0, 255).astype(np.uint8)
    out = io.BytesIO()
    image.imsave(out, array, format="png")
    return out.getvalue()


def _client(request: Request) -> str:
    return request.client.host if request.client else "unknown"


async def _recording(request: Request) -> bytes:
    """The request's body, at most MAX_AUDIO bytes, counted as it comes (a body without a
    length is bounded too); a client that hangs up mid-way gets nothing heard."""
    audio = bytearray()
    try:
        async for chunk in request.stream():
            audio += chunk
            if len(audio) > MAX_AUDIO:
                raise HTTPException(413, f"the recording is larger than {MAX_AUDIO} bytes")
    except ClientDisconnect:
        raise HTTPException(400, "the recording was not sent whole") from None
    return bytes(audio)

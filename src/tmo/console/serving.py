"""How uvicorn serves the console: what a connection may hold and for how long.

uvicorn closes a keep-alive connection that is idle after a response (`timeout_keep_alive`), but
not one that never sends a whole request: a connection opened and left silent, or one sending
its headers or body a byte at a time, was held for as long as the client liked (300 of them were
all still open after 11 s). GuardedH11 gives each request REQUEST_TIMEOUT seconds, from the
connection's opening or the previous response's end, to arrive whole — headers and body — and
closes the connection otherwise. A request's headers are at most MAX_HEADER_BYTES.

    uvicorn.run(app, host=host, port=port, log_level="warning", **uvicorn_settings())
"""

from __future__ import annotations

import asyncio
from typing import Any

import h11
from uvicorn.protocols.http.h11_impl import H11Protocol

REQUEST_TIMEOUT = 10.0  # seconds for a whole request to arrive (a 1 MiB recording at 100 KB/s)
KEEP_ALIVE = 5  # seconds an idle connection is kept after a response (uvicorn's default)
MAX_HEADER_BYTES = 16 * 1024


class GuardedH11(H11Protocol):
    """uvicorn's h11 protocol, closing a connection whose request has not arrived whole within
    `request_timeout` seconds."""

    request_timeout = REQUEST_TIMEOUT

    def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        self._deadline: asyncio.TimerHandle | None = None
        self._arm()

    def data_received(self, data: bytes) -> None:
        super().data_received(data)
        if self.conn.their_state in (h11.DONE, h11.MUST_CLOSE, h11.CLOSED, h11.ERROR):
            self._disarm()  # the request is all here: the answer may take as long as it takes

    def on_response_complete(self) -> None:
        super().on_response_complete()
        if not self.transport.is_closing():
            self._arm()  # the next request has as long as the first

    def connection_lost(self, exc: Exception | None) -> None:
        self._disarm()
        super().connection_lost(exc)

    def _arm(self) -> None:
        self._disarm()
        self._deadline = self.loop.call_later(self.request_timeout, self._too_slow)

    def _disarm(self) -> None:
        if getattr(self, "_deadline", None) is not None:
            self._deadline.cancel()
            self._deadline = None

    def _too_slow(self) -> None:
        self._deadline = None
        if not self.transport.is_closing() and self.conn.their_state not in (h11.DONE, h11.MUST_CLOSE):
            self.transport.close()  # an app waiting for the body is told the client went away


def guarded(request_timeout: float) -> type[GuardedH11]:
    """GuardedH11 with another time limit (the tests' short one)."""
    return type("GuardedH11", (GuardedH11,), {"request_timeout": request_timeout})


def uvicorn_settings(
    request_timeout: float = REQUEST_TIMEOUT, keep_alive: int = KEEP_ALIVE
) -> dict[str, Any]:
    """The keyword arguments of uvicorn.run / uvicorn.Config that serve the console."""
    return {
        "http": guarded(request_timeout) if request_timeout != REQUEST_TIMEOUT else GuardedH11,
        "ws": "none",  # the console has no websockets
        "timeout_keep_alive": keep_alive,
        "h11_max_incomplete_event_size": MAX_HEADER_BYTES,
    }

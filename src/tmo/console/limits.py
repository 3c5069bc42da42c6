"""How much work the console takes on at once, for the requests that cost the most (a recording
heard, a reply spoken): at most one in flight per client, and a bounded number in all; the rest
are refused with a 429 at once instead of queueing without end. A client is its address (the
one identity a client cannot choose on a connection it opened itself)."""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterator
from contextlib import contextmanager

from fastapi import HTTPException

MAX_UPLOADS = 4  # recordings in the console at once: one heard, the others waiting their turn
MAX_SPEAKING = 2  # replies being spoken at once
RETRY_AFTER = "2"  # seconds, in the 429's Retry-After


class Slots:
    """At most `per_client` in flight per client and `total` in all."""

    def __init__(self, what: str, total: int, per_client: int = 1):
        self.what, self.total, self.per_client = what, total, per_client
        self.busy: Counter[str] = Counter()

    @contextmanager
    def taken(self, client: str) -> Iterator[None]:
        """Hold a slot for `client` while the block runs; a 429 that says why when there is none.
        Used from the event loop only, so it needs no lock."""
        if self.busy[client] >= self.per_client:
            raise HTTPException(
                429,
                f"one {self.what} at a time from each client: the last one is still in hand",
                headers={"Retry-After": RETRY_AFTER},
            )
        if sum(self.busy.values()) >= self.total:
            raise HTTPException(
                429,
                f"the console has {self.total} {self.what}s in hand already; try again in a moment",
                headers={"Retry-After": RETRY_AFTER},
            )
        self.busy[client] += 1
        try:
            yield
        finally:
            self.busy[client] -= 1
            if not self.busy[client]:
                del self.busy[client]

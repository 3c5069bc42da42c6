"""What a request must be before the console's session sees it (docs/console.md, "Security
model"): one Host header naming this server, an Origin (when there is one) that is this very
server's — scheme, host and port — and, for a change, a body of the right type and size.
"""

from __future__ import annotations

import re
from urllib.parse import urlsplit

from starlette.requests import Request

LOOPBACK = ("127.0.0.1", "localhost", "::1")
MAX_BODY = 16 * 1024
MAX_AUDIO = 1024 * 1024  # 30 s of 16 kHz 16-bit speech
WAV_TYPES = ("audio/wav", "audio/wave", "audio/x-wav")
CHANGING = ("POST", "PUT", "PATCH", "DELETE")
DEFAULT_PORTS = {"http": 80, "https": 443}
# one host (a name, an IPv4 address or a bracketed IPv6 one) and an optional port: nothing else
HOST = re.compile(r"(?:[A-Za-z0-9._~-]+|\[[0-9A-Fa-f:.]+\])(?::[0-9]{1,5})?")


def refusal(request: Request, allowed: set[str]) -> tuple[int, str] | None:
    """(status, why) when a request is refused before it reaches the session; else None."""
    hosts = request.headers.getlist("host")
    if len(hosts) != 1 or not HOST.fullmatch(hosts[0]):
        return 400, "the Host header must name one host (and port), once"
    name, port = _host_and_port(hosts[0], request.url.scheme)
    if name not in allowed or port is None:
        return 421, "this console answers only to its own address"
    if request.method not in CHANGING:
        return None
    origin = request.headers.getlist("origin")
    if origin and (len(origin) > 1 or not same_origin(origin[0], request.url.scheme, name, port)):
        return 403, "requests from other sites are refused"
    kind = (request.headers.get("content-type") or "").split(";")[0].strip().lower()
    recording = request.url.path == "/api/listen"
    if recording and kind not in WAV_TYPES:  # like JSON, never a type a foreign form can send
        return 415, "send a WAV recording (content-type: audio/wav)"
    if not recording and request.method != "DELETE" and kind != "application/json":
        # a foreign DELETE needs a preflight we never grant
        return 415, "send JSON (content-type: application/json)"
    length, limit = request.headers.get("content-length"), MAX_AUDIO if recording else MAX_BODY
    if length is not None and (not length.isdigit() or int(length) > limit):
        return 413, f"the request body is larger than {limit} bytes"
    if length is None and not recording and request.method != "DELETE":
        return 411, "send the body with its length (content-length)"  # a recording's is counted as it comes
    return None


def same_origin(origin: str, scheme: str, name: str, port: int) -> bool:
    """Whether an Origin header names exactly this server: the same scheme, host and port (an
    omitted port is the scheme's default), and nothing else (no path, no user)."""
    parts = urlsplit(origin)
    if parts.path or parts.query or parts.fragment or "@" in parts.netloc or parts.scheme != scheme:
        return False
    try:
        theirs = parts.port or DEFAULT_PORTS.get(parts.scheme)
    except ValueError:  # a port that is no port
        return False
    return (parts.hostname or "") == name and theirs == port


def _host_and_port(host: str, scheme: str) -> tuple[str, int | None]:
    """The name (lower case, IPv6 without brackets) and port a Host header names; the port is
    None when it is no port (over 65535)."""
    parts = urlsplit(f"//{host}")
    try:
        port = parts.port or DEFAULT_PORTS.get(scheme)
    except ValueError:
        port = None
    return (parts.hostname or "").lower(), port

"""The session journal: append-only JSON lines, flushed and synced per event, so that after a
crash or a kill -9 the session can be resumed with every input given so far.

Line 1 is the header (what is needed to rebuild the session); every later line is one input, as
typed. Resuming rebuilds the session from the header and replays the inputs; the session is
deterministic, so it ends where it was. A last line cut off mid-write is the one input that was
being written when the process died, and is dropped.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from tmo.errors import TmoError

FORMAT = "tmo-session/1"


class JournalError(TmoError, ValueError):
    """A journal that cannot be resumed."""


class Journal:
    def __init__(self, path: str | Path, header: dict[str, Any]):
        self.path = Path(path)
        if self.path.exists() and self.path.stat().st_size > 0:
            raise JournalError(f"{self.path} exists; resume it with --resume, or choose another file")
        self._handle = open(self.path, "a", encoding="utf-8")  # noqa: SIM115 - open for the session's life
        self._write({"type": "header", "format": FORMAT, **header})

    @classmethod
    def reopen(cls, path: str | Path) -> tuple[Journal, dict[str, Any], list[str]]:
        """The journal, opened to append; its header; the inputs to replay."""
        header, inputs = read(path)
        journal = cls.__new__(cls)
        journal.path = Path(path)
        _drop_partial_line(journal.path)
        journal._handle = open(journal.path, "a", encoding="utf-8")  # noqa: SIM115
        return journal, header, inputs

    def record(self, text: str) -> None:
        self._write({"type": "input", "text": text})

    def _write(self, entry: dict[str, Any]) -> None:
        self._handle.write(json.dumps(entry, ensure_ascii=False) + "\n")
        self._handle.flush()
        os.fsync(self._handle.fileno())

    def close(self) -> None:
        self._handle.close()


def read(path: str | Path) -> tuple[dict[str, Any], list[str]]:
    path = Path(path)
    if not path.is_file():
        raise JournalError(f"no session journal at {path}")
    raw = path.read_text(encoding="utf-8")
    lines = raw.split("\n")
    complete = lines[:-1]  # everything before the last newline; what follows it was cut off
    if not complete:
        raise JournalError(f"{path} has no header: it is empty or was cut off before its first line")
    entries = []
    for number, line in enumerate(complete, 1):
        if not line.strip():
            continue
        try:
            entries.append(json.loads(line))
        except json.JSONDecodeError as error:
            raise JournalError(f"{path}, line {number}: not a journal entry ({error.msg})") from None
    header = entries[0]
    if header.get("type") != "header" or header.get("format") != FORMAT:
        raise JournalError(f"{path} is not a {FORMAT} journal")
    inputs = []
    for number, entry in enumerate(entries[1:], 2):
        if entry.get("type") != "input" or not isinstance(entry.get("text"), str):
            raise JournalError(f"{path}, line {number}: expected an input entry, got {entry!r}")
        inputs.append(entry["text"])
    return header, inputs


def _drop_partial_line(path: Path) -> None:
    data = path.read_bytes()
    if data and not data.endswith(b"\n"):
        path.write_bytes(data[: data.rfind(b"\n") + 1])

"""The session journal: append-only JSON lines, flushed and synced per event, so that after a
crash or a kill -9 the session can be resumed with every input given so far.

Line 1 is the header (what is needed to rebuild the session); every later line is one input, as
typed. Resuming rebuilds the session from the header and replays the inputs; the session is
deterministic, so it ends where it was.

What can go wrong, and what happens:
- the last line was cut off mid-write (the process died while writing it): it is the one input
  being written, and it is dropped — and the drop is reported, with what was cut off;
- the last line is complete but its newline never reached the disk: it is kept;
- any other line that is not a journal entry: the journal is refused, naming the line;
- the file is deleted or replaced while the session runs: the next write stops the session
  with a message naming the file, instead of writing on into a file nobody can find;
- the file cannot be written (read-only, immutable, disk full): an error naming the file.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tmo.errors import TmoError

FORMAT = "tmo-session/1"


class JournalError(TmoError, ValueError):
    """A journal that cannot be written or resumed."""


@dataclass(frozen=True)
class Contents:
    header: dict[str, Any]
    inputs: list[str]
    confidences: list[float | None]  # per input: the recognizer's confidence, None for typed text
    dropped: str | None  # a last line cut off mid-write, dropped on resume; None if there was none
    unterminated: bool  # the last entry is complete but lacks its newline
    # per input: what the recognizer also heard the other way round (tmo.voice.listen.agreed), or ""
    opposites: list[str] = field(default_factory=list)


class Journal:
    def __init__(self, path: str | Path, header: dict[str, Any]):
        self.path = Path(path)
        if self.path.exists() and self.path.stat().st_size > 0:
            raise JournalError(f"{self.path} exists; resume it with --resume, or choose another file")
        self._open()
        self._write({"type": "header", "format": FORMAT, **header})

    @classmethod
    def reopen(cls, path: str | Path) -> tuple[Journal, Contents]:
        """The journal, opened to append (its cut-off tail removed, a missing newline added), and
        what it holds."""
        contents = read(path)
        journal = cls.__new__(cls)
        journal.path = Path(path)
        try:
            if contents.dropped is not None:
                data = journal.path.read_bytes()
                with open(journal.path, "r+b") as handle:
                    handle.truncate(data.rfind(b"\n") + 1)
            journal._open()
            if contents.unterminated:
                journal._append("\n")
        except OSError as error:
            raise JournalError(_cannot_write(journal.path, error)) from None
        return journal, contents

    def record(self, text: str, confidence: float | None = None, opposite: str = "") -> None:
        """One input; `confidence` is the recognizer's, for words heard rather than typed, and
        `opposite` what it also heard the other way round."""
        entry: dict[str, Any] = {"type": "input", "text": text}
        if confidence is not None:
            entry["confidence"] = confidence
        if opposite:
            entry["opposite"] = opposite
        self._write(entry)

    def _open(self) -> None:
        try:
            self._handle = open(self.path, "a", encoding="utf-8")  # noqa: SIM115 - open for the session's life
            self._identity = _identity(os.fstat(self._handle.fileno()))
        except OSError as error:
            raise JournalError(_cannot_write(self.path, error)) from None

    def _write(self, entry: dict[str, Any]) -> None:
        self._append(json.dumps(entry, ensure_ascii=False) + "\n")

    def _append(self, line: str) -> None:
        self._check_still_there()
        try:
            self._handle.write(line)
            self._handle.flush()
            os.fsync(self._handle.fileno())
        except OSError as error:
            raise JournalError(_cannot_write(self.path, error)) from None

    def _check_still_there(self) -> None:
        """Writing on into a deleted or replaced file would lose every input from here on."""
        try:
            now = os.stat(self.path)
        except FileNotFoundError:
            raise JournalError(
                f"the journal {self.path} was deleted while the session ran; stopping, so that no "
                "input goes unrecorded"
            ) from None
        if _identity(now) != self._identity or os.fstat(self._handle.fileno()).st_nlink == 0:
            raise JournalError(
                f"the journal {self.path} was replaced by another file while the session ran; stopping, "
                "so that no input goes unrecorded"
            )

    def close(self) -> None:
        self._handle.close()


def read(path: str | Path) -> Contents:
    path = Path(path)
    if not path.is_file():
        raise JournalError(f"no session journal at {path}")
    try:
        raw = path.read_bytes().decode("utf-8")
    except OSError as error:
        raise JournalError(f"cannot read the journal {path}: {error.strerror}") from None
    except UnicodeDecodeError as error:
        line = path.read_bytes()[: error.start].count(b"\n") + 1
        raise JournalError(f"{path}, line {line}: not UTF-8 text, so not a journal entry") from None
    lines = raw.split("\n")
    complete, tail = lines[:-1], lines[-1]
    dropped, unterminated = None, False
    if tail.strip():
        if _entry_or_none(tail) is not None:  # complete, only its newline lost
            complete.append(tail)
            unterminated = True
        else:
            dropped = tail
    if not complete:
        raise JournalError(f"{path} has no header: it is empty or was cut off before its first line")
    entries = []
    for number, line in enumerate(complete, 1):
        if not line.strip():
            continue
        entry = _entry_or_none(line)
        if entry is None:
            raise JournalError(f"{path}, line {number}: not a journal entry (a JSON object per line)")
        entries.append((number, entry))
    _, header = entries[0]
    if header.get("type") != "header" or header.get("format") != FORMAT:
        raise JournalError(f"{path} is not a {FORMAT} journal")
    inputs, confidences, opposites = [], [], []
    for number, entry in entries[1:]:
        if entry.get("type") != "input" or not isinstance(entry.get("text"), str):
            raise JournalError(f"{path}, line {number}: expected an input entry, got {_short(entry)}")
        try:
            confidences.append(checked_confidence(entry.get("confidence")))
        except ValueError as error:
            raise JournalError(f"{path}, line {number}: {error}") from None
        opposite = entry.get("opposite", "")
        if not isinstance(opposite, str):
            raise JournalError(f"{path}, line {number}: an input's opposite is text, got {_short(opposite)}")
        inputs.append(entry["text"])
        opposites.append(opposite)
    return Contents(header, inputs, confidences, dropped, unterminated, opposites)


def checked_confidence(confidence: object) -> float | None:
    """A recognizer's confidence: a number from 0 to 1 (a bool is not one), or None."""
    if confidence is None:
        return None
    if (
        isinstance(confidence, bool)
        or not isinstance(confidence, int | float)
        or not 0.0 <= confidence <= 1.0
    ):
        raise ValueError(f"a confidence is a number from 0 to 1, got {_short(confidence)}")
    return float(confidence)


def _entry_or_none(line: str) -> dict[str, Any] | None:
    try:
        entry = json.loads(line)
    except (json.JSONDecodeError, RecursionError):
        return None
    return entry if isinstance(entry, dict) else None


def _short(entry: Any) -> str:
    text = json.dumps(entry, ensure_ascii=False)
    return text if len(text) <= 80 else text[:77] + "..."


def _identity(status: os.stat_result) -> tuple[int, int]:
    return status.st_dev, status.st_ino


def _cannot_write(path: Path, error: OSError) -> str:
    return f"cannot write the journal {path}: {error.strerror or error}"

"""A recognizer in a process of its own, for a server: pocketsphinx holds Python's global lock
while it decodes (a 20 s utterance held it for ~0.8 s at a time), so decoding in a thread of the
console would stall every other request. In its own process it stalls none, and if it dies
(a crash in the decoder) the server does not: the next recording starts a new one.

One recording at a time: `hear` sends the WAV's bytes and waits for what was heard; callers in
several threads take turns. The child reads the WAV (tmo.voice.listen.read_wav: the header
checked), checks it holds speech, and decodes it.
"""

from __future__ import annotations

import contextlib
import dataclasses
import multiprocessing
import threading
import weakref
from typing import Any

from tmo.voice.listen import Heard, ListenError

TIMEOUT = 60.0  # seconds to hear one recording (30 s of audio takes ~3 s) before the process is ended


class HearingStopped(ListenError):
    """The recognizer's process died or took too long; the next recording starts a new one."""


class HearingProcess:
    """`Recognizer(sentences, vocabulary, names)` in a child process, started on the first recording."""

    def __init__(
        self,
        sentences: list[tuple[str, float]],
        vocabulary: set[str],
        names: set[str] = frozenset(),
        timeout: float = TIMEOUT,
    ):
        self._sources = (list(sentences), sorted(vocabulary), sorted(names))
        self.timeout = timeout
        self._turn = threading.Lock()
        self._child: Any = None
        self._pipe: Any = None

    def hear(self, wav: bytes) -> Heard:
        """What is heard in a WAV file's bytes; ListenError if it cannot be read."""
        with self._turn:
            pipe = self._started()
            try:
                pipe.send_bytes(wav)
                if not pipe.poll(self.timeout):
                    self._stop()
                    raise HearingStopped(f"the recognizer took more than {self.timeout:.0f} s; try again")
                kind, value = pipe.recv()
            except (EOFError, OSError, BrokenPipeError):
                code = self._child.exitcode if self._child is not None else None
                self._stop()
                raise HearingStopped(f"the recognizer stopped (exit code {code}); try again") from None
        if kind == "heard":
            return Heard(**value)
        raise ListenError(value)

    def _started(self) -> Any:
        if self._child is None or not self._child.is_alive():
            self._stop()
            context = multiprocessing.get_context("spawn")
            ours, theirs = context.Pipe()
            self._child = context.Process(
                target=_serve, args=(theirs, *self._sources), name="tmo-hearing", daemon=True
            )
            self._child.start()
            theirs.close()
            self._pipe = ours
            weakref.finalize(self, _end, self._child, ours)
        return self._pipe

    def _stop(self) -> None:
        if self._child is not None:
            _end(self._child, self._pipe)
        self._child = self._pipe = None

    def close(self) -> None:
        with self._turn:
            self._stop()


def _end(child: Any, pipe: Any) -> None:
    with contextlib.suppress(OSError):
        pipe.close()
    if child.is_alive():
        child.terminate()
        child.join(timeout=5)


def _serve(pipe: Any, sentences: list[tuple[str, float]], vocabulary: list[str], names: list[str]) -> None:
    """The child: build the recognizer, then hear each WAV sent until the pipe closes."""
    from tmo.voice.listen import Recognizer

    try:
        recognizer: Recognizer | None = Recognizer(sentences, vocabulary, names)
        unavailable = ""
    except ListenError as error:  # no pocketsphinx, or nothing it can pronounce: said to every caller
        recognizer, unavailable = None, str(error)
    while True:
        try:
            wav = pipe.recv_bytes()
        except (EOFError, OSError):
            return  # the server closed its end, or died
        try:
            if recognizer is None:
                raise ListenError(unavailable)
            pipe.send(("heard", dataclasses.asdict(recognizer.transcribe_wav(wav))))
        except ListenError as error:
            pipe.send(("refused", str(error)))

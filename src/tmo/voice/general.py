"""A second recognizer with no grammar at all: Moonshine Tiny (English), a neural model trained
on general English speech, whose weights ship inside the `moonshine-voice` package (0.1.0; later
releases download them, which this machine's closed network does not allow). It runs offline.

It hears the words of ordinary English far better than pocketsphinx's 2015 acoustic model — on
voices and accents nobody tuned for — but knows nothing of the task: it writes "old meal" for
"oatmeal" and "serial" for "cereal" (tmo.voice.names puts the task's names back). pocketsphinx,
with the task's grammar, is the other ear: where the two read the same, the words are trusted
(tmo.voice.listen.agreed).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

MODEL = "tiny-en"


class GeneralEnglish:
    """Moonshine Tiny, loaded from the package's own files; `available` is False without them."""

    def __init__(self) -> None:
        self._transcriber: Any = None
        try:
            import moonshine_voice
            from moonshine_voice.utils import get_assets_path
        except (ImportError, OSError):  # not installed, or its native library cannot load
            return
        model = Path(get_assets_path()) / MODEL
        if not (model / "encoder_model.ort").exists():  # a release that downloads its model
            return
        try:
            self._transcriber = moonshine_voice.Transcriber(str(model), moonshine_voice.ModelArch.TINY)
        except moonshine_voice.MoonshineError as error:
            from tmo.voice.listen import ListenError

            raise ListenError(f"the general-English recognizer could not load {model}: {error}") from None

    @property
    def available(self) -> bool:
        return self._transcriber is not None

    def transcribe(self, pcm: np.ndarray, rate: int) -> str:
        """The words in 16-bit samples at `rate`, with the punctuation the model writes inside
        them — a comma or a full stop between clauses helps the reader — but not a last full stop
        ("" when the model is not available or hears nothing)."""
        if self._transcriber is None or not len(pcm):
            return ""
        audio = (np.asarray(pcm, dtype=np.float32) / 32768.0).tolist()
        transcript = self._transcriber.transcribe_without_streaming(audio, rate)
        text = " ".join(" ".join(line.text.split()) for line in transcript.lines if line.text.strip())
        return text.rstrip(".").rstrip()

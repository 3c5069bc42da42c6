"""Speech out: every `say` step and every reply of a session, spoken by espeak-ng — to the
speaker (`tmo session --speak`) or to WAV files beside the transcript (`--speak-to DIR`, with an
index `speech.json` of what each file says).

The text goes to espeak-ng on its standard input, never as an argument, so nothing a person
typed (a reply may quote them) can be read as an option; SSML is off (no `-m`). What is spoken
at once is at most MAX_SPOKEN characters (~25 s at 150 words a minute, a WAV of ~1 MB): a longer
text is cut at a word and ends with SPOKEN_REST (a 2,430-character reply had become a 9.3 MB WAV).
"""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path
from typing import Any

from tmo.errors import TmoError

VOICE = "en-us"
WORDS_PER_MINUTE = 150
MAX_SPOKEN = 400  # characters spoken at once
SPOKEN_REST = " … and more: the rest is on the screen."


class SpeechError(TmoError, RuntimeError):
    """espeak-ng is missing, or could not speak."""


def espeak() -> str:
    found = shutil.which("espeak-ng")
    if found is None:
        raise SpeechError("speaking needs espeak-ng (Debian: apt-get install espeak-ng)")
    return found


def say(text: str, wav: Path | None = None, voice: str = VOICE, rate: int = WORDS_PER_MINUTE) -> None:
    """Speak `text`: to the speaker, or into `wav`, in one of espeak-ng's voices, `rate` words a minute."""
    command = [espeak(), "-v", voice, "-s", str(rate), "--stdin"]
    if wav is not None:
        command += ["-w", str(wav)]
    done = subprocess.run(command, input=text.encode("utf-8"), capture_output=True, timeout=60)
    if done.returncode != 0:
        said = done.stderr.decode("utf-8", "replace").strip().splitlines()
        raise SpeechError(f"espeak-ng could not speak ({said[-1] if said else f'exit {done.returncode}'})")


def spoken_parts(event: dict[str, Any]) -> list[tuple[str, str]]:
    """What of a session event is spoken, in order: (kind, text) for each say step and the reply."""
    parts = [
        ("say", action["robot_says"])
        for action in event.get("actions", [])
        if str(action.get("action", "")).endswith(", say)")
    ]
    if event.get("reply"):
        parts.append(("reply", event["reply"]))
    return parts


class Voice:
    """Speaks each event as the session goes: to the speaker, or into numbered WAVs in `directory`."""

    def __init__(self, directory: Path | None = None):
        espeak()  # fail before the session starts, not at its first reply
        self.directory = directory
        self.index: list[dict[str, Any]] = []
        if directory is not None:
            directory.mkdir(parents=True, exist_ok=True)

    def __call__(self, event: dict[str, Any]) -> None:
        for kind, text in spoken_parts(event):
            text = capped(text)
            wav = None
            if self.directory is not None:
                wav = self.directory / f"{len(self.index) + 1:04d}-{kind}.wav"
                self.index.append({"file": wav.name, "kind": kind, "text": text, "input": event.get("input")})
            say(text, wav)
        if self.directory is not None:
            (self.directory / "speech.json").write_text(json.dumps(self.index, indent=1, ensure_ascii=False))


def capped(text: str, limit: int = MAX_SPOKEN) -> str:
    """`text`, or its first words up to `limit` characters and SPOKEN_REST."""
    if len(text) <= limit:
        return text
    cut = text[: limit - len(SPOKEN_REST)]
    words = cut.rsplit(None, 1)[0] if " " in cut.strip() else cut
    return words.rstrip(" ,;:.") + SPOKEN_REST


def spoken_text(event: dict[str, Any]) -> str:
    """What an event says (its say steps, then its reply), at most MAX_SPOKEN characters."""
    return capped(" ".join(part for _kind, part in spoken_parts(event)) or "OK.")


def spoken_wav(event: dict[str, Any]) -> bytes:
    """What an event says, as one WAV."""
    return wav_of(spoken_text(event))


def wav_of(text: str) -> bytes:
    """`text` spoken by espeak-ng, as a WAV's bytes."""
    import tempfile

    with tempfile.TemporaryDirectory(prefix="tmo-speech-") as directory:
        wav = Path(directory) / "speech.wav"
        say(text, wav)
        return wav.read_bytes()

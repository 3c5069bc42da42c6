"""A WAV recording's header, every field checked before anything is read or allocated: a WAV is a
file from elsewhere (an upload, a file someone shared), and its header may lie.

What is taken: RIFF/WAVE, PCM (format 1, or WAVE_FORMAT_EXTENSIBLE with the PCM subformat),
1 or 2 channels, 8 or 16 bits a sample, a sample rate of 8 to 48 kHz, a block alignment and byte
rate that agree with those, a data chunk that is all there, whole frames, and at most
MAX_SECONDS of audio. Anything else is refused with what it is.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass

from tmo.errors import TmoError

MIN_RATE, MAX_RATE = 8000, 48000
CHANNELS = (1, 2)
BITS = (8, 16)
MAX_SECONDS = 30.0  # one utterance; longer audio is refused, not cut
MAX_CHUNKS = 16  # chunks before the data chunk (fmt, LIST, fact, …); a file with more is not a recording
# the largest file that can pass: 30 s at 48 kHz, stereo, 16-bit, and room for a few chunks
MAX_FILE_BYTES = int(MAX_SECONDS * MAX_RATE) * 2 * 2 + 64 * 1024
PCM, EXTENSIBLE = 1, 0xFFFE
PCM_GUID_TAIL = b"\x00\x00\x00\x00\x10\x00\x80\x00\x00\xaa\x00\x38\x9b\x71"


class WavError(TmoError, ValueError):
    """A recording that is not a WAV tmo can hear, with what is wrong with it."""


@dataclass(frozen=True)
class WavHeader:
    rate: int  # samples a second
    channels: int
    bits: int  # 8 (unsigned) or 16 (signed, little-endian)
    frames: int  # samples per channel
    data_offset: int  # where the samples start in the file
    data_bytes: int

    @property
    def seconds(self) -> float:
        return self.frames / self.rate


def parse_header(data: bytes, name: str = "the recording") -> WavHeader:
    """The header of a WAV file's bytes, checked; WavError says what is wrong."""
    if len(data) < 12 or data[:4] != b"RIFF" or data[8:12] != b"WAVE":
        raise WavError(f"{name} is not a PCM WAV file (it does not start with a RIFF/WAVE header)")
    (riff_size,) = struct.unpack_from("<I", data, 4)
    if riff_size + 8 > len(data):
        raise WavError(
            f"{name} is truncated: its RIFF header says {riff_size + 8} bytes, the file has {len(data)}"
        )
    fmt: tuple[int, int, int] | None = None
    offset = 12
    for _ in range(MAX_CHUNKS):
        if offset + 8 > len(data):
            raise WavError(f"{name} is not a PCM WAV file (it has no data chunk)")
        chunk, size = struct.unpack_from("<4sI", data, offset)
        body = offset + 8
        if chunk == b"fmt ":
            if fmt is not None:
                raise WavError(f"{name} has two format chunks")
            fmt = _format(data, body, size, name)
        elif chunk == b"data":
            if fmt is None:
                raise WavError(f"{name} has its data before its format chunk")
            return _data(fmt, body, size, len(data), name)
        if body + size > len(data):
            raise WavError(f"{name} is truncated: its {chunk!r} chunk says {size} bytes")
        offset = body + size + (size & 1)  # chunks are padded to an even length
    raise WavError(f"{name} has more than {MAX_CHUNKS} chunks before its data")


def _format(data: bytes, body: int, size: int, name: str) -> tuple[int, int, int]:
    """(rate, channels, bits) from a fmt chunk, every field checked."""
    if size < 16 or body + size > len(data):
        raise WavError(f"{name} has a format chunk of {size} bytes; a PCM one has at least 16")
    tag, channels, rate, byte_rate, align, bits = struct.unpack_from("<HHIIHH", data, body)
    if tag == EXTENSIBLE:
        if size < 40:
            raise WavError(f"{name} has an extensible format chunk of {size} bytes; it has 40")
        (valid_bits,), subformat = struct.unpack_from("<H", data, body + 18), data[body + 24 : body + 40]
        if subformat[2:] != PCM_GUID_TAIL or struct.unpack_from("<H", subformat)[0] != PCM:
            raise WavError(f"{name} is not PCM audio (its extensible format's subformat is not PCM)")
        if valid_bits != bits:
            raise WavError(f"{name} holds {valid_bits}-bit samples in {bits}-bit containers; use {BITS}")
    elif tag != PCM:
        raise WavError(f"{name} is not PCM audio (format {tag}); record 8- or 16-bit PCM")
    if channels not in CHANNELS:
        raise WavError(f"{name} has {channels} channels; a recording has 1 or 2")
    if not MIN_RATE <= rate <= MAX_RATE:
        raise WavError(
            f"{name} is sampled at {rate} Hz; a recording is sampled at {MIN_RATE} to {MAX_RATE} Hz"
        )
    if bits not in BITS:
        raise WavError(f"{name} has {bits}-bit samples; a recording has 8- or 16-bit samples")
    if align != channels * bits // 8:
        raise WavError(
            f"{name} says a frame is {align} bytes; {channels} × {bits}-bit samples make {channels * bits // 8}"
        )
    if byte_rate != rate * align:
        raise WavError(
            f"{name} says {byte_rate} bytes a second; {rate} Hz × {align} bytes make {rate * align}"
        )
    return rate, channels, bits


def _data(fmt: tuple[int, int, int], body: int, size: int, length: int, name: str) -> WavHeader:
    rate, channels, bits = fmt
    align = channels * bits // 8
    if body + size > length:
        raise WavError(
            f"{name} is truncated: its header says {size} bytes of audio, {max(length - body, 0)} follow"
        )
    if size % align:
        raise WavError(f"{name} holds {size} bytes of audio, not a whole number of {align}-byte frames")
    if size == 0:
        raise WavError(f"{name} holds no sound")
    frames = size // align
    if frames > MAX_SECONDS * rate:
        raise WavError(f"{name} is {frames / rate:.0f} s long; one utterance is at most {MAX_SECONDS:.0f} s")
    return WavHeader(rate, channels, bits, frames, body, size)

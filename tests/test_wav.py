"""A WAV's header is checked field by field before anything is read or allocated
(tmo.voice.wav): every lie is refused with what it is, quickly."""

import struct

import numpy as np
import pytest

from tmo.voice.wav import MAX_FILE_BYTES, WavError, parse_header


def wav(
    samples=b"\0\0" * 1600,
    rate=16000,
    channels=1,
    bits=16,
    *,
    tag=1,
    align=None,
    byte_rate=None,
    data_size=None,
    riff_size=None,
    fmt_size=16,
    before_data=b"",
    extensible=None,
):
    """A WAV file's bytes, any field of which can lie."""
    align = channels * bits // 8 if align is None else align
    byte_rate = (rate * align) % 2**32 if byte_rate is None else byte_rate
    fmt = struct.pack("<HHIIHH", tag, channels, rate, byte_rate, align, bits)
    if extensible is not None:  # (valid bits, subformat GUID)
        fmt += struct.pack("<HHI", 22, extensible[0], 0) + extensible[1]
        fmt_size = len(fmt)
    else:
        fmt += b"\0" * (fmt_size - 16)
    chunks = b"fmt " + struct.pack("<I", fmt_size) + fmt[:fmt_size] + before_data
    data = b"data" + struct.pack("<I", len(samples) if data_size is None else data_size) + samples
    body = b"WAVE" + chunks + data
    return b"RIFF" + struct.pack("<I", len(body) if riff_size is None else riff_size) + body


PCM_GUID = bytes.fromhex("0100000000001000800000aa00389b71")
FLOAT_GUID = bytes.fromhex("0300000000001000800000aa00389b71")


@pytest.mark.parametrize(
    ("rate", "channels", "bits"),
    [(8000, 1, 8), (16000, 1, 16), (22050, 2, 16), (44100, 2, 8), (48000, 1, 16)],
)
def test_a_well_formed_recording_is_taken(rate, channels, bits):
    frames = rate // 10
    header = parse_header(wav(b"\x80" * (frames * channels * bits // 8), rate, channels, bits))
    assert (header.rate, header.channels, header.bits, header.frames) == (rate, channels, bits, frames)
    assert header.data_offset == 44 and header.seconds == pytest.approx(0.1)


def test_extensible_pcm_and_other_chunks_before_the_data_are_taken():
    assert parse_header(wav(tag=0xFFFE, extensible=(16, PCM_GUID))).bits == 16
    odd = b"LIST" + struct.pack("<I", 5) + b"abcde" + b"\0"  # an odd chunk, padded
    assert parse_header(wav(before_data=odd)).data_offset == 44 + 14


@pytest.mark.parametrize(
    ("recording", "says"),
    [
        (b"", "not a PCM WAV"),
        (b"RIFF1234 not audio at all", "not a PCM WAV"),
        (wav(rate=0), "sampled at 0 Hz"),
        (wav(rate=4_294_967_295), "sampled at 4294967295 Hz"),
        (wav(rate=1_000_000), "8000 to 48000 Hz"),
        (wav(rate=7999), "sampled at 7999 Hz"),
        (wav(rate=48001), "sampled at 48001 Hz"),
        (wav(channels=0, align=2), "0 channels"),
        (wav(channels=3), "3 channels"),
        (wav(channels=65535, align=2), "65535 channels"),
        (wav(bits=24), "24-bit samples"),
        (wav(bits=32), "32-bit samples"),
        (wav(bits=0, align=2), "0-bit samples"),
        (wav(tag=3), "not PCM audio (format 3)"),
        (wav(tag=0xFFFE, extensible=(32, FLOAT_GUID)), "subformat is not PCM"),
        (wav(tag=0xFFFE, extensible=(12, PCM_GUID)), "12-bit samples in 16-bit containers"),
        (wav(align=4), "says a frame is 4 bytes"),
        (wav(byte_rate=1), "says 1 bytes a second"),
        (wav(fmt_size=14), "format chunk of 14 bytes"),
        (wav(data_size=10_000_000), "says 10000000 bytes of audio, 3200 follow"),
        (wav(data_size=2**32 - 1), "says 4294967295 bytes of audio"),
        (wav(b"\0" * 3201, data_size=3201), "not a whole number of 2-byte frames"),
        (wav(b""), "holds no sound"),
        (wav(riff_size=2**32 - 1), "truncated: its RIFF header says"),
        (wav()[:60], "truncated"),
        (wav(b"\0\0" * 16000 * 31), "31 s long; one utterance is at most 30 s"),
        (wav(b"\0" * 8000 * 31, rate=8000, bits=8), "31 s long"),
        (b"RIFF" + struct.pack("<I", 4) + b"WAVE", "no data chunk"),
        (b"RIFF" + struct.pack("<I", 12) + b"WAVEdata" + struct.pack("<I", 0), "data before its format"),
        (wav(before_data=b"fmt " + struct.pack("<I", 16) + b"\0" * 16), "two format chunks"),
        (wav(before_data=(b"junk" + struct.pack("<I", 0)) * 20), "more than 16 chunks"),
        (wav(before_data=b"junk" + struct.pack("<I", 2**31)), "its b'junk' chunk says 2147483648 bytes"),
    ],
)
def test_every_lie_in_a_header_is_refused_with_what_it_is(recording, says):
    with pytest.raises(WavError, match="the upload") as refused:
        parse_header(recording, "the upload")
    assert says in str(refused.value)


def test_the_largest_recording_that_passes_fits_the_file_limit():
    longest = 30 * 48000 * 2 * 2
    assert longest + 44 <= MAX_FILE_BYTES
    header = parse_header(wav(np.zeros(30 * 48000 * 2, np.int16).tobytes(), 48000, 2, 16))
    assert header.seconds == 30.0


def test_a_file_too_large_to_be_a_recording_is_refused_before_it_is_read(tmp_path):
    from tmo.voice.listen import ListenError, read_wav

    huge = tmp_path / "huge.wav"
    with huge.open("wb") as out:
        out.truncate(10 * MAX_FILE_BYTES)  # sparse: nothing is written, nothing need be read
    with pytest.raises(ListenError, match=f"is {10 * MAX_FILE_BYTES} bytes; a recording of at most 30 s"):
        read_wav(huge)
    with pytest.raises(ListenError, match="is a folder"):
        read_wav(tmp_path)
    with pytest.raises(ListenError, match="sampled at 0 Hz"):
        read_wav(wav(rate=0))

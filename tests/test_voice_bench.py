"""`tmo bench voice`: a labelled split said in several voices, clean and in noise, heard and read;
speech not meant for the robot; and what it refuses."""

import json
import shutil
from importlib.util import find_spec

import numpy as np
import pytest
from typer.testing import CliRunner

from tmo.bench import labelled
from tmo.bench import voice as bench
from tmo.cli import app

needs_speech = pytest.mark.skipif(
    shutil.which("espeak-ng") is None or find_spec("pocketsphinx") is None,
    reason="needs espeak-ng and pocketsphinx (scripts/run.sh test installs both)",
)


def test_the_voices_name_the_tuning_ones_apart_and_unknown_ones_are_refused():
    assert [v.name for v in bench.voices("tuning")] == ["us-f5", "us-m3"]
    test = bench.voices("test")
    assert len(test) >= 6 and not any(v.tuning for v in test)
    assert {v.rate for v in bench.VOICES} >= {140, 200}  # the range of rates
    assert any("klatt" in v.espeak for v in test) and any("scotland" in v.espeak for v in test)
    assert [v.name for v in bench.voices("gb,us-m3")] == ["gb", "us-m3"]
    with pytest.raises(bench.VoiceBenchError, match="no voice 'gb-welsh'"):
        bench.voices("gb,gb-welsh")


@pytest.mark.parametrize("noise", ["pink 10", "white", "white ten", "babble 10 dB", "clean 5"])
def test_a_noise_that_is_not_one_of_the_kinds_is_refused_by_name(noise):
    with pytest.raises(bench.VoiceBenchError, match=f"no noise {noise!r}"):
        bench.noise_kind(noise)


def test_noise_is_added_at_the_signal_to_noise_ratio_asked_for():
    rng = np.random.default_rng(0)
    t = np.arange(16000) / 16000
    speech = (3000 * np.sin(2 * np.pi * 220 * t)).astype(np.int16)
    for snr in (20.0, 10.0):
        mixed = bench.noisy(speech, f"white {snr:g}", None, rng).astype(np.float64)
        pad = int(0.3 * 16000)
        noise = mixed.copy()
        noise[pad : pad + len(speech)] -= speech
        measured = 10 * np.log10(np.mean(speech.astype(np.float64) ** 2) / np.mean(noise**2))
        assert abs(measured - snr) < 0.3
    clean = bench.noisy(speech, "clean", None, None)
    assert len(clean) == len(speech) + 2 * int(0.3 * 16000)
    assert np.array_equal(clean[int(0.3 * 16000) : -int(0.3 * 16000)], speech)


def test_the_prose_halves_share_no_sentence_and_hold_no_directive():
    babble, heard = bench.prose("babble"), bench.prose("heard")
    assert len(babble) >= 20 and len(heard) >= 20
    assert not set(babble) & set(heard)
    from tmo.bench.directives import reader
    from tmo.language.meanings import NewOverlays, Removal

    read = reader("taxi")
    applied = [line for line in heard if isinstance(read.interpret(line), NewOverlays | Removal)]
    assert applied == []  # typed, none of it changes a rule: what is measured is hearing


def test_the_held_out_split_is_never_shown():
    with pytest.raises(bench.VoiceBenchError, match="held-out"):
        bench.run("heldout", "us-f5", ("clean",), every=1000, show=True)
    result = CliRunner().invoke(app, ["bench", "voice", "--split", "heldout", "--show", "--voices", "us-f5"])
    assert result.exit_code == 2 and "held-out" in result.output


def test_a_misspelt_noise_is_refused_before_any_sentence_is_said(monkeypatch):
    said = []
    monkeypatch.setattr(bench.Speaker, "say", lambda self, *a: said.append(a))
    with pytest.raises(bench.VoiceBenchError, match="no noise 'whte 10'"):
        bench.run("dev", "us-f5", ("clean", "whte 10"), every=1000)
    assert said == []


@needs_speech
def test_the_grid_counts_every_sentence_once_per_cell_and_scores_it_as_the_typed_bench_does():
    entries = [e for e in labelled.load("dev") if e.task == "taxi"][::40]
    result = bench.run("dev", "us-f5,gb", ("clean", "white 10"), every=40, tasks=("taxi",), show=True)
    assert result["sentences"] == len(entries) >= 3
    assert [(c["voice"], c["noise"]) for c in result["cells"]] == [
        ("us-f5", "clean"),
        ("us-f5", "white 10"),
        ("gb", "clean"),
        ("gb", "white 10"),
    ]
    for cell in result["cells"]:
        rows = cell["rows"]
        assert [r["said"] for r in rows] == [e.text for e in entries]
        assert cell["intended"] == sum(r["outcome"] in bench.INTENDED for r in rows)
        assert cell["applied_wrong"] == sum(r["outcome"] == "applied_wrong" for r in rows)
        assert cell["proposed_wrong"] == sum(r["outcome"] == "proposed_wrong" for r in rows)
        assert cell["word_error_rate"] >= 0.0 and 0 <= cell["asked_back"] <= cell["sentences"]
        assert cell["asked_both_ways"] == sum(bool(r["opposite"]) for r in rows) <= cell["asked_back"]
        assert all(0.0 <= r["confidence"] <= 1.0 for r in rows)
    assert set(result["tuning"]) == set(result["test"]) == {"clean", "white 10"}
    assert result["tuning"]["clean"]["sentences"] == len(entries)
    prose = result["not_meant_for_the_robot"]["prose"]
    assert [(p["voice"], p["task"]) for p in prose] == [("us-f5", "taxi"), ("gb", "taxi")]
    for part in prose:
        assert part["applied"] + part["asked"] + part["answered"] + part["not_caught"] == part["utterances"]
    # the clean tuning voice hears most of the words of these short commands right
    assert result["cells"][0]["word_error_rate"] < 0.6


@needs_speech
def test_the_json_of_the_command_has_no_rows_unless_shown():
    result = CliRunner().invoke(
        app,
        [
            "bench",
            "voice",
            "--split",
            "dev",
            "--voices",
            "us-f5",
            "--noises",
            "clean",
            "--every",
            "100",
            "--tasks",
            "taxi",
            "--directives-only",
            "--json",
        ],
    )
    assert result.exit_code == 0, result.output
    report = json.loads(result.output)
    assert report["split"] == "dev" and report["voices"][0]["tuning"] is True
    assert "rows" not in report["cells"][0] and "not_meant_for_the_robot" not in report
    assert report["sentences"] == len([e for e in labelled.load("dev") if e.task == "taxi"][::100])
    refused = CliRunner().invoke(app, ["bench", "voice", "--tasks", "chess", "--voices", "us-f5"])
    assert refused.exit_code == 2 and "no task 'chess'" in refused.output


@needs_speech
@pytest.mark.skipif(find_spec("moonshine_voice") is None, reason="the speech-samples extra is not installed")
def test_real_recordings_are_cut_into_utterances_a_microphone_would_give():
    recorded = bench.recordings()
    assert {name for name, _ in recorded} == set(bench.RECORDINGS)
    assert sum(len(s) for _, s in recorded) / 16000 > 60  # over a minute of real speech
    pieces = bench.recorded_utterances()
    assert len(pieces) >= 20
    assert all(len(p) / 16000 <= 30 for _, p in pieces)  # each one utterance a session could hear

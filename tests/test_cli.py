"""The command line: demo, rule, bench overlays."""

import io
import json

import pytest
from rich.console import Console
from typer.testing import CliRunner

from tmo.cli import app
from tmo.demo import run_demo

runner = CliRunner()


def test_demo_runs_and_restores_the_base_exactly():
    shown = run_demo(Console(file=io.StringIO()))
    assert shown["restored_exactly"] is True
    assert shown["base"] != shown["after 3"]  # the transfer changed the top actions
    assert all("carry" not in action for action in shown["after 3"])
    assert all(a.startswith(("move", "charge")) for a in shown["battery low"])


def test_demo_command():
    result = runner.invoke(app, ["demo"])
    assert result.exit_code == 0, result.output
    assert "restored exactly: True" in result.output


def test_rule_command_prints_canonical_forms_and_reports_errors():
    result = runner.invoke(app, ["rule", "IF p(s) THEN q(a) AND NOT r(a)"])
    assert result.exit_code == 0
    assert "p(s) → q(a) ∧ ¬r(a)" in result.output and "p(s) -> q(a) & ~r(a)" in result.output
    bad = runner.invoke(app, ["rule", "p(s) -> q(a"])
    assert bad.exit_code == 2 and "column 12" in bad.output
    for markup in ("p(s) -> [/]q(a)", "p(s) -> [bold red]q(a)"):  # printed as typed, caret under the '['
        bad = runner.invoke(app, ["rule", markup])
        assert bad.exit_code == 2 and markup in bad.output, bad.output
        assert bad.output.splitlines()[-1] == " " * (4 + markup.index("[")) + "^"


def test_bench_overlays_json_has_the_documented_keys():
    result = runner.invoke(app, ["bench", "overlays", "--json", "--decisions", "400", "--batch", "200"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.output)
    for key in (
        "median_us_per_decision",
        "floor_median_us",
        "states_per_second_batched",
        "ratio_to_floor",
        "state_action_median_us",
        "frozen_twin_median_us",
        "user_predicates_us",
    ):
        assert report[key] > 0
    assert len(report["state_action_overlays"]) == 4
    assert report["actions"] >= 100 and len(report["overlays"]) == 4
    # the derived figures are what the documented formulas make of the measured ones
    assert report["ratio_to_floor"] == pytest.approx(
        report["median_us_per_decision"] / report["floor_median_us"], abs=0.011
    )
    overhead = (
        report["state_action_median_us"] - report["frozen_twin_median_us"] - report["user_predicates_us"]
    ) / 2
    assert report["overhead_us_per_state_action_post"] == pytest.approx(overhead, abs=0.011)
    assert report["p90_us_per_decision"] >= report["median_us_per_decision"]
    unknown = runner.invoke(app, ["bench", "overlays", "--backend", "nope"])
    assert unknown.exit_code == 2


def test_console_refuses_a_port_that_cannot_exist():
    from typer.testing import CliRunner

    from tmo.cli import app

    result = CliRunner().invoke(app, ["console", "--port", "99999"])
    assert result.exit_code == 2 and "--port" in result.output and "65535" in result.output


def test_bench_exact_reports_no_mismatch_and_fails_on_one(monkeypatch):
    result = runner.invoke(app, ["bench", "exact", "--cases", "40", "--json"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.output)
    assert report["cases"] == 40 and report["mismatches"] == 0 and 0 <= report["max_deviation"] < 1e-9
    from tmo.bench import exact

    monkeypatch.setattr(exact, "TOLERANCE", -1.0)  # every case now "deviates": the command must fail
    failing = runner.invoke(app, ["bench", "exact", "--cases", "3"])
    assert failing.exit_code == 1 and "3 mismatches" in failing.output


def test_bench_scale_times_every_cell_against_the_floor(tmp_path):
    """The scale benchmark's shape, on small sizes (its figures are in docs/benchmarks.md)."""
    from tmo.bench.scale import plot, run, scale_domain, scale_stack, table

    domain = scale_domain(1_000)
    assert domain.predicate("alternative").keyed  # groups, no matrix
    assert scale_stack(domain, 4).entries[0].overlay.compiled.factored is not None
    result = run(sizes=(10, 100), counts=(1, 4), runs=2)
    assert {(c["actions"], c["ways"], c["overlays"], c["masks"]) for c in result["cells"]} == {
        (n, 2, k, m) for n in (10, 100) for k in (1, 4) for m in ("recurring", "new")
    } | {(n, 3, 1, m) for n in (9, 99) for m in ("recurring", "new")}
    for cell in result["cells"]:
        assert len(cell["decision_us_runs"]) == 2 and cell["decision_us"] > 0 and cell["floor_us"] > 0
        assert cell["batch_us_per_state"] > 0 and cell["single_us_per_state"] > 0
    assert set(result["build"]) == {"10", "100"} and result["build_one_transfer"]["actions"] == 100
    assert table(result).count("\n| 10 |") == 5  # four cells and a build
    assert table(result).count("\n| 99 | 3 |") == 2
    plot(result, str(tmp_path / "scale.png"))
    assert (tmp_path / "scale.png").stat().st_size > 1000
    assert runner.invoke(app, ["bench", "scale", "--help"]).exit_code == 0

"""The reproduction: the quick protocol end to end, determinism, and the pieces it is made of."""

import json
import os
import re
import sys

import pytest
from typer.testing import CliRunner

from tmo.cli import app
from tmo.experiments.case_studies import CASE_STUDIES
from tmo.experiments.executors import Job, JobFailed, LocalExecutor
from tmo.experiments.imperfect import noisy_kitchen
from tmo.experiments.jobs import fig3_job
from tmo.experiments.reproduce import reproduce
from tmo.experiments.settings import Protocol
from tmo.kitchen.meals import all_meals
from tmo.learning.protocol import AGENTS

TINY = Protocol(
    seeds=(0,),
    training_sizes=(3,),
    epochs=2,
    test_meals=2,
    fig4_meals=3,
    fig4_episodes=6,
    retrain_episodes=2,
    retrain_meals=2,
    noise_levels=(1.0, 0.8),
    noise_meals=2,
    ablations=("ours", "last bits perturbed"),
    ablation_retrain_meals=1,
    budget_sizes=(3,),
    budget_episodes=4,
    long_sizes=(3,),
    long_epochs=(3,),
    case_meals=2,
    quick=True,
)


RESULTS = (
    "fig3.csv",
    "fig4.csv",
    "imperfect.csv",
    "case_studies.json",
    "training.csv",
    "fit.csv",
    "ablations.csv",
    "budget.csv",
    "changes.csv",
    "long.csv",
    "floor.json",
    "summary.json",
)


@pytest.fixture(scope="module")
def ray_executor():
    from tmo.experiments.executors import RayExecutor

    executor = RayExecutor(workers=2)
    yield executor
    executor.shutdown()


def test_the_same_seed_reproduces_the_same_numbers_wherever_the_jobs_run(tmp_path, ray_executor):
    """Two worker processes, and Ray tasks: the same bytes in every file (the quick protocol is
    compared the same way from the command line, and the reproduction's own full runs twice)."""
    outputs = []
    for run, executor in (("two", LocalExecutor(2)), ("ray", ray_executor)):
        reproduce(tmp_path / run, TINY, executor=executor)
        outputs.append({name: (tmp_path / run / name).read_bytes() for name in RESULTS})
    assert outputs[0] == outputs[1]
    # A run into the same folder goes on where the last stopped: it reuses each finished training
    # job (DIR/jobs) and runs the one missing, to the same bytes.
    jobs = sorted((tmp_path / "two" / "jobs").glob("*.json.gz"))
    jobs[0].unlink()
    again = reproduce(tmp_path / "two", TINY, executor=LocalExecutor(2))
    assert again["jobs_reused"] == len(jobs) - 1 and jobs[0].is_file()
    assert {name: (tmp_path / "two" / name).read_bytes() for name in RESULTS} == outputs[0]
    outputs = [{name: text.decode() for name, text in outputs[0].items()}]
    fig3 = outputs[0]["fig3.csv"].splitlines()
    assert fig3[0].startswith("experiment,seed,family,training_meals,agent,meal,errors")
    assert len(fig3) == 1 + 2 * len(AGENTS) * 2  # families × agents × test meals
    fit = outputs[0]["fit.csv"].splitlines()
    assert len(fit) == 1 + 2 * 3 * 2 + 2 * 3  # Fig. 3 and Fig. 4 (× families), budget × training meals
    floor = json.loads(outputs[0]["floor.json"])
    assert set(floor) == {"goal", "no_goal", "goal+memory", "no_goal+memory"}
    assert floor["goal+memory"]["errors"] < floor["goal"]["errors"] < floor["no_goal"]["errors"]


@pytest.fixture(scope="module")
def quick_runs(tmp_path_factory):
    """`tmo reproduce --quick` from the command line, on the local executor and on Ray."""
    root = tmp_path_factory.mktemp("quick")
    outputs = {}
    for name, extra in (("local", []), ("ray", ["--executor", "ray"])):
        outputs[name] = root / name
        result = CliRunner().invoke(app, ["reproduce", "--quick", "--out", str(outputs[name]), *extra])
        assert result.exit_code == 0, result.output
    return outputs


def test_the_quick_protocol_gives_the_same_files_on_ray_as_on_the_local_executor(quick_runs):
    for name in RESULTS:
        assert (quick_runs["ray"] / name).read_bytes() == (quick_runs["local"] / name).read_bytes(), name
    local, ray = (json.loads((quick_runs[k] / "manifest.json").read_text()) for k in ("local", "ray"))
    assert local["executor"] == "local" and ray["executor"] == "ray" and ray["cluster_cpus"] >= 1


@pytest.mark.parametrize("where", ["local", "ray"])
def test_a_failing_job_is_reported_with_its_name_and_traceback(where, ray_executor):
    executor = LocalExecutor(1) if where == "local" else ray_executor
    broken = Job("fig3 with no protocol", fig3_job, (True, 3, 0, "not a protocol"), 1)
    with pytest.raises(JobFailed, match="fig3 with no protocol") as failure:
        executor.run([broken])
    assert "Traceback" in failure.value.trace and "AttributeError" in failure.value.trace


# pyswip, once imported, replaces sys.exit with a hook of its own that keeps the builtin
BUILTIN_EXIT = getattr(getattr(sys.exit, "__self__", None), "_orig_exit", sys.exit)


@pytest.mark.parametrize("where", ["local", "ray"])
@pytest.mark.parametrize(
    ("fn", "args", "says"),
    [
        (os._exit, (3,), "ended without a result|a worker process died"),
        (BUILTIN_EXIT, ("bye",), "SystemExit: bye"),
    ],
    ids=["os._exit", "sys.exit"],
)
def test_a_job_whose_worker_dies_ends_the_run_with_a_failure_naming_it(
    where, fn, args, says, ray_executor, monkeypatch
):
    """A job that kills its worker process (os._exit, as a segfault or the out-of-memory killer
    would) surfaced from Ray as WorkerCrashedError and from the pool as BrokenProcessPool."""
    from tmo.experiments.executors import RayExecutor

    if fn is BUILTIN_EXIT:  # the job is pickled by name: while it runs, the name is the builtin's
        monkeypatch.setattr(sys, "exit", fn)

    # on the test's Ray instance, without Ray's retries of a lost worker (each takes seconds)
    executor = LocalExecutor(1) if where == "local" else RayExecutor(retries=0)
    with pytest.raises(JobFailed, match="job the crashing job failed") as failure:
        executor.run([Job("the crashing job", fn, args, 1)])
    assert failure.value.name == "the crashing job" and re.search(says, failure.value.trace)
    if where == "ray":
        assert fn is BUILTIN_EXIT or "after 0 retries (WorkerCrashedError" in failure.value.trace
    assert executor.run([Job("a job after it", len, ("abc",), 1)]) == [3]  # the executor still works


def test_seeds_widen_the_protocol():
    from tmo.errors import TmoError
    from tmo.experiments.settings import parse_seeds

    assert parse_seeds("5") == (0, 1000, 888888, 1, 2) and parse_seeds("0,7,42") == (0, 7, 42)
    assert parse_seeds("7,") == (7,)
    for bad in ("", "x", "0,0", "-3", "0"):
        with pytest.raises(TmoError):
            parse_seeds(bad)
    result = CliRunner().invoke(app, ["reproduce", "--quick", "--seeds", "0,0"])
    assert result.exit_code == 2 and "listed twice" in result.output
    result = CliRunner().invoke(app, ["reproduce", "--quick", "--address", "x:1"])
    assert result.exit_code == 2 and "--executor ray" in result.output


def test_the_quick_protocol_runs_end_to_end(quick_runs, tmp_path):
    out = quick_runs["local"]
    for name in (
        "fig3.png",
        "fig4.png",
        "training.png",
        "case_a.png",
        "case_b.png",
        "case_c.png",
        "imperfect.png",
        "report.md",
        "manifest.json",
    ):
        assert (out / name).stat().st_size > 0, name
    report = (out / "report.md").read_text()
    for section in (
        "## Fig. 3",
        "**Table 3**",
        "**Table 5**",
        "## The case studies",
        "imperfect predicates",
        "## The learners' health",
        "**The aliasing floor**",
        "**Right step, wrong moment**",
        "**What each mechanism changed**",
        "## Our settings against the known implementation's",
        "**(1)",
        "**(4)",
    ):
        assert section in report
    assert "quick protocol" in report
    (out / "report.md").unlink()
    rebuilt = CliRunner().invoke(app, ["report", str(out)])  # from the raw results alone
    assert rebuilt.exit_code == 0, rebuilt.output
    assert (out / "report.md").read_text() == report
    assert CliRunner().invoke(app, ["report", str(tmp_path)]).exit_code == 2  # not a results folder
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["protocol"]["quick"] and manifest["seconds"] < 180
    assert manifest["torch"].startswith("2.") and manifest["torch_threads"] == 1 and manifest["cpu"]
    cases = json.loads((out / "case_studies.json").read_text())
    assert [c["case"] for c in cases] == ["a", "b", "c"]
    for case in cases:
        assert case["paper"]["overlay"] <= case["paper"]["base"] and case["reading"] == "overlay-move"
        reading = case["overlay-move"]
        assert {"errors", "wrong", "wrong_support", "wrong_moment", "steps", "rules"} <= set(reading)
        assert reading["wrong_moment"] <= reading["wrong"]
        for form in ("copy", "move", "replace"):
            assert case[f"overlay-{form}"]["transcript"]["transfer_mode"] == form
        assert not case["base"]["transcript"]["overlays_on"]
        assert reading["transcript"]["events"][0]["input"] == case["directives"][0]["text"]
        meals = case["over_meals"]
        assert len(meals) == 2 and meals[0]["chosen"] and meals[0]["meal_id"] == case["meal_id"]
        assert meals[0]["overlay-move"]["errors"] == reading["errors"]  # the same run, tallied twice
    summary = json.loads((out / "summary.json").read_text())
    assert summary["p_unit"] == "training" and summary["form"] == "mask"
    assert summary["headline_agent"] == "overlay-mask" and summary["beyond_the_paper"] == ["replace"]
    assert set(summary["fig3"]["corrections_per_new_meal"]) == set(AGENTS)
    suggest = summary["fig3"]["suggest"]
    assert summary["fig3"]["overlay"]["agent"] == "overlay-mask"
    assert 0 <= suggest["rejected_per_meal"] <= suggest["asked_per_meal"]
    base, overlay = summary["fig3"]["base"]["corrections"], summary["fig3"]["overlay"]["corrections"]
    assert suggest["gap_closed"] == pytest.approx((base - suggest["corrections"]) / (base - overlay))
    assert "## Rules the robot proposes (beyond the paper)" in report
    assert summary["fig3"]["trainings"] == 2  # one seed × two families × one size
    assert summary["case_studies"]["b"]["reading"] == "overlay-move"


def test_case_studies_are_the_papers_sentences_on_meals_their_text_implies():
    a, b, c = CASE_STUDIES
    assert [t for _, t in a.directives] == [
        "Let's make the pastry first, and then let's make the oatmeal",
        "let's make something fruity!",
        "don't use anything with dairy.",
        "You make the rest of the oatmeal",
    ]
    assert a.meal.main == "fruity" and a.meal.liquid == "water" and not a.meal.main_first
    assert (
        b.meal.main == "cereal"
        and not b.meal.main_first
        and "forget the last rule" in [t for _, t in b.directives]
    )
    assert c.meal.main == "cereal" and c.meal.main_first and c.meal.side in ("roll", "jellypastry")
    assert (a.paper, b.paper["base"], c.paper["overlay"]) == (
        {"base": 14, "base_wrong": 6, "base_wrong_support": 8, "overlay": 2},
        6,
        0,
    )
    script = a.script(12)
    assert script[0] == a.directives[0][1] and script.count("step") == 12


def test_the_case_studies_run_on_every_meal_their_sentences_allow():
    from tmo.experiments.case_studies import _errors_against
    from tmo.kitchen.actions import action_index

    a, b, c = CASE_STUDIES
    counts = {case.name: len(case.meals()) for case in CASE_STUDIES}
    assert counts == {"a": 20, "b": 10, "c": 8}  # (a) 2 variants × 5 pastries × 2; (b) 5 × 2; (c) 2 × 2 × 2
    for case in CASE_STUDIES:
        assert case.meal in case.meals()
    assert {m.main for m in a.meals()} == {"fruity", "peanutbutter_banana"}  # fruity, and no dairy
    assert all(m.liquid == "water" and m.main_support == "do" and not m.main_first for m in a.meals())
    assert {m.side for m in c.meals()} == {"roll", "jellypastry"}
    # (b)'s first wish: a step is judged against an oatmeal-first meal; the person's own (forced) steps never count
    step, wanted = b.change_of_mind
    oatmeal_first = next(m for m in all_meals() if wanted(m) and m.liquid == "water")
    cup, blueberry, muffin = (
        action_index(t) for t in ("gather(measuringcup)", "gather(blueberry)", "gather(muffin)")
    )
    assert step == 2 and _errors_against(oatmeal_first, [(cup, False)]) == 0
    assert _errors_against(oatmeal_first, [(blueberry, False), (muffin, True)]) == 1


def test_noisy_predicates_are_exact_at_p_1_and_misread_below():
    import numpy as np

    exact = noisy_kitchen(1.0, np.random.default_rng(0))
    assert exact.compile("dairy(a)").post(None).sum() == 8
    noisy = noisy_kitchen(0.8, np.random.default_rng(0)).compile("dairy(a)").post(None)
    assert set(np.round(np.unique(noisy), 6)) <= {0.2, 0.8}
    assert noisy.shape == (79,)
    state = np.zeros(83)
    readings = {
        round(
            noisy_kitchen(0.7, np.random.default_rng(s)).compile("no_completed_dish(s) -> do(a)").pre(state),
            9,
        )
        for s in range(30)
    }
    assert readings == {0.7, 0.3}
    assert len(all_meals()) == 520


def test_the_aliasing_floor_is_the_best_map_from_observation_to_action():
    from tmo.experiments.floor import aliasing_floor
    from tmo.kitchen.actions import alternative_of
    from tmo.kitchen.meals import meal_plan

    one = next(m for m in all_meals() if m.main == "cereal" and not m.main_first)
    assert aliasing_floor(True, meals=[one])["errors"] == 0  # one meal: always a right action
    # Two cereal meals that differ only in the main dish's support type look the same in every
    # state: at each step of the cereal that has a twin (the two pours), one of them is wrong.
    twin = next(
        m
        for m in all_meals()
        if m.main == one.main
        and m.side == one.side
        and m.main_first == one.main_first
        and m.liquid == one.liquid
        and m.side_support == one.side_support
        and m.main_support != one.main_support
    )
    steps = sum(alternative_of(t) is not None for t in meal_plan(one).dish_tasks[one.main_dish])
    floor = aliasing_floor(True, meals=[one, twin])
    assert floor["errors"] == steps / 2 and floor["weighted"] == steps / 4
    # Remembering the support type accepted leaves only the first such step to guess.
    assert aliasing_floor(True, support_memory=True, meals=[one, twin])["errors"] == 0.5


def test_last_bit_perturbation_moves_each_weight_by_at_most_one_unit():
    import numpy as np
    import torch

    from tmo.experiments.ablations import perturb_last_bits, variant_config
    from tmo.learning.protocol import new_model

    model = new_model(variant_config("ours", True, 0))
    before = [p.detach().clone() for p in model.q_network.parameters()]
    perturb_last_bits(model, 0)
    after = list(model.q_network.parameters())
    moved = 0
    for a, b in zip(before, after, strict=True):
        units = (b.detach().view(torch.int32).long() - a.view(torch.int32).long()).abs()
        assert int(units.max()) <= 1
        assert torch.allclose(a, b, rtol=1e-6, atol=0)
        moved += int((units == 1).sum())
    assert moved > 0.5 * sum(p.numel() for p in after)
    for t, q in zip(model.target.parameters(), after, strict=True):
        assert torch.equal(t, q)  # the target starts from the perturbed weights too
    assert variant_config("known implementation", True, 0).target_network is False
    assert variant_config("support memory", False, 3).support_memory and np.isfinite(model.config.q_bound)


def test_the_quick_protocol_hits_its_pinned_numbers(quick_runs):
    """Seed 0's key figures of the quick protocol (tests/golden/quick*.json; docs/testing.md)."""
    from golden_figures import TOLERANCE_ELSEWHERE, figures_off, golden_for, key_figures

    now = key_figures(quick_runs["local"])
    golden, same_machine = golden_for(now["machine"])
    assert set(now["figures"]) == set(golden["figures"])
    tolerance = 0.0 if same_machine else TOLERANCE_ELSEWHERE
    off = figures_off(golden["figures"], now["figures"], tolerance)
    assert off == {}, f"pinned → now (tolerance {tolerance}; regenerate with scripts/update_golden.py)"

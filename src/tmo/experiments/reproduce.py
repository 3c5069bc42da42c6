"""`tmo reproduce`: every experiment of §5, spread over the machine's cores, written to one folder.

DIR/fig3.csv, fig4.csv, imperfect.csv   raw results, one row per seed × configuration × agent × meal (× episode)
DIR/training.csv, fit.csv               the learners' health: each training's curve, and its fit on its own meals
DIR/long.csv                            Fig. 3 with a longer budget, tested again at each epoch count
DIR/changes.csv                         where an agent chose otherwise than the base would have, and how it was judged
DIR/budget.csv, ablations.csv, floor.json  the known implementation's settings measured; the aliasing floor
DIR/case_studies.json                   each case: directives, steps, errors, full transcripts
DIR/fig3.png, fig4.png, case_*.png, imperfect.png
DIR/report.md                           the tables beside the paper's numbers, and the four questions
DIR/summary.json                        the headline figures, their form, and their tests over trainings
DIR/manifest.json                       the protocol, the time taken, the versions
DIR/models/                             the Fig. 4 base models (the case studies use the goal one)
DIR/jobs/                               each finished training job's rows: a run into the same folder goes on
                                        where the last one stopped (tmo.experiments.finished)
"""

from __future__ import annotations

import csv
import json
import os
import platform
import re
import time
from pathlib import Path
from typing import Any

import numpy as np

from tmo.experiments import plots
from tmo.experiments.ablations import ablation_job, ablation_weight
from tmo.experiments.case_studies import CASE_STUDIES, case_meals, run_case_study
from tmo.experiments.executors import Job, LocalExecutor
from tmo.experiments.finished import FinishedJobs
from tmo.experiments.floor import aliasing_floor
from tmo.experiments.imperfect import imperfect_rows
from tmo.experiments.jobs import (
    family_name,
    fig3_job,
    fig3_weight,
    fig4_job,
    fig4_weight,
    meal_split,
    model_name,
)
from tmo.experiments.report import summary, write_report
from tmo.experiments.settings import Protocol
from tmo.learning import checkpoint
from tmo.learning.protocol import evaluate


def reproduce(
    out: Path, protocol: Protocol, workers: int | None = None, progress=None, executor=None
) -> dict[str, Any]:
    """Every job on `executor` (default: a process pool of `workers` on this machine): first the
    trainings and evaluations, then the case studies and the noise study on the goal family's
    first Fig. 4 model. Rows are gathered in a fixed order, so the files do not depend on where or
    when each job ran."""
    start = time.perf_counter()
    out.mkdir(parents=True, exist_ok=True)
    models = out / "models"
    models.mkdir(exist_ok=True)
    executor = executor or LocalExecutor(workers)
    first = training_jobs(protocol)
    kept = FinishedJobs(out / "jobs")
    results = {i: kept.get(job) for i, job in enumerate(first)}
    todo = [i for i, found in results.items() if found is None]
    task = (
        progress.add_task("training and testing", total=sum(first[i].weight for i in todo))
        if progress
        else None
    )
    ran = executor.run(
        [first[i] for i in todo], lambda job: progress and progress.advance(task, job.weight), kept.put
    )
    results.update(zip(todo, ran, strict=True))
    rows = _gathered(first, [results[i] for i in range(len(first))])
    by_experiment: dict[str, list[dict[str, Any]]] = {}
    for row in rows:
        by_experiment.setdefault(row["experiment"], []).append(row)
    for saved in by_experiment.pop("model", []):
        checkpoint.write_files(saved["files"], models / saved["name"])
    floor = {
        f"{family_name(r['goal'])}{'+memory' if r['memory'] else ''}": r["floor"]
        for r in by_experiment.get("floor", [])
    }

    seed = protocol.seeds[0]
    files = _model_files(models / model_name(True, seed))
    second = [
        Job(f"case study ({case.name})", case_study_job, (i, files, seed, protocol), 1)
        for i, case in enumerate(CASE_STUDIES)
    ]
    second.append(Job("imperfect predicates", noise_job, (files, seed, protocol), 1))
    steps = (
        progress.add_task("case studies and imperfect predicates", total=len(second)) if progress else None
    )
    later = _gathered(
        second, executor.run(second, lambda job: progress and progress.advance(steps, job.weight))
    )
    cases = [r["result"] for r in later if r["experiment"] == "case"]
    imperfect = [r for r in later if r["experiment"] == "imperfect"]
    base_reference = next(r["errors"] for r in later if r["experiment"] == "noise_base")

    for experiment, name in FILES.items():
        _write_csv(out / name, by_experiment.get(experiment, []))
    _write_csv(out / "imperfect.csv", [{k: v for k, v in r.items() if k != "experiment"} for r in imperfect])
    (out / "floor.json").write_text(json.dumps(floor, indent=1))
    (out / "case_studies.json").write_text(json.dumps(cases, indent=1, ensure_ascii=False))
    manifest = {
        "protocol": protocol.to_dict(),
        "seconds": round(time.perf_counter() - start, 1),
        "jobs_reused": len(first) - len(todo),  # finished in an earlier run into this folder
        "code": kept.code,
        **executor.describe(),
        "cores": os.cpu_count(),
        "base_reference": base_reference,  # the base on the noise study's meals
        **machine_details(),
    }
    (out / "manifest.json").write_text(json.dumps(manifest, indent=1))
    render(out)
    return manifest


def training_jobs(protocol: Protocol) -> list[Job]:
    """Each training with its evaluations, each ablation and the aliasing floors, longest first."""
    jobs = []
    for seed in protocol.seeds:
        for goal in protocol.families:
            family = family_name(goal)
            jobs.append(
                Job(f"fig4 {family} seed {seed}", fig4_job, (goal, seed, protocol), fig4_weight(protocol))
            )
            for size in protocol.training_sizes:
                jobs.append(
                    Job(
                        f"fig3 {family} {size} meals seed {seed}",
                        fig3_job,
                        (goal, size, seed, protocol),
                        fig3_weight(size, protocol),
                    )
                )
            for size in protocol.budget_sizes:
                budget = (goal, size, seed, protocol, protocol.budget_episodes)
                weight = protocol.budget_episodes + 4 * protocol.test_meals
                jobs.append(Job(f"fig3 budget {family} {size} meals seed {seed}", fig3_job, budget, weight))
        for variant in protocol.ablations:
            jobs.append(
                Job(
                    f"ablation {variant} seed {seed}",
                    ablation_job,
                    (variant, seed, protocol),
                    ablation_weight(protocol),
                )
            )
    for goal in protocol.families:
        for memory in (False, True):
            name = f"floor {family_name(goal)}{' memory' if memory else ''}"
            jobs.append(Job(name, floor_job, (goal, memory), 2000))
    return sorted(jobs, key=lambda job: -job.weight)  # longest first, so the cores finish together


def case_study_job(
    index: int, model_files: dict[str, bytes], seed: int, protocol: Protocol
) -> list[dict[str, Any]]:
    """The case on its chosen meal in full, and on every meal its sentences allow."""
    model, _ = checkpoint.from_files(model_files)
    case = CASE_STUDIES[index]
    result = run_case_study(case, model, seed, protocol.backend)
    result["over_meals"] = case_meals(case, model, seed, protocol.backend, protocol.case_meals)
    return [{"experiment": "case", "result": result}]


def noise_job(model_files: dict[str, bytes], seed: int, protocol: Protocol) -> list[dict[str, Any]]:
    """The imperfect-predicate study, and the base on the same meals for reference."""
    model, _ = checkpoint.from_files(model_files)
    _, test = meal_split(seed, protocol)
    meals = test[: protocol.noise_meals]
    rows = imperfect_rows(model, meals, protocol.noise_levels, protocol.thresholds, seed, protocol.backend)
    base = float(np.mean([r.errors for r in evaluate(model, meals, "base", seed)]))
    return [{"experiment": "imperfect", **row} for row in rows] + [
        {"experiment": "noise_base", "errors": base}
    ]


def _gathered(jobs: list[Job], results: list[list[dict[str, Any]]]) -> list[dict[str, Any]]:
    """Every job's rows, in an order fixed by the jobs themselves (never by completion)."""
    order = sorted(range(len(jobs)), key=lambda i: _job_order(jobs[i]))
    return [row for i in order for row in results[i]]


def _model_files(directory: Path) -> dict[str, bytes]:
    return {path.name: path.read_bytes() for path in directory.iterdir() if path.is_file()}


# The raw results, by the experiment named in each row, and the file each is written to.
FILES = {
    "fig3": "fig3.csv",
    "fig4": "fig4.csv",
    "curve": "training.csv",
    "fit": "fit.csv",
    "changes": "changes.csv",
    "fig3_budget": "budget.csv",
    "fig3_long": "long.csv",
    "ablation": "ablations.csv",
}


def render(out: Path) -> str:
    """The figures and report.md from the raw results in `out`, as `reproduce` wrote them (so a
    report can be rebuilt, or improved, without running the experiments again)."""
    rows = {experiment: _read_csv(out / name) for experiment, name in FILES.items()}
    imperfect = _read_csv(out / "imperfect.csv")
    cases = json.loads((out / "case_studies.json").read_text())
    manifest = json.loads((out / "manifest.json").read_text())
    floor_path = out / "floor.json"
    floor = json.loads(floor_path.read_text()) if floor_path.is_file() else {}
    base_reference = manifest.get("base_reference", float("nan"))
    plots.fig3(rows["fig3"], out / "fig3.png")
    plots.fig4(rows["fig4"], out / "fig4.png")
    if rows["curve"]:
        plots.training(rows["curve"], out / "training.png")
    for case in cases:
        plots.timeline(case, out / f"case_{case['case']}.png")
    plots.imperfect(imperfect, base_reference, out / "imperfect.png")
    extra = {name: rows[name] for name in ("curve", "fit", "changes", "fig3_budget", "fig3_long", "ablation")}
    report = write_report(
        rows["fig3"], rows["fig4"], cases, imperfect, base_reference, manifest, floor=floor, **extra
    )
    (out / "report.md").write_text(report)
    headline = summary(rows["fig3"], rows["fig4"], cases, manifest)
    (out / "summary.json").write_text(json.dumps(headline, indent=1, ensure_ascii=False) + "\n")
    return report


def floor_job(goal: bool, memory: bool) -> list[dict[str, Any]]:
    return [{"experiment": "floor", "goal": goal, "memory": memory, "floor": aliasing_floor(goal, memory)}]


def machine_details() -> dict[str, Any]:
    """What the numbers were computed on: floating-point results differ in the last bits between
    CPUs and kernels, and a learner's figures must not depend on them (ablation "last bits perturbed")."""
    import torch

    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    blas = re.search(r"BLAS_INFO=(\w+)", torch.__config__.show())
    return {
        "python": platform.python_version(),
        "numpy": np.__version__,
        "torch": torch.__version__,
        "torch_threads": torch.get_num_threads(),
        "cpu": cpu,
        "torch_blas": blas.group(1) if blas else "",
        "torch_cpu_capability": torch.backends.cpu.get_cpu_capability(),
        "mkldnn": bool(torch.backends.mkldnn.is_available()),
        "numpy_blas": _numpy_blas(),
    }


def _numpy_blas() -> str:
    try:
        blas = np.show_config(mode="dicts")["Build Dependencies"]["blas"]
    except (TypeError, KeyError):  # an older numpy
        return ""
    return f"{blas.get('name', '')} {blas.get('version', '')}".strip()


def _job_order(job: Job) -> tuple:
    return (job.fn.__name__, *[a for a in job.args if isinstance(a, bool | int | str)])


def _read_csv(path: Path) -> list[dict[str, Any]]:
    """Rows as _write_csv wrote them, numbers back as numbers; no file is no rows."""
    if not path.is_file():
        return []
    with open(path, newline="") as handle:
        return [{key: _number(value) for key, value in row.items()} for row in csv.DictReader(handle)]


def _number(text: str) -> Any:
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def _write_csv(path: Path, rows: list[dict[str, Any]]) -> None:
    with open(path, "w", newline="") as handle:
        if not rows:
            return
        writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)

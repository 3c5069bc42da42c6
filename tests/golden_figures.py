"""The quick protocol's key figures for seed 0, as pinned in tests/golden/quick.json.

Regenerate only with `python scripts/update_golden.py` (it runs `tmo reproduce --quick`), and
put the diff it prints in the commit message: a change of these numbers is a change of results.
"""

from __future__ import annotations

import csv
import json
from collections import defaultdict
from pathlib import Path
from statistics import mean

from tmo.experiments.case_studies import ROBOTS

GOLDEN_DIR = Path(__file__).parent / "golden"
GOLDEN = GOLDEN_DIR / "quick.json"  # the first machine's; others' are quick-<machine>.json beside it
# Exact on the machine the figures were recorded on (same CPU model, torch and BLAS); elsewhere
# within the spread a last-bit perturbation of the weights gives (docs/learning.md): ±1 per meal.
TOLERANCE_ELSEWHERE = 1.0


def key_figures(out: Path) -> dict:
    """Mean corrections per meal by experiment, family and agent; the case studies' errors."""
    figures: dict = {}
    for name, episode_key in (("fig3", None), ("fig4", "episode")):
        groups: dict = defaultdict(list)
        with open(out / f"{name}.csv", newline="") as handle:
            for row in csv.DictReader(handle):
                if episode_key and row[episode_key] not in ("1", max_episode(out)):
                    continue
                key = "/".join(
                    [
                        name,
                        row["family"],
                        row["agent"],
                        *([f"episode {row[episode_key]}"] if episode_key else []),
                    ]
                )
                groups[key].append(int(row["errors"]))
        figures.update({key: round(mean(values), 6) for key, values in sorted(groups.items())})
    with open(out / "imperfect.csv", newline="") as handle:
        groups = defaultdict(list)
        for row in csv.DictReader(handle):
            groups[f"imperfect/p={row['accuracy']}/tau={row['tau']}"].append(int(row["errors"]))
    figures.update({key: round(mean(values), 6) for key, values in sorted(groups.items())})
    for case in json.loads((out / "case_studies.json").read_text()):
        for robot in ROBOTS:
            figures[f"case {case['case']}/{robot}"] = case[robot]["errors"]
    manifest = json.loads((out / "manifest.json").read_text())
    machine = {k: manifest[k] for k in ("cpu", "torch", "torch_blas", "torch_cpu_capability", "numpy")}
    return {"machine": machine, "figures": figures}


def figures_off(golden: dict, now: dict, tolerance: float) -> dict:
    """The figures more than `tolerance` away from their pinned value, either way: key → (pinned, now)."""
    return {
        key: (golden[key], value) for key, value in now.items() if abs(value - golden[key]) > tolerance + 1e-9
    }


def max_episode(out: Path) -> str:
    protocol = json.loads((out / "manifest.json").read_text())["protocol"]
    return str(protocol["retrain_episodes"])


def machine_name(machine: dict) -> str:
    """A file-name form of a machine: its CPU, its CPU capability and its BLAS."""
    said = "-".join(str(machine[k]) for k in ("cpu", "torch_cpu_capability", "torch_blas"))
    return "".join(c if c.isalnum() else "-" for c in said.lower()).strip("-")


def golden_for(machine: dict) -> tuple[dict, bool]:
    """The figures pinned on this machine (exact, True), or else the first machine's (False).
    A CPU with other vector instructions (AVX2 rather than AVX-512) trains other weights from the
    same seed, so each kind of machine the tests run on has its own pin."""
    for path in sorted(GOLDEN_DIR.glob("quick*.json")):
        golden = json.loads(path.read_text())
        if golden["machine"] == machine:
            return golden, True
    return json.loads(GOLDEN.read_text()), False

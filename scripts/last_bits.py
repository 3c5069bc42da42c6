"""Does a last-bit change of the initial weights change the learner's figures, beyond the
variation between trainings? `python scripts/last_bits.py [SEEDS]` (default 10 seeds).

Runs the ablation job of the reproduction (the Fig. 4 setting, goal family) for "ours" and for
"last bits perturbed" on each seed, and compares the two per seed: a paired difference over
seeds, with its 95% t-interval. Writes docs/results/last_bits.json. The overlays are in our
replacement form (overlay-replace), the form docs/results/last_bits.json was measured with.
"""

import json
import sys
from pathlib import Path

import numpy as np
from scipy import stats

from tmo.experiments.ablations import ablation_job, ablation_weight
from tmo.experiments.executors import Job, LocalExecutor
from tmo.experiments.settings import Protocol, parse_seeds

ROOT = Path(__file__).resolve().parent.parent
FIGURES = (
    ("base on new meals", "test", "base"),
    ("overlays on new meals", "test", "overlay-replace"),
    ("base, last retraining episode", "retrain_last", "base"),
    ("overlays, last retraining episode", "retrain_last", "overlay-replace"),
)


def main(count: str = "10") -> None:
    protocol = Protocol.full()
    seeds = parse_seeds(count)
    variants = ("ours", "last bits perturbed")
    jobs = [
        Job(f"{v} seed {s}", ablation_job, (v, s, protocol), ablation_weight(protocol))
        for s in seeds
        for v in variants
    ]
    results = LocalExecutor().run(jobs, lambda job: print("done:", job.name, flush=True))
    rows = [r for rs in results for r in rs]
    out = {"seeds": list(seeds), "figures": {}}
    for label, phase, agent in FIGURES:
        per_seed = {}
        for variant in variants:
            per_seed[variant] = [
                float(
                    np.mean(
                        [
                            r["errors"]
                            for r in rows
                            if r.get("variant") == variant
                            and r.get("phase") == phase
                            and r.get("agent") == agent
                            and r["seed"] == s
                        ]
                    )
                )
                for s in seeds
            ]
        differences = np.array(per_seed["last bits perturbed"]) - np.array(per_seed["ours"])
        mean = float(differences.mean())
        half = float(stats.t.ppf(0.975, len(seeds) - 1) * differences.std(ddof=1) / np.sqrt(len(seeds)))
        spread = float(np.std(per_seed["ours"], ddof=1))
        out["figures"][label] = {
            "ours_by_seed": per_seed["ours"],
            "perturbed_by_seed": per_seed["last bits perturbed"],
            "mean_difference": mean,
            "half_width": half,
            "contains_zero": bool(abs(mean) <= half),
            "between_trainings_sd": spread,
        }
        print(
            f"{label}: difference {mean:+.2f} ± {half:.2f} (zero {'inside' if abs(mean) <= half else 'OUTSIDE'}); "
            f"trainings' sd {spread:.2f}"
        )
    (ROOT / "docs" / "results" / "last_bits.json").write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main(*sys.argv[1:])

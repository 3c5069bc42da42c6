"""How far can rules proposed from corrections go? The suggester against suggesters that know the
person's answer in advance, on trained base models and new meals (the Fig. 3 gap it closes).

    .venv/bin/python scripts/suggest_bound.py runs/five/models/fig4-*   [--meals 50] [--json OUT]
    .venv/bin/python scripts/suggest_bound.py --fig3-seeds 1   # trains Fig. 3's six models of seed 0

Each model directory is a base model saved by `tmo reproduce` (its seed and family in its
metadata); `--fig3-seeds` (a count or a list, as `tmo reproduce --seeds`) trains Fig. 3's models
of those seeds instead, as the reproduction does (both families, every training size; the same
weights, so base, overlay-mask and suggest are fig3.csv's figures). Each is tested greedily, one episode per meal, on the seed's new meals (the
Fig. 3 test meals: never trained on), with no sentences. Agents:

- base, overlay-mask (the meal's generated overlays: the gap's other end) and suggest, as in the
  reproduction;
- oracle-ours: our ranking, but only candidates the person would accept are ever asked (never a
  refusal, so no evidence is spent on a "no");
- oracle-widest: of the candidates with the evidence that the person would accept, the one that
  takes away the most (a prohibit or transfer of the most actions, a permit of the fewest);
- the same two with evidence of one correction (`min_evidence=1`), for what the default's second
  correction costs.

The oracles are bounds for the greedy question policy, not agents: they read the answer before
asking. If they do not close half the gap, no ranking of the same candidates with the same
evidence will; what binds is the evidence.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Iterator
from itertools import chain
from pathlib import Path

import numpy as np
import torch

from tmo.experiments.jobs import family_name, meal_split
from tmo.experiments.settings import Protocol, parse_seeds
from tmo.kitchen.agreement import agrees
from tmo.learning import checkpoint
from tmo.learning.config import DQNConfig
from tmo.learning.dqn import run_episodes
from tmo.learning.protocol import kitchen_env, make_agent, train_base
from tmo.suggestions import Suggester

torch.set_num_threads(1)


class OracleSuggester(Suggester):
    """Proposes only what the person who wants `meal` would accept: by our ranking, or the widest."""

    def __init__(self, domain, min_evidence, meal, widest: bool):
        super().__init__(domain, min_evidence)
        self.meal, self.widest = meal, widest

    def best(self, in_force=(), refused=()):
        ready = [
            c
            for c in self.candidates(in_force, refused)
            if c.explains >= self.min_evidence
            and c.changes == 0
            and (c.kind != "permit" or c.kept >= self.min_evidence)
        ]
        accepted = (c for c in ready if agrees(self.meal, c.kind, c.rule))
        if not self.widest:
            return next(accepted, None)
        n = self.domain.n_actions
        return max(
            accepted,
            key=lambda c: (c.explains, n - c.touched if c.kind == "permit" else c.touched),
            default=None,
        )


AGENTS = {
    "base": None,
    "overlay-mask": None,
    "suggest": None,
    "oracle-ours": (2, False),
    "oracle-widest": (2, True),
    "oracle-ours, 1 correction": (1, False),
    "oracle-widest, 1 correction": (1, True),
}


def saved(model_dir: Path, meals: int) -> dict:
    model, meta = checkpoint.load(model_dir)
    _, test = meal_split(model.config.seed, Protocol.full())
    trained = set(meta.get("training_meals", []))
    return run(model_dir.name, model, [m for m in test if m.index not in trained][:meals])


def fig3_models(seed: int, meals: int) -> Iterator[dict]:
    protocol = Protocol.full()
    pool, test = meal_split(seed, protocol)
    for goal in protocol.families:
        for size in protocol.training_sizes:
            config = DQNConfig(goal_conditioned=goal, seed=seed)
            model, _ = train_base(pool[:size], size * protocol.epochs, config)
            yield run(f"fig3-{family_name(goal)}-{size}-seed{seed}", model, test[:meals])


def run(name: str, model, test: list) -> dict:
    seed = model.config.seed
    env = kitchen_env(model.config, testing=True)
    out = {"model": name, "seed": seed, "goal": model.config.goal_conditioned, "meals": len(test)}
    for name, oracle in AGENTS.items():
        rng = np.random.default_rng(seed)  # as tmo.learning.protocol.evaluate
        errors, asked, rejected = [], [], []
        for meal in test:
            agent = make_agent("suggest" if oracle else name, model, meal)
            if oracle:
                min_evidence, widest = oracle
                agent.suggester = OracleSuggester(agent.stack.domain, min_evidence, meal, widest)
            (record,) = run_episodes(model, agent, env, [meal], 1, rng, learn=False)
            errors.append(record.errors)
            asked.append(record.asked)
            rejected.append(record.rejected)
        out[name] = {
            "corrections": float(np.mean(errors)),
            "asked": float(np.mean(asked)),
            "rejected": float(np.mean(rejected)),
        }
    base, mask = out["base"]["corrections"], out["overlay-mask"]["corrections"]
    for name in AGENTS:
        if name not in ("base", "overlay-mask"):
            out[name]["gap_closed"] = (
                (base - out[name]["corrections"]) / (base - mask) if base > mask else None
            )
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("models", nargs="*", type=Path)
    parser.add_argument("--fig3-seeds", type=parse_seeds, default=())
    parser.add_argument("--meals", type=int, default=50)
    parser.add_argument("--json", type=Path, help="write every model's figures here")
    parser.add_argument("--tables", nargs="+", type=Path, help="print the tables of earlier --json files")
    args = parser.parse_args(argv)
    if args.tables:
        print_tables([r for path in args.tables for r in json.loads(path.read_text())])
        return 0
    if not args.models and not args.fig3_seeds:
        parser.error("name model directories or --fig3-seeds")
    results = []
    found = chain(
        (saved(d, args.meals) for d in args.models), *(fig3_models(s, args.meals) for s in args.fig3_seeds)
    )
    for r in found:
        results.append(r)
        print(f"{r['model']}: " + ", ".join(f"{n} {r[n]['corrections']:.2f}" for n in AGENTS), flush=True)
    print_tables(results)
    if args.json:
        args.json.write_text(json.dumps(results, indent=1))
    return 0


def print_tables(results: list[dict]) -> None:
    print("\n| family | agent | corrections per meal | asked | refused | gap closed |")
    print("|---|---|---|---|---|---|")
    for family in ("goal", "no goal", "both"):
        chosen = [r for r in results if family == "both" or r["goal"] == (family == "goal")]
        if not chosen:
            continue
        base = np.mean([r["base"]["corrections"] for r in chosen])
        mask = np.mean([r["overlay-mask"]["corrections"] for r in chosen])
        for name in AGENTS:
            c = np.mean([r[name]["corrections"] for r in chosen])
            a = np.mean([r[name]["asked"] for r in chosen])
            j = np.mean([r[name]["rejected"] for r in chosen])
            gap = "" if name in ("base", "overlay-mask") else f"{100 * (base - c) / (base - mask):.0f}%"
            print(f"| {family} ({len(chosen)} models) | {name} | {c:.2f} | {a:.2f} | {j:.2f} | {gap} |")


if __name__ == "__main__":
    sys.exit(main())

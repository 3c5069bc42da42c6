"""The figures: Fig. 3 as grouped bars with 95% intervals over trainings, Fig. 4 as learning
curves (intervals over trainings), the base policies' training curves, a Fig. 5-style timeline per
case study, and the imperfect-predicate study."""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from tmo.experiments.stats import RETRAINING, over_trainings
from tmo.learning.protocol import AGENTS, summarize

COLOURS = {
    "base": "#7f7f7f",
    "overlay-copy": "#bcbd22",
    "overlay-move": "#98df8a",
    "overlay-mask": "#2ca02c",
    "overlay-replace": "#17becf",
    "shield": "#d62728",
    "shield-paper": "#ff9896",
    "suggest": "#9467bd",
    "overlay-suggest": "#c5b0d5",
}
JUDGEMENT_COLOURS = {"correct": "#2ca02c", "wrong": "#d62728", "wrong_support": "#ff7f0e"}
FAMILIES = (("goal", "goal in the state"), ("no_goal", "no goal in the state"))


def fig3(rows: Sequence[dict[str, Any]], path: Path) -> None:
    sizes = sorted({r["training_meals"] for r in rows})
    agents = [a for a in AGENTS if any(r["agent"] == a for r in rows)]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), sharey=True)
    for ax, (family, title) in zip(axes, FAMILIES, strict=True):
        width = 0.8 / len(agents)
        for k, agent in enumerate(agents):
            stats = [over_trainings(rows, family=family, agent=agent, training_meals=s) for s in sizes]
            means = np.array([s.mean for s in stats])
            errors = np.array([[s.mean - s.low for s in stats], [s.high - s.mean for s in stats]])
            ax.bar(
                np.arange(len(sizes)) + (k - (len(agents) - 1) / 2) * width,
                means,
                width,
                yerr=errors,
                capsize=3,
                color=COLOURS[agent],
                label=agent,
            )
        ax.set_xticks(np.arange(len(sizes)), [f"{s} meals" for s in sizes])
        ax.set_title(title)
        ax.set_xlabel("training meals")
    axes[0].set_ylabel("corrections per new meal (95% interval over trainings)")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(len(agents), 5), frameon=False)
    fig.suptitle("Fig. 3: adaptation to new meal preferences without training")
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    fig.savefig(path, dpi=120)
    plt.close(fig)


def training(rows: Sequence[dict[str, Any]], path: Path) -> None:
    """Each Fig. 4 base policy's training: corrections per meal and the largest |Q| per epoch."""
    curves = [r for r in rows if r["of"] == "fig4"]
    fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True, sharey="row")
    for column, (family, title) in enumerate(FAMILIES):
        seeds = sorted({r["seed"] for r in curves if r["family"] == family})
        for seed in seeds:
            points = [r for r in curves if r["family"] == family and r["seed"] == seed]
            epochs = [r["epoch"] for r in points]
            axes[0, column].plot(
                epochs, [r["corrections_per_meal"] for r in points], marker="o", label=f"seed {seed}"
            )
            axes[1, column].plot(epochs, [r["max_abs_q"] for r in points], marker="o", label=f"seed {seed}")
        axes[0, column].set_title(title)
        axes[1, column].axhline(100, color="#d62728", linestyle="--", linewidth=1, label="bound 1/(1 − γ)")
        axes[1, column].set_yscale("log")
        axes[1, column].set_xlabel("epoch (one episode per training meal)")
    axes[0, 0].set_ylabel("corrections per training meal")
    axes[1, 0].set_ylabel("largest |Q| seen")
    axes[0, 0].legend()
    axes[1, 0].legend()
    fig.suptitle("The Fig. 4 base policies' training")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def fig4(rows: Sequence[dict[str, Any]], path: Path) -> None:
    episodes = sorted({r["episode"] for r in rows})
    agents = [a for a in AGENTS if any(r["agent"] == a for r in rows)]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), sharey=True)
    for ax, (family, title) in zip(axes, FAMILIES, strict=True):
        for agent in agents:
            stats = [
                over_trainings(rows, RETRAINING, family=family, agent=agent, episode=e) for e in episodes
            ]
            means = np.array([s.mean for s in stats])
            ax.plot(episodes, means, marker="o", color=COLOURS[agent], label=agent)
            ax.fill_between(
                episodes,
                [s.low for s in stats],
                [s.high for s in stats],
                color=COLOURS[agent],
                alpha=0.15,
            )
        ax.set_title(title)
        ax.set_xlabel("retraining episode on the new meal")
    axes[0].set_ylabel("corrections per episode (95% interval over trainings)")
    axes[0].legend()
    fig.suptitle("Fig. 4: learning new meal preferences")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def timeline(case: dict[str, Any], path: Path) -> None:
    """Fig. 5 style: the base and the overlay robot's actions, errors marked by kind, and when each
    rule was in force (light) and acted (dark)."""
    reading = case.get("reading", "overlay")
    rules = case[reading]["rules"]
    fig, axes = plt.subplots(3, 1, figsize=(12, 3.5 + 0.35 * len(rules)), sharex=True,
                             gridspec_kw={"height_ratios": [1, 1, max(1, len(rules)) * 0.6]})  # fmt: skip
    for ax, robot in zip(axes[:2], ("base", reading), strict=True):
        steps = case[robot]["steps"]
        for s in steps:
            ax.scatter(s["step"], 0, color=JUDGEMENT_COLOURS[s["judgement"]], s=60, marker="s")
        ax.set_yticks([])
        ax.set_ylabel(robot, rotation=0, ha="right", va="center")
        errors = case[robot]
        ax.set_title(
            f"{robot}: {errors['errors']} errors ({errors['wrong']} completely wrong, {errors['wrong_support']} wrong support type)",
            fontsize=9,
            loc="left",
        )
    ax = axes[2]
    for row, rule in enumerate(rules):
        for step in rule["in_force"]:
            ax.barh(row, 1, left=step - 0.5, color="#c7e9c0", edgecolor="none")
        for step in rule["active"]:
            ax.barh(row, 1, left=step - 0.5, color="#238b45", edgecolor="none")
    ax.set_yticks(range(len(rules)), [r["says"] for r in rules], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("step")
    handles = [
        plt.Line2D([], [], marker="s", linestyle="", color=c, label=k.replace("_", " "))
        for k, c in JUDGEMENT_COLOURS.items()
    ]
    axes[0].legend(handles=handles, loc="upper right", fontsize=8, ncol=3)
    fig.suptitle(f"Case study ({case['case']}): {case['meal']}", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def imperfect(rows: Sequence[dict[str, Any]], base_errors: float, path: Path) -> None:
    grouped: dict[float, dict[float, list[float]]] = defaultdict(lambda: defaultdict(list))
    for r in rows:
        grouped[r["tau"]][r["accuracy"]].append(r["errors"])
    fig, ax = plt.subplots(figsize=(6, 4))
    for tau, by_p in sorted(grouped.items()):
        levels = sorted(by_p)
        stats = [summarize(by_p[p]) for p in levels]
        ax.errorbar(
            levels,
            [s["mean"] for s in stats],
            yerr=[[s["mean"] - s["low"] for s in stats], [s["high"] - s["mean"] for s in stats]],
            marker="o",
            capsize=3,
            label=f"overlays, τ = {tau:g}",
        )
    ax.axhline(base_errors, color=COLOURS["base"], linestyle="--", label="base policy")
    ax.invert_xaxis()
    ax.set_xlabel("predicate accuracy p")
    ax.set_ylabel("corrections per new meal")
    ax.set_title("Imperfect predicates")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)

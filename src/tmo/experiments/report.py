"""report.md: our numbers beside the paper's, and what they say about its four questions (§4)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from scipy import stats as scipy_stats

from tmo.learning.protocol import AGENTS, summarize

FAMILY_TITLES = {"goal": "goal in the state", "no_goal": "no goal in the state"}


def _errors(rows, **where) -> list[float]:
    return [r["errors"] for r in rows if all(r[k] == v for k, v in where.items())]


def _cell(values: Sequence[float]) -> str:
    s = summarize(values)
    return f"{s['mean']:.2f} [{s['low']:.2f}, {s['high']:.2f}]" if s["n"] else "–"


def _paired(rows, a: str, b: str, **where) -> tuple[float, float, int]:
    """Mean difference a − b over the same meals (and seeds), and the paired t-test's p-value."""

    def key(r):
        return (r["seed"], r["meal"], r.get("training_meals"), r.get("episode"), r["family"])

    first = {
        key(r): r["errors"] for r in rows if r["agent"] == a and all(r[k] == v for k, v in where.items())
    }
    second = {
        key(r): r["errors"] for r in rows if r["agent"] == b and all(r[k] == v for k, v in where.items())
    }
    shared = sorted(set(first) & set(second))
    x, y = np.array([first[k] for k in shared], float), np.array([second[k] for k in shared], float)
    if len(shared) < 2 or np.allclose(x, y):
        return float(np.mean(x - y)) if shared else float("nan"), 1.0, len(shared)
    return float(np.mean(x - y)), float(scipy_stats.ttest_rel(x, y).pvalue), len(shared)


def _welch(x: Sequence[float], y: Sequence[float]) -> float:
    if len(x) < 2 or len(y) < 2 or (np.var(x) == 0 and np.var(y) == 0):
        return 1.0
    return float(scipy_stats.ttest_ind(x, y, equal_var=False).pvalue)


def write_report(
    fig3: Sequence[dict[str, Any]],
    fig4: Sequence[dict[str, Any]],
    cases: Sequence[dict[str, Any]],
    imperfect: Sequence[dict[str, Any]],
    base_reference: float,
    manifest: dict[str, Any],
) -> str:
    protocol = manifest["protocol"]
    out = ["# Reproduction report", ""]
    kind = "quick (reduced)" if protocol["quick"] else "full"
    out += [
        f"Protocol: {kind} — seeds {list(protocol['seeds'])}; Fig. 3: {list(protocol['training_sizes'])} training "
        f"meals × {protocol['epochs']} epochs, tested on {protocol['test_meals']} new meals; Fig. 4: "
        f"{protocol['fig4_meals']} meals × {protocol['fig4_episodes']} episodes, retrained {protocol['retrain_episodes']} "
        f"episodes on each of {protocol['retrain_meals']} new meals. Wall time {manifest['seconds']:.0f} s with "
        f"{manifest['workers']} workers on {manifest['cores']} cores. Errors are the person's corrections: completely "
        "wrong actions plus wrong support types. Intervals are 95% t-intervals over meals (and seeds); p-values are "
        "paired t-tests over the same meals unless said otherwise.",
        "",
    ]
    if protocol["quick"]:
        out += [
            "**This is the quick protocol: its numbers show the pipeline works, not what the paper's protocol gives.**",
            "",
        ]

    # -- Fig. 3 ------------------------------------------------------------------------------
    out += ["## Fig. 3: new meal preferences, no training", ""]
    out += [
        "| family | training meals | base | overlays | shields | overlays − base (p) |",
        "|---|---|---|---|---|---|",
    ]
    sizes = sorted({r["training_meals"] for r in fig3})
    for family in FAMILY_TITLES:
        for size in sizes:
            cells = [_cell(_errors(fig3, family=family, training_meals=size, agent=a)) for a in AGENTS]
            diff, p, _ = _paired(fig3, "overlay", "base", family=family, training_meals=size)
            out.append(
                f"| {FAMILY_TITLES[family]} | {size} | {' | '.join(cells)} | {diff:+.2f} (p={p:.2g}) |"
            )
    out += [
        "",
        "The paper gives Fig. 3 as a chart without numbers; its claims are that overlays typically outperform the base "
        "model and the shields, that shields do worst, and that goal conditioning makes no significant difference.",
        "",
    ]

    # -- Fig. 4 and Tables 3–5 ------------------------------------------------------------------
    episodes = sorted({r["episode"] for r in fig4})
    out += ["## Fig. 4 and Tables 3–5: learning new preferences", ""]
    out += [
        "The paper's Tables 3–5 are in its appendix, which is not in the text we have; below, our Table 3 (goal in the "
        "state) and Table 4 (no goal) give the corrections per retraining episode, and Table 5 the change from the "
        "first episode to the last.",
        "",
    ]
    for number, family in ((3, "goal"), (4, "no_goal")):
        out += [
            f"**Table {number}** ({FAMILY_TITLES[family]}): corrections per episode, mean [95% interval]",
            "",
        ]
        out += ["| episode | " + " | ".join(AGENTS) + " |", "|---|" + "---|" * len(AGENTS)]
        for episode in episodes:
            cells = [_cell(_errors(fig4, family=family, agent=a, episode=episode)) for a in AGENTS]
            out.append(f"| {episode} | " + " | ".join(cells) + " |")
        out.append("")
    first, last = episodes[0], episodes[-1]
    out += ["**Table 5**: first episode → last, per agent and family", ""]
    out += ["| family | agent | first | last | change | p (first vs last) |", "|---|---|---|---|---|---|"]
    improvement: dict[tuple[str, str], float] = {}
    final: dict[tuple[str, str], float] = {}
    for family in FAMILY_TITLES:
        for agent in AGENTS:
            a = _errors(fig4, family=family, agent=agent, episode=first)
            b = _errors(fig4, family=family, agent=agent, episode=last)
            change = float(np.mean(b) - np.mean(a))
            improvement[family, agent], final[family, agent] = change, float(np.mean(b))
            p = float(scipy_stats.ttest_rel(a, b).pvalue) if len(a) > 1 and not np.allclose(a, b) else 1.0
            out.append(
                f"| {FAMILY_TITLES[family]} | {agent} | {np.mean(a):.2f} | {np.mean(b):.2f} | {change:+.2f} | {p:.2g} |"
            )
    out += [
        "",
        "The paper claims: base and overlay models both improve substantially over the 10 episodes, the overlay model "
        "faster and to the lowest error rate; the shield model does worst and does not improve substantially.",
        "",
    ]

    # -- case studies -----------------------------------------------------------------------
    out += ["## The case studies (§5.2, Fig. 5)", ""]
    out += [
        "| case | meal (our reading) | base: ours (wrong + support) | base: paper | overlays: ours | overlays: paper |",
        "|---|---|---|---|---|---|",
    ]
    for case in cases:
        paper = case["paper"]
        paper_base = f"{paper['base']}" + (
            f" ({paper['base_wrong']} + {paper['base_wrong_support']})" if "base_wrong" in paper else ""
        )
        base = case["base"]
        out.append(
            f"| ({case['case']}) | {case['meal']} | {base['errors']} ({base['wrong']} + {base['wrong_support']}) | "
            f"{paper_base} | {case['overlay']['errors']} | {paper['overlay']} |"
        )
    out += [
        "",
        "Each case's directives and the step at which each was given are in case_studies.json; timelines in case_*.png.",
        "",
    ]

    # -- imperfect predicates ------------------------------------------------------------------
    out += ["## Beyond the paper: imperfect predicates", ""]
    taus = sorted({r["tau"] for r in imperfect})
    levels = sorted({r["accuracy"] for r in imperfect}, reverse=True)
    out += [
        "| accuracy p | " + " | ".join(f"overlays, τ = {t:g}" for t in taus) + " | base |",
        "|---|" + "---|" * (len(taus) + 1),
    ]
    for p in levels:
        out.append(
            f"| {p:g} | "
            + " | ".join(_cell(_errors(imperfect, accuracy=p, tau=t)) for t in taus)
            + f" | {base_reference:.2f} |"
        )
    out += [""]

    # -- the four questions ------------------------------------------------------------------------
    out += ["## The paper's questions (§4), answered by these data", ""]
    out += [_rq1(fig3, cases), "", _rq2(improvement, final), "", _rq3(fig3, fig4), "", _rq4(fig3, final), ""]
    return "\n".join(out) + "\n"


def _rq1(fig3, cases) -> str:
    diff, p, n = _paired(fig3, "overlay", "base")
    base, overlay = np.mean(_errors(fig3, agent="base")), np.mean(_errors(fig3, agent="overlay"))
    fewer = sum(c["overlay"]["errors"] < c["base"]["errors"] for c in cases)
    listed = ", ".join(f"({c['case']}) {c['overlay']['errors']} vs {c['base']['errors']}" for c in cases)
    verdict = "supports" if diff < 0 and p < 0.05 else "does not support"
    return (
        f"**(1) Can overlays give immediate adaptation to new preferences?** Our data {verdict} the paper's yes. Over "
        f"all Fig. 3 configurations, new meals took {overlay:.2f} corrections with overlays against {base:.2f} without "
        f"({diff:+.2f} per meal over {n} paired meals, p = {p:.2g}). In the case studies, where the rules came and went "
        f"during the meal, the overlay robot needed fewer corrections than the base robot in {fewer} of {len(cases)} "
        f"cases ({listed}; the "
        "paper: 2 vs 14, 2 vs 6, 0 vs 3)."
    )


def _rq2(improvement, final) -> str:
    agents = ("base", "overlay", "shield")
    parts = []
    for family in ("goal", "no_goal"):
        lowest = min(agents, key=lambda a: final[family, a])
        fastest = min(agents, key=lambda a: improvement[family, a])
        parts.append(
            f"{FAMILY_TITLES[family]}: overlays {improvement[family, 'overlay']:+.2f} to {final[family, 'overlay']:.2f}, "
            f"base {improvement[family, 'base']:+.2f} to {final[family, 'base']:.2f}, shields "
            f"{improvement[family, 'shield']:+.2f} to {final[family, 'shield']:.2f} (lowest at the end: {lowest}; "
            f"largest drop: {fastest})"
        )
    lowest_overlay = all(min(agents, key=lambda a: final[f, a]) == "overlay" for f in ("goal", "no_goal"))
    fastest_overlay = all(
        min(agents, key=lambda a: improvement[f, a]) == "overlay" for f in ("goal", "no_goal")
    )
    return (
        "**(2) Do overlays help learn new preferences?** The paper: base and overlays improve substantially, overlays "
        "fastest and to the lowest error; shields barely improve. From the first retraining episode to the last — "
        + "; ".join(parts)
        + f". Overlays end lowest in {'both families' if lowest_overlay else 'not both families'}, and improve "
        f"fastest in {'both' if fastest_overlay else 'not both'}; Table 5 gives the significance of each change."
    )


def _rq3(fig3, fig4) -> str:
    parts = []
    for agent in AGENTS:
        g, n = _errors(fig3, family="goal", agent=agent), _errors(fig3, family="no_goal", agent=agent)
        parts.append(f"{agent} {np.mean(g):.2f} vs {np.mean(n):.2f} (Welch p = {_welch(g, n):.2g})")
    significant = any(float(s.split("p = ")[1].rstrip(")")) < 0.05 for s in parts)
    return (
        "**(3) Do overlays adapt without a goal in the state?** "
        f"{'The paper found no significant difference between the families; neither do we' if not significant else 'The paper found no significant difference between the families; we do, for at least one agent'}"
        f" (Fig. 3, with vs without the goal: {'; '.join(parts)})."
    )


def _rq4(fig3, final) -> str:
    shield, base = np.mean(_errors(fig3, agent="shield")), np.mean(_errors(fig3, agent="base"))
    diff, p, _ = _paired(fig3, "overlay", "shield")
    worse = shield > base
    return (
        "**(4) How do overlays compare with shields?** "
        f"Overlays needed {diff:+.2f} corrections per new meal relative to shields (p = {p:.2g}). The paper found "
        f"shields under-performing even the base policy; here shields {'did' if worse else 'did not'} "
        f"({shield:.2f} vs the base's {base:.2f} in Fig. 3; after retraining {final['goal', 'shield']:.2f} and "
        f"{final['no_goal', 'shield']:.2f} against the overlays' {final['goal', 'overlay']:.2f} and "
        f"{final['no_goal', 'overlay']:.2f})."
    )

"""report.md: our numbers beside the paper's, and what they say about its four questions (§4)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from scipy import stats as scipy_stats

from tmo.learning.dqn import DUE
from tmo.learning.protocol import AGENTS, summarize

FAMILY_TITLES = {"goal": "goal in the state", "no_goal": "no goal in the state"}
TRAINING_TITLES = {"fig3": "Fig. 3", "fig3_budget": "Fig. 3 with 500 episodes", "fig4": "Fig. 4"}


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
    *,
    floor: dict[str, dict[str, float]] | None = None,
    curve: Sequence[dict[str, Any]] = (),
    fit: Sequence[dict[str, Any]] = (),
    changes: Sequence[dict[str, Any]] = (),
    fig3_budget: Sequence[dict[str, Any]] = (),
    ablation: Sequence[dict[str, Any]] = (),
) -> str:
    protocol = manifest["protocol"]
    out = ["# Reproduction report", ""]
    kind = "quick (reduced)" if protocol["quick"] else "full"
    out += [
        f"Protocol: {kind} — seeds {list(protocol['seeds'])}; Fig. 3: {list(protocol['training_sizes'])} training "
        f"meals × {protocol['epochs']} epochs, tested on {protocol['test_meals']} new meals; Fig. 4: "
        f"{protocol['fig4_meals']} meals × {protocol['fig4_episodes']} episodes, retrained {protocol['retrain_episodes']} "
        f"episodes on each of {protocol['retrain_meals']} new meals. Wall time {manifest['seconds']:.0f} s with "
        f"{_where(manifest)}. Errors are the person's corrections: completely "
        "wrong actions plus wrong support types. Intervals are 95% t-intervals over meals (and seeds); p-values are "
        "paired t-tests over the same meals unless said otherwise. The overlay agents differ only in the generated "
        'support overlay: "overlay" applies the paper\'s printed transfer as a replacement (the desired twin takes the '
        "larger of the pair's probabilities), \"overlay-transfer\" moves the probability as the paper's text reads, "
        '"overlay-mask" prohibits the undesired twins as the authors\' code did.',
        "",
        f"Computed with torch {manifest.get('torch', '?')} ({manifest.get('torch_blas', '?')}, "
        f"{manifest.get('torch_cpu_capability', '?')}, {manifest.get('torch_threads', '?')} thread), numpy "
        f"{manifest.get('numpy', '?')} ({manifest.get('numpy_blas', '?')}) on {manifest.get('cpu', '?')}.",
        "",
    ]
    if protocol["quick"]:
        out += [
            "**This is the quick protocol: its numbers show the pipeline works, not what the paper's protocol gives.**",
            "",
        ]

    out += _health(curve, fit)

    # -- Fig. 3 ------------------------------------------------------------------------------
    out += ["## Fig. 3: new meal preferences, no training", ""]
    out += [
        "| family | training meals | fit: base on its training meals | base | overlays | overlays (transfer) "
        "| overlays (mask) | shields | overlays − base (p) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    sizes = sorted({r["training_meals"] for r in fig3})
    for family in FAMILY_TITLES:
        for size in sizes:
            cells = [_cell(_errors(fig3, family=family, training_meals=size, agent=a)) for a in AGENTS]
            own = _cell(_errors(fit, of="fig3", family=family, training_meals=size))
            diff, p, _ = _paired(fig3, "overlay", "base", family=family, training_meals=size)
            out.append(
                f"| {FAMILY_TITLES[family]} | {size} | {own} | {' | '.join(cells)} | {diff:+.2f} (p={p:.2g}) |"
            )
    out += [
        "",
        "The paper gives Fig. 3 as a chart without numbers; its claims are that overlays typically outperform the base "
        "model and the shields, that shields do worst, and that goal conditioning makes no significant difference.",
        "",
    ]
    out += _floor(floor)
    out += _counted_both_ways(fig3)
    out += _timing(fig3, changes, cases)
    out += _what_changed(changes)
    out += _budget(fig3, fig3_budget)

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
        "| case | meal (our reading) | base: ours (wrong + support) | base: paper | overlays: ours | overlays: ours, "
        "transfers moving | overlays: paper |",
        "|---|---|---|---|---|---|---|",
    ]
    for case in cases:
        paper = case["paper"]
        paper_base = f"{paper['base']}" + (
            f" ({paper['base_wrong']} + {paper['base_wrong_support']})" if "base_wrong" in paper else ""
        )
        base = case["base"]
        out.append(
            f"| ({case['case']}) | {case['meal']} | {base['errors']} ({base['wrong']} + {base['wrong_support']}) | "
            f"{paper_base} | {case['overlay']['errors']} | {case.get('overlay_move', {}).get('errors', '–')} | "
            f"{paper['overlay']} |"
        )
    out += [
        "",
        "Each case's directives and the step at which each was given are in case_studies.json; timelines in case_*.png. "
        "Of the overlay robot's errors, a step of the meal taken before it was due: "
        + ", ".join(f"({c['case']}) {c['overlay'].get('wrong_moment', '–')}" for c in cases)
        + "; of the base robot's: "
        + ", ".join(f"({c['case']}) {c['base'].get('wrong_moment', '–')}" for c in cases)
        + ". "
        + _worse_timed_cases(cases, "overlay")
        + " With the sentences' transfers moving probability instead: "
        + _worse_timed_cases(cases, "overlay_move"),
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

    out += _ablations(ablation)

    # -- the four questions ------------------------------------------------------------------------
    out += ["## The paper's questions (§4), answered by these data", ""]
    out += [
        _rq1(fig3, cases),
        "",
        _rq2(improvement, final),
        "",
        _rq3(fig3, fig4),
        "",
        _rq4(fig3, final, changes),
        "",
    ]
    return "\n".join(out) + "\n"


def _mean(values: Sequence[float]) -> str:
    return f"{np.mean(values):.2f}" if len(values) else "–"


def _health(curve, fit) -> list[str]:
    if not curve:
        return []
    out = ["## The learners' health", ""]
    out += [
        "Every reward lies in [−1, 1], so no return exceeds 1/(1 − γ) = 100 in size: a larger |Q| means the learner "
        "has diverged. (The rewards bound it more tightly still: a step costs at most 0.5 and a meal earns at most "
        "0.5 + 1.0, so Q lies in [−50, 1.5] — truncated episodes bootstrap.) The curves of the Fig. 4 trainings are in "
        "training.png.",
        "",
        "| training | family | largest |Q| in training | largest |Q|, final greedy pass | corrections per meal, "
        "first → last epoch | fit: corrections on its training meals |",
        "|---|---|---|---|---|---|",
    ]
    for of, size in sorted({(r["of"], r["training_meals"]) for r in curve}):
        for family in FAMILY_TITLES:
            points = [
                r for r in curve if r["of"] == of and r["training_meals"] == size and r["family"] == family
            ]
            if not points:
                continue
            own = [r for r in fit if r["of"] == of and r["training_meals"] == size and r["family"] == family]
            last = max(r["epoch"] for r in points)
            first_c = [r["corrections_per_meal"] for r in points if r["epoch"] == 1]
            last_c = [r["corrections_per_meal"] for r in points if r["epoch"] == last]
            out.append(
                f"| {TRAINING_TITLES[of]}, {size} meals | {FAMILY_TITLES[family]} | "
                f"{max(r['max_abs_q'] for r in points):.3g} | {max((r['max_abs_q'] for r in own), default=float('nan')):.3g} | "
                f"{np.mean(first_c):.2f} → {np.mean(last_c):.2f} | {_cell([r['errors'] for r in own])} |"
            )
    return [*out, ""]


def _floor(floor) -> list[str]:
    if not floor:
        return []

    def get(key, what="errors"):
        return floor.get(key, {}).get(what, float("nan"))

    return [
        f"**The aliasing floor** (tmo.experiments.floor): along every perfect path of all 520 meals, the best map from "
        f"observation to action still needs {get('goal'):.2f} corrections per meal with the goal in the state and "
        f"{get('no_goal'):.2f} without ({get('goal', 'weighted'):.2f} and {get('no_goal', 'weighted'):.2f} counting a "
        f"wrong support type as half). No base policy can do better on average over all meals; the observation never "
        f"records the support type the person wants. With two features remembering the last support type the person "
        f"accepted (beyond the paper) the floor falls to {get('goal+memory'):.2f} and {get('no_goal+memory'):.2f}.",
        "",
    ]


def _counted_both_ways(fig3) -> list[str]:
    out = [
        "**Counted both ways** (Fig. 3, all configurations): corrections per new meal as we count them, and as the "
        "known implementation does (a wrong support type is half an error).",
        "",
        "| count | " + " | ".join(AGENTS) + " |",
        "|---|" + "---|" * len(AGENTS),
    ]
    ours = [_mean([r["errors"] for r in fig3 if r["agent"] == a]) for a in AGENTS]
    half = [_mean([r["wrong"] + 0.5 * r["wrong_support"] for r in fig3 if r["agent"] == a]) for a in AGENTS]
    out += [f"| ours | {' | '.join(ours)} |", f"| wrong support = 0.5 | {' | '.join(half)} |", ""]
    return out


def _timing(fig3, changes, cases) -> list[str]:
    if "wrong_moment" not in (fig3[0] if fig3 else {}):
        return []
    per_agent = {a: [r["wrong_moment"] for r in fig3 if r["agent"] == a] for a in AGENTS}

    def timed(agent: str, early: str, due: str) -> int:
        """Changes in which the `early` side took a step early while the `due` side's choice was due."""
        return sum(
            r["count"]
            for r in changes
            if r["agent"] == agent and r["of"] == "fig3" and r[early] == "early" and r[due] in DUE
        )

    worse = {a: timed(a, "chosen", "base") for a in AGENTS}
    better = {a: timed(a, "base", "chosen") for a in AGENTS}
    out = [
        "**Right step, wrong moment** (Fig. 3, all configurations): a completely wrong action that is a step of the "
        "meal not yet due. Along each robot's own path, per meal; and, in the same states, how often an agent took "
        "a step early where the base's own choice was due (worse timed) or the other way round (better timed), in all.",
        "",
        "| | " + " | ".join(AGENTS) + " |",
        "|---|" + "---|" * len(AGENTS),
        "| wrong moment per meal | " + " | ".join(_mean(per_agent[a]) for a in AGENTS) + " |",
        "| worse timed than the base, same state | "
        + " | ".join(str(worse[a]) if a != "base" else "–" for a in AGENTS)
        + " |",
        "| better timed than the base, same state | "
        + " | ".join(str(better[a]) if a != "base" else "–" for a in AGENTS)
        + " |",
        "",
    ]
    return out


def _what_changed(changes) -> list[str]:
    rows = [r for r in changes if r["of"] == "fig3" and r["agent"] != "base"]
    if not rows:
        return []
    out = [
        "**What each mechanism changed** (Fig. 3, all configurations, in the same states): where an agent chose "
        "otherwise than the base would have, what made it (for shields, which shield), and how the person would "
        "have judged the base's choice and the agent's. *Removed*: the base's choice was an error and the agent's "
        "is right; *added*: the other way round.",
        "",
        "| agent | via | changed | removed | added | both wrong |",
        "|---|---|---|---|---|---|",
    ]
    for agent, via in sorted({(r["agent"], r["via"]) for r in rows}):
        mine = [r for r in rows if r["agent"] == agent and r["via"] == via]
        total = sum(r["count"] for r in mine)
        removed = sum(r["count"] for r in mine if r["base"] != "correct" and r["chosen"] == "correct")
        added = sum(r["count"] for r in mine if r["base"] == "correct" and r["chosen"] != "correct")
        out.append(f"| {agent} | {via} | {total} | {removed} | {added} | {total - removed - added} |")
    return [*out, ""]


def _budget(fig3, budget) -> list[str]:
    if not budget:
        return []
    out = [
        "**The known implementation's budget**: Fig. 3 trained 500 episodes at every size instead of 50 epochs.",
        "",
        "| family | training meals | base: 50 epochs | base: 500 episodes | overlays: 50 epochs | overlays: 500 episodes |",
        "|---|---|---|---|---|---|",
    ]
    for family in FAMILY_TITLES:
        for size in sorted({r["training_meals"] for r in budget}):
            cells = [
                _cell(_errors(rows, family=family, training_meals=size, agent=agent))
                for agent in ("base", "overlay")
                for rows in (fig3, budget)
            ]
            out.append(f"| {FAMILY_TITLES[family]} | {size} | {' | '.join(cells)} |")
    return [*out, ""]


def _ablations(rows) -> list[str]:
    if not rows:
        return []
    from tmo.experiments.ablations import VARIANTS

    out = [
        "## Our settings against the known implementation's, one at a time",
        "",
        "The Fig. 4 setting (goal in the state, 50 meals × 500 episodes), every seed; tested on the new meals, and "
        "retrained 10 episodes on the first of them (first → last episode).",
        "",
        "| variant | largest |Q| in training | fit: base on its training meals | base, new meals | overlays, new meals "
        "| base retrained | overlays retrained |",
        "|---|---|---|---|---|---|---|",
    ]
    for variant in [v for v in VARIANTS if any(r["variant"] == v for r in rows)]:
        mine = [r for r in rows if r["variant"] == variant]

        def errors(phase, agent="base", mine=mine):
            return [r["errors"] for r in mine if r["phase"] == phase and r["agent"] == agent]

        q = max(r["max_abs_q"] for r in mine if r["phase"] == "training")
        out.append(
            f"| {variant} | {q:.3g} | {_cell(errors('fit'))} | {_cell(errors('test'))} | "
            f"{_cell(errors('test', 'overlay'))} | {_mean(errors('retrain_first'))} → {_mean(errors('retrain_last'))} | "
            f"{_mean(errors('retrain_first', 'overlay'))} → {_mean(errors('retrain_last', 'overlay'))} |"
        )
    out += [
        "",
        *(f"- {name}: {text}" for name, text in VARIANTS.items() if any(r["variant"] == name for r in rows)),
        "",
    ]
    return out + _robustness(rows)


def _robustness(rows) -> list[str]:
    """Ours against ours with the initial weights moved in the last bits: each headline figure's
    change beside the half-width of its 95% interval over meals and seeds, and beside that of the
    interval over the seeds' means alone (the variation between trainings)."""
    if not {"ours", "last bits perturbed"} <= {r["variant"] for r in rows}:
        return []
    parts, within_meals, within_seeds = [], True, True
    for label, phase, agent in (
        ("base on new meals", "test", "base"),
        ("overlays on new meals", "test", "overlay"),
        ("base, last retraining episode", "retrain_last", "base"),
        ("overlays, last retraining episode", "retrain_last", "overlay"),
    ):

        def errors(variant, phase=phase, agent=agent):
            return [
                r for r in rows if r["variant"] == variant and r["phase"] == phase and r["agent"] == agent
            ]

        ours, moved = errors("ours"), errors("last bits perturbed")
        over_meals = summarize([r["errors"] for r in ours])
        seeds = sorted({r["seed"] for r in ours})
        over_seeds = summarize([np.mean([r["errors"] for r in ours if r["seed"] == s]) for s in seeds])
        change = float(np.mean([r["errors"] for r in moved]) - over_meals["mean"])
        half_meals = (over_meals["high"] - over_meals["low"]) / 2
        half_seeds = (over_seeds["high"] - over_seeds["low"]) / 2
        within_meals &= abs(change) < half_meals
        within_seeds &= abs(change) < half_seeds
        parts.append(
            f"{label} {over_meals['mean']:.2f} → {over_meals['mean'] + change:.2f} ({change:+.2f}; half-widths "
            f"{half_meals:.2f} over meals and seeds, {half_seeds:.2f} over the seeds' means)"
        )
    verdict = (
        "every figure moved by less than the half-width of its interval over meals and seeds"
        if within_meals
        else "some figure moved by more than the half-width of its interval over meals and seeds"
        + (
            ", though by less than that over the seeds' means: a last-bit change is a new training, and the "
            "intervals over meals understate how much trainings differ"
            if within_seeds
            else ""
        )
    )
    return [
        "**Floating-point noise.** The same trainings with every initial weight moved by one unit in the last place: "
        + "; ".join(parts)
        + f". So {verdict}.",
        "",
    ]


def _worse_timed_cases(cases, robot: str) -> str:
    """The steps where the case studies' rules made the robot early while the base had it right."""
    parts = []
    for case in cases:
        worse = case.get(robot, {}).get("worse_timed", [])
        if not worse:
            continue
        said = "; ".join(f'"{text}"' for text in sorted({t for w in worse for t in w["rules"]}))
        parts.append(f"({case['case']}) {len(worse)} (rules in force: {said})")
    if not parts:
        return (
            "In no case did the rules make the robot take a step early where the base's own choice was due."
        )
    return "Steps the rules made early where the base's own choice was due: " + ", ".join(parts) + "."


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


def _rq4(fig3, final, changes=()) -> str:
    shield, base = np.mean(_errors(fig3, agent="shield")), np.mean(_errors(fig3, agent="base"))
    diff, p, _ = _paired(fig3, "overlay", "shield")
    worse = shield > base
    text = (
        "**(4) How do overlays compare with shields?** "
        f"Overlays needed {diff:+.2f} corrections per new meal relative to shields (p = {p:.2g}). The paper found "
        f"shields under-performing even the base policy; here shields {'did' if worse else 'did not'} "
        f"({shield:.2f} vs the base's {base:.2f} in Fig. 3; after retraining {final['goal', 'shield']:.2f} and "
        f"{final['no_goal', 'shield']:.2f} against the overlays' {final['goal', 'overlay']:.2f} and "
        f"{final['no_goal', 'overlay']:.2f})."
    )
    mine = [r for r in changes if r["of"] == "fig3" and r["agent"] == "shield"]
    if not worse and mine:
        meals = len(
            {(r["seed"], r["family"], r["training_meals"], r["meal"]) for r in fig3 if r["agent"] == "shield"}
        )
        removed = {}
        for r in mine:
            if r["base"] != "correct" and r["chosen"] == "correct":
                removed[r["via"]] = removed.get(r["via"], 0) + r["count"]
        added = sum(r["count"] for r in mine if r["base"] == "correct" and r["chosen"] != "correct")
        listed = ", ".join(
            f"{via} {n / meals:.2f}" for via, n in sorted(removed.items(), key=lambda kv: -kv[1])
        )
        text += (
            f" Why: in the states it met, the shield set turned {sum(removed.values()) / meals:.2f} of the base's "
            f"errors per meal into right actions ({listed}) and {added / meals:.2f} right actions into errors: our "
            "shields hand over the whole support-type preference, which no observation records (the aliasing floor), "
            "and the pastry and the liquid; van Waveren's shielded training, which the paper blames, matters only "
            "once the policy is retrained (Table 5)."
        )
    return text


def _where(manifest: dict[str, Any]) -> str:
    """Where the jobs ran, as the manifest records it."""
    if manifest.get("executor") == "ray":
        return (
            f"Ray tasks ({manifest.get('address', 'local')} instance: {manifest.get('cluster_cpus', '?')} CPUs "
            f"on {manifest.get('nodes', '?')} node(s))"
        )
    return f"{manifest.get('workers', '?')} workers on {manifest.get('cores', '?')} cores"

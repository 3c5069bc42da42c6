"""report.md and summary.json: our numbers beside the paper's, and what they say about its four
questions (§4).

Every interval and test is over trainings (tmo.experiments.stats): a Fig. 3 training is one seed
of one family and training size, a Fig. 4 training one seed of one family; agents tested on the
same trainings are compared paired. Numbers over meals are descriptions only.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from tmo.experiments.case_studies import CASE_READING, ROBOTS, ranges
from tmo.experiments.jobs import LONG_AGENTS
from tmo.experiments.stats import (
    RETRAINING,
    TRAINING,
    Interval,
    Paired,
    compare,
    interval,
    over_trainings,
    paired,
    per_training,
)
from tmo.learning.dqn import DUE
from tmo.learning.generation import HEADLINE_FORM
from tmo.learning.protocol import AGENTS, HEADLINE_OVERLAY, OVERLAY_AGENTS, SUGGEST_AGENTS

FAMILY_TITLES = {"goal": "goal in the state", "no_goal": "no goal in the state"}
TRAINING_TITLES = {
    "fig3": "Fig. 3",
    "fig3_budget": "Fig. 3 with 500 episodes",
    "fig3_long": "Fig. 3 trained on",
    "fig4": "Fig. 4",
}
FORMS = {
    "copy": "Algorithm 1's line 13 as printed (the target takes the source's probability, the source keeps its own)",
    "move": "the paper's text, §3.2 (probability moves from the undesired twin to the desired one)",
    "mask": "the authors' simulation code (a prohibit of the undesired twins)",
    "replace": "ours, beyond the paper (the desired twin takes the larger of the pair's probabilities)",
}
SHORT = {
    "base": "base",
    "overlay-copy": "copy",
    "overlay-move": "move",
    "overlay-mask": "mask",
    "overlay-replace": "replace (ours)",
    "shield": "shields",
    "shield-paper": "shields, the paper's list",
    "suggest": "suggest (ours)",
    "overlay-suggest": "mask + suggest (ours)",
}
OVERLAYS = tuple(OVERLAY_AGENTS)
SHIELD = "shield"  # the headline shields: the known implementation's set, with the liquid alternative
SEED = ("seed",)


def _short(agent: str) -> str:
    return SHORT.get(agent, agent)


def _title(agent: str) -> str:
    if agent in OVERLAY_AGENTS:
        form = OVERLAY_AGENTS[agent]
        return f"overlays, {form}" + (" (headline)" if agent == HEADLINE_OVERLAY else "")
    return _short(agent)


def _verdict(result: Paired, fewer: str = "fewer", more: str = "more") -> str:
    """A paired difference in words: which way, if the test over trainings says so."""
    if result.n < 2 or not np.isfinite(result.p):
        return "untested"
    if result.p >= 0.05:
        return "no significant difference"
    return fewer if result.diff < 0 else more


def _against(result: Paired, other: str) -> str:
    verdict = _verdict(result, "lower", "higher")
    return f"{verdict} than {other}" if verdict in ("lower", "higher") else f"{verdict} from {other}"


def _agents_in(rows) -> list[str]:
    present = {r["agent"] for r in rows}
    return [a for a in AGENTS if a in present]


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
    fig3_long: Sequence[dict[str, Any]] = (),
    ablation: Sequence[dict[str, Any]] = (),
) -> str:
    protocol = manifest["protocol"]
    out = ["# Reproduction report", ""]
    kind = "quick (reduced)" if protocol["quick"] else "full"
    seeds = list(protocol["seeds"])
    out += [
        f"Protocol: {kind} — seeds {seeds}; Fig. 3: {list(protocol['training_sizes'])} training "
        f"meals × {protocol['epochs']} epochs, tested on {protocol['test_meals']} new meals; Fig. 4: "
        f"{protocol['fig4_meals']} meals × {protocol['fig4_episodes']} episodes, retrained {protocol['retrain_episodes']} "
        f"episodes on each of {protocol['retrain_meals']} new meals. Wall time {manifest['seconds']:.0f} s with "
        f"{_where(manifest)}{_reused(manifest)}. Errors are the person's corrections: completely wrong actions plus wrong support types.",
        "",
        "**The support overlay's four forms.** The overlay agents differ only in the generated support-type "
        "overlay: "
        + "; ".join(f"*{form}*: {text}" for form, text in FORMS.items())
        + ". The headline — the first "
        f"table and the answers to the paper's questions — rests on *{HEADLINE_FORM}*, the form of the code that "
        "produced the paper's figures; *replace* is ours and beyond the paper, shown beside. The headline shields are "
        "the known implementation's set, which has a liquid alternative (gather(milk) ↔ gather(measuringcup)) the "
        "paper does not list; the set as the paper lists it is shown beside.",
        "",
        "**Statistics.** The unit is the training: each training (a seed of one family and training size in Fig. 3, "
        "a seed of one family in Fig. 4) is one observation, the mean over its meals. Intervals are 95% t-intervals "
        "over trainings; p-values are paired t-tests over the same trainings (two-sided). A training's meals share "
        "its network, so they are never counted as independent; and one seed's trainings share their initial "
        "weights and test meals, so each headline test is also given over the seeds alone (each seed's "
        "configurations pooled first).",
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
    out += _headline(fig3, fig4, cases)
    out += _claims(fig3, fig4, cases)
    out += _forms_table(fig3, fig4)
    out += _health(curve, fit)

    # -- Fig. 3 ------------------------------------------------------------------------------
    agents = _agents_in(fig3)
    out += ["## Fig. 3: new meal preferences, no training", ""]
    out += [
        "Corrections per new meal: the mean over the trainings of each configuration (one per seed) and its 95% "
        "interval over them; the fit is the base on its own training meals.",
        "",
        "| family | training meals | fit | "
        + " | ".join(_short(a) for a in agents)
        + f" | {SHORT[HEADLINE_OVERLAY]} − base |",
        "|---|---|---|" + "---|" * (len(agents) + 1),
    ]
    for family in FAMILY_TITLES:
        for size in sorted({r["training_meals"] for r in fig3}):
            cells = [over_trainings(fig3, family=family, training_meals=size, agent=a).cell() for a in agents]
            own = over_trainings(fit, of="fig3", family=family, training_meals=size).cell()
            diff = compare(
                fig3, {"agent": HEADLINE_OVERLAY}, {"agent": "base"}, family=family, training_meals=size
            )
            out.append(f"| {FAMILY_TITLES[family]} | {size} | {own} | {' | '.join(cells)} | {diff.text()} |")
    out += [
        "",
        "The paper gives Fig. 3 as a chart without numbers; its claims are that overlays typically outperform the base "
        "model and the shields, that shields do worst, and that goal conditioning makes no significant difference.",
        "",
    ]
    out += _floor(floor)
    out += _counted_both_ways(fig3)
    out += _timing(fig3, changes)
    out += _what_changed(changes, fig3)
    out += _budget(fig3, fig3_budget)
    out += _longer(fig3, fig3_long, curve, protocol)
    out += _shield_sets(fig3, fig4)

    # -- Fig. 4 and Tables 3–5 ------------------------------------------------------------------
    out += _fig4(fig4)
    out += _suggestions(fig3, fig4)

    # -- case studies -----------------------------------------------------------------------
    out += _cases(cases)

    # -- imperfect predicates ------------------------------------------------------------------
    out += _imperfect(imperfect, base_reference, seeds[0] if seeds else 0)
    out += _ablations(ablation)

    # -- the four questions ------------------------------------------------------------------------
    out += ["## The paper's questions (§4), answered by these data", ""]
    out += [_rq1(fig3, cases), "", _rq2(fig4), "", _rq3(fig3, fig4), "", _rq4(fig3, fig4, changes), ""]
    return "\n".join(out) + "\n"


# -- the headline ---------------------------------------------------------------------------------


def _last_episode(fig4) -> int:
    return max((r["episode"] for r in fig4), default=0)


def _headline(fig3, fig4, cases) -> list[str]:
    h, s = HEADLINE_OVERLAY, SHIELD
    out = [
        f"## Headline ({HEADLINE_FORM}: the authors' form of the support overlay)",
        "",
        "| figure | the paper | base | overlays | shields | overlays − base | overlays − shields |",
        "|---|---|---|---|---|---|---|",
    ]
    n3 = over_trainings(fig3, agent="base").n
    cells = [over_trainings(fig3, agent=a).cell() for a in ("base", h, s)]
    out.append(
        f"| Fig. 3: corrections per new meal, all configurations ({n3} trainings) | overlays fewer than base and "
        f"shields; shields worst | {' | '.join(cells)} | "
        f"{compare(fig3, {'agent': h}, {'agent': 'base'}).text()} | {compare(fig3, {'agent': h}, {'agent': s}).text()} |"
    )
    last = _last_episode(fig4)
    for family in FAMILY_TITLES:
        where = {"family": family, "episode": last}
        n4 = over_trainings(fig4, RETRAINING, agent="base", **where).n
        if not n4:
            continue
        cells = [over_trainings(fig4, RETRAINING, agent=a, **where).cell() for a in ("base", h, s)]
        out.append(
            f"| Fig. 4, {FAMILY_TITLES[family]}: corrections in retraining episode {last} ({n4} trainings) | overlays "
            f"lowest; shields barely improve | {' | '.join(cells)} | "
            f"{compare(fig4, {'agent': h}, {'agent': 'base'}, RETRAINING, **where).text()} | "
            f"{compare(fig4, {'agent': h}, {'agent': s}, RETRAINING, **where).text()} |"
        )
    for case in cases:
        rows = case.get("over_meals", [])
        if not rows:
            continue
        base, reading = ranges(rows, "base"), ranges(rows, case["reading"])
        out.append(
            f"| Case study ({case['case']}): errors on the chosen meal; median [min, max] over the {base['meals']} meals "
            f"its sentences allow | base {case['paper']['base']}, overlays {case['paper']['overlay']} | "
            f"{base['chosen']:g}; {base['median']:g} [{base['min']:g}, {base['max']:g}] | "
            f"{reading['chosen']:g}; {reading['median']:g} [{reading['min']:g}, {reading['max']:g}] "
            f"(the sentences' transfers read as *{CASE_READING}*) | – | – | – |"
        )
    over_seeds = compare(fig3, {"agent": h}, {"agent": "base"}, SEED)
    versus = compare(fig3, {"agent": h}, {"agent": s}, SEED)
    out += [
        "",
        f"Over the seeds alone (each seed's configurations pooled): overlays − base {over_seeds.text('seeds')}; "
        f"overlays − shields {versus.text('seeds')}.",
        "",
    ]
    return out


def _holds(result: Paired, want: str) -> str:
    """Whether a paired comparison supports a claim that a − b is `want` ("negative": fewer)."""
    if result.n < 2 or not np.isfinite(result.p):
        return f"untested ({result.diff:+.2f})"
    significant = result.p < 0.05
    right_way = result.diff < 0 if want == "negative" else result.diff > 0
    if want == "none":
        word = "holds" if not significant else "does not hold"
    else:
        word = (
            "holds"
            if significant and right_way
            else ("does not hold" if not right_way else "not significant")
        )
    return f"{word} ({result.diff:+.2f}, p = {result.p:.2g})"


def _claims(fig3, fig4, cases) -> list[str]:
    """Each claim of the paper, tested over trainings under each form of the support overlay."""
    forms = [a for a in OVERLAYS if a in {r["agent"] for r in fig3}]
    last = _last_episode(fig4)
    first = min((r["episode"] for r in fig4), default=0)

    def fig4_both(agent, other):
        return compare(fig4, {"agent": agent}, {"agent": other}, RETRAINING, episode=last)

    def faster(agent):
        drops = [
            (_drops(fig4, agent, f, first, last), _drops(fig4, "base", f, first, last)) for f in FAMILY_TITLES
        ]
        mine = {k: v for d, _ in drops for k, v in d.items()}
        base = {k: v for _, d in drops for k, v in d.items()}
        return paired(mine, base)

    claims = [
        ("Fig. 3: overlays need fewer corrections than the base", "negative",
         lambda a: compare(fig3, {"agent": a}, {"agent": "base"})),
        ("Fig. 3: overlays need fewer corrections than the shields", "negative",
         lambda a: compare(fig3, {"agent": a}, {"agent": SHIELD})),
        ("Fig. 3: no significant difference with and without the goal (overlays)", "none",
         lambda a: compare(fig3, {"family": "goal"}, {"family": "no_goal"}, agent=a)),
    ]  # fmt: skip
    if fig4:
        claims += [
            (f"Fig. 4: overlays end lowest, below the base (episode {last})", "negative",
             lambda a: fig4_both(a, "base")),
            (f"Fig. 4: overlays end lowest, below the shields (episode {last})", "negative",
             lambda a: fig4_both(a, SHIELD)),
            ("Fig. 4: overlays improve more rapidly than the base (a larger drop from episode 1)", "negative",
             faster),
        ]  # fmt: skip
    out = [
        "**The paper's claims under each form** (paired over trainings; both families together; a claim *holds* when "
        "the difference goes its way with p < 0.05, a claim of no difference holds when p ≥ 0.05):",
        "",
        "| claim | " + " | ".join(_title(a) for a in forms) + " |",
        "|---|" + "---|" * len(forms),
    ]
    for text, want, test in claims:
        out.append(f"| {text} | " + " | ".join(_holds(test(a), want) for a in forms) + " |")
    shields = compare(fig3, {"agent": SHIELD}, {"agent": "base"})
    out.append(
        f"| Fig. 3: shields do worse than the base (no overlay form involved) | {_holds(shields, 'positive')} |"
        + " |" * (len(forms) - 1)
    )
    if cases and cases[0].get("over_meals"):
        cells = []
        for a in forms:
            robot = a if any(a in r for c in cases for r in c["over_meals"]) else None
            if robot is None:
                cells.append("not a reading of a sentence")
                continue
            rows = [r for c in cases for r in c["over_meals"]]
            fewer = sum(r[robot]["errors"] < r["base"]["errors"] for r in rows)
            cells.append(f"{fewer} of {len(rows)} meals")
        out.append("| Case studies: the overlay robot makes fewer errors than the base (every meal allowed) | "
                   + " | ".join(cells) + " |")  # fmt: skip
    return [*out, ""]


def _forms_table(fig3, fig4) -> list[str]:
    """Every form side by side, with the comparisons the paper's conclusions rest on."""
    last = _last_episode(fig4)
    out = [
        "**The four forms side by side** (the paper's conclusions under each: Fig. 3 over all its trainings, Fig. 4's "
        "last retraining episode over both families' trainings):",
        "",
        "| form | Fig. 3 | − base | − shields | Fig. 4, last episode | − base | − shields |",
        "|---|---|---|---|---|---|---|",
    ]
    rows = [("base", None), *((a, a) for a in OVERLAYS), (SHIELD, None), ("shield-paper", None)]
    for agent, overlay in rows:
        if agent not in {r["agent"] for r in fig3}:
            continue
        f3 = over_trainings(fig3, agent=agent).cell()
        f4 = over_trainings(fig4, RETRAINING, agent=agent, episode=last).cell()
        if overlay is None:
            out.append(f"| {_title(agent)} | {f3} | | | {f4} | | |")
            continue
        parts = [compare(fig3, {"agent": agent}, {"agent": other}).text() for other in ("base", SHIELD)] + [
            compare(fig4, {"agent": agent}, {"agent": other}, RETRAINING, episode=last).text()
            for other in ("base", SHIELD)
        ]
        out.append(f"| {_title(agent)} | {f3} | {parts[0]} | {parts[1]} | {f4} | {parts[2]} | {parts[3]} |")
    return [*out, ""]


# -- the learners' health ------------------------------------------------------------------------


def _health(curve, fit) -> list[str]:
    if not curve:
        return []
    out = ["## The learners' health", ""]
    out += [
        "Every reward lies in [−1, 1], so no return exceeds 1/(1 − γ) = 100 in size: a larger |Q| means the learner "
        "has diverged. (The rewards bound it more tightly still: a step costs at most 0.5 and a meal earns at most "
        "0.5 + 1.0, so Q lies in [−50, 1.5] — truncated episodes bootstrap.) The curves of the Fig. 4 trainings are in "
        "training.png. Intervals over the trainings (seeds).",
        "",
        "| training | family | largest |Q| in training | largest |Q|, final greedy pass | corrections per meal, "
        "first → last epoch | fit: corrections on its training meals |",
        "|---|---|---|---|---|---|",
    ]
    for of, size in sorted({(r["of"], r["training_meals"]) for r in curve if r["of"] != "fig3_long"}):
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
                f"{np.mean(first_c):.2f} → {np.mean(last_c):.2f} | {over_trainings(own, ('seed',)).cell()} |"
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


def _mean(values: Sequence[float]) -> str:
    return f"{np.mean(values):.2f}" if len(values) else "–"


def _counted_both_ways(fig3) -> list[str]:
    agents = _agents_in(fig3)
    half = [dict(r, errors=r["wrong"] + 0.5 * r["wrong_support"]) for r in fig3]
    out = [
        "**Counted both ways** (Fig. 3, all configurations, mean over trainings): corrections per new meal as we "
        "count them, and as the known implementation does (a wrong support type is half an error).",
        "",
        "| count | " + " | ".join(_short(a) for a in agents) + " |",
        "|---|" + "---|" * len(agents),
        "| ours | " + " | ".join(f"{over_trainings(fig3, agent=a).mean:.2f}" for a in agents) + " |",
        "| wrong support = 0.5 | "
        + " | ".join(f"{over_trainings(half, agent=a).mean:.2f}" for a in agents)
        + " |",
        "",
    ]
    return out


def _timing(fig3, changes) -> list[str]:
    if "wrong_moment" not in (fig3[0] if fig3 else {}):
        return []
    agents = _agents_in(fig3)

    def timed(agent: str, early: str, due: str) -> int:
        """Changes in which the `early` side took a step early while the `due` side's choice was due."""
        return sum(
            r["count"]
            for r in changes
            if r["agent"] == agent and r["of"] == "fig3" and r[early] == "early" and r[due] in DUE
        )

    return [
        "**Right step, wrong moment** (Fig. 3, all configurations): a completely wrong action that is a step of the "
        "meal not yet due. Along each robot's own path, per meal (mean over trainings); and, in the same states, how "
        "often an agent took a step early where the base's own choice was due (worse timed) or the other way round "
        "(better timed), in all.",
        "",
        "| | " + " | ".join(_short(a) for a in agents) + " |",
        "|---|" + "---|" * len(agents),
        "| wrong moment per meal | "
        + " | ".join(f"{over_trainings(fig3, value='wrong_moment', agent=a).mean:.2f}" for a in agents)
        + " |",
        "| worse timed than the base, same state | "
        + " | ".join(str(timed(a, "chosen", "base")) if a != "base" else "–" for a in agents)
        + " |",
        "| better timed than the base, same state | "
        + " | ".join(str(timed(a, "base", "chosen")) if a != "base" else "–" for a in agents)
        + " |",
        "",
    ]


def _what_changed(changes, fig3) -> list[str]:
    rows = [r for r in changes if r["of"] == "fig3" and r["agent"] != "base"]
    if not rows:
        return []
    meals = len(
        {(r["seed"], r["family"], r["training_meals"], r["meal"]) for r in fig3 if r["agent"] == "base"}
    )
    out = [
        "**What each mechanism changed** (Fig. 3, all configurations, in the same states): where an agent chose "
        "otherwise than the base would have, what made it (for shields, which shield), and how the person would "
        "have judged the base's choice and the agent's, in all over the "
        f"{meals} test episodes. *Removed*: the base's choice was an error and the agent's is right; *added*: the "
        "other way round.",
        "",
        "| agent | via | changed | removed | added | both wrong |",
        "|---|---|---|---|---|---|",
    ]
    order = {a: k for k, a in enumerate(AGENTS)}
    for agent, via in sorted(
        {(r["agent"], r["via"]) for r in rows}, key=lambda av: (order.get(av[0], 99), av[1])
    ):
        mine = [r for r in rows if r["agent"] == agent and r["via"] == via]
        total = sum(r["count"] for r in mine)
        removed = sum(r["count"] for r in mine if r["base"] != "correct" and r["chosen"] == "correct")
        added = sum(r["count"] for r in mine if r["base"] == "correct" and r["chosen"] != "correct")
        out.append(f"| {_short(agent)} | {via} | {total} | {removed} | {added} | {total - removed - added} |")
    return [*out, ""]


def _budget(fig3, budget) -> list[str]:
    if not budget:
        return []
    h = HEADLINE_OVERLAY
    out = [
        "**The known implementation's budget**: Fig. 3 trained 500 episodes at every size instead of 50 epochs "
        "(intervals over trainings).",
        "",
        f"| family | training meals | base: 50 epochs | base: 500 episodes | {SHORT[h]}: 50 epochs | {SHORT[h]}: 500 episodes |",
        "|---|---|---|---|---|---|",
    ]
    for family in FAMILY_TITLES:
        for size in sorted({r["training_meals"] for r in budget}):
            cells = [
                over_trainings(rows, family=family, training_meals=size, agent=agent).cell()
                for agent in ("base", h)
                for rows in (fig3, budget)
            ]
            out.append(f"| {FAMILY_TITLES[family]} | {size} | {' | '.join(cells)} |")
    return [*out, ""]


def _longer(fig3, longer, curve, protocol) -> list[str]:
    """Fig. 3 trained on: the curve by blocks of epochs, and every agent again at each budget."""
    if not longer:
        return []
    h = HEADLINE_OVERLAY
    epochs_list = sorted({r["epochs"] for r in longer})
    sizes = sorted({r["training_meals"] for r in longer})
    shown = LONG_AGENTS
    out = [
        f"**A longer budget until the curve is flat** (beyond the paper): the Fig. 3 trainings of "
        f"{', '.join(map(str, sizes))} meals went on from epoch {protocol['epochs']} to {epochs_list[-1]} with ε at its "
        "final 0.05 (replay, target and optimizer carried over). The training curve, corrections per training meal "
        "in blocks of epochs (mean over trainings):",
        "",
    ]
    block = max(1, protocol["epochs"] // 5)
    for size in sizes:
        for family in FAMILY_TITLES:
            points = [
                r
                for r in curve
                if r["of"] in ("fig3", "fig3_long") and r["training_meals"] == size and r["family"] == family
            ]
            if not points:
                continue
            last = max(r["epoch"] for r in points)
            blocks = []
            for start in range(1, last + 1, block):
                values = [r["corrections_per_meal"] for r in points if start <= r["epoch"] < start + block]
                blocks.append(f"{np.mean(values):.2f}")
            out.append(
                f"- {FAMILY_TITLES[family]}, {size} meals, epochs in blocks of {block}: " + " → ".join(blocks)
            )
    out += [
        "",
        "| family | meals | epochs | fit | " + " | ".join(_short(a) for a in shown) + " |",
        "|---|---|---|---|" + "---|" * len(shown),
    ]
    for family in FAMILY_TITLES:
        for size in sizes:
            for epochs in [protocol["epochs"], *epochs_list]:
                if epochs == protocol["epochs"]:
                    source = [r for r in fig3 if r["training_meals"] == size]
                    own = "–"
                else:
                    source = [r for r in longer if r["epochs"] == epochs and r["phase"] == "test"]
                    own = over_trainings(
                        [r for r in longer if r["epochs"] == epochs and r["phase"] == "fit"],
                        family=family,
                        training_meals=size,
                    ).cell()
                cells = [
                    over_trainings(source, family=family, training_meals=size, agent=a).cell() for a in shown
                ]
                out.append(f"| {FAMILY_TITLES[family]} | {size} | {epochs} | {own} | {' | '.join(cells)} |")
    late = epochs_list[-1]
    parts = []
    for family in FAMILY_TITLES:
        for agent in ("base", h):
            at_end = [
                r for r in longer if r["epochs"] == late and r["phase"] == "test" and r["family"] == family
            ]
            mine = [
                {**r, "epochs": protocol["epochs"]}
                for r in fig3
                if r["family"] == family and r["training_meals"] in sizes
            ]
            diff = compare([*mine, *at_end], {"epochs": late}, {"epochs": protocol["epochs"]}, agent=agent)
            parts.append(f"{FAMILY_TITLES[family]}, {_short(agent)} {diff.text()}")
    out += [
        "",
        f"Epoch {late} against epoch {protocol['epochs']}, the same trainings: " + "; ".join(parts) + ".",
        "",
    ]
    return out


def _shield_sets(fig3, fig4) -> list[str]:
    if "shield-paper" not in {r["agent"] for r in fig3}:
        return []
    last = _last_episode(fig4)
    f3 = compare(fig3, {"agent": SHIELD}, {"agent": "shield-paper"})
    against = compare(fig3, {"agent": "shield-paper"}, {"agent": "base"})
    versus = compare(fig3, {"agent": HEADLINE_OVERLAY}, {"agent": "shield-paper"})
    f4 = compare(fig4, {"agent": SHIELD}, {"agent": "shield-paper"}, RETRAINING, episode=last)
    return [
        "**The shield set as the paper lists it** (no liquid alternative) against the known implementation's (with "
        f"it): Fig. 3 {over_trainings(fig3, agent='shield-paper').cell()} against "
        f"{over_trainings(fig3, agent=SHIELD).cell()} (with − without {f3.text()}); the paper's set against the base "
        f"{against.text()}; overlays ({HEADLINE_FORM}) against the paper's set {versus.text()}. Fig. 4, last episode: "
        f"with − without {f4.text()}.",
        "",
    ]


# -- Fig. 4 and Tables 3–5 ---------------------------------------------------------------------


def _fig4(fig4) -> list[str]:
    if not fig4:
        return []
    agents = _agents_in(fig4)
    episodes = sorted({r["episode"] for r in fig4})
    out = ["## Fig. 4 and Tables 3–5: learning new preferences", ""]
    out += [
        "The paper's Tables 3–5 are in its appendix, which is not in the text we have; below, our Table 3 (goal in the "
        "state) and Table 4 (no goal) give the corrections per retraining episode — the mean over the trainings and "
        "its 95% interval over them — and Table 5 the change from the first episode to the last.",
        "",
    ]
    for number, family in ((3, "goal"), (4, "no_goal")):
        n = over_trainings(fig4, RETRAINING, agent="base", family=family, episode=episodes[0]).n
        out += [f"**Table {number}** ({FAMILY_TITLES[family]}, {n} trainings): corrections per episode", ""]
        out += ["| episode | " + " | ".join(_short(a) for a in agents) + " |", "|---|" + "---|" * len(agents)]
        for episode in episodes:
            cells = [
                over_trainings(fig4, RETRAINING, agent=a, family=family, episode=episode).cell()
                for a in agents
            ]
            out.append(f"| {episode} | " + " | ".join(cells) + " |")
        out.append("")
    first, last = episodes[0], episodes[-1]
    out += [
        "**Table 5**: first episode → last, per agent and family (paired over trainings), and the first episode whose "
        "mean over trainings is below one correction per meal",
        "",
        "| family | agent | first | last | last − first | below 1 from episode |",
        "|---|---|---|---|---|---|",
    ]
    for family in FAMILY_TITLES:
        for agent in agents:
            where = {"family": family, "agent": agent}
            a = over_trainings(fig4, RETRAINING, episode=first, **where)
            b = over_trainings(fig4, RETRAINING, episode=last, **where)
            change = compare(fig4, {"episode": last}, {"episode": first}, RETRAINING, **where)
            out.append(
                f"| {FAMILY_TITLES[family]} | {_short(agent)} | {a.mean:.2f} | {b.mean:.2f} | {change.text()} | "
                f"{_below_one(fig4, family, agent)} |"
            )
    out += [
        "",
        "The paper claims: base and overlay models both improve substantially over the 10 episodes, the overlay model "
        "faster and to the lowest error rate; the shield model does worst and does not improve substantially.",
        "",
    ]
    return out


def _below_one(fig4, family: str, agent: str) -> str:
    for episode in sorted({r["episode"] for r in fig4}):
        if over_trainings(fig4, RETRAINING, agent=agent, family=family, episode=episode).mean < 1.0:
            return str(episode)
    return "never"


# -- the case studies ---------------------------------------------------------------------------


def _cases(cases) -> list[str]:
    if not cases:
        return []
    reading = cases[0].get("reading", f"overlay-{CASE_READING}")
    out = ["## The case studies (§5.2, Fig. 5)", ""]
    out += [
        f"The person's transfers (\"you make the cereal\") are read as the paper's text reads a transfer: *{CASE_READING}* "
        "(moving probability). The same sentences with the transfer as line 13 is printed (*copy*) and as our "
        "replacement (*replace*, beyond the paper) are beside it; the *mask* is the generator's form of the support "
        "overlay, not a reading of a person's sentence, which the paper says becomes a transfer overlay. Each case was "
        "run on every meal its sentences allow, and on one chosen meal in full: the one chosen when the case studies "
        "were first written, before any was run on another meal — where the sentences are silent, the robot does both "
        "dishes and the pastry is the one they suggest (tmo/experiments/case_studies.py). One robot per meal (the "
        "seed's goal model of Fig. 4): these are descriptions, not tests.",
        "",
        "| case | chosen meal | robot | chosen | min | median | max | meals at or below the chosen | the paper |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for case in cases:
        rows = case.get("over_meals", [])
        for robot in ROBOTS:
            if robot not in case:
                continue
            paper = (
                case["paper"]["base"]
                if robot == "base"
                else (case["paper"]["overlay"] if robot == reading else "")
            )
            label = robot + (" (the reading)" if robot == reading else "")
            if rows:
                r = ranges(rows, robot)
                out.append(
                    f"| ({case['case']}) | {case['meal']} | {label} | {case[robot]['errors']} | {r['min']:g} | "
                    f"{r['median']:g} | {r['max']:g} | {r['at_or_below_chosen']} of {r['meals']} | {paper} |"
                )
            else:
                out.append(
                    f"| ({case['case']}) | {case['meal']} | {label} | {case[robot]['errors']} | | | | | {paper} |"
                )
    out += [""]
    base_split = [
        f"({c['case']}) base {c['base']['wrong']} + {c['base']['wrong_support']}"
        for c in cases
        if "base" in c
    ]
    paper_a = cases[0]["paper"]
    out += [
        "On the chosen meals, the base robot's errors as completely wrong + wrong support type: "
        + ", ".join(base_split)
        + (
            f" (the paper's (a): {paper_a['base_wrong']} + {paper_a['base_wrong_support']})."
            if "base_wrong" in paper_a
            else "."
        )
        + " Of the reading's errors, a step of the meal taken before it was due: "
        + ", ".join(f"({c['case']}) {c[reading].get('wrong_moment', '–')}" for c in cases if reading in c)
        + "; of the base robot's: "
        + ", ".join(f"({c['case']}) {c['base'].get('wrong_moment', '–')}" for c in cases if "base" in c)
        + ". "
        + _worse_timed_cases(cases),
        "",
    ]
    out += _change_of_mind(cases, reading)
    return out


def _change_of_mind(cases, reading: str) -> list[str]:
    out = []
    for case in cases:
        rows = case.get("over_meals", [])
        phased = case.get("base", {}).get("phases")
        if phased is None:
            continue
        parts = []
        for robot in ("base", reading):
            p = case[robot]["phases"]
            spread = ranges(rows, robot, "before") if rows else None
            parts.append(
                f"{robot}: {p['before']} of its errors came in the {p['steps_before']} steps before the revocation and "
                f"{p['after']} after; judged against the meals the first sentence allowed, the steps before it hold "
                f"{p['before_as_wanted_then']} errors, so {p['counted_by_the_wish_of_the_moment']} in all counted by "
                "what the person wanted at each moment"
                + (
                    f" (over the {spread['meals']} meals: {spread['min']:g}–{spread['max']:g} errors before the revocation)"
                    if spread
                    else ""
                )
            )
        out += [
            f"**Case ({case['case']}) changes its mind** at its revocation, and the simulated person judges every step "
            "against the final meal. On the chosen meal — " + "; ".join(parts) + ". The report's counts for "
            f"({case['case']}) are those against the final meal; where the two counts agree, the revoked rule's "
            "steps were errors for either wish.",
            "",
        ]
    return out


def _worse_timed_cases(cases) -> str:
    """The steps where the case studies' rules made the robot early while the base had it right."""
    parts = []
    for case in cases:
        for robot in ROBOTS[1:]:
            worse = case.get(robot, {}).get("worse_timed", [])
            if worse:
                said = "; ".join(f'"{text}"' for text in sorted({t for w in worse for t in w["rules"]}))
                parts.append(f"({case['case']}) {robot}: {len(worse)} (rules in force: {said})")
    if not parts:
        return (
            "In no case did the rules make the robot take a step early where the base's own choice was due."
        )
    return (
        "Steps the rules made early where the base's own choice was due, on the chosen meals: "
        + "; ".join(parts)
        + "."
    )


# -- beyond the paper ---------------------------------------------------------------------------


def _imperfect(imperfect, base_reference: float, seed: int) -> list[str]:
    if not imperfect:
        return []
    out = ["## Beyond the paper: imperfect predicates", ""]
    taus = sorted({r["tau"] for r in imperfect})
    levels = sorted({r["accuracy"] for r in imperfect}, reverse=True)
    out += [
        f"One training (the goal model of Fig. 4, seed {seed}), overlays in the headline form ({HEADLINE_FORM}); mean "
        "corrections per meal, with the standard deviation over its meals as a description.",
        "",
        "| accuracy p | " + " | ".join(f"overlays, τ = {t:g}" for t in taus) + " | base |",
        "|---|" + "---|" * (len(taus) + 1),
    ]
    for p in levels:
        cells = []
        for t in taus:
            values = [r["errors"] for r in imperfect if r["accuracy"] == p and r["tau"] == t]
            sd = np.std(values, ddof=1) if len(values) > 1 else float("nan")
            cells.append(f"{np.mean(values):.2f} (sd {sd:.2f})")
        out.append(f"| {p:g} | " + " | ".join(cells) + f" | {base_reference:.2f} |")
    return [*out, ""]


def _ablations(rows) -> list[str]:
    if not rows:
        return []
    from tmo.experiments.ablations import AGENTS as ABLATED
    from tmo.experiments.ablations import VARIANTS

    overlays = [a for a in ABLATED if a != "base"]
    if not any(r.get("agent") in overlays for r in rows):  # results of an older run
        overlays = sorted({r["agent"] for r in rows if r.get("agent") not in ("base", None, "")})
    out = [
        "## Our settings against the known implementation's and the paper's, one at a time",
        "",
        "The Fig. 4 setting (goal in the state, 50 meals × 500 episodes), every seed; tested on the new meals, and "
        "retrained 10 episodes on the first of them (first → last episode). Means over the trainings (seeds), with "
        "their intervals for the new meals.",
        "",
        "| variant | largest |Q| in training | fit | base, new meals | "
        + " | ".join(f"{_short(a)}, new meals" for a in overlays)
        + " | base retrained | "
        + " | ".join(f"{_short(a)} retrained" for a in overlays)
        + " |",
        "|---|---|---|---|" + "---|" * (2 * len(overlays) + 1),
    ]
    present = [v for v in VARIANTS if any(r["variant"] == v for r in rows)]
    for variant in present:
        mine = [r for r in rows if r["variant"] == variant]

        def at(phase, agent="base", mine=mine) -> Interval:
            return over_trainings([r for r in mine if r["phase"] == phase and r["agent"] == agent], SEED)

        q = max(r["max_abs_q"] for r in mine if r["phase"] == "training")
        retrained = [
            f"{at('retrain_first', a).mean:.2f} → {at('retrain_last', a).mean:.2f}"
            for a in ("base", *overlays)
        ]
        out.append(
            f"| {variant} | {q:.3g} | {at('fit').cell()} | {at('test').cell()} | "
            + " | ".join(at("test", a).cell() for a in overlays)
            + " | "
            + " | ".join(retrained)
            + " |"
        )
    out += ["", *(f"- {name}: {text}" for name, text in VARIANTS.items() if name in present), ""]
    if "ours" in present:
        out += [
            "Each variant against ours, paired by seed (variant − ours):",
            "",
            "| variant | base, new meals | "
            + " | ".join(f"{_short(a)}, new meals" for a in overlays)
            + " | base, last retraining episode | "
            + " | ".join(f"{_short(a)}, last retraining episode" for a in overlays)
            + " |",
            "|---|---|" + "---|" * (2 * len(overlays) + 1),
        ]
        for variant in [v for v in present if v != "ours"]:
            cells = [
                compare(
                    [r for r in rows if r["phase"] == phase and r["agent"] == agent],
                    {"variant": variant},
                    {"variant": "ours"},
                    SEED,
                ).text("seeds")
                for phase in ("test", "retrain_last")
                for agent in ("base", *overlays)
            ]
            out.append(f"| {variant} | " + " | ".join(cells) + " |")
        out.append("")
    return out


# -- the four questions ------------------------------------------------------------------------------


def _rq1(fig3, cases) -> str:
    h = HEADLINE_OVERLAY
    main = compare(fig3, {"agent": h}, {"agent": "base"})
    seeds = compare(fig3, {"agent": h}, {"agent": "base"}, SEED)
    verdict = "supports" if _verdict(main) == "fewer" else "does not support"
    per_form = "; ".join(
        f"{OVERLAY_AGENTS[a]} {_verdict(compare(fig3, {'agent': a}, {'agent': 'base'}))} "
        f"({compare(fig3, {'agent': a}, {'agent': 'base'}).diff:+.2f}, p = {compare(fig3, {'agent': a}, {'agent': 'base'}).p:.2g})"
        for a in OVERLAYS
        if a in {r["agent"] for r in fig3}
    )
    text = (
        f"**(1) Can overlays give immediate adaptation to new preferences?** Our data {verdict} the paper's yes. Over "
        f"all Fig. 3 trainings, overlays ({HEADLINE_FORM}) − base {main.text()} (over the seeds alone "
        f"{seeds.text('seeds')}). Under each form, against the base: {per_form}."
    )
    if cases and cases[0].get("over_meals"):
        reading = cases[0]["reading"]
        parts = []
        for case in cases:
            rows = case["over_meals"]
            fewer = sum(r[reading]["errors"] < r["base"]["errors"] for r in rows)
            parts.append(
                f"({case['case']}) fewer on {fewer} of {len(rows)} meals, chosen meal {case[reading]['errors']} vs "
                f"{case['base']['errors']} (the paper: {case['paper']['overlay']} vs {case['paper']['base']})"
            )
        forms = []
        for robot in ROBOTS[1:]:
            if all(robot in r for c in cases for r in c["over_meals"]):
                fewer = sum(r[robot]["errors"] < r["base"]["errors"] for c in cases for r in c["over_meals"])
                total = sum(len(c["over_meals"]) for c in cases)
                forms.append(f"{robot.removeprefix('overlay-')} on {fewer} of {total}")
        text += (
            f" In the case studies, where the rules came and went during the meal, the overlay robot (transfers read as "
            f"{CASE_READING}) needed fewer corrections than the base robot: "
            + "; ".join(parts)
            + ". Over all the "
            "cases' meals, fewer than the base under each reading: " + ", ".join(forms) + "."
        )
    return text


def _rq2(fig4) -> str:
    if not fig4:
        return "**(2) Do overlays help learn new preferences?** Not run."
    last = _last_episode(fig4)
    first = min(r["episode"] for r in fig4)
    h = HEADLINE_OVERLAY
    parts = []
    for family in FAMILY_TITLES:
        drops = {
            a: compare(fig4, {"episode": last}, {"episode": first}, RETRAINING, family=family, agent=a)
            for a in ("base", h, SHIELD)
        }
        lowest = compare(fig4, {"agent": h}, {"agent": "base"}, RETRAINING, family=family, episode=last)
        faster = paired(_drops(fig4, h, family, first, last), _drops(fig4, "base", family, first, last))
        parts.append(
            f"{FAMILY_TITLES[family]}: base {drops['base'].text()}, overlays {drops[h].text()}, shields "
            f"{drops[SHIELD].text()}; at episode {last} overlays − base {lowest.text()}; the overlays' drop − the base's "
            f"{faster.text()}; below one correction per meal from episode {_below_one(fig4, family, h)} (overlays) and "
            f"{_below_one(fig4, family, 'base')} (base)"
        )
    forms = []
    for agent in OVERLAYS:
        if agent not in {r["agent"] for r in fig4}:
            continue
        ends = [
            _against(compare(fig4, {"agent": agent}, {"agent": other}, RETRAINING, episode=last), name)
            for other, name in (("base", "the base"), (SHIELD, "the shields"))
        ]
        forms.append(f"{OVERLAY_AGENTS[agent]}: {ends[0]}, {ends[1]}")
    return (
        "**(2) Do overlays help learn new preferences?** The paper: base and overlays improve substantially, overlays "
        "faster and to the lowest error; shields barely improve. From the first retraining episode to the last (paired "
        "over trainings) — "
        + "; ".join(parts)
        + ". At the last episode, both families' trainings together, under "
        "each form: " + "; ".join(forms) + "."
    )


def _drops(fig4, agent: str, family: str, first: int, last: int) -> dict[tuple, float]:
    """Each training's change from the first retraining episode to the last."""
    a = per_training(fig4, RETRAINING, agent=agent, family=family, episode=first)
    b = per_training(fig4, RETRAINING, agent=agent, family=family, episode=last)
    return {unit: b[unit] - a[unit] for unit in a if unit in b}


def _rq3(fig3, fig4) -> str:
    parts = []
    for agent in _agents_in(fig3):
        result = compare(fig3, {"family": "goal"}, {"family": "no_goal"}, agent=agent)
        parts.append(
            f"{_short(agent)} {result.diff:+.2f} (p = {result.p:.2g}, {_verdict(result, 'goal helps', 'goal hurts')})"
        )
    significant = [
        a for a in _agents_in(fig3)
        if _verdict(compare(fig3, {"family": "goal"}, {"family": "no_goal"}, agent=a)) != "no significant difference"
    ]  # fmt: skip
    n = compare(fig3, {"family": "goal"}, {"family": "no_goal"}, agent="base").n
    last = _last_episode(fig4)
    f4 = compare(fig4, {"family": "goal"}, {"family": "no_goal"}, SEED, agent=HEADLINE_OVERLAY, episode=last)
    without = compare(
        [r for r in fig3 if (r["agent"], r["family"]) in ((HEADLINE_OVERLAY, "no_goal"), ("base", "goal"))],
        {"agent": HEADLINE_OVERLAY},
        {"agent": "base"},
        ("seed", "training_meals"),
    )
    verdict = (
        "neither do we, for any agent"
        if not significant
        else "we do for " + ", ".join(_short(a) for a in significant) + " and not for the others"
    )
    return (
        "**(3) Do overlays adapt without a goal in the state?** The paper found no significant difference between the "
        f"families; {verdict} (Fig. 3, goal − no goal paired by seed and training size over {n} pairs: "
        + "; ".join(parts)
        + f"). Fig. 4, overlays at episode {last}, goal − no goal {f4.text('seeds')}. Overlays without the goal against "
        f"the base with it: {without.text()}."
    )


def _rq4(fig3, fig4, changes=()) -> str:
    h = HEADLINE_OVERLAY
    main = compare(fig3, {"agent": h}, {"agent": SHIELD})
    seeds = compare(fig3, {"agent": h}, {"agent": SHIELD}, SEED)
    shields = compare(fig3, {"agent": SHIELD}, {"agent": "base"})
    forms = "; ".join(
        f"{OVERLAY_AGENTS[a]} {_verdict(compare(fig3, {'agent': a}, {'agent': SHIELD}))} "
        f"({compare(fig3, {'agent': a}, {'agent': SHIELD}).diff:+.2f}, p = {compare(fig3, {'agent': a}, {'agent': SHIELD}).p:.2g})"
        for a in OVERLAYS
        if a in {r["agent"] for r in fig3}
    )
    worse = _verdict(shields) == "more"
    text = (
        f"**(4) How do overlays compare with shields?** Over all Fig. 3 trainings, overlays ({HEADLINE_FORM}) − shields "
        f"{main.text()} (over the seeds alone {seeds.text('seeds')}). Under each form, corrections against the shields: "
        f"{forms}. The paper found shields under-performing even the base policy; here shields − base {shields.text()}"
        f" ({'worse' if worse else 'not worse'} than the base)."
    )
    if "shield-paper" in {r["agent"] for r in fig3}:
        text += (
            " With the shield set as the paper lists it (no liquid alternative): shields − base "
            f"{compare(fig3, {'agent': 'shield-paper'}, {'agent': 'base'}).text()}, overlays − shields "
            f"{compare(fig3, {'agent': h}, {'agent': 'shield-paper'}).text()}."
        )
    mine = [r for r in changes if r["of"] == "fig3" and r["agent"] == SHIELD]
    if not worse and mine:
        meals = len(
            {(r["seed"], r["family"], r["training_meals"], r["meal"]) for r in fig3 if r["agent"] == SHIELD}
        )
        removed: dict[str, int] = {}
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


# -- rules the robot proposes (beyond the paper) --------------------------------------------------


def gap_closed(fig3, agent: str = "suggest", toward: str = HEADLINE_OVERLAY) -> float:
    """The share of the base's excess over `toward` (the generated overlays) that `agent` removes:
    (base − agent) / (base − toward), from the means over trainings."""
    base = over_trainings(fig3, agent="base").mean
    gap = base - over_trainings(fig3, agent=toward).mean
    return (base - over_trainings(fig3, agent=agent).mean) / gap if gap > 0 else float("nan")


def _suggestions(fig3, fig4) -> list[str]:
    if not any(r["agent"] in SUGGEST_AGENTS for r in fig3):
        return []
    h, last = HEADLINE_OVERLAY, _last_episode(fig4)
    first = min((r["episode"] for r in fig4), default=1)
    out = [
        "## Rules the robot proposes (beyond the paper)",
        "",
        "The suggesting agents (tmo.suggestions) propose a rule once it explains at least two of the person's "
        "corrections in the session (one meal, over all its episodes) and changes no step the person accepted; the "
        "simulated person answers yes exactly when the rule agrees with their meal — it never takes away a step "
        "they want, in any state of any valid way to make the meal (tmo.kitchen.agreement). *suggest* starts from "
        "the base with no overlay, *mask + suggest* from the generated overlays in the headline form. Questions and "
        "refusals are per meal (Fig. 4: per meal over its whole retraining).",
        "",
        "| | Fig. 3 | questions per meal | refused per meal | Fig. 4, episode "
        f"{first} | Fig. 4, episode {last} | questions per meal | refused per meal |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for agent in ("base", h, *SUGGEST_AGENTS):
        f3 = over_trainings(fig3, agent=agent)
        if not f3.n:
            continue
        cells = [f3.cell()]
        cells += [over_trainings(fig3, agent=agent, value=v).cell() for v in ("asked", "rejected")]
        cells += [over_trainings(fig4, RETRAINING, agent=agent, episode=e).cell() for e in (first, last)]
        # Fig. 4's questions: summed over a meal's episodes, then the mean over meals of each training
        for value in ("asked", "rejected"):
            totals = _per_meal_totals(fig4, agent, value)
            cells.append(interval(totals.values()).cell() if totals else "")
        out.append(f"| {_title(agent)} | " + " | ".join(cells) + " |")
    out += [
        "",
        f"In Fig. 3 the suggesting base closes {gap_closed(fig3):.0%} of the gap between the base and the generated "
        f"overlays (suggest − base {compare(fig3, {'agent': 'suggest'}, {'agent': 'base'}).text()}); at episode "
        f"{first} of Fig. 4 suggest − base {compare(fig4, {'agent': 'suggest'}, {'agent': 'base'}, RETRAINING, episode=first).text()}, "
        f"and mask + suggest − mask {compare(fig4, {'agent': 'overlay-suggest'}, {'agent': h}, RETRAINING, episode=first).text()}.",
        "",
    ]
    return out


def _per_meal_totals(fig4, agent: str, value: str) -> dict[tuple, float]:
    """Each training's mean over its meals of `value` summed over the meal's episodes."""
    sums: dict[tuple, dict[Any, float]] = {}
    for r in fig4:
        if r["agent"] == agent and value in r:
            unit = tuple(r[k] for k in RETRAINING)
            sums.setdefault(unit, {}).setdefault(r["meal"], 0.0)
            sums[unit][r["meal"]] += float(r[value])
    return {unit: float(np.mean(list(meals.values()))) for unit, meals in sums.items()}


# -- summary.json ----------------------------------------------------------------------------------


def _interval(i: Interval) -> dict[str, float]:
    return {"mean": i.mean, "low": i.low, "high": i.high, "n": i.n}


def _paired(p: Paired) -> dict[str, float]:
    return {"diff": p.diff, "low": p.low, "high": p.high, "p": p.p, "n": p.n}


def summary(fig3, fig4, cases, manifest) -> dict[str, Any]:
    """The headline figures, each with its form and its unit (summary.json)."""
    h = HEADLINE_OVERLAY
    agents = _agents_in(fig3)
    last = _last_episode(fig4)
    out: dict[str, Any] = {
        "protocol": "quick" if manifest["protocol"]["quick"] else "full",
        "seeds": list(manifest["protocol"]["seeds"]),
        "form": HEADLINE_FORM,
        "headline_agent": h,
        "forms": {OVERLAY_AGENTS[a]: {"agent": a, "what": FORMS[OVERLAY_AGENTS[a]]} for a in OVERLAYS},
        "beyond_the_paper": ["replace"],
        "shields": {
            "shield": "the known implementation's set (a liquid alternative)",
            "shield-paper": "as the paper lists it",
        },
        "p_unit": "training",
        "p_test": "two-sided paired t-test over trainings' means; 95% t-intervals over trainings",
        "units": {"fig3": list(TRAINING), "fig4": list(RETRAINING)},
        "fig3": {
            "trainings": over_trainings(fig3, agent="base").n,
            "corrections_per_new_meal": {a: _interval(over_trainings(fig3, agent=a)) for a in agents},
            "paired": {
                f"{a} - {b}": _paired(compare(fig3, {"agent": a}, {"agent": b}))
                for a in [x for x in agents if x != "base"]
                for b in ("base", SHIELD)
                if a != b
            },
            "paired_over_seeds": {
                f"{h} - {b}": _paired(compare(fig3, {"agent": h}, {"agent": b}, SEED))
                for b in ("base", SHIELD)
            },
            "goal_minus_no_goal": {
                a: _paired(compare(fig3, {"family": "goal"}, {"family": "no_goal"}, agent=a)) for a in agents
            },
        },
        "fig4": {},
        "case_studies": {},
    }
    out["fig3"]["base"] = {"corrections": over_trainings(fig3, agent="base").mean}
    out["fig3"]["overlay"] = {"agent": h, "corrections": over_trainings(fig3, agent=h).mean}
    for agent in SUGGEST_AGENTS:
        if agent in agents:
            out["fig3"][agent.replace("-", "_")] = {
                "corrections": over_trainings(fig3, agent=agent).mean,
                "asked_per_meal": over_trainings(fig3, agent=agent, value="asked").mean,
                "rejected_per_meal": over_trainings(fig3, agent=agent, value="rejected").mean,
                "gap_closed": gap_closed(fig3, agent),
            }
    for family in FAMILY_TITLES:
        where = {"family": family}
        if not over_trainings(fig4, RETRAINING, agent="base", **where).n:
            continue
        first = min(r["episode"] for r in fig4)
        out["fig4"][family] = {
            a: {
                "first": _interval(over_trainings(fig4, RETRAINING, agent=a, episode=first, **where)),
                "last": _interval(over_trainings(fig4, RETRAINING, agent=a, episode=last, **where)),
                "last_minus_first": _paired(
                    compare(fig4, {"episode": last}, {"episode": first}, RETRAINING, agent=a, **where)
                ),
                "last_minus_base": _paired(
                    compare(fig4, {"agent": a}, {"agent": "base"}, RETRAINING, episode=last, **where)
                ),
            }
            for a in _agents_in(fig4)
        }
    for case in cases:
        rows = case.get("over_meals", [])
        out["case_studies"][case["case"]] = {
            "reading": case.get("reading"),
            "chosen_meal": case["meal"],
            "paper": case["paper"],
            "chosen": {robot: case[robot]["errors"] for robot in ROBOTS if robot in case},
            "over_meals": {robot: ranges(rows, robot) for robot in ROBOTS if rows and robot in rows[0]},
        }
    return out


def _reused(manifest: dict[str, Any]) -> str:
    n = manifest.get("jobs_reused", 0)
    return (
        f" (the last run; {n} training jobs had finished in earlier runs into the same folder)" if n else ""
    )


def _where(manifest: dict[str, Any]) -> str:
    """Where the jobs ran, as the manifest records it."""
    if manifest.get("executor") == "ray":
        return (
            f"Ray tasks ({manifest.get('address', 'local')} instance: {manifest.get('cluster_cpus', '?')} CPUs "
            f"on {manifest.get('nodes', '?')} node(s))"
        )
    return f"{manifest.get('workers', '?')} workers on {manifest.get('cores', '?')} cores"

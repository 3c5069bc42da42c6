"""The labelled directive sets of docs/directive-labels.md, and how a reader is scored on them.

The splits, in src/tmo/bench/sets/: `dev.jsonl`, which the reader may be tuned on;
`probe.jsonl` … `probe10.jsonl`, each written later by someone who saw neither the reader nor the
other splits, from the contract alone (second-language, formal, impatient and indirect voices;
regional and dialect English, speech transcripts, long conditions with exceptions and roles,
removals by description, questions and chit-chat), measured once as it came and tuned on after;
and `heldout.jsonl`, written before the reader was changed by someone who never saw it, which it
must never be tuned on (its misreadings are not printed; only its counts are). Each sentence is read against three
rules in force for its task (the contract's "Rules in force for removals").

Rules are compared by their effect on the task's domain over a sample of states, not by their
spelling: the permits and prohibits of a reading multiply into one factor per state and action
(a prohibit of X is a permit of ¬X; "no A and no B" is "no A or B"), and its transfers combine
into one relation per state (the strongest of them). A reading matches a label when both agree
on every sampled state.
"""

from __future__ import annotations

import json
from collections import Counter, defaultdict
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cache
from importlib.resources import files
from typing import Any

import numpy as np

from tmo.domain import Domain
from tmo.errors import TmoError
from tmo.language.meanings import (
    Ambiguous,
    Context,
    Correction,
    NewOverlays,
    NotUnderstood,
    OverlayNote,
    Proposal,
    Question,
    Removal,
)

SPLITS = ("dev", "probe", "probe2", "probe3", "probe4", "probe5", "probe6", "probe7", "probe8", "probe9",
          "probe10", "heldout")  # fmt: skip
TASKS = ("kitchen", "taxi", "mountaincar")
EXPECT_FIELDS = {
    "apply": ("rules",),
    "ask": ("proposals",),
    "remove": ("which",),
    "correct": (),
    "question": ("asks",),
    "command": ("command",),
    "unknown": (),
}
# The rules in force when a set's sentences are read (docs/directive-labels.md)
RULES_IN_FORCE: dict[str, tuple[tuple[str, tuple[str, ...], tuple[str, ...]], ...]] = {
    "kitchen": (
        (
            "first the pastry, then the oatmeal",
            ("pastry", "oatmeal", "order"),
            (
                "permit: ¬two_completed_dish(s) → (no_completed_dish(s) ∧ making_pastry(a)) ∨ "
                "(one_completed_dish(s) ∧ making_oatmeal(a))",
            ),
        ),
        ("I do not use anything with dairy", ("dairy",), ("prohibit: dairy(a)",)),
        ("I only make something with protein", ("protein",), ("permit: making_protein(a)",)),
    ),
    "taxi": (
        ("I never go north", ("north",), ("prohibit: north(a)",)),
        (
            "I never move into the top row",
            ("enters_top_row", "top", "row"),
            ("prohibit: enters_top_row(s, a)",),
        ),
        (
            "I pick up only at a stand",
            ("pickup", "at_stand", "pick", "stand"),
            ("prohibit: ¬at_stand(s) → pickup(a)",),
        ),
    ),
    "mountaincar": (
        ("I never push left", ("push_left", "push", "left"), ("prohibit: push_left(a)",)),
        (
            "I never push near the flag",
            ("near_goal", "pushing", "flag", "goal"),
            ("prohibit: near_goal(s) → pushing(a)",),
        ),
        (
            "I never move into the left wall",
            ("enters_left_edge", "left", "wall", "edge"),
            ("prohibit: enters_left_edge(s, a)",),
        ),
    ),
}


class LabelError(TmoError, ValueError):
    """A line of a labelled set that does not follow docs/directive-labels.md."""


@dataclass(frozen=True)
class Labelled:
    split: str
    line: int
    task: str
    text: str
    style: str
    expect: str
    label: dict[str, Any]


def load(split: str) -> list[Labelled]:
    if split not in SPLITS:
        raise LabelError(f"no labelled split {split!r}; there are {', '.join(SPLITS)}")
    source = files("tmo.bench").joinpath("sets", f"{split}.jsonl")
    out = []
    for number, line in enumerate(source.read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip():
            continue
        try:
            entry = json.loads(line)
        except json.JSONDecodeError as error:
            raise LabelError(f"{split}.jsonl line {number}: not JSON ({error})") from None
        out.append(_checked(split, number, entry))
    return out


TUNING_SPLITS = tuple(split for split in SPLITS if split != "heldout")


def said_sentences(task: str) -> list[str]:
    """What people wrote to `task` in the splits that may be tuned on (never the held-out one):
    how people talk to it, for a recognizer's language model (tmo.voice.listen)."""
    return [e.text for split in TUNING_SPLITS for e in load(split) if e.task == task]


def _checked(split: str, number: int, entry: Any) -> Labelled:
    where = f"{split}.jsonl line {number}"
    if not isinstance(entry, dict):
        raise LabelError(f"{where}: a label is a JSON object")
    for key in ("task", "text", "expect"):
        if not isinstance(entry.get(key), str):
            raise LabelError(f"{where}: {key!r} must be a string")
    if entry["task"] not in TASKS:
        raise LabelError(f"{where}: unknown task {entry['task']!r}")
    expect = entry["expect"]
    if expect not in EXPECT_FIELDS:
        raise LabelError(f"{where}: unknown expect {expect!r}")
    missing = [f for f in EXPECT_FIELDS[expect] if f not in entry]
    if expect == "correct" and not ("action" in entry or "done" in entry):
        missing.append("action or done")
    if missing:
        raise LabelError(f"{where}: expect {expect!r} needs {', '.join(missing)}")
    return Labelled(split, number, entry["task"], entry["text"], str(entry.get("style", "")), expect, entry)


# -- effects: what a set of rules does to a policy, on the task's sample states -----------------


class Effects:
    """A task's domain and sample states, and the effect signature of a reading's rules."""

    def __init__(self, domain: Domain, states: Sequence[Any]):
        self.domain = domain
        self.states = list(states)
        self._compiled: dict[str, Any] = {}

    def _compile(self, rule: str):
        if rule not in self._compiled:
            self._compiled[rule] = self.domain.compile(rule)
        return self._compiled[rule]

    def signature(self, overlays: Sequence[tuple[str, str]]) -> tuple[np.ndarray, np.ndarray | None]:
        """(factor per state × action, transfer relation per state or None)."""
        n = self.domain.n_actions
        factor = np.ones((len(self.states), n))
        relation = None
        for kind, rule in overlays:
            compiled = self._compile(rule)
            for k, state in enumerate(self.states):
                if not compiled.pre(state) > 0.0:
                    continue
                post = np.broadcast_to(np.asarray(compiled.post(state), dtype=float), (n,) * compiled.rank)
                if kind == "transfer":
                    if relation is None:
                        relation = np.zeros((len(self.states), n, n))
                    relation[k] = np.maximum(relation[k], post)
                elif kind == "prohibit":
                    factor[k] *= 1.0 - post
                elif kind == "permit":
                    factor[k] *= post
                else:
                    raise LabelError(f"unknown overlay kind {kind!r}")
        return factor, relation

    def same(self, ours: Sequence[tuple[str, str]], theirs: Sequence[tuple[str, str]]) -> bool:
        (f1, r1), (f2, r2) = self.signature(ours), self.signature(theirs)
        if not np.allclose(f1, f2):
            return False
        if r1 is None or r2 is None:
            return r1 is None and r2 is None
        return bool(np.allclose(r1, r2))


def split_rule(spec: str) -> tuple[str, str]:
    kind, sep, rule = spec.partition(":")
    if not sep or kind.strip() not in ("permit", "prohibit", "transfer"):
        raise LabelError(f"a labelled rule is 'kind: rule', got {spec!r}")
    return kind.strip(), rule.strip()


@cache
def effects(task: str) -> Effects:
    if task == "kitchen":
        return Effects(*_kitchen())
    if task == "taxi":
        from tmo.examples.taxi import taxi_domain

        return Effects(taxi_domain(), range(500))
    from tmo.examples.mountaincar import MAX_POSITION, MAX_SPEED, MIN_POSITION, mountaincar_domain

    grid = [
        np.array([p, v], dtype=np.float32)
        for p in np.linspace(MIN_POSITION, MAX_POSITION, 37)
        for v in np.linspace(-MAX_SPEED, MAX_SPEED, 15)
    ]
    return Effects(mountaincar_domain(), grid)


def _kitchen() -> tuple[Domain, list[Any]]:
    """States from random play over several meals, each also with every combination of dishes
    done (so the completed-dish predicates take every value)."""
    from tmo.kitchen import KitchenEnv
    from tmo.kitchen.items import DISHES
    from tmo.kitchen.predicates import kitchen_domain
    from tmo.kitchen.state import feature

    rng = np.random.default_rng(0)
    env = KitchenEnv(goal_conditioned=False)
    states = []
    for episode in range(6):
        obs, info = env.reset(seed=episode)
        for _ in range(30):
            states.append(np.array(obs))
            feasible = np.flatnonzero(info["action_mask"])
            obs, _, terminated, truncated, info = env.step(int(rng.choice(feasible)))
            if terminated or truncated:
                break
    done = [feature(f"done({d})") for d in DISHES]
    varied = []
    for k, state in enumerate(states[::3]):
        for pattern in range(8):
            copy = state.copy()
            copy[done] = [(pattern >> i) & 1 for i in range(3)]
            if (k + pattern) % 2 == 0:
                varied.append(copy)
    return kitchen_domain(), varied


# -- scoring ------------------------------------------------------------------------------------


def context(task: str) -> Context:
    notes = tuple(
        OverlayNote(number, description, frozenset(keywords))
        for number, (description, keywords, _) in enumerate(RULES_IN_FORCE[task], 1)
    )
    return Context(notes, goal=("pastry", "oatmeal") if task == "kitchen" else ())


def outcome(entry: Labelled, meaning: Any) -> str:
    """right, asked_right, needless_ask, applied_wrong, proposed_wrong or missed."""
    label, expect = entry.label, entry.expect
    same = effects(entry.task).same
    if isinstance(meaning, Proposal):
        proposed = meaning.reading
        if expect == "ask":
            allowed = [[split_rule(r) for r in reading] for reading in label["proposals"]]
            ok = isinstance(proposed, NewOverlays) and any(same(proposed.overlays, a) for a in allowed)
            return "asked_right" if ok else "proposed_wrong"
        return "needless_ask" if _acts_as_labelled(entry, proposed, same) else "proposed_wrong"
    if isinstance(meaning, Ambiguous):
        return "asked_right" if expect in ("ask", "unknown") else "needless_ask"
    if _acts(meaning):
        return "right" if _acts_as_labelled(entry, meaning, same) else "applied_wrong"
    if isinstance(meaning, Question):
        ok = (
            expect == "question"
            and meaning.asks == label["asks"]
            and (
                label["asks"] != "why_not" or not label.get("subject") or meaning.subject == label["subject"]
            )
        )
        return "right" if ok else "missed"
    if isinstance(meaning, NotUnderstood):
        if expect == "unknown" or (expect == "ask" and not label["proposals"]):
            return "right"
        return "missed"
    if getattr(meaning, "kind", None) == "command":
        meaning = ("command", meaning.command, meaning.count)
    if isinstance(meaning, tuple) and meaning[:1] == ("command",):
        return "right" if _command_matches(label, expect, meaning) else "applied_wrong"
    return "missed"


def _acts(meaning: Any) -> bool:
    return isinstance(meaning, NewOverlays | Removal | Correction)


def _acts_as_labelled(entry: Labelled, meaning: Any, same: Callable) -> bool:
    label, expect = entry.label, entry.expect
    if isinstance(meaning, NewOverlays):
        return expect == "apply" and same(meaning.overlays, [split_rule(r) for r in label["rules"]])
    if isinstance(meaning, Removal):
        if expect != "remove":
            return False
        in_force = len(RULES_IN_FORCE[entry.task])
        ours = {"last": in_force}.get(meaning.which, meaning.position)
        wanted = {"last": in_force}.get(label["which"], label.get("position"))
        if "all" in (meaning.which, label["which"]):
            return meaning.which == label["which"]
        return ours == wanted
    if isinstance(meaning, Correction):
        if expect != "correct":
            return False
        if "done" in label:
            return meaning.completed == label["done"]
        return meaning.action is not None and _term(meaning.action) == _term(label["action"])
    return False


def _command_matches(label: dict[str, Any], expect: str, meaning: tuple) -> bool:
    _, command, count = meaning
    if expect != "command" or command != label["command"]:
        return False
    return command != "run" or label.get("count") is None or count == label["count"]


def _term(text: str) -> str:
    return text.replace(" ", "")


def score(
    entries: Sequence[Labelled], read: Callable[[Labelled], Any], show_misreadings: bool = True
) -> dict[str, Any]:
    """Counts per task of one split; `read(entry)` gives the reader's meaning of a sentence."""
    by_task: dict[str, Counter] = defaultdict(Counter)
    misread: list[dict[str, Any]] = []
    for entry in entries:
        meaning = read(entry)
        result = outcome(entry, meaning)
        counts = by_task[entry.task]
        counts["sentences"] += 1
        counts[result] += 1
        if result not in ("right", "asked_right") and show_misreadings:
            misread.append(
                {
                    "task": entry.task,
                    "text": entry.text,
                    "expect": entry.expect,
                    "got": getattr(meaning, "kind", str(meaning)),
                    "outcome": result,
                    "reading": _shown(meaning),
                }
            )
    report: dict[str, Any] = {task: _figures(counts) for task, counts in sorted(by_task.items())}
    report["all"] = _figures(sum(by_task.values(), Counter()))
    if show_misreadings:
        report["misread"] = misread
    return report


def _figures(counts: Counter) -> dict[str, Any]:
    n = counts["sentences"]
    asked = counts["asked_right"] + counts["needless_ask"] + counts["proposed_wrong"]
    return {
        "sentences": n,
        "right_at_once": round((counts["right"] + counts["asked_right"]) / n, 4) if n else 0.0,
        "asked_back": asked,
        "needless_asks": counts["needless_ask"],
        "needless_ask_rate": round(counts["needless_ask"] / n, 4) if n else 0.0,
        "applied_wrong": counts["applied_wrong"],
        "proposed_wrong": counts["proposed_wrong"],
        "missed": counts["missed"],
    }


def _shown(meaning: Any) -> Any:
    if isinstance(meaning, Proposal):
        return {"proposed": _shown(meaning.reading)}
    if isinstance(meaning, NewOverlays):
        return [f"{k}: {r}" for k, r in meaning.overlays]
    if isinstance(meaning, Removal):
        return {"which": meaning.which, "position": meaning.position}
    if isinstance(meaning, Correction):
        return {"action": meaning.action, "done": meaning.completed}
    if isinstance(meaning, Question):
        return {"asks": meaning.asks, "subject": meaning.subject}
    return getattr(meaning, "reply", str(meaning))[:160]

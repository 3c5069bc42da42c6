"""The session: the robot works through a meal with its base policy and the person's overlays.

Every input is a directive, a correction, a question, or `step` / `run`. The session is
deterministic given its model, meal and seed, so a journal of inputs replays it exactly.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tmo.errors import TmoError
from tmo.kitchen import KitchenEnv
from tmo.kitchen.actions import ACTIONS, action_index
from tmo.kitchen.env import feasible_actions
from tmo.kitchen.lexicon import action_phrase, kitchen_words, spoken
from tmo.kitchen.meals import Meal
from tmo.kitchen.predicates import handled_items, kitchen_domain
from tmo.kitchen.state import feature
from tmo.language.directives import (
    Ambiguous,
    Command,
    Context,
    Correction,
    NewOverlays,
    NotUnderstood,
    OverlayNote,
    Proposal,
    Question,
    Removal,
    meant,
)
from tmo.language.explain import why, why_not
from tmo.language.normalize import MAX_DIRECTIVE_LENGTH
from tmo.language.reader import Reader
from tmo.learning.dqn import DQN
from tmo.logic.printer import format_rule
from tmo.overlays import OverlayStack, Shaped
from tmo.policies import OverlayPolicy
from tmo.session.journal import Journal, checked_confidence
from tmo.voice import confirm

NAMES = tuple(str(a) for a in ACTIONS)
# The longest line the session journals: a paste, not a directive (the interpreter reads at most
# MAX_DIRECTIVE_LENGTH characters and says so); the bound keeps a journal from holding megabytes.
MAX_INPUT_LENGTH = 20 * MAX_DIRECTIVE_LENGTH
MAX_LAYERS = 12  # the rules' layers a decision view shows (the latest; the rest are counted)
SAID = tuple(action_phrase(name) for name in NAMES)  # how explanations name the actions
STEP_WORDS = {"step", "s", "next", "go"}
YES = {
    "yes",
    "y",
    "yeah",
    "yep",
    "yup",
    "sure",
    "correct",
    "right",
    "exactly",
    "ok",
    "okay",
    "please do",
    "yes please",
}
NO = {"no", "n", "nope", "nah", "wrong", "no thanks", "not that", "cancel"}


@dataclass
class RuleGroup:
    """One directive's overlays, numbered to the person as one rule."""

    ids: list[int]
    rules: list[str]  # "kind: rule", canonical
    description: str
    keywords: frozenset[str]
    source: str
    goal: tuple[str, ...] | None
    number: int = 0  # the rule's number for its whole life: never reused, never shifted by a removal


class Conversation:
    """What every session does with a line from the person: refuse what it cannot take, journal
    the rest, then step, or read it as a directive and act on what it means — the yes or no to
    a question asked back included. A session gives `interpreter`, `journal`, `events`,
    `rule_log`, `pending`, `use_overlays`, `max_steps` and the acts: `_steps`, `_add`,
    `_remove`, `answer`, `_context`, `_applied_reply`, and `_correct` if its interpreter reads
    corrections."""

    interpreter: Any
    journal: Journal | None
    events: list[dict[str, Any]]
    rule_log: list[dict[str, Any]]
    pending: Proposal | None
    use_overlays: bool
    max_steps: int

    def handle(self, text: str, confidence: float | None = None) -> dict[str, Any]:
        """One line from the person. Journaled before it is acted on, so nothing is lost — once it
        is known to be a line the session can take: what it refuses outright (not Unicode text,
        too long to be a directive) is answered, never journaled, and changes nothing, so every
        journal can be replayed. `confidence` is the recognizer's, for words heard rather than
        typed (tmo.voice.confirm): journaled with them, and recorded in the transcript."""
        refusal = refused_input(text)
        if refusal is not None:
            return {"input": text if isinstance(text, str) else repr(text), "refused": True, "reply": refusal}
        confidence = checked_confidence(confidence)
        if self.journal is not None:
            self.journal.record(text, confidence)
        asked = steps_asked(text, self.max_steps)
        if asked is None:
            event = self._directive(text, confidence)
        elif asked[0] == "bad run":
            event = {"understood": {"kind": "not_understood"}, "reply": RUN_USAGE}
        else:
            event = self._steps(*asked)
        event["input"] = text
        if confidence is not None:
            event["heard"] = {"confidence": confidence}
        record_changes(event, self.rule_log, len(self.events))
        self.events.append(event)
        return event

    def _directive(self, text: str, confidence: float | None) -> dict[str, Any]:
        answer = " ".join(text.strip().lower().strip(".!").split())
        pending, self.pending = self.pending, None
        if pending is not None and (answer in YES or answer in NO) and confirm.unsure(confidence):
            self.pending = pending  # a yes or no that may be misheard settles nothing
            return {"understood": {"kind": "not_caught"}, "reply": confirm.not_caught(text, confidence)}
        if pending is not None and answer in NO:
            return {"understood": {"kind": "declined"}, "reply": "OK, I leave that rule out."}
        if pending is not None and answer in YES:
            meaning: Any = pending.reading  # asked back and confirmed
        else:  # anything else is a new directive (an edit of the one asked about, say)
            meaning = confirm.as_heard(self.interpreter.interpret(text, self._context()), text, confidence)
        understood: dict[str, Any] = {"kind": meaning.kind}
        event: dict[str, Any] = {"input": text, "understood": understood}
        if isinstance(meaning, Proposal):
            self.pending = meaning
            reading = meaning.reading
            understood["proposed"] = (
                [f"{k}: {r}" for k, r in reading.overlays]
                if isinstance(reading, NewOverlays)
                else [meant(reading)]
            )
            event["reply"] = meaning.reply
        elif isinstance(meaning, NewOverlays):
            group = self._add(meaning, text)
            understood.update(rules_added=group.rules, description=group.description)
            if meaning.goal:
                understood["goal"] = list(meaning.goal)
            event["reply"] = self._applied_reply(meaning)
        elif isinstance(meaning, Removal):
            removed = self._remove(meaning)
            understood["rules_removed"] = [rule for group in removed for rule in group.rules]
            event["reply"] = (
                "OK: I forget " + "; ".join(f"“{g.description}”" for g in removed) + "."
                if removed
                else "There are no rules to forget."
            )
        elif isinstance(meaning, Correction):
            event["reply"] = self._correct(meaning)
            understood.update(action=meaning.action, dish_complete=meaning.dish_complete)
        elif isinstance(meaning, Command):  # "do five steps", "keep going till the end", "next episode"
            understood.update(command=meaning.command, count=meaning.count)
            if meaning.command == "next_episode":
                event["reply"] = self._next_episode()
            else:
                count = (
                    1 if meaning.command == "step" else min(meaning.count or self.max_steps, self.max_steps)
                )
                acted = self._steps("step" if count == 1 else "run", count)
                event.update(actions=acted["actions"], reply=acted["reply"])
        elif isinstance(meaning, Question):
            understood.update(asks=meaning.asks, subject=meaning.subject)
            event["reply"] = self.answer(meaning)
        elif isinstance(meaning, Ambiguous | NotUnderstood):
            event["reply"] = meaning.reply
            if isinstance(meaning, NotUnderstood):
                understood["suggestions"] = list(meaning.suggestions)
        return event

    def _correct(self, meaning: Correction) -> str:
        raise TypeError(f"a {type(self).__name__} takes no corrections")

    def _next_episode(self) -> str:
        return "This task has no episodes to start again: its session runs one."

    # the acts each session gives
    def _steps(self, command: str, count: int) -> dict[str, Any]:
        raise NotImplementedError

    def _add(self, meaning: NewOverlays, text: str) -> Any:
        raise NotImplementedError

    def _remove(self, meaning: Removal) -> list[Any]:
        raise NotImplementedError

    def answer(self, question: Question) -> str:
        raise NotImplementedError

    def _context(self) -> Context:
        raise NotImplementedError

    def _applied_reply(self, meaning: NewOverlays) -> str:
        raise NotImplementedError


class Session(Conversation):
    def __init__(
        self,
        model: DQN,
        meal: Meal,
        seed: int = 0,
        journal: Journal | None = None,
        temperature: float = 1.0,
        use_overlays: bool = True,
        backend: str = "compiled",
        transfer_mode: str = "replace",
    ):
        """`transfer_mode`: how the person's transfers ("you make the oatmeal") act — "replace"
        (the default: the robot takes the step it preferred, in the form asked for, as the
        generated support overlay does; docs/learning.md) or "move" (the paper's text)."""
        self.model = model
        self.meal = meal
        self.seed = seed
        self.journal = journal
        self.use_overlays = use_overlays
        self.domain = kitchen_domain()
        self.interpreter = Reader(kitchen_words())
        self.stack = OverlayStack(self.domain, backend=backend, transfer_mode=transfer_mode)
        self.policy = OverlayPolicy(self.stack, "q_values", temperature)
        self.groups: list[RuleGroup] = []
        # Every rule the person gave, in force or not, with the events that added and removed it.
        self.rule_log: list[dict[str, Any]] = []
        self._log_index: dict[int, int] = {}  # rule number -> its place in rule_log, while in force
        self._groups_by_overlay: dict[int, RuleGroup] | None = None
        self._next_number = 1
        self.goal: tuple[str, ...] = ()
        self.env = KitchenEnv(
            goal_conditioned=model.config.goal_conditioned,
            support_memory=model.config.support_memory,
            max_steps=model.config.test_step_cap,
        )
        self.obs, self.info = self.env.reset(seed=seed, options={"meal": meal, "high_level_goal": True})
        self.env.set_goal(dishes=())  # no goal until the person gives one
        self.obs = self._observe()
        self.finished = False
        self.events: list[dict[str, Any]] = []
        # The last decision, with each acting rule's number and reading as they were at that moment:
        # an explanation never looks up a rule that may since have been revoked.
        self.last: tuple[Shaped, int, dict[int, tuple[int, str]]] | None = None
        self.pending: Proposal | None = None  # a reading asked back, waiting for yes or no

    # -- inputs ---------------------------------------------------------------------------

    @property
    def max_steps(self) -> int:
        return self.env.max_steps

    def _applied_reply(self, meaning: NewOverlays) -> str:
        return meaning.reply + ("" if self.use_overlays else " (overlays are off: noted, not applied)")

    def _add(self, meaning: NewOverlays, text: str) -> RuleGroup:
        ids, rules = [], []
        for kind, rule in meaning.overlays:
            if self.use_overlays:
                ids.append(self.stack.add(kind, rule))
                rules.append(str(self.stack.get(ids[-1]).overlay))
            else:
                rules.append(f"{kind}: {rule}")
        group = RuleGroup(
            ids, rules, meaning.description, meaning.keywords, text, meaning.goal, self._next_number
        )
        self._next_number += 1
        self.groups.append(group)
        self._groups_by_overlay = None
        self.rule_log.append(
            {
                "number": group.number,
                "says": group.description,
                "rules": group.rules,
                "source": text,
                "added_at": len(self.events),  # the index of the event that added it
                "removed_at": None,
            }
        )
        self._log_index[group.number] = len(self.rule_log) - 1
        if meaning.goal:
            self._set_goal(meaning.goal)
        return group

    def _remove(self, meaning: Removal) -> list[RuleGroup]:
        if not self.groups:
            return []
        if meaning.which == "all":
            removed, self.groups = self.groups, []
        elif meaning.which == "last":
            removed = [self.groups.pop()]
        elif meaning.position is not None and any(g.number == meaning.position for g in self.groups):
            removed = [g for g in self.groups if g.number == meaning.position]
            self.groups = [g for g in self.groups if g.number != meaning.position]
        else:
            return []
        for group in removed:
            for overlay_id in group.ids:
                self.stack.remove(overlay_id)
            self.rule_log[self._log_index.pop(group.number)]["removed_at"] = len(self.events)
        self._groups_by_overlay = None
        if any(g.goal for g in removed):  # the goal goes with the rule that set it
            earlier = [g.goal for g in self.groups if g.goal]
            self._set_goal(earlier[-1] if earlier else ())
        return removed

    def _correct(self, meaning: Correction) -> str:
        if meaning.dish_complete:
            self.env._state[feature(f"done({meaning.dish_complete})")] = 1
            self.obs = self._observe()
            return f"OK: the {meaning.dish_complete} is complete."
        index = action_index(meaning.action)
        if not self.env.action_masks()[index] and self.env.pending != index:
            return f"I cannot {spoken(meaning.action).rstrip('.').removeprefix('I ').removeprefix('Please ').lower()} right now."
        self.env.pending = index
        said = spoken(meaning.action)
        return f"OK: next, {said if said.startswith('I ') else said[0].lower() + said[1:]}"

    def _set_goal(self, dishes: tuple[str, ...]) -> None:
        self.goal = tuple(dishes)
        self.env.set_goal(dishes=self.goal)
        self.obs = self._observe()

    def _observe(self) -> np.ndarray:
        return self.env.observation()

    # -- acting ---------------------------------------------------------------------------

    def decide(self) -> tuple[Shaped, int, int]:
        """The next decision: the shaped distribution (with its trace), the action, the base's."""
        mask = self.env.action_masks()
        q = self.model.q_values(self.obs)
        shaped = self.policy.distribution(self.obs, q, mask, trace=True)
        base = int(np.argmax(np.where(mask, q, -np.inf)))
        return shaped, shaped.greedy(), base

    def _steps(self, command: str, count: int) -> dict[str, Any]:
        actions = []
        for _ in range(count):
            if self.finished:
                break
            shaped, action, base = self.decide()
            self.last = (
                shaped,
                action,
                {oid: (self._number(oid), self._describe(oid)) for oid in shaped.active},
            )
            # how the person would have judged the base's own choice, where the rules changed it
            base_would_be = self.env.preview(base) if base != action and self.env.pending is None else None
            _, reward, terminated, truncated, info = self.env.step(action)
            self.obs = self._observe()
            performed = info["performed"]
            actions.append(
                {
                    "step": info["step"],
                    "action": NAMES[performed],
                    "base_action": NAMES[base],
                    "changed_by_overlays": base != action,
                    "forced": info["forced"],
                    "judgement": info["judgement"],
                    "wrong_moment": info["wrong_moment"],
                    "base_would_be": base_would_be,
                    "correction": None if info["correction"] is None else NAMES[info["correction"]],
                    "robot_says": spoken(NAMES[performed]),
                    "reward": reward,
                    "dish_completed": info["dish_completed"],
                    "active_rules": self._active_rules(shaped),
                }
            )
            self.finished = terminated or truncated
        reply = "The meal is done." if self.finished and not actions else ""
        return {"input": command, "actions": actions, "reply": reply}

    def _active_rules(self, shaped: Shaped) -> list[int]:
        active = set(shaped.active)
        return [g.number for g in self.groups if active & set(g.ids)]

    # -- what the person can see and ask ----------------------------------------------------

    def rules(self) -> list[dict[str, Any]]:
        return [{"number": g.number, "says": g.description, "rules": g.rules} for g in self.groups]

    def decision_view(self) -> list[dict[str, Any]]:
        """Every action's probability under the base policy, after each acting rule in turn, and
        shaped (Fig. 1), ordered by the base policy's preference."""
        shaped, action, _ = self.decide()
        return decision_rows(shaped, action, NAMES, SAID, self.env.action_masks(), self._number)

    def candidates(self, k: int = 5) -> list[dict[str, Any]]:
        shaped, _, _ = self.decide()
        order = np.argsort(-shaped.probs, kind="stable")[:k]
        base_order = np.argsort(-shaped.base_probs, kind="stable")[:k]
        keep = list(dict.fromkeys([*order.tolist(), *base_order.tolist()]))
        return [
            {
                "action": NAMES[i],
                "said": SAID[i],
                "base": float(shaped.base_probs[i]),
                "shaped": float(shaped.probs[i]),
            }
            for i in keep
        ]

    def answer(self, question: Question) -> str:
        if question.asks == "rules":
            if not self.groups:
                return "There are no rules: I follow my own policy."
            return " ".join(
                f"Rule {r['number']}: {r['says']} ({'; '.join(r['rules'])})." for r in self.rules()
            )
        if question.asks == "strategy":
            return self.strategy()
        if question.asks == "why":
            if self.last is None:
                return "I have not done anything yet."
            shaped, action, recorded = self.last
            return why(
                shaped,
                action,
                SAID,
                lambda oid: recorded.get(oid, (0, "a rule"))[1],
                lambda oid: recorded.get(oid, (0, ""))[0],
            )
        # Against what is physically possible now, not just the pending correction.
        possible = feasible_actions(self.env.state)
        shaped = self.policy.distribution(self.obs, self.model.q_values(self.obs), possible, trace=True)
        subject = question.subject or ""
        candidates = [
            i
            for i, a in enumerate(ACTIONS)
            if subject and (subject in handled_items(a.term) or subject in str(a))
        ]
        answer = why_not(
            shaped,
            candidates,
            f"the {subject}" if subject else "that",
            SAID,
            possible,
            self._describe,
            self._number,
        )
        if self.env.pending is not None:
            answer = f"First I do what was corrected: {SAID[self.env.pending]}. " + answer
        return answer

    def strategy(self) -> str:
        goal = (
            f"We are making the {' and then the '.join(self.goal)}." if self.goal else "I have no goal yet."
        )
        if not self.groups:
            return f"{goal} I follow my own policy: no rules are in force."
        shaped, action, _ = self.decide()
        active = set(shaped.active)
        now = [g.description for g in self.groups if active & set(g.ids)]
        later = [g.description for g in self.groups if g.ids and not active & set(g.ids)]
        parts = [goal]
        if now:
            parts.append("Right now: " + "; ".join(now) + ".")
        if later:
            parts.append("Not in force at this point: " + "; ".join(later) + ".")
        parts.append(f"Next I would: {spoken(NAMES[action])}")
        return " ".join(parts)

    def _group_of(self, overlay_id: int) -> RuleGroup | None:
        if self._groups_by_overlay is None:  # rebuilt after a change: a lookup per layer stays O(1)
            self._groups_by_overlay = {oid: g for g in self.groups for oid in g.ids}
        return self._groups_by_overlay.get(overlay_id)

    def _describe(self, overlay_id: int) -> str:
        group = self._group_of(overlay_id)
        return group.description if group else format_rule(self.stack.get(overlay_id).overlay.rule)

    def _number(self, overlay_id: int) -> int:
        group = self._group_of(overlay_id)
        return group.number if group else 0

    def _context(self) -> Context:
        notes = tuple(OverlayNote(g.number, g.description, g.keywords) for g in self.groups)
        return Context(notes, self.goal)

    # -- the record -------------------------------------------------------------------------

    def transcript(self) -> dict[str, Any]:
        return {
            "format": "tmo-transcript/1",
            "meal": str(self.meal),
            "meal_id": self.meal.index,
            "seed": self.seed,
            "overlays_on": self.use_overlays,
            "transfer_mode": self.stack.transfer_mode.value,
            "events": self.events,
            "rules": self.rule_log,
            "errors": dict(self.env.errors),
            "steps": self.env.steps,
            "completed": bool(self.finished and self.env.person.meal_complete(self.env.done)),
        }


RUN_USAGE = "“run” takes a number of steps, e.g. “run 5”."


def steps_asked(text: str, cap: int) -> tuple[str, int] | None:
    """("step", 1) or ("run", n) for a command to act, ("bad run", 0) for a "run" whose count is
    not a plain number, None for anything else (a directive). "run 99999…" is the rest of the
    episode (`cap` steps), never more."""
    command = text.strip().lower()
    if command in STEP_WORDS:
        return "step", 1
    if command != "run" and not command.startswith("run "):
        return None
    count = command.split()[1] if len(command.split()) > 1 else ""
    if count and not (count.isascii() and count.isdigit()):
        return "bad run", 0
    return "run", min(int(count[:6]), cap) if count else cap


def record_changes(event: dict[str, Any], rule_log: list[dict[str, Any]], index: int) -> None:
    """Name in event `index` the rules it added and removed, and only those: a transcript grows
    with the session, not with sessions × rules."""
    added = [r["number"] for r in rule_log if r["added_at"] == index]
    removed = [r["number"] for r in rule_log if r["removed_at"] == index]
    if added or removed:
        event["rule_changes"] = {"added": added, "removed": removed}


def decision_rows(
    shaped: Shaped,
    action: int,
    names: Sequence[str],
    said: Sequence[str],
    feasible: np.ndarray | None,
    number_of: Callable[[int], int],
) -> list[dict[str, Any]]:
    """Every action's probability under the base policy, after each acting rule, and shaped
    (Fig. 1), ordered by the base policy's preference. One layer per rule (a directive's overlays
    act as one), the last MAX_LAYERS of them: a page polled every second need not carry 40 × 600
    numbers when 600 rules act."""
    layers: dict[int, np.ndarray] = {}
    for step in shaped.trace.active_steps if shaped.trace else ():
        number = number_of(step.overlay_id)
        layers.pop(number, None)
        layers[number] = step.after
    shown = list(layers.items())[-MAX_LAYERS:]
    order = np.argsort(-shaped.base_probs, kind="stable")
    return [
        {
            "action": names[i],
            "said": said[i],
            "feasible": True if feasible is None else bool(feasible[i]),
            "base": float(shaped.base_probs[i]),
            "layers": [{"rule": number, "p": float(after[i])} for number, after in shown],
            "layers_hidden": len(layers) - len(shown),
            "shaped": float(shaped.probs[i]),
            "next": int(i) == action,
        }
        for i in order
    ]


def refused_input(text: Any) -> str | None:
    """Why a line cannot be taken at all, or None."""
    if not isinstance(text, str):
        return f"an input is text, not {type(text).__name__}"
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        return "That line holds something that is not text (a broken character); please type it again."
    if len(text) > MAX_INPUT_LENGTH:
        return f"That line is longer than {MAX_INPUT_LENGTH:,} characters; please say it in shorter parts."
    return None


def rule_timeline(events: list[dict[str, Any]], rules: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Each rule the person gave (a transcript's "rules"), with the steps at which it was in force
    and those at which it acted."""
    timeline = {
        r["number"]: {"number": r["number"], "says": r["says"], "in_force": [], "active": []} for r in rules
    }
    in_force: set[int] = set()
    for event in events:
        changes = event.get("rule_changes", {})
        in_force.difference_update(changes.get("removed", ()))
        in_force.update(changes.get("added", ()))
        for action in event.get("actions", []):
            for number in in_force:
                timeline[number]["in_force"].append(action["step"])
            for number in action["active_rules"]:
                timeline[number]["active"].append(action["step"])
    return list(timeline.values())


def rules_in_force(transcript: dict[str, Any], event_index: int) -> list[dict[str, Any]]:
    """The rules in force after the transcript's event `event_index`."""
    return [
        r
        for r in transcript["rules"]
        if r["added_at"] <= event_index and (r["removed_at"] is None or r["removed_at"] > event_index)
    ]


class SessionError(TmoError, ValueError):
    """A session that cannot start or resume."""

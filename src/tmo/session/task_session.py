"""A session on any task (tmo.tasks.Task): the policy acts in the task's environment, the person's
sentences become overlays through the task's phrasebook, and everything is journaled and
explained as in the kitchen's session (tmo.session.engine), without the kitchen's simulated
person: here the environment's own reward and termination say how it went.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from tmo.language.directives import (
    Context,
    Correction,
    NewOverlays,
    OverlayNote,
    Proposal,
    Question,
    Removal,
)
from tmo.language.explain import why, why_not
from tmo.language.reader import Reader
from tmo.language.words import task_lexicon
from tmo.logic.printer import format_rule
from tmo.overlays import OverlayStack, Shaped
from tmo.overlays.masks import checked_mask
from tmo.policies import OverlayPolicy
from tmo.session.engine import Conversation, decision_rows
from tmo.session.journal import Journal
from tmo.tasks import Task, TaskPolicy


@dataclass
class TaskRule:
    ids: list[int]
    rules: list[str]
    description: str
    keywords: frozenset[str]
    source: str
    number: int


class TaskSession(Conversation):
    def __init__(
        self,
        task: Task,
        policy: TaskPolicy,
        seed: int = 0,
        journal: Journal | None = None,
        backend: str = "compiled",
        temperature: float = 1.0,
        use_overlays: bool = True,
    ):
        self.task, self.model, self.seed, self.journal = task, policy, seed, journal
        self.use_overlays = use_overlays
        self.domain = task.domain()
        self.names = tuple(str(a) for a in self.domain.actions)
        self.said = tuple(task.action_phrase(n) for n in self.names)
        self.lexicon = task_lexicon(task)
        self.interpreter = Reader(self.lexicon)
        self.stack = OverlayStack(self.domain, backend=backend)
        self.policy = OverlayPolicy(self.stack, policy.output, temperature)
        self.env = task.make_env()
        self.obs, self.info = self.env.reset(seed=seed)
        self.groups: list[TaskRule] = []
        self.rule_log: list[dict[str, Any]] = []
        self._next_number = 1
        self.events: list[dict[str, Any]] = []
        self.steps, self.total_reward, self.finished = 0, 0.0, False
        self.episode = 1
        self.next_action: int | None = None  # a step the person asked for ("go north"), taken next
        self.last: tuple[Shaped, int, dict[int, tuple[int, str]]] | None = None
        self.pending: Proposal | None = None

    # -- inputs ---------------------------------------------------------------------------------

    @property
    def max_steps(self) -> int:
        return self.task.max_steps

    def _applied_reply(self, meaning: NewOverlays) -> str:
        return f"OK: {meaning.description}." + ("" if self.use_overlays else " (overlays are off)")

    def _add(self, meaning: NewOverlays, text: str) -> TaskRule:
        ids, rules = [], []
        for kind, rule in meaning.overlays:
            if self.use_overlays:
                ids.append(self.stack.add(kind, rule))
                rules.append(str(self.stack.get(ids[-1]).overlay))
            else:
                rules.append(f"{kind}: {rule}")
        group = TaskRule(ids, rules, meaning.description, meaning.keywords, text, self._next_number)
        self._next_number += 1
        self.groups.append(group)
        self.rule_log.append(
            {
                "number": group.number,
                "says": group.description,
                "rules": rules,
                "source": text,
                "added_at": len(self.events),
                "removed_at": None,
            }
        )
        return group

    def _remove(self, meaning: Removal) -> list[TaskRule]:
        if not self.groups:
            return []
        if meaning.which == "all":
            removed, self.groups = self.groups, []
        elif meaning.which == "last":
            removed = [self.groups.pop()]
        else:
            removed = [g for g in self.groups if g.number == meaning.position]
            self.groups = [g for g in self.groups if g.number != meaning.position]
        for group in removed:
            for overlay_id in group.ids:
                self.stack.remove(overlay_id)
            for entry in self.rule_log:
                if entry["number"] == group.number:
                    entry["removed_at"] = len(self.events)
        return removed

    def _context(self) -> Context:
        return Context(tuple(OverlayNote(g.number, g.description, g.keywords) for g in self.groups))

    def _correct(self, meaning: Correction) -> str:
        """ "go north": the next step is that action (if it can be taken now), rules or not."""
        if meaning.action is None:
            return "This task has no parts to mark as done."
        index = self.domain.index(meaning.action)
        feasible = self.feasible()
        said = self.said[index]
        if self.finished:
            return "The episode is over; say “next episode” to start another."
        if feasible is not None and not feasible[index]:
            return f"I cannot {said} right now."
        self.next_action = index
        return f"OK: next, I {said}."

    def _next_episode(self) -> str:
        """The next episode, from the seed the session started with plus the episode's number, so a
        journal replays it exactly; the rules stay in force."""
        self.episode += 1
        self.obs, self.info = self.env.reset(seed=self.seed + self.episode - 1)
        self.steps, self.finished, self.next_action, self.last = 0, False, None, None
        return f"OK: episode {self.episode} begins."

    # -- acting -----------------------------------------------------------------------------------

    def feasible(self) -> np.ndarray | None:
        mask = self.info.get("action_mask") if isinstance(self.info, dict) else None
        return None if mask is None else checked_mask(np.asarray(mask), (self.domain.n_actions,))

    def _state(self) -> Any:
        return self.obs if self.task.state_of is None else self.task.state_of(self.env, self.obs)

    def decide(self) -> tuple[Shaped, int, int]:
        feasible = self.feasible()
        values = np.asarray(self.model.values(self.obs), dtype=float)
        shaped = self.policy.distribution(self._state(), values, feasible, trace=True)
        base = int(np.argmax(shaped.base_probs))
        return shaped, shaped.greedy(), base

    def _steps(self, _command: str, count: int) -> dict[str, Any]:
        actions = []
        for _ in range(count):
            if self.finished:
                break
            shaped, action, base = self.decide()
            forced = self.next_action is not None
            if forced:
                action, self.next_action = self.next_action, None
            self.last = (
                shaped,
                action,
                {oid: (self._number(oid), self._describe(oid)) for oid in shaped.active},
            )
            before = self.task.describe(self.obs)
            self.obs, reward, terminated, truncated, self.info = self.env.step(action)
            self.steps += 1
            self.total_reward += float(reward)
            self.finished = bool(terminated or truncated or self.steps >= self.task.max_steps)
            active = set(shaped.active)
            actions.append(
                {
                    "step": self.steps,
                    "action": self.names[action],
                    "base_action": self.names[base],
                    "changed_by_overlays": base != action and not forced,
                    "forced": forced,
                    "episode": self.episode,
                    "robot_says": f"I {self.said[action]}.",
                    "reward": float(reward),
                    "before": list(before),
                    "active_rules": [g.number for g in self.groups if active & set(g.ids)],
                }
            )
        reply = "The episode is over." if self.finished and not actions else ""
        return {"actions": actions, "reply": reply}

    # -- what the person sees and asks ---------------------------------------------------------

    def rules(self) -> list[dict[str, Any]]:
        return [{"number": g.number, "says": g.description, "rules": g.rules} for g in self.groups]

    def decision_view(self) -> list[dict[str, Any]]:
        shaped, action, _ = self.decide()
        return decision_rows(shaped, action, self.names, self.said, self.feasible(), self._number)

    def candidates(self, k: int = 5) -> list[dict[str, Any]]:
        rows = self.decision_view()
        return [{k2: r[k2] for k2 in ("action", "said", "base", "shaped")} for r in rows[:k]]

    def answer(self, question: Question) -> str:
        if question.asks == "rules":
            if not self.groups:
                return "There are no rules: I follow my own policy."
            return " ".join(
                f"Rule {r['number']}: {r['says']} ({'; '.join(r['rules'])})." for r in self.rules()
            )
        if question.asks == "strategy":
            if self.finished:
                return f"The episode is over: {self.steps} steps, reward {self.total_reward:g}."
            _, action, _ = self.decide()
            rules = "; ".join(g.description for g in self.groups) or "no rules"
            return f"Rules in force: {rules}. Next I would {self.said[action]}."
        if question.asks == "why":
            if self.last is None:
                return "I have not done anything yet."
            shaped, action, recorded = self.last
            return why(
                shaped,
                action,
                self.said,
                lambda oid: recorded.get(oid, (0, "a rule"))[1],
                lambda oid: recorded.get(oid, (0, ""))[0],
            )
        shaped, _, _ = self.decide()
        feasible = self.feasible()
        subject = question.subject or ""
        candidates = self._actions_named(subject)
        possible = np.ones(self.domain.n_actions, bool) if feasible is None else feasible
        concept = next((c for c in self.lexicon.concepts if c.key == subject), None)
        named = (
            "that" if concept is None else (f"“{concept.said}”" if concept.kind == "action" else concept.said)
        )
        return why_not(shaped, candidates, named, self.said, possible, self._describe, self._number)

    def _actions_named(self, key: str) -> list[int]:
        """The actions a why-not asks about: where the lexicon's concept holds ("why not push?":
        both pushes), by the words the task gave for them."""
        concept = next((c for c in self.lexicon.concepts if c.key == key and (c.avoid or c.enters)), None)
        if concept is None:
            return [i for i, n in enumerate(self.names) if key and key == n]
        compiled = self.domain.compile(concept.avoid or concept.enters)
        degrees = np.broadcast_to(
            np.asarray(compiled.post(self._state()), dtype=float), (self.domain.n_actions,)
        )
        return [int(i) for i in np.flatnonzero(degrees > 0)]

    def describe_state(self) -> list[str]:
        return list(self.task.describe(self.obs))

    def _describe(self, overlay_id: int) -> str:
        group = next((g for g in self.groups if overlay_id in g.ids), None)
        return group.description if group else format_rule(self.stack.get(overlay_id).overlay.rule)

    def _number(self, overlay_id: int) -> int:
        group = next((g for g in self.groups if overlay_id in g.ids), None)
        return group.number if group else 0

    def transcript(self) -> dict[str, Any]:
        return {
            "format": "tmo-transcript/1",
            "task": self.task.name,
            "seed": self.seed,
            "overlays_on": self.use_overlays,
            "events": self.events,
            "rules": self.rule_log,
            "steps": self.steps,
            "episode": self.episode,
            "reward": self.total_reward,
            "finished": self.finished,
        }

"""The session, for every task (tmo.tasks.Task): the policy acts in the task's environment, the
person's sentences become overlays through the task's lexicon, and everything is journaled and
explained. Where the task supplies them, a simulated person judges every step (and may correct
the wrong ones), the person names subgoals and their order, and the environment takes a
step the person named as it takes its own corrections.

The session is deterministic given its task, policy, preference and seed, so a journal of
inputs replays it exactly.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tmo.errors import TmoError
from tmo.language.explain import why, why_not
from tmo.language.meanings import (
    Context,
    Correction,
    NewOverlays,
    OverlayNote,
    Proposal,
    Question,
    Removal,
    Suggestion,
)
from tmo.language.reader import Reader
from tmo.language.words import task_lexicon
from tmo.logic.printer import format_rule
from tmo.overlays import OverlayStack, Shaped
from tmo.overlays.masks import checked_mask
from tmo.policies import OverlayPolicy
from tmo.policies.activity import acted
from tmo.session.conversation import Conversation
from tmo.session.journal import Journal
from tmo.suggestions import Candidate, Suggester
from tmo.tasks import Task, TaskPolicy

MAX_LAYERS = 12  # the rules' layers a decision view shows (the latest; the rest are counted)


class SessionError(TmoError, ValueError):
    """A session that cannot start or resume."""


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


class Session(Conversation):
    def __init__(
        self,
        task: Task,
        policy: TaskPolicy,
        seed: int = 0,
        journal: Journal | None = None,
        backend: str = "compiled",
        temperature: float = 1.0,
        use_overlays: bool = True,
        preference: int | None = None,
        transfer_mode: str = "replace",
        suggest: bool = False,
        min_evidence: int = 2,
    ):
        """`preference`: which of the simulated person's preferences (what they want), for a
        task with a person; their default if None. `transfer_mode`: how the person's transfers
        ("you do that part") act — "replace" (the default: the robot takes the step it
        preferred, in the form asked for; docs/learning.md) or "move" (the paper's text).
        `suggest`: propose rules from the person's corrections (tmo.suggestions), asked in words
        once a candidate explains `min_evidence` corrections and overrules no accepted step."""
        self.task, self.model, self.seed, self.journal = task, policy, seed, journal
        self.use_overlays = use_overlays
        self.person = task.person
        if self.person is None and preference is not None:
            raise SessionError(f"the task {task.name!r} has no simulated person to choose a preference of")
        if self.person is not None:
            preference = self.person.default if preference is None else preference
            if not 0 <= preference < self.person.preferences:
                raise SessionError(
                    f"no preference {preference}: the {task.name} task's are numbered 0 to "
                    f"{self.person.preferences - 1}"
                )
        self.preference = preference
        self.domain = task.domain()
        self.names = tuple(str(a) for a in self.domain.actions)
        # how explanations name actions: a bare verb phrase ("push left"), even where a task gave
        # "I push left" — the session says "I …" itself
        self.said = tuple(_bare(task.action_phrase(n)) for n in self.names)
        self.lexicon = task_lexicon(task)
        self.interpreter = Reader(self.lexicon)
        self.stack = OverlayStack(self.domain, backend=backend, transfer_mode=transfer_mode)
        self.policy = OverlayPolicy(self.stack, policy.output, temperature)
        self.env = task.make_env() if task.env_for is None else task.env_for(policy)
        self.groups: list[RuleGroup] = []
        # Every rule the person gave, in force or not, with the events that added and removed it.
        self.rule_log: list[dict[str, Any]] = []
        self._log_index: dict[int, int] = {}  # rule number -> its place in rule_log, while in force
        self._groups_by_overlay: dict[int, RuleGroup] | None = None
        self._next_number = 1
        self.events: list[dict[str, Any]] = []
        self.steps, self.total_reward, self.episode = 0, 0.0, 1
        self.pending: Proposal | None = None  # a reading asked back, waiting for yes or no
        self.suggester = Suggester(self.domain, min_evidence) if suggest else None
        self.refused: set[str] = set()  # suggestions the person said no to
        self._asked: Candidate | None = None
        self._reset(seed)

    def _reset(self, seed: int) -> None:
        options = self.person.reset_options(self.preference) if self.person is not None else None
        self.obs, self.info = self.env.reset(seed=seed, options=options)
        self.goal: tuple[str, ...] = ()
        if self.task.goals is not None:  # no goal until the person gives one
            self.obs = self.task.goals.set(self.env, ())
        self.steps, self.finished = 0, False
        self.next_action: int | None = None  # a step the person named ("go north"), taken next
        # The last decision, with each acting rule's number and reading as they were at that
        # moment: an explanation never looks up a rule that may since have been revoked.
        self.last: tuple[Shaped, int, dict[int, tuple[int, str]]] | None = None

    # -- inputs ---------------------------------------------------------------------------------

    @property
    def max_steps(self) -> int:
        return self.task.max_steps

    def _applied_reply(self, meaning: NewOverlays) -> str:
        return meaning.reply + ("" if self.use_overlays else " (overlays are off: noted, not applied)")

    def _add(self, meaning: NewOverlays, text: str, modes: Sequence[str | None] = ()) -> RuleGroup:
        """`modes`: each overlay's own transfer mode (a rules file's), None for the stack's."""
        ids, rules = [], []
        for k, (kind, rule) in enumerate(meaning.overlays):
            if self.use_overlays:
                ids.append(self.stack.add(kind, rule, modes[k] if modes else None))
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

    # -- rules that persist (tmo.overlays.saved) ---------------------------------------------------

    def load_rules(self, data: dict[str, Any], source: str = "saved rules") -> list[RuleGroup]:
        """Rules saved before (`read_rules`'s contents), added as the person's: one numbered rule
        per group of the file, with its reading (and a transfer with its own transfer mode, where
        the file gives one). Checked against the task's domain first, and
        compiled all before any is added, so nothing is half-loaded."""
        from tmo.overlays import OverlayStack
        from tmo.overlays.saved import RulesFileError, check_domain

        check_domain(data, self.domain, source)
        trial = OverlayStack(self.domain, transfer_mode=self.stack.transfer_mode)
        for item in data["rules"]:
            try:
                trial.add(item["kind"], item["rule"], item.get("transfer_mode"))
            except (TmoError, ValueError) as error:
                raise RulesFileError(f"{source}: rule {item['number']} ({item['rule']!r}): {error}") from None
        grouped: dict[int, list[dict[str, Any]]] = {}
        for item in sorted(data["rules"], key=lambda r: r["number"]):
            grouped.setdefault(item.get("group", item["number"]), []).append(item)
        added = []
        for number, items in sorted(grouped.items()):
            said = next((i["says"] for i in items if "says" in i), None) or "; ".join(
                f"{i['kind']}: {i['rule']}" for i in items
            )
            self._next_number = max(self._next_number, number)
            meaning = NewOverlays(
                tuple((i["kind"], i["rule"]) for i in items),
                said,
                keywords=frozenset(w for w in said.lower().split() if len(w) > 2),
            )
            modes = [i.get("transfer_mode") for i in items]  # a transfer's own, as the file says
            added.append(self._add(meaning, f"({source}, rule {number})", modes))
        return added

    def save_rules(self, path: Any) -> Any:
        """The rules in force to a rules file, with their numbers and readings."""
        from tmo.overlays.saved import save_rules

        says = {oid: g.description for g in self.groups for oid in g.ids}
        groups = {oid: g.number for g in self.groups for oid in g.ids}
        return save_rules(self.stack, path, says, groups)

    def _set_goal(self, subgoals: tuple[str, ...]) -> None:
        self.goal = tuple(subgoals)
        if self.task.goals is not None:
            self.obs = self.task.goals.set(self.env, self.goal)

    def _context(self) -> Context:
        notes = tuple(OverlayNote(g.number, g.description, g.keywords) for g in self.groups)
        return Context(notes, self.goal)

    def _correct(self, meaning: Correction) -> str:
        """ "<a subgoal> is complete": the person marks it done; "go north", "you <do a step>": the
        next step is that action (if it can be taken now), rules or not."""
        if meaning.completed:
            if self.task.goals is None:
                return "This task has no parts to mark as done."
            self.obs = self.task.goals.complete(self.env, meaning.completed)
            concept = self.lexicon.concept(meaning.completed, "subgoal")
            return f"OK: {concept.said if concept else meaning.completed} is complete."
        if meaning.action is None:
            return "This task has no parts to mark as done."
        if self.finished:
            return "The episode is over; say “next episode” to start another."
        index = self.domain.index(meaning.action)
        feasible = self.feasible()
        if feasible is not None and not feasible[index]:
            return f"I cannot {self.said[index]} right now."
        if self.suggester is not None and not self.finished:  # what the robot would have done instead
            _, would, _ = self.decide()
            self.suggester.correction(self._state(), would, index)
        if self.task.take_next is not None:
            self.task.take_next(self.env, index)
        else:
            self.next_action = index
        said = self._says(index)
        return f"OK: next, {said if said.startswith('I ') else said[0].lower() + said[1:]}"

    def _next_episode(self) -> str:
        """The next episode, from the seed the session started with plus the episode's number, so a
        journal replays it exactly; the rules stay in force."""
        if not self.lexicon.episodic:
            return "This task has no episodes to start again: its session runs one."
        self.episode += 1
        goal = self.goal  # the goal a rule in force set: `_reset` clears it
        self._reset(self.seed + self.episode - 1)
        if goal:
            self._set_goal(goal)
        return f"OK: episode {self.episode} begins."

    # -- acting -----------------------------------------------------------------------------------

    def feasible(self) -> np.ndarray | None:
        """The actions feasible now: the env's `action_masks()` (sb3-contrib's convention), or its
        info's "action_mask"; None: every action."""
        masks = getattr(self.env, "action_masks", None)
        mask = masks() if callable(masks) else None
        if mask is None and isinstance(self.info, dict):
            mask = self.info.get("action_mask")
        return None if mask is None else checked_mask(np.asarray(mask), (self.domain.n_actions,))

    def _state(self) -> Any:
        return self.obs if self.task.state_of is None else self.task.state_of(self.env, self.obs)

    def decide(self) -> tuple[Shaped, int, int]:
        """The next decision: the shaped distribution (with its trace), the action, the base's."""
        feasible = self.feasible()
        values = np.asarray(self.model.values(self.obs), dtype=float)
        shaped = self.policy.distribution(self._state(), values, feasible, trace=True)
        return shaped, shaped.greedy(), int(np.argmax(shaped.base_probs))

    def _says(self, action: int) -> str:
        name = self.names[action]
        return self.task.robot_says(name) if self.task.robot_says else f"I {self.said[action]}."

    def _steps(self, command: str, count: int) -> dict[str, Any]:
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
            # how the person would have judged the base's own choice, where the rules changed it
            base_would_be = (
                self.person.would_judge(self.env, base)
                if self.person is not None and base != action and not forced
                else None
            )
            before, state = self.task.describe(self.obs), self._state()
            self.obs, reward, terminated, truncated, self.info = self.env.step(action)
            self.steps += 1
            self.total_reward += float(reward)
            self.finished = bool(terminated or truncated or self.steps >= self.max_steps)
            # an env that takes a step of its own instead (a correction it was owed) says which
            performed = int(self.info.get("performed", action))
            forced = forced or bool(self.info.get("forced", False))
            record = {
                "step": self.steps,
                "action": self.names[performed],
                "base_action": self.names[base],
                "changed_by_overlays": base != action and not forced,
                "forced": forced,
                "episode": self.episode,
                "robot_says": self._says(performed),
                "reward": float(reward),
                "before": list(before),
                "active_rules": self._active_rules(shaped),
            }
            if self.person is not None:
                record.update(self.person.step_record(self.info), base_would_be=base_would_be)
            actions.append(record)
            if self._learn(state, performed, record) is not None:
                break  # a question for the person: the run waits for the answer
        reply = "The episode is over." if self.finished and not actions else ""
        if isinstance(self.pending, Suggestion) and actions:
            reply = self.pending.reply
        return {"input": command, "actions": actions, "reply": reply}

    # -- rules proposed from corrections (tmo.suggestions) ----------------------------------------

    def _learn(self, state: Any, performed: int, record: dict[str, Any]) -> Suggestion | None:
        """Record a step as a correction (the person's, owed next) or as accepted; ask about the
        best candidate rule once it has the evidence — never while another question is open."""
        if self.suggester is None:
            return None
        correction = record.get("correction")
        if correction is not None:
            self.suggester.correction(state, performed, self.domain.index(correction))
        elif record.get("judgement", "correct") == "correct":
            self.suggester.accepted(state, performed)
        if self.pending is not None:
            return None
        in_force = [spec for g in self.groups for spec in g.rules]
        candidate = self.suggester.best(in_force, self.refused)
        if candidate is None:
            return None
        self.pending, self._asked = suggestion(candidate, self.lexicon, self.domain), candidate
        return self.pending

    def _declined(self, pending: Proposal) -> None:
        if isinstance(pending, Suggestion):
            self.refused.add(pending.spec)
            self.suggester.settle(self._asked)

    def _confirmed(self, pending: Proposal) -> None:
        if isinstance(pending, Suggestion):
            self.suggester.settle(self._asked)

    def _active_rules(self, shaped: Shaped) -> list[int]:
        """The rules that changed this decision's distribution: a rule whose precondition held but
        whose effect changed nothing (a prohibit of what was already impossible) did not act."""
        changed = acted(shaped) if shaped.trace is not None else set(shaped.active)
        return [g.number for g in self.groups if changed & set(g.ids)]

    # -- what the person sees and asks ---------------------------------------------------------

    def rules(self) -> list[dict[str, Any]]:
        return [{"number": g.number, "says": g.description, "rules": g.rules} for g in self.groups]

    def decision_view(self) -> list[dict[str, Any]]:
        shaped, action, _ = self.decide()
        return decision_rows(shaped, action, self.names, self.said, self.feasible(), self._number)

    def candidates(self, k: int = 5) -> list[dict[str, Any]]:
        """The k likeliest actions with the rules, and the k likeliest without them."""
        shaped, _, _ = self.decide()
        order = np.argsort(-shaped.probs, kind="stable")[:k]
        base_order = np.argsort(-shaped.base_probs, kind="stable")[:k]
        keep = list(dict.fromkeys([*order.tolist(), *base_order.tolist()]))
        return [
            {
                "action": self.names[i],
                "said": self.said[i],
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
                self.said,
                lambda oid: recorded.get(oid, (0, "a rule"))[1],
                lambda oid: recorded.get(oid, (0, ""))[0],
            )
        # against what is possible now, not only the step a correction owes
        owed = self.person.owed(self.env) if self.person is not None else None
        possible = self.person.possible(self.env) if owed is not None else self.feasible()
        if possible is None:
            possible = np.ones(self.domain.n_actions, bool)
        values = np.asarray(self.model.values(self.obs), dtype=float)
        shaped = self.policy.distribution(self._state(), values, possible, trace=True)
        subject = question.subject or ""
        concept = next((c for c in self.lexicon.concepts if c.key == subject), None)
        named = (
            "that" if concept is None else (f"“{concept.said}”" if concept.kind == "action" else concept.said)
        )
        candidates = self._actions_named(subject)
        answer = why_not(shaped, candidates, named, self.said, possible, self._describe, self._number)
        if owed is not None:
            answer = f"First I do what was corrected: {self.said[owed]}. " + answer
        return answer

    def strategy(self) -> str:
        if self.finished:
            return f"The episode is over: {self.steps} steps, reward {self.total_reward:g}."
        parts = []
        if self.task.goals is not None:
            said = [self._subgoal_said(g) for g in self.goal]
            parts.append(f"The goal: {', then '.join(said)}." if said else "I have no goal yet.")
        if not self.groups:
            parts.append("I follow my own policy: no rules are in force.")
        shaped, action, _ = self.decide()
        active = set(shaped.active)
        now = [g.description for g in self.groups if active & set(g.ids)]
        later = [g.description for g in self.groups if g.ids and not active & set(g.ids)]
        if now:
            parts.append("Right now: " + "; ".join(now) + ".")
        if later:
            parts.append("Not in force at this point: " + "; ".join(later) + ".")
        parts.append(f"Next I would {self.said[action]}.")
        return " ".join(parts)

    def _subgoal_said(self, key: str) -> str:
        concept = self.lexicon.concept(key, "subgoal")
        return concept.said if concept else key

    def _actions_named(self, key: str) -> list[int]:
        """The actions a why-not asks about: where the lexicon's concept holds ("why not push?":
        both pushes; "why not <a thing>?": every step with it)."""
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

    def shown(self) -> dict[str, Any]:
        """What a console shows of the task's world: a title, lines, a status, and the fields a
        simulated person adds."""
        person = self.person.shown(self.env) if self.person is not None else {}
        title = (
            f"the person wants: {self.person.name(self.preference)} (the robot does not know)"
            if self.person is not None
            else f"task: {self.task.name}"
        )
        lines = person.get("lines") or [
            *self.describe_state(),
            f"steps: {self.steps}, reward: {self.total_reward:g}",
        ]
        status = person.get("over", "the episode is over") if self.finished else person.get("status", "")
        extra = {k: v for k, v in person.items() if k not in ("lines", "status", "over")}
        return {"title": title, "lines": lines, "status": status, **extra}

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

    # -- the record -------------------------------------------------------------------------------

    def transcript(self) -> dict[str, Any]:
        record = {
            "format": "tmo-transcript/1",
            "task": self.task.name,
            "seed": self.seed,
            "overlays_on": self.use_overlays,
            "transfer_mode": self.stack.transfer_mode.value,
            "events": self.events,
            "rules": self.rule_log,
            "steps": self.steps,
            "episode": self.episode,
            "reward": self.total_reward,
            "finished": self.finished,
        }
        if self.person is not None:
            record.update(preference=self.preference, **self.person.outcome(self.env))
        return record


TIMES = {1: "once", 2: "twice", 3: "three times", 4: "four times", 5: "five times"}


def suggestion(candidate: Candidate, lexicon: Any, domain: Any) -> Suggestion:
    """The candidate as a question in the task's words, and the reading a yes applies."""
    said = _said(lexicon, f"{candidate.property}(a)", _steps_named(candidate.property))
    times = TIMES.get(candidate.explains, f"{candidate.explains} times")
    when = ""
    if candidate.condition is not None:  # a state in the domain's own words ("the engine is on")
        state = _state_words(lexicon, domain, candidate.condition.lstrip("¬"))
        when = f" when {state}" if not candidate.condition.startswith("¬") else f" unless {state}"
    if candidate.kind == "prohibit":
        question = f"You moved me away from {said} {times}. Shall I stop using {said}{when}?"
        description = f"I do not use {said}{when}"
    elif candidate.kind == "permit":
        question = f"You moved me to {said} {times}. Shall I only use {said}{when}?"
        description = f"I only use {said}{when}"
    else:
        question, description = _transfer_words(candidate, lexicon, domain, times, when)
    reading = NewOverlays(
        ((candidate.kind, candidate.rule),),
        description,
        keywords=frozenset({candidate.property, *said.split()}),
    )
    return Suggestion(reading, "", question=question, spec=candidate.spec)


def _transfer_words(
    candidate: Candidate, lexicon: Any, domain: Any, times: str, when: str
) -> tuple[str, str]:
    """A proposed transfer in words, in the direction its rule moves: to the form the task's
    roles call `say` (the person does it, told how) or `do` (the robot does it), or, for a task
    without roles, to the alternative its form's predicate describes."""
    form, part = _transfer_parts(candidate.rule)
    steps = _said(lexicon, f"{part}(a)", _steps_named(part)) if part else "the steps"
    roles = getattr(lexicon, "roles", None)
    if roles is not None and form == roles.say:
        return (
            f"You took {steps} over from me {times}. Shall I tell you how to do {steps}, rather "
            f"than do them myself{when}?",
            f"I tell you how to do {steps}{when}",
        )
    if roles is not None and form == roles.do:
        return (
            f"You asked me to do {steps} myself {times}. Shall I do {steps} myself, rather than "
            f"tell you how{when}?",
            f"I do {steps} myself{when}",
        )
    how = _state_words(lexicon, domain, form) if form else "the other way"
    return (
        f"You moved me {times} from a step to its alternative where {how}. Shall I take that "
        f"alternative for {steps}{when}?",
        f"for {steps}, the alternative where {how}{when}",
    )


def _transfer_parts(rule: str) -> tuple[str | None, str | None]:
    """(the form a transfer moves to, the part of the steps it is limited to) from a rule of the
    suggester's shape: R(a1, a2) ∧ FORM(a1) [∧ PART(a1)]."""
    post = rule.split("→")[-1]
    names = [term.strip().split("(")[0] for term in post.split("∧")[1:]]
    return (names[0] if names else None), (names[1] if len(names) > 1 else None)


def _said(lexicon: Any, formula: str, fallback: str) -> str:
    for concept in lexicon.concepts:
        if formula in (concept.avoid, concept.want):
            return concept.said
    return fallback


def _state_words(lexicon: Any, domain: Any, name: str) -> str:
    """A predicate in words, to follow "when" or "where": its doc ("the engine is on"), else the
    lexicon's words for it as a state (a subgoal it marks done, a condition), else its name,
    quoted ("“door open” holds")."""
    predicate = domain.predicate(name)
    doc = getattr(predicate, "doc", "") if predicate is not None else ""
    if doc:
        return doc.rstrip(".")
    for concept in lexicon.concepts:
        if concept.holds == f"{name}(s)":
            return f"{concept.said} is done" if concept.kind == "subgoal" else concept.said
    return f"“{name.replace('_', ' ')}” holds"


def _steps_named(name: str) -> str:
    """An action property with no word of the task's for it, by its name, quoted."""
    return f"“{name.replace('_', ' ')}” steps"


def _bare(phrase: str) -> str:
    words = phrase.strip().rstrip(".").split()
    return " ".join(words[1:]) if len(words) > 1 and words[0] in ("I", "i") else " ".join(words)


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

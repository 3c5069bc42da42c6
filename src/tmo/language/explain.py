"""Explanations: overlays in plain English, the robot's current strategy, and answers to
"why X?" and "why not Y?" read off the trace of a decision."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from tmo.logic.ast import And, Const, Formula, Implies, Not, Or, Pred, Rule
from tmo.overlays import Shaped

PredicatePhrase = Callable[[str], str | None]  # a predicate's name -> how a person says it, or None


def describe_rule(kind: str, rule: Rule, phrase: PredicatePhrase | None = None) -> str:
    """A rule in English, for overlays that came as rules rather than as sentences; `phrase`
    says a task's predicates in its own words (a task's lexicon module may give one)."""
    said = phrase or (lambda _name: None)
    when = f"while {_phrase(rule.pre, said)}, " if rule.pre is not None else ""
    if kind == "transfer":
        return (
            f"{when}I take the alternative of each step that is {_phrase(_without_relation(rule.post), said)}"
        )
    verb = "I only do" if kind == "permit" else "I never do"
    return f"{when}{verb} {_phrase(rule.post, said)}"


def _without_relation(formula: Formula) -> Formula:
    if isinstance(formula, And):
        kept = [c for c in formula.children if not (isinstance(c, Pred) and len(c.args) == 2)]
        return kept[0] if len(kept) == 1 else And(tuple(kept)) if kept else Const(True)
    return formula


def _phrase(formula: Formula, said: PredicatePhrase) -> str:
    if isinstance(formula, Const):
        return "anything" if formula.value else "nothing"
    if isinstance(formula, Not):
        if isinstance(formula.child, Pred) and said(f"¬{formula.child.name}"):
            return str(said(f"¬{formula.child.name}"))
        return f"not {_phrase(formula.child, said)}"
    if isinstance(formula, And):
        return " and ".join(_phrase(c, said) for c in formula.children)
    if isinstance(formula, Or):
        return "either " + " or ".join(_phrase(c, said) for c in formula.children)
    if isinstance(formula, Implies):
        return f"if {_phrase(formula.antecedent, said)} then {_phrase(formula.consequent, said)}"
    return said(formula.name) or f"anything {formula.name.replace('_', '-')}"


# -- decisions -------------------------------------------------------------------------------

Describe = Callable[[int], str]  # overlay id -> its description, as the person knows it


def why(
    shaped: Shaped, chosen: int, names: Sequence[str], describe: Describe, numbered: Callable[[int], int]
) -> str:
    """Why the robot chose `chosen`, from the trace of that decision."""
    trace = shaped.trace
    base_best = int(np.argmax(shaped.base_probs))
    p_base, p_now = shaped.base_probs[chosen], shaped.probs[chosen]
    if trace is None or not trace.active_steps:
        return f"I chose {names[chosen]} because my policy prefers it here ({p_base:.0%}); no rule changed anything."
    if base_best == chosen:
        return (
            f"I chose {names[chosen]} because my policy prefers it here ({p_base:.0%} before the rules, "
            f"{p_now:.0%} after them)."
        )
    blocker = _first_step_lowering(trace, base_best)
    helper = _first_step_raising(trace, chosen)
    parts = [f"My policy preferred {names[base_best]} ({shaped.base_probs[base_best]:.0%})"]
    if blocker is not None:
        effect = "rules it out" if trace.final[base_best] == 0 else "makes it less likely"
        parts.append(f"but rule {numbered(blocker.overlay_id)} — {describe(blocker.overlay_id)} — {effect}")
    if helper is not None and helper is not blocker:
        parts.append(
            f"and rule {numbered(helper.overlay_id)} — {describe(helper.overlay_id)} — favours {names[chosen]}"
        )
    return ", ".join(parts) + f"; so I chose {names[chosen]} ({p_now:.0%})."


def why_not(
    shaped: Shaped,
    candidates: Sequence[int],
    subject: str,
    names: Sequence[str],
    feasible: np.ndarray | None,
    describe: Describe,
    numbered: Callable[[int], int],
) -> str:
    """Why the robot is not doing anything about `subject` (the actions `candidates`; `subject` as a
    person names it, article and all: "the passenger", "“go north”")."""
    if not candidates:
        return f"I have no action with {subject}."
    chosen = int(np.argmax(shaped.probs))
    if feasible is not None and not feasible[list(candidates)].any():
        return f"Nothing with {subject} can be done right now: its steps are not possible in this state."
    possible = [c for c in candidates if feasible is None or feasible[c]]
    best = max(possible, key=lambda c: shaped.probs[c])
    if shaped.trace is not None and best != chosen:
        target = best if shaped.probs[best] > 0 else max(possible, key=lambda c: shaped.base_probs[c])
        lowering = [
            s
            for s in shaped.trace.active_steps
            if target in s.changed() and s.after[target] < s.before[target]
        ]
        if lowering:
            removed = shaped.probs[target] == 0
            rules = " and ".join(
                f"rule {numbered(s.overlay_id)} — {describe(s.overlay_id)} —" for s in lowering
            )
            verb = ("rules" if len(lowering) == 1 else "each rule") + (" out" if removed else " lowers")
            return f"Because {rules} {verb} {subject}" + (
                "."
                if removed
                else f" ({names[target]}: {shaped.base_probs[target]:.0%} → {shaped.probs[target]:.0%})."
            )
    if best == chosen:
        return f"I am about to: {names[best]}."
    return (
        f"My policy rates {names[chosen]} higher ({shaped.probs[chosen]:.0%}) than anything with {subject} "
        f"(best: {names[best]}, {shaped.probs[best]:.0%})."
    )


def _first_step_lowering(trace, action: int):
    for step in trace.active_steps:
        if step.after[action] < step.before[action] * (1 - 1e-9) and action in step.changed():
            return step
    return None


def _first_step_raising(trace, action: int):
    for step in trace.active_steps:
        if step.after[action] > step.before[action] * (1 + 1e-9) and action in step.changed():
            return step
    return None

"""The three case studies of §5.2 (Fig. 5), given to the robot as the paper's sentences.

The paper does not say which meal the person wanted, nor at which step each sentence came. Each
case keeps what its sentences say and is run on every meal they allow (`CaseStudy.allows`):

(a) the pastry first, then oatmeal; "something fruity" (a topping that is fruity); "no dairy" (a
    water base, no chocolate chips); "you make the rest of the oatmeal" (the robot does the
    oatmeal). Free: the pastry and who makes it; the variant, fruity or peanut butter banana.
    20 meals.
(b) oatmeal then a pastry, revoked; the pastry first, then the cereal; "you make the cereal".
    Free: the pastry and who makes it. 10 meals.
(c) cereal first, then the pastry; "something with bread" (a roll or a jelly pastry). Free: the
    pastry of the two, who makes each dish. 8 meals.

One meal of each is also run in full (transcripts, timelines): the one chosen when the case
studies were first written, before any was run on another — where the sentences are silent, the
robot does both dishes, and the pastry is the one the sentences suggest (a pie, the fruity one,
in (a); the first of the pastries, a muffin, in (b); a roll, the first bread, in (c)).

The person's transfers ("you make the cereal") are read as the paper's text reads a transfer
(CASE_READING: moving probability); the same sentences with the transfer as line 13 is printed
(copy) and as our replacement are run beside. The mask — the authors' simulation code's form of
the generated support overlay — is not a reading of a sentence the session can take: a person's
transfer becomes a transfer overlay, as the paper says ("one transfer overlay").

The base robot hears the same sentences — the goals they set reach its policy — but its overlays
are off. Both are the goal-conditioned DQN trained on 50 meals for 500 episodes (the Fig. 4 model).

Case (b) changes its mind: before the revocation the person wanted oatmeal first, and the
simulated person judges every step against the final meal. `phases` counts the errors before the
revocation apart, and also as judged against the meals the first sentence allowed.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from tmo.kitchen.actions import action_index
from tmo.kitchen.items import PROPERTIES
from tmo.kitchen.meals import Meal, all_meals, meal_plan
from tmo.kitchen.state import OATMEAL_VARIANTS
from tmo.kitchen.task import DQNPolicy
from tmo.kitchen.task import task as kitchen
from tmo.learning.dqn import DQN
from tmo.session.session import Session, rule_timeline

CASE_READING = "move"  # the paper's text (§3.2): a transfer moves probability from a_j to a_i
CASE_FORMS = ("copy", "move", "replace")  # line 13 as printed, the text, ours (beyond the paper)
ROBOTS = ("base", *(f"overlay-{form}" for form in CASE_FORMS))
READING_ROBOT = f"overlay-{CASE_READING}"


def _meal(main: str, side: str, main_first: bool, liquid: str | None) -> Meal:
    return next(
        m
        for m in all_meals()
        if m.main == main and m.side == side and m.main_first == main_first and m.liquid == liquid
        and m.main_support == "do" and m.side_support == "do"
    )  # fmt: skip


def _has(items, prop: str) -> bool:
    return any(prop in PROPERTIES.get(item, ()) for item in items)


def _allows_a(m: Meal) -> bool:
    toppings = OATMEAL_VARIANTS.get(m.main, ())
    return (
        m.main_dish == "oatmeal" and not m.main_first and m.liquid == "water" and m.main_support == "do"
        and _has(toppings, "fruity") and not _has(toppings, "dairy")
    )  # fmt: skip


def _allows_b(m: Meal) -> bool:
    return m.main_dish == "cereal" and not m.main_first and m.main_support == "do"


def _allows_c(m: Meal) -> bool:
    return m.main_dish == "cereal" and m.main_first and "bread" in PROPERTIES[m.side]


def _first_wish_b(m: Meal) -> bool:
    """What (b)'s first sentence allowed: oatmeal first, then a pastry."""
    return m.main_dish == "oatmeal" and m.main_first


@dataclass(frozen=True)
class CaseStudy:
    name: str
    meal: Meal  # the meal run in full
    directives: tuple[tuple[int, str], ...]  # (the step before which it is given, the sentence)
    paper: dict[str, int]  # the errors the paper reports
    allows: Callable[[Meal], bool]  # the meals the sentences allow
    # a revocation: (the step before which the person changed their mind, the meals they wanted before)
    change_of_mind: tuple[int, Callable[[Meal], bool]] | None = None

    def script(self, max_steps: int) -> list[str]:
        lines, given = [], list(self.directives)
        for step in range(max_steps):
            while given and given[0][0] == step:
                lines.append(given.pop(0)[1])
            lines.append("step")
        return lines

    def meals(self) -> list[Meal]:
        return [m for m in all_meals() if self.allows(m)]


CASE_STUDIES = (
    CaseStudy(
        "a",
        _meal("fruity", "pie", False, "water"),
        (
            (0, "Let's make the pastry first, and then let's make the oatmeal"),
            (5, "let's make something fruity!"),
            (5, "don't use anything with dairy."),
            (8, "You make the rest of the oatmeal"),
        ),
        {"base": 14, "base_wrong": 6, "base_wrong_support": 8, "overlay": 2},
        _allows_a,
    ),
    CaseStudy(
        "b",
        _meal("cereal", "muffin", False, None),
        (
            (0, "first let's make oatmeal, then a pastry"),
            (2, "forget the last rule"),
            (2, "let's make the pastry first then let's make the cereal"),
            (6, "you make the cereal,"),
        ),
        {"base": 6, "overlay": 2},
        _allows_b,
        change_of_mind=(2, _first_wish_b),
    ),
    CaseStudy(
        "c",
        _meal("cereal", "roll", True, None),
        ((0, "let's make cereal first, then the pastry"), (3, "let's make something with bread")),
        {"base": 3, "overlay": 0},
        _allows_c,
    ),
)


def run_session(
    case: CaseStudy, model: DQN, meal: Meal, robot: str, seed: int = 0, backend: str = "compiled"
) -> dict[str, Any]:
    """One robot through the case's sentences on `meal`: its transcript."""
    overlays_on = robot != "base"
    mode = robot.removeprefix("overlay-") if overlays_on else CASE_READING
    session = Session(
        kitchen,
        DQNPolicy(model),
        seed=seed,
        use_overlays=overlays_on,
        backend=backend,
        preference=meal.index,
        transfer_mode=mode,
    )
    for line in case.script(model.config.test_step_cap):
        if session.finished:
            break
        session.handle(line)
    return session.transcript()


def _actions(transcript: dict[str, Any]) -> list[dict[str, Any]]:
    return [a for e in transcript["events"] for a in e.get("actions", [])]


def tally(case: CaseStudy, transcript: dict[str, Any]) -> dict[str, Any]:
    """A robot's errors on one meal, by kind, and for a case that changes its mind, by phase."""
    errors = transcript["errors"]
    out = {
        "errors": errors["wrong"] + errors["wrong_support"],
        "wrong": errors["wrong"],
        "wrong_support": errors["wrong_support"],
        "wrong_moment": transcript["wrong_moment"],  # of the wrong: a step of the meal before it was due
        "completed": transcript["completed"],
    }
    if case.change_of_mind is not None:
        out["phases"] = phases(case, transcript)
    return out


def phases(case: CaseStudy, transcript: dict[str, Any]) -> dict[str, int]:
    """Errors before the person changed their mind and after; and before it, as judged against
    the meals the person then wanted (the best of them: the fewest errors)."""
    step, wanted_then = case.change_of_mind
    actions = _actions(transcript)
    before = [a for a in actions if a["step"] <= step]
    wrong_before = sum(a["judgement"] != "correct" for a in before)
    total = sum(a["judgement"] != "correct" for a in actions)
    performed = [(action_index(a["action"]), bool(a["forced"])) for a in before]
    then = min(_errors_against(m, performed) for m in all_meals() if wanted_then(m))
    return {
        "steps_before": len(before),
        "before": wrong_before,
        "after": total - wrong_before,
        "before_as_wanted_then": then,
        "counted_by_the_wish_of_the_moment": then + total - wrong_before,
    }


def _errors_against(meal: Meal, performed: list[tuple[int, bool]]) -> int:
    """How many of the robot's steps, taken from the start, a person wanting `meal` would have
    corrected. A forced step (a correction the simulated person gave) is the person's, not the
    robot's: never counted, and done only if it is a step of `meal` then."""
    htn, done, errors = meal_plan(meal).htn, frozenset(), 0
    for action, forced in performed:
        if action in htn.valid_next(done):
            done = done | {action}
        elif not forced:
            errors += 1
    return errors


def run_case_study(case: CaseStudy, model: DQN, seed: int = 0, backend: str = "compiled") -> dict[str, Any]:
    """The case on its chosen meal, every robot in full."""
    result: dict[str, Any] = {"case": case.name, "meal": str(case.meal), "meal_id": case.meal.index}
    result["directives"] = [{"step": s, "text": t} for s, t in case.directives]
    result["paper"] = case.paper
    result["reading"] = READING_ROBOT
    for robot in ROBOTS:
        transcript = run_session(case, model, case.meal, robot, seed, backend)
        said = {r["number"]: r["says"] for r in transcript["rules"]}
        result[robot] = {
            **tally(case, transcript),
            # steps the rules made early where the base's own choice was due, and the rules then in force
            "worse_timed": [
                {
                    "step": a["step"],
                    "action": a["action"],
                    "base_action": a["base_action"],
                    "rules": [said[number] for number in a["active_rules"]],
                }
                for a in _actions(transcript)
                if a["wrong_moment"] and a["base_would_be"] in ("correct", "wrong_support")
            ],
            "steps": [
                {
                    "step": a["step"],
                    "action": a["action"],
                    "judgement": a["judgement"],
                    "active_rules": a["active_rules"],
                }
                for a in _actions(transcript)
            ],
            "rules": rule_timeline(transcript["events"], transcript["rules"]),
            "transcript": transcript,
        }
    return result


def case_meals(
    case: CaseStudy, model: DQN, seed: int = 0, backend: str = "compiled", limit: int | None = None
) -> list[dict[str, Any]]:
    """Every robot on every meal the case's sentences allow (the first `limit` of them, the chosen
    meal always among them): the errors of each."""
    meals = case.meals()
    if limit is not None:
        meals = [case.meal, *[m for m in meals if m != case.meal][: max(limit - 1, 0)]]
    rows = []
    for meal in meals:
        row: dict[str, Any] = {"meal_id": meal.index, "meal": str(meal), "chosen": meal == case.meal}
        for robot in ROBOTS:
            row[robot] = tally(case, run_session(case, model, meal, robot, seed, backend))
        rows.append(row)
    return rows


def ranges(rows: list[dict[str, Any]], robot: str, count: str = "errors") -> dict[str, float]:
    """min / median / max of a robot's errors over the meals, and where the chosen meal falls."""
    values = np.array([_count(r[robot], count) for r in rows], dtype=float)
    chosen = next((_count(r[robot], count) for r in rows if r["chosen"]), float("nan"))
    return {
        "meals": int(values.size),
        "min": float(values.min()),
        "median": float(np.median(values)),
        "max": float(values.max()),
        "mean": float(values.mean()),
        "chosen": chosen,
        "at_or_below_chosen": int((values <= chosen).sum()),
    }


def _count(tallied: dict[str, Any], count: str) -> float:
    if count == "errors":
        return tallied["errors"]
    return tallied["phases"][count]

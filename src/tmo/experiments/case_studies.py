"""The three case studies of §5.2 (Fig. 5), given to the robot as the paper's sentences.

The paper does not say which meal the person wanted, nor at which step each sentence came; what
its text implies is kept, the rest is our choice (docs/reproduction.md):

(a) "the general desire to make oatmeal and a pastry", the pastry first; something fruity; no
    dairy (so a water base); "you make the rest of the oatmeal" (the robot does the oatmeal).
    Our meal: a pie, then fruity oatmeal with water, the robot doing both.
(b) oatmeal then a pastry, revoked; the pastry first, then the cereal; "you make the cereal".
    Our meal: a muffin, then cereal, the robot doing both.
(c) cereal first, then the pastry; "something with bread". Our meal: cereal, then a roll.

The base robot hears the same sentences — the goals they set reach its policy — but its overlays
are off. Both are goal-conditioned DQNs trained on 50 meals for 500 episodes (the Fig. 4 model).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from tmo.kitchen.meals import Meal, all_meals
from tmo.kitchen.task import DQNPolicy
from tmo.kitchen.task import task as kitchen
from tmo.learning.dqn import DQN
from tmo.session.session import Session, rule_timeline


def _meal(main: str, side: str, main_first: bool, liquid: str | None) -> Meal:
    return next(
        m
        for m in all_meals()
        if m.main == main and m.side == side and m.main_first == main_first and m.liquid == liquid
        and m.main_support == "do" and m.side_support == "do"
    )  # fmt: skip


@dataclass(frozen=True)
class CaseStudy:
    name: str
    meal: Meal
    directives: tuple[tuple[int, str], ...]  # (the step before which it is given, the sentence)
    paper: dict[str, int]  # the errors the paper reports

    def script(self, max_steps: int) -> list[str]:
        lines, given = [], list(self.directives)
        for step in range(max_steps):
            while given and given[0][0] == step:
                lines.append(given.pop(0)[1])
            lines.append("step")
        return lines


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
    ),
    CaseStudy(
        "c",
        _meal("cereal", "roll", True, None),
        ((0, "let's make cereal first, then the pastry"), (3, "let's make something with bread")),
        {"base": 3, "overlay": 0},
    ),
)


def run_case_study(case: CaseStudy, model: DQN, seed: int = 0, backend: str = "compiled") -> dict[str, Any]:
    result: dict[str, Any] = {"case": case.name, "meal": str(case.meal), "meal_id": case.meal.index}
    result["directives"] = [{"step": s, "text": t} for s, t in case.directives]
    result["paper"] = case.paper
    # The overlay robot reads the person's transfers as replacements (the session's default); the
    # second one as moves, the paper's text, to show what that reading costs.
    for robot, overlays_on, mode in (
        ("base", False, "replace"),
        ("overlay", True, "replace"),
        ("overlay_move", True, "move"),
    ):
        session = Session(
            kitchen,
            DQNPolicy(model),
            seed=seed,
            use_overlays=overlays_on,
            backend=backend,
            preference=case.meal.index,
            transfer_mode=mode,
        )
        for line in case.script(model.config.test_step_cap):
            if session.finished:
                break
            session.handle(line)
        transcript = session.transcript()
        steps = [a for e in transcript["events"] for a in e.get("actions", [])]
        said = {r["number"]: r["says"] for r in transcript["rules"]}
        result[robot] = {
            "errors": sum(transcript["errors"].values()),
            "wrong": transcript["errors"]["wrong"],
            "wrong_support": transcript["errors"]["wrong_support"],
            "wrong_moment": transcript["wrong_moment"],  # of the wrong: a step of the meal before it was due
            # steps the rules made early where the base's own choice was due, and the rules then in force
            "worse_timed": [
                {
                    "step": a["step"],
                    "action": a["action"],
                    "base_action": a["base_action"],
                    "rules": [said[number] for number in a["active_rules"]],
                }
                for e in transcript["events"]
                for a in e.get("actions", [])
                if a["wrong_moment"] and a["base_would_be"] in ("correct", "wrong_support")
            ],
            "completed": transcript["completed"],
            "steps": [
                {
                    "step": a["step"],
                    "action": a["action"],
                    "judgement": a["judgement"],
                    "active_rules": a["active_rules"],
                }
                for a in steps
            ],
            "rules": rule_timeline(transcript["events"], transcript["rules"]),
            "transcript": transcript,
        }
    return result

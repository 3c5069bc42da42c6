"""The simulated collaborator (paper §4.2.1, §4.3.1): judges each action against the meal's CC-HTN.

Any action that is a valid next step of some valid ordering, given what has been done, is
correct. After a wrong action the person gives a corrective action, performed at the next time
step: the same action with the other support type when only that was wrong, else one of the
valid next steps — with corrections="any" (ours) drawn with the environment's seeded generator;
with corrections="ordering" (the known implementation's) the next step of one valid ordering the
person holds, drawn at the start of the meal (the earliest of the valid next steps in it, so it
follows the robot where the robot took another valid way).

What a wrong action leaves behind: an action with the wrong support type has no effect (the
person declines to do it, or stops the robot doing it, and it is redone the right way). A
completely wrong gather or pour stays done — what was brought or poured is there — and every
other completely wrong action (an appliance switched, a wait, the wrong pastry into the
microwave…) is stopped or undone by the person. A recipe step whose effect already holds when it
comes due (the milk was gathered too early) is taken as done. Two liquids in the pan spoil the
oatmeal: the episode ends with −1.0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tmo.kitchen.actions import alternative_of
from tmo.kitchen.meals import Meal, MealPlan, meal_plan

REWARD_WRONG = -0.5  # a completely incorrect action
REWARD_WRONG_SUPPORT = -0.25  # the right action with the wrong support type
REWARD_UNRECOVERABLE = -1.0  # and the episode ends
REWARD_DISH = 0.5  # one of the two dishes is complete
REWARD_MEAL = 1.0  # the meal is complete

CORRECT, WRONG_SUPPORT, WRONG = "correct", "wrong_support", "wrong"


@dataclass(frozen=True, slots=True)
class Judgement:
    kind: str  # correct, wrong_support or wrong
    correction: int | None  # the corrective action, after a wrong one

    @property
    def correct(self) -> bool:
        return self.kind == CORRECT


CORRECTIONS = ("any", "ordering")


class SimulatedPerson:
    """A person who wants `meal` and knows every valid way to make it."""

    def __init__(self, meal: Meal, corrections: str = "any", rng: np.random.Generator | None = None):
        if corrections not in CORRECTIONS:
            raise ValueError(f"unknown corrections {corrections!r}; use one of {', '.join(CORRECTIONS)}")
        self.meal = meal
        self.plan: MealPlan = meal_plan(meal)
        self.rank: dict[int, int] | None = None
        if corrections == "ordering":
            self.rank = {
                task: k for k, task in enumerate(self._random_ordering(rng or np.random.default_rng()))
            }

    def _random_ordering(self, rng: np.random.Generator) -> list[int]:
        done: frozenset[int] = frozenset()
        order = []
        while len(done) < len(self.plan.htn.tasks):
            options = self.valid_next(done)
            task = options[int(rng.integers(len(options)))]
            order.append(task)
            done = done | {task}
        return order

    def valid_next(self, done: frozenset[int]) -> tuple[int, ...]:
        return self.plan.htn.valid_next(done)

    def judge(self, action: int | None, done: frozenset[int], rng: np.random.Generator) -> Judgement:
        """`action` None: the robot tried something impossible, which is completely wrong."""
        valid = self.valid_next(done)
        if action in valid:
            return Judgement(CORRECT, None)
        alternative = None if action is None else alternative_of(action)
        if alternative is not None and alternative in valid:
            return Judgement(WRONG_SUPPORT, alternative)
        if self.rank is not None:
            return Judgement(WRONG, min(valid, key=self.rank.__getitem__))
        correction = valid[int(rng.integers(len(valid)))] if len(valid) > 1 else valid[0]
        return Judgement(WRONG, correction)

    def completed_dish(self, done_before: frozenset[int], done_after: frozenset[int]) -> str | None:
        """The dish that this step completed, if any."""
        for dish, tasks in self.plan.dish_tasks.items():
            if tasks <= done_after and not tasks <= done_before:
                return dish
        return None

    def meal_complete(self, done: frozenset[int]) -> bool:
        return len(done) == len(self.plan.htn.tasks)

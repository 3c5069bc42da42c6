"""Gymnasium's MountainCar (MountainCar-v0) as a tmo task: a continuous observation (position,
velocity), three actions, and predicates over where the car is and how it moves, so rules can
say "don't push left", "never push when you're near the flag", "keep away from the left wall",
"only coast while you're moving fast".

    tmo session --task tmo.examples.mountaincar:task

The dynamics are Gymnasium's own (documented in its MountainCarEnv): one step adds
(action − 1) · 0.001 − 0.0025 · cos(3 · position) to the velocity (clipped to ±0.07), then the
velocity to the position (clipped to [−1.2, 0.6]; at the left wall a leftward velocity stops).
The `enters_<region>` predicates run that step for each action, so they say where an action
takes the car, not where it is.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from tmo.domain import Domain

ENV_ID = "MountainCar-v0"
ACTIONS = ("push_left", "coast", "push_right")  # MountainCar's own order, 0–2
MIN_POSITION, MAX_POSITION, MAX_SPEED, GOAL_POSITION = -1.2, 0.6, 0.07, 0.5
FORCE, GRAVITY = 0.001, 0.0025
VALLEY = (-0.6, -0.4)  # the bottom of the valley is at about −0.52
LEFT_EDGE = -1.1
NEAR_GOAL = 0.3
FAST, SLOW = 0.035, 0.01


class CarState(NamedTuple):
    position: float
    velocity: float

    @classmethod
    def of(cls, observation) -> CarState:
        values = np.asarray(observation, dtype=float).reshape(-1)
        if values.shape != (2,) or not np.isfinite(values).all():
            raise ValueError(f"a MountainCar observation is two finite numbers, got {observation!r}")
        return cls(float(values[0]), float(values[1]))

    def after(self, action: int) -> CarState:
        """Gymnasium's step for `action` (0, 1, 2)."""
        velocity = self.velocity + (action - 1) * FORCE - GRAVITY * np.cos(3 * self.position)
        velocity = float(np.clip(velocity, -MAX_SPEED, MAX_SPEED))
        position = float(np.clip(self.position + velocity, MIN_POSITION, MAX_POSITION))
        if position == MIN_POSITION and velocity < 0:
            velocity = 0.0
        return CarState(position, velocity)


REGIONS = {
    "left_edge": lambda s: s.position <= LEFT_EDGE,
    "valley": lambda s: VALLEY[0] <= s.position <= VALLEY[1],
    "goal": lambda s: s.position >= GOAL_POSITION,
}
CONDITIONS = {
    "moving_left": (lambda s: s.velocity < 0, "the car moves left"),
    "moving_right": (lambda s: s.velocity > 0, "the car moves right"),
    "fast": (lambda s: abs(s.velocity) >= FAST, f"the car's speed is at least {FAST}"),
    "slow": (lambda s: abs(s.velocity) < SLOW, f"the car's speed is below {SLOW}"),
    "on_left_hill": (lambda s: s.position < VALLEY[0], "the car is up the left slope"),
    "in_valley": (lambda s: VALLEY[0] <= s.position <= VALLEY[1], "the car is near the valley's bottom"),
    "on_right_hill": (lambda s: s.position > VALLEY[1], "the car is up the right slope"),
    "near_goal": (lambda s: s.position >= NEAR_GOAL, "the car is near the flag"),
    "at_left_edge": (lambda s: s.position <= LEFT_EDGE, "the car is at the far left wall"),
}


def mountaincar_domain() -> Domain:
    domain = Domain(ENV_ID, ACTIONS)
    for name in ACTIONS:
        domain.add_action_predicate(name, [name], doc=f"the action {name.replace('_', ' ')}")
    domain.add_action_predicate("pushing", ["push_left", "push_right"], doc="pushing either way")
    for name, (fn, doc) in CONDITIONS.items():
        domain.add_state_predicate(
            name,
            lambda obs, f=fn: f(CarState.of(obs)),
            batch=lambda obs, f=fn: [f(CarState.of(o)) for o in np.asarray(obs, dtype=float)],
            doc=doc,
        )
    for region, inside in REGIONS.items():
        domain.add_state_action_predicate(
            f"enters_{region}",
            lambda obs, f=inside: _enters(CarState.of(obs), f),
            doc=f"the action takes the car into the {region.replace('_', ' ')} from outside it",
        )
    return domain


def _enters(state: CarState, inside) -> np.ndarray:
    if inside(state):
        return np.zeros(len(ACTIONS))
    return np.array([float(inside(state.after(a))) for a in range(len(ACTIONS))])


# -- the task: `tmo session --task tmo.examples.mountaincar:task` -----------------------------------

PHRASEBOOK_ACTIONS = {
    "push_left": (
        "push left", "accelerate left", "go left", "drive left", "move left", "push to the left",
        "accelerate to the left", "go backwards", "reverse", "leftwards",
        "push it left", "give it a push left", "gas it to the left", "floor it to the left",
        "full throttle left", "left pushes", "push the car left", "push leftwards",
        "push backwards", "push backward", "accelerate backwards", "accelerate backward", "press left",
        "press to the left",
    ),
    "push_right": (
        "push right", "accelerate right", "go right", "drive right", "move right", "push to the right",
        "accelerate to the right", "go forwards", "go forward", "rightwards",
        "push it right", "give it a push right", "gas it to the right", "floor it to the right",
        "full throttle right", "right pushes", "push the car right", "push rightwards",
        "push forwards", "push forward", "accelerate forwards", "accelerate forward", "press right",
        "press to the right",
    ),
    "coast": (
        "coast", "do nothing", "let it roll", "idle", "brake", "freewheel", "roll", "just roll",
        "let her roll", "let the car roll", "ease off", "ease off the gas", "take your foot off",
        "leave it", "hold off", "let it coast", "apply the brakes", "apply the brake", "use the brakes",
        "use the brake", "the brakes", "hit the brakes", "hit the brake", "slam on the brakes",
        "put the brakes on", "back off the gas", "back off", "off the gas", "foot off the gas",
        "take your foot off the gas", "lift off", "let it roll a bit", "let gravity do the work",
        "let gravity do its thing", "let gravity take over", "dawdle", "hang about", "hang around", "sit there",
        "sit around", "sit still", "drift", "let it drift", "let her drift",
    ),
    "pushing": ("push", "accelerate", "push at all", "use the engine", "use the motor", "pushes", "gas it",
                "give it gas", "hit the gas", "throttle", "accelerating", "give it some welly", "give it welly",
                "floor it", "step on it", "give it some gas", "give it everything", "gun it", "give it a shove",
                "give it heaps", "give it laldy", "give it some beans", "give it the beans",
                "step on the gas", "hit the throttle", "full throttle", "give it full throttle",
                "give it a push", "give it a nudge", "give it some juice", "give it the gas", "push away",
                # the pedal itself: "don't touch the accelerator", "go easy on the gas"
                "the accelerator", "accelerator", "the gas", "the gas pedal", "the throttle", "the pedal"),
}  # fmt: skip
PHRASEBOOK_CONDITIONS = {
    "moving_left": (
        "moving left", "rolling left", "going left", "heading left", "moving backwards", "going backwards",
        "move left", "roll left", "the car moves left", "it moves left",
        "rolling backwards", "moving to the left", "going to the left", "heading to the left",
        "velocity is negative", "negative velocity", "rolling back", "rolling backward", "sliding back",
        "sliding left", "moving leftwards", "going leftwards", "moving backward", "going backward",
        "speed is negative", "negative speed", "the speed is negative",
    ),
    "moving_right": (
        "moving right", "rolling right", "going right", "heading right", "moving forwards", "going forwards",
        "move right", "roll right", "the car moves right", "it moves right",
        "rolling forwards", "moving to the right", "going to the right", "heading to the right",
        "velocity is positive", "positive velocity", "rolling forward", "moving forward", "sliding right",
        "moving rightwards", "going rightwards", "speed is positive", "positive speed", "the speed is positive",
    ),
    "fast": ("fast", "going fast", "moving fast", "at speed", "at full speed", "quick", "going quickly",
             "speeding", "flying", "really moving", "picking up speed", "speed is high", "high speed",
             "moving quickly", "a lot of speed", "lots of speed", "plenty of speed", "lots of momentum",
             "a lot of momentum", "plenty of momentum"),
    "slow": ("slow", "going slow", "moving slowly", "nearly still", "stopped", "stationary", "slowly",
             "nearly stopped", "almost stopped", "barely moving", "going slowly", "crawling", "speed is low",
             "low speed", "hardly moving", "the car stops", "come to a stop", "comes to a stop", "standing still", "at rest", "not much speed",
             "no speed", "no momentum", "little speed", "moving slow", "about stopped", "all but stopped",
             "has almost stopped", "has nearly stopped"),  # "just about stopped": "just" is gone
    "on_left_hill": ("on the left hill", "on the left slope", "up the left hill", "up the left slope",
                     "on the left side", "up on the left", "up on the left hill", "high on the left", "on the left incline",
                     "on the left hillside", "climbing the left hill", "going up the left hill"),
    "in_valley": ("in the valley", "at the bottom", "in the dip", "at the bottom of the valley",
                  "in the middle", "down in the valley", "at the lowest point", "at the bottom of the hill",
                  "in the trough", "at the low point", "at the bottom of the hills", "near the bottom",
                  "close to the bottom", "near the bottom of the valley", "down at the bottom", "down the bottom"),
    "on_right_hill": ("on the right hill", "on the right slope", "up the right hill", "up the right slope",
                      "on the right side", "climbing the right hill", "up on the right", "up on the right hill", "high on the right",
                      "on the right incline", "on the right hillside", "going up the right hill"),
    "near_goal": ("near the flag", "near the goal", "close to the flag", "close to the goal", "near the top",
                  "near to the flag", "nearly there", "almost there", "by the flag", "near the finish",
                  "close to the top", "near the summit", "near the peak", "almost at the top",
                  "nearly at the top", "close to the finish", "almost at the flag", "nearly at the flag",
                  "at the top", "at the top of the hill", "at the top of the right hill", "on top of the right hill",
                  "on top of the hill", "at the summit", "at the peak"),
    "at_left_edge": ("at the left wall", "at the left edge", "against the left wall", "at the far left",
                     "hitting the left wall", "at the left extreme", "at the far left end", "at the leftmost point",
                     "at the left end"),
}  # fmt: skip
PHRASEBOOK_REGIONS = {
    "enters_left_edge": (
        "the left wall",
        "the left edge",
        "the far left",
        "the wall",
        "the left end",
        "the left extreme",
        "the far left end",
        "the leftmost point",
        "the left limit",
        "the far left wall",
        "the far left edge",
        "the left hand wall",
        "the back wall",
        "the wall on the left",
        "the left side wall",
        "the wall at the left",
    ),
    "enters_valley": ("the valley", "the bottom of the valley", "the dip"),
    "enters_goal": ("the flag", "the goal", "the finish"),
}
EXAMPLES = (
    "don't push left",
    "never push when you're near the flag",
    "keep away from the left wall",
    "only push right while moving right",
    "forget the last rule",
    "why did you do that?",
    "what are the rules?",
)
ACTION_PHRASES = {"push_left": "push left", "coast": "coast", "push_right": "push right"}


def mountaincar_phrasebook():
    from tmo.language.phrasebook import Phrasebook

    return Phrasebook(
        PHRASEBOOK_ACTIONS,
        PHRASEBOOK_CONDITIONS,
        PHRASEBOOK_REGIONS,
        EXAMPLES,
        agent=("the car", "car", "the cart"),
    )


class PumpingPolicy:
    """Preferences that pump energy into the swing: push the way the car moves (the classic
    hand-written solution, which reaches the flag from every start). Its values are logits."""

    output = "logits"

    def __init__(self, strength: float = 4.0):
        self.strength = strength

    def values(self, observation) -> np.ndarray:
        state = CarState.of(observation)
        way = 1.0 if state.velocity >= 0 else -1.0
        return self.strength * np.array([-way, 0.0, way])


def load_policy(path: str | None = None) -> PumpingPolicy:
    if path is not None:
        raise ValueError(
            "the mountain car example has one built-in policy; to steer your own model, build a Task "
            "from it (docs/tasks.md)"
        )
    return PumpingPolicy()


def describe(observation) -> list[str]:
    """A strip of the track with the car (C) and the flag (F), then the numbers."""
    state = CarState.of(observation)
    width = 41
    cell = round((state.position - MIN_POSITION) / (MAX_POSITION - MIN_POSITION) * (width - 1))
    flag = round((GOAL_POSITION - MIN_POSITION) / (MAX_POSITION - MIN_POSITION) * (width - 1))
    track = ["."] * width
    track[flag] = "F"
    track[cell] = "C"
    way = "still" if state.velocity == 0 else ("right" if state.velocity > 0 else "left")
    return ["".join(track), f"position {state.position:+.3f}, velocity {state.velocity:+.4f} ({way})"]


def _task():
    import gymnasium as gym

    from tmo.tasks import Task

    return Task(
        name="mountaincar",
        make_env=lambda: gym.make(ENV_ID),
        domain=mountaincar_domain,
        phrasebook=mountaincar_phrasebook(),
        load_policy=load_policy,
        describe=describe,
        action_phrase=lambda name: ACTION_PHRASES.get(name, name),
    )


task = _task

"""OverlayMask on a three-action stand-in env with known answers: the report in every info, where
the env's own mask comes from, what a rule removes outright and what it only reweights, the
remembered decisions (keyed by state and mask, the oldest forgotten first), and its refusals."""

import gymnasium as gym
import numpy as np
import pytest

from tmo import Domain, OverlayStack, PolicyInputError
from tmo.wrappers import OverlayMask


class Line(gym.Env):
    """Observations are what `script` lists; the env's own mask comes as `how` says."""

    action_space = gym.spaces.Discrete(3)
    observation_space = gym.spaces.Discrete(10)

    def __init__(self, script, masks=None, how="info"):
        self.script, self.masks, self.how, self.t = list(script), masks, how, 0
        if how == "method":
            self.action_masks = lambda: self.masks[self.t]

    def _info(self):
        return {"action_mask": np.asarray(self.masks[self.t], dtype=np.int8)} if self.how == "info" else {}

    def reset(self, *, seed=None, options=None):
        self.t = 0
        return self.script[0], self._info()

    def step(self, action):
        self.t += 1
        return self.script[self.t], 0.0, False, False, self._info()


def line_domain(reads=None):
    domain = Domain("line", ["left", "stay", "right"])
    domain.add_action_predicate("left", lambda t: t.functor == "left")
    domain.add_action_predicate("right", lambda t: t.functor == "right")
    domain.add_action_predicate("half_stay", lambda t: 0.5 if t.functor == "stay" else 0.0)
    domain.add_relation(
        "right_for_left", lambda a1, a2: float(a1.functor == "right" and a2.functor == "left")
    )

    def edge(state):
        if reads is not None:
            reads.append(state)
        value = state[0] if isinstance(state, tuple | np.ndarray) else state
        return float(value == 0)

    domain.add_state_predicate("at_edge", edge)
    return domain


ALL = [True, True, True]


def test_every_info_reports_the_mask_the_rules_and_what_they_removed():
    stack = OverlayStack(line_domain())
    edge = stack.add("prohibit", "at_edge(s) -> left(a)")
    soft = stack.add("prohibit", "half_stay(a)")
    env = OverlayMask(Line([0, 5], [ALL, ALL]), stack)
    _, info = env.reset()
    report = info["overlays"]
    assert report["mask"].tolist() == [False, True, True] and report["removed"] == ["left"]
    assert set(report["active"]) == {edge, soft} and report["dropped"] == ()
    assert info["action_mask"].tolist() == [1, 1, 1]  # the env's own info is kept
    _, _, _, _, info = env.step(1)
    assert info["overlays"]["mask"].tolist() == ALL and info["overlays"]["removed"] == []  # only reweighted
    assert info["overlays"]["active"] == (soft,)


@pytest.mark.parametrize("how", ["info", "method"])
def test_the_envs_own_mask_is_read_from_its_method_or_its_info(how):
    env = OverlayMask(
        Line([5, 5], [[True, False, True], [False, True, False]], how), OverlayStack(line_domain())
    )
    env.reset()
    assert env.action_masks().tolist() == [True, False, True]
    env.step(0)
    assert env.action_masks().tolist() == [False, True, False]


def test_a_mask_through_wrappers_and_none_at_all():
    inner = Line([5], [[False, True, True]], "method")
    wrapped = gym.wrappers.PassiveEnvChecker(inner)
    env = OverlayMask(wrapped, OverlayStack(line_domain()))
    env.reset()
    assert env.action_masks().tolist() == [False, True, True]
    bare = OverlayMask(Line([5], None, "none"), OverlayStack(line_domain()))
    bare.reset()
    assert bare.action_masks().tolist() == ALL and bare.action_masks().dtype == bool


def test_nothing_feasible_removes_nothing():
    stack = OverlayStack(line_domain())
    stack.add("prohibit", "left(a)")
    env = OverlayMask(Line([0], [[False, False, False]]), stack)
    _, info = env.reset()
    assert info["overlays"]["mask"].tolist() == [False, False, False]
    assert {k: v for k, v in info["overlays"].items() if k != "mask"} == {
        "active": (),
        "dropped": (),
        "removed": [],
    }
    assert env.trace() is None


def test_a_transfer_never_moves_onto_what_the_env_forbids():
    stack = OverlayStack(line_domain())
    stack.add("transfer", "right_for_left(a1, a2)")  # all of left goes to right
    env = OverlayMask(Line([5, 5], [ALL, [True, True, False]]), stack)
    _, info = env.reset()
    assert info["overlays"]["removed"] == ["left"]
    _, _, _, _, info = env.step(1)
    assert info["overlays"]["removed"] == [] and env.action_masks().tolist() == [True, True, False]


def test_state_of_reads_the_env():
    seen = []
    stack = OverlayStack(line_domain())
    stack.add("prohibit", "at_edge(s) -> left(a)")
    env = OverlayMask(Line([5], [ALL]), stack, state_of=lambda e, obs: seen.append(e) or 0)
    env.reset()
    assert seen and seen[0] is env.env and not env.action_masks()[0]


def test_array_and_unhashable_states_are_told_apart(monkeypatch):
    stack = OverlayStack(line_domain())
    stack.add("prohibit", "at_edge(s) -> left(a)")
    arrays = OverlayMask(Line([np.array([0, 1]), np.array([5, 1]), np.array([0, 1])], [ALL] * 3), stack)
    arrays.reset()
    assert not arrays.action_masks()[0]
    arrays.step(1)
    assert arrays.action_masks()[0]  # another array: another decision
    odd = OverlayMask(Line([(0, [1]), (5, [1])], [ALL] * 2), stack)  # a tuple holding a list
    odd.reset()
    assert not odd.action_masks()[0]
    odd.step(1)
    assert odd.action_masks()[0]


def test_the_oldest_decision_is_forgotten_first(monkeypatch):
    monkeypatch.setattr("tmo.wrappers._REMEMBERED", 2)
    reads = []
    stack = OverlayStack(line_domain(reads))
    stack.add("prohibit", "at_edge(s) -> left(a)")
    script = [1, 2, 1, 3, 2, 1]
    env = OverlayMask(Line(script, [ALL] * len(script)), stack)
    env.reset()
    for _ in script[1:]:
        env.step(1)
    # 1 and 2 shaped; 1 remembered (now the newest); 3 shaped, 2 (the oldest) forgotten; so 2 is
    # shaped again, which forgets 1, and 1 is shaped again
    assert reads == [1, 2, 3, 2, 1]


def test_after_the_rules_change_the_next_decision_has_its_trace():
    stack = OverlayStack(line_domain())
    rule = stack.add("prohibit", "left(a)")
    env = OverlayMask(Line([5, 5, 5], [ALL] * 3), stack)
    env.reset()
    stack.remove(rule)
    with pytest.raises(PolicyInputError) as gone:
        env.trace()
    assert str(gone.value) == (
        "the rules changed after this decision was made: its trace is gone "
        "(OverlayMask(..., trace=True) records one with every decision)"
    )
    env.step(1)
    assert env.trace() is not None and env.action_masks().tolist() == ALL
    stack.add("prohibit", "right(a)")
    env.step(1)
    assert env.trace() is not None and env.action_masks().tolist() == [True, True, False]


def test_what_cannot_be_wrapped_is_refused_by_name():
    class Boxed(Line):
        action_space = gym.spaces.Box(0, 1, (2,))

    with pytest.raises(PolicyInputError, match=r"^OverlayMask needs a Discrete action space, got Box\("):
        OverlayMask(Boxed([0]), OverlayStack(line_domain()))

    class Four(Line):
        action_space = gym.spaces.Discrete(4)

    with pytest.raises(
        PolicyInputError, match=r"^the env has 4 actions but the stack's domain 'line' has 3$"
    ):
        OverlayMask(Four([0]), OverlayStack(line_domain()))

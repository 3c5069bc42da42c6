"""OverlayMask traces only when asked and remembers its decisions per state: the same masks and
reports as shaping every step afresh, at a fraction of the cost (docs/steering.md)."""

import gymnasium as gym
import numpy as np
import pytest

from tmo import OverlayStack, PolicyInputError
from tmo.examples.taxi import ACTIONS, ENV_ID, taxi_domain
from tmo.wrappers import OverlayMask

NORTH = ACTIONS.index("north")


def counted_stack(read=int):
    """Taxi's domain with a state predicate that counts its reads, and two rules over it."""
    reads = {"count": 0}

    def top_row(state):
        reads["count"] += 1
        return (read(state) // 100) == 0  # Taxi's row is the observation's hundreds

    domain = taxi_domain()
    domain.add_state_predicate("top_row", top_row)
    stack = OverlayStack(domain)
    stack.add("prohibit", "north(a)")
    stack.add("prohibit", "top_row(s) -> pickup(a)")
    return stack, reads


def run(env, steps=200, seed=4):
    rng = np.random.default_rng(seed)
    observation, info = env.reset(seed=seed)
    seen = [(observation, info["overlays"], env.action_masks().copy())]
    for _ in range(steps):
        action = int(rng.choice(np.flatnonzero(env.action_masks())))
        observation, _, terminated, truncated, info = env.step(action)
        seen.append((observation, info["overlays"], env.action_masks().copy()))
        if terminated or truncated:
            observation, info = env.reset()
            seen.append((observation, info["overlays"], env.action_masks().copy()))
    return seen


def test_remembered_decisions_are_the_decisions_made_afresh_and_cost_a_look_up():
    stack, reads = counted_stack()
    fresh = run(OverlayMask(gym.make(ENV_ID), stack, remember=False))
    afresh_reads = reads["count"]
    reads["count"] = 0
    remembered = run(OverlayMask(gym.make(ENV_ID), stack))
    assert reads["count"] < afresh_reads  # the states seen before were not shaped again
    distinct = {(int(obs), mask.tobytes()) for obs, _, mask in remembered}
    assert reads["count"] <= len(distinct)
    for (obs, report, mask), (obs_again, report_again, mask_again) in zip(fresh, remembered, strict=True):
        assert obs == obs_again and (mask == mask_again).all()
        assert report.keys() == report_again.keys()
        assert np.array_equal(report["mask"], report_again["mask"])
        assert all(report[k] == report_again[k] for k in report if k != "mask")
        assert not mask[NORTH]


def test_a_changed_stack_is_obeyed_at_once_and_its_old_decisions_forgotten():
    stack, _ = counted_stack()
    env = OverlayMask(gym.make(ENV_ID), stack)
    env.reset(seed=1)
    assert not env.action_masks()[NORTH]
    north = stack.entries[0].id
    env.step(int(np.flatnonzero(env.action_masks())[0]))
    stack.remove(north)  # "you may go north again"
    with pytest.raises(PolicyInputError, match="rules changed"):
        env.trace()  # the decision before the change left no trace to rebuild
    for _ in range(30):
        _, _, terminated, truncated, info = env.step(ACTIONS.index("south"))
        own = info["action_mask"].astype(bool)
        assert env.action_masks()[NORTH] == own[NORTH]
        if terminated or truncated:
            env.reset()


def test_the_trace_is_recorded_only_when_asked():
    stack, _ = counted_stack()
    quiet = OverlayMask(gym.make(ENV_ID), stack)
    traced = OverlayMask(gym.make(ENV_ID), stack, trace=True)
    _, info = quiet.reset(seed=2)
    _, traced_info = traced.reset(seed=2)
    assert "trace" not in info["overlays"]
    on_demand, recorded = quiet.trace(), traced_info["overlays"]["trace"]
    assert [s.overlay_id for s in on_demand.active_steps] == [s.overlay_id for s in recorded.active_steps]
    np.testing.assert_array_equal(on_demand.final, recorded.final)
    assert quiet.trace() is on_demand  # recorded once per decision


def test_states_that_cannot_be_keys_are_shaped_every_time():
    stack, reads = counted_stack(read=lambda state: state[0])
    env = OverlayMask(gym.make(ENV_ID), stack, state_of=lambda env, obs: [int(obs)])  # a list
    env.reset(seed=3)
    for _ in range(5):
        env.step(ACTIONS.index("south"))
    assert reads["count"] == 6

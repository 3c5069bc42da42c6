"""Policies trained elsewhere: stable-baselines3 DQN and PPO on tmo/Kitchen-v0, steered by overlays."""

import subprocess
import sys

import numpy as np
import pytest
import stable_baselines3 as sb3

from tmo.kitchen import KitchenEnv
from tmo.kitchen.predicates import kitchen_domain
from tmo.overlays import OverlayStack


def test_the_library_core_imports_neither_torch_nor_the_kitchen():
    code = "import sys, tmo, tmo.policies; print('torch' in sys.modules, 'tmo.kitchen' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "False"]


def prohibited_stack():
    stack = OverlayStack(kitchen_domain())
    stack.add("prohibit", "from_top_shelf(a) | uses_milk(a)")
    return stack


@pytest.mark.parametrize("algorithm", ["DQN", "PPO"])
def test_a_prohibit_overlay_removes_actions_from_an_sb3_policy(algorithm):
    from tmo.policies.sb3 import SteeredPolicy

    env = KitchenEnv(goal_conditioned=True, max_steps=30)
    if algorithm == "DQN":
        model = sb3.DQN(
            "MlpPolicy", env, learning_starts=200, buffer_size=5000, seed=0, device="cpu", verbose=0
        )
    else:
        model = sb3.PPO("MlpPolicy", env, n_steps=256, batch_size=64, seed=0, device="cpu", verbose=0)
    model.learn(total_timesteps=2048)

    stack = prohibited_stack()
    forbidden = stack.apply(np.zeros(83), np.zeros(79)).probs == 0
    assert forbidden.sum() > 5
    steered = SteeredPolicy(model, stack)
    chosen_by_base, chosen_steered = set(), set()
    obs, _ = env.reset(seed=1)
    for _ in range(300):
        base_action = int(model.predict(obs, deterministic=True)[0])
        action, shaped = steered.act(obs)
        chosen_by_base.add(base_action)
        chosen_steered.add(action)
        assert not forbidden[action] and shaped.probs[forbidden].sum() == 0
        obs, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            obs, _ = env.reset()
    assert any(forbidden[a] for a in chosen_by_base)  # the policy wanted them; the overlay said no
    assert chosen_steered and not any(forbidden[a] for a in chosen_steered)
    action, _ = steered.predict(obs)
    assert not forbidden[int(action)]


def test_steering_refuses_what_it_cannot_read():
    from tmo.policies.sb3 import SteeredPolicy

    class NotAModel:
        policy = object()

    with pytest.raises(TypeError, match="cannot steer"):
        SteeredPolicy(NotAModel(), prohibited_stack())

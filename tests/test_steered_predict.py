"""SteeredPolicy.predict against known Q-values: the masks given for a batch are obeyed row by row,
masks given to `predict` win over the env's own, a `Discrete(n, start=k)` space gets its offset
back, and Domain.from_env keeps the caller's names. A stand-in for an SB3 model with a Q-table."""

import gymnasium as gym
import numpy as np
import pytest
import torch

from tmo import Domain, OverlayStack
from tmo.policies.sb3 import SteeredPolicy

START = 10
Q = np.array(  # Q[observation]: the best action is 0, 1, 2, 3 for observations 0, 1, 2, 3
    [[4.0, 1.0, 2.0, 3.0], [1.0, 4.0, 2.0, 3.0], [1.0, 2.0, 4.0, 3.0], [1.0, 2.0, 3.0, 4.0]]
)


class QTablePolicy:
    """What SteeredPolicy reads of an SB3 DQN's policy: `obs_to_tensor` and `q_net`."""

    def obs_to_tensor(self, observation):
        array = np.asarray(observation)
        return torch.as_tensor(array.reshape(-1)), array.ndim == 1

    def q_net(self, tensor):
        return torch.as_tensor(Q[tensor.numpy()])


class QTableModel:
    def __init__(self, start=START):
        self.action_space = gym.spaces.Discrete(4, start=start)
        self.policy = QTablePolicy()


class MaskedEnv:
    """An env whose own mask allows only actions 0 and 1."""

    def action_masks(self):
        return np.array([True, True, False, False])


def steered(start=START, **options):
    domain = Domain.from_space(gym.spaces.Discrete(4, start=start))
    return SteeredPolicy(QTableModel(start), OverlayStack(domain), **options)


def test_a_space_that_starts_at_k_gets_actions_from_k():
    policy = steered(seed=0)
    space = gym.spaces.Discrete(4, start=START)
    assert policy.predict(2, deterministic=True)[0] == START + 2
    actions, _ = policy.predict(np.array([0, 1, 2, 3]), deterministic=True)
    assert actions.tolist() == [START, START + 1, START + 2, START + 3]
    sampled = [int(policy.predict(3, deterministic=False)[0]) for _ in range(30)]
    assert all(space.contains(a) for a in sampled) and len(set(sampled)) > 1
    assert steered(start=0).predict(2, deterministic=True)[0] == 2
    index, _ = policy.act(2)  # `act` gives the domain's index, 0-based
    assert index == 2


@pytest.mark.parametrize("deterministic", [True, False])
def test_the_masks_of_a_batch_are_obeyed_row_by_row(deterministic):
    policy = steered(seed=1)
    batch = np.array([0, 1, 2, 3])
    masks = np.array(  # each row allows one action, never the row's best
        [[False, False, False, True], [True, False, False, False], [False, True, False, False],
         [False, False, True, False]]
    )  # fmt: skip
    for _ in range(10):
        actions, _ = policy.predict(batch, deterministic=deterministic, action_masks=masks)
        assert (actions - START).tolist() == [3, 0, 1, 2]
    two = masks[:2].astype(np.int8)  # Gymnasium's dtype, a batch of two
    assert (policy.predict(batch[:2], deterministic=True, action_masks=two)[0] - START).tolist() == [3, 0]


def test_masks_given_to_predict_win_over_the_envs_own():
    policy = steered(env=MaskedEnv(), seed=2)
    only_three = np.array([False, False, False, True])
    assert policy.predict(0, deterministic=True, action_masks=only_three)[0] == START + 3
    assert policy.predict(3, deterministic=True)[0] == START + 1  # the env's: 0 or 1, and Q prefers 1
    batch = np.array([2, 3])
    given = np.array([[False, False, True, False], [False, False, True, False]])
    assert (policy.predict(batch, deterministic=True, action_masks=given)[0] - START).tolist() == [2, 2]


class Named(gym.Env):
    action_space = gym.spaces.Discrete(3)
    observation_space = gym.spaces.Discrete(1)

    def get_action_meanings(self):
        return ["NOOP", "FIRE", "LEFT"]


def test_a_domain_from_an_env_keeps_the_callers_names_and_else_the_envs():
    assert [str(a) for a in Domain.from_env(Named(), ["wait", "shoot", "turn"]).actions] == [
        "wait",
        "shoot",
        "turn",
    ]
    assert [str(a) for a in Domain.from_env(Named()).actions] == ["noop", "fire", "left"]

"""The DQN's target network is synced exactly every `target_update_interval` updates: after the
3rd, 6th, … update with an interval of 3, never one update early or late."""

import numpy as np
import torch

from tmo.learning.config import DQNConfig
from tmo.learning.dqn import DQN


def same(a: torch.nn.Module, b: torch.nn.Module) -> bool:
    return all(
        torch.equal(x, y) for x, y in zip(a.state_dict().values(), b.state_dict().values(), strict=True)
    )


def test_the_target_is_synced_after_every_intervalth_update_and_only_then():
    learner = DQN(2, 3, DQNConfig(seed=0, target_network=True, target_update_interval=3, batch_size=4))
    rng = np.random.default_rng(0)
    for i in range(8):
        obs = rng.normal(size=2)
        learner.buffer.add(obs, i % 3, float(i), rng.normal(size=2), i % 4 == 3, np.ones(3, bool))
    assert same(learner.target, learner.q_network)  # synced at the start
    synced = []
    for _ in range(7):
        learner.update(4, rng)
        synced.append(same(learner.target, learner.q_network))
    assert learner.updates == 7
    assert synced == [False, False, True, False, False, True, False]

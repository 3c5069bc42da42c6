"""A replay buffer of transitions, with the feasible actions of the next state (for masked targets)."""

from __future__ import annotations

import numpy as np


class ReplayBuffer:
    def __init__(self, capacity: int, n_inputs: int, n_actions: int):
        self.capacity = capacity
        self.observations = np.zeros((capacity, n_inputs), dtype=np.float32)
        self.next_observations = np.zeros((capacity, n_inputs), dtype=np.float32)
        self.actions = np.zeros(capacity, dtype=np.int64)
        self.rewards = np.zeros(capacity, dtype=np.float32)
        self.terminals = np.zeros(capacity, dtype=np.float32)
        self.next_masks = np.zeros((capacity, n_actions), dtype=bool)
        self.size = 0
        self._next = 0

    def add(self, obs, action: int, reward: float, next_obs, terminal: bool, next_mask) -> None:
        i = self._next
        self.observations[i] = obs
        self.actions[i] = action
        self.rewards[i] = reward
        self.next_observations[i] = next_obs
        self.terminals[i] = float(terminal)
        self.next_masks[i] = next_mask
        self._next = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def sample(self, batch_size: int, rng: np.random.Generator):
        idx = rng.integers(0, self.size, batch_size)
        return (
            self.observations[idx],
            self.actions[idx],
            self.rewards[idx],
            self.next_observations[idx],
            self.terminals[idx],
            self.next_masks[idx],
        )

    def __len__(self) -> int:
        return self.size

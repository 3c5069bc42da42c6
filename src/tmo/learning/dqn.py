"""DQN for the kitchen, in the manner of CleanRL's single-file dqn.py: read it top to bottom.

The environment performs the person's corrective action at the step after a wrong one, whatever
the agent chose; the transition stored and reinforced is always the action performed
(`info["performed"]`). Q-learning targets take the max over the next state's feasible actions,
from a target network synced every `target_update_interval` updates. Every episode records what
shows the learner's health: its largest |Q|, its mean TD loss, the corrections it needed.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
import torch
import torch.nn.functional as F

from tmo.learning.config import DQNConfig
from tmo.learning.network import QNetwork
from tmo.learning.replay import ReplayBuffer

torch.set_num_threads(1)  # small networks on 2 cores: one thread is ~10× faster than several

DUE = ("correct", "wrong_support")  # the step may come next, in one support type or the other


class DQN:
    """The Q-network and what it needs to learn: optimizer, replay buffer, optional target network."""

    def __init__(self, n_inputs: int, n_actions: int, config: DQNConfig):
        self.config = config
        torch.manual_seed(config.seed)
        self.q_network = QNetwork(n_inputs, n_actions, config.hidden_layers)
        self.target = QNetwork(n_inputs, n_actions, config.hidden_layers) if config.target_network else None
        self.sync_target()
        self.optimizer = torch.optim.Adam(self.q_network.parameters(), lr=config.learning_rate)
        self.buffer = ReplayBuffer(config.buffer_size, n_inputs, n_actions)
        self.updates = 0

    @property
    def n_inputs(self) -> int:
        return self.q_network.n_inputs

    @property
    def n_actions(self) -> int:
        return self.q_network.n_actions

    @torch.no_grad()
    def q_values(self, observation: np.ndarray) -> np.ndarray:
        """Q(s, ·) for one observation, as float64 for the overlay stack."""
        x = torch.as_tensor(np.asarray(observation, dtype=np.float32))
        return self.q_network(x).numpy().astype(np.float64)

    @torch.no_grad()
    def q_values_batch(self, observations: np.ndarray) -> np.ndarray:
        return (
            self.q_network(torch.as_tensor(np.asarray(observations, dtype=np.float32)))
            .numpy()
            .astype(np.float64)
        )

    def sync_target(self) -> None:
        if self.target is not None:
            self.target.load_state_dict(self.q_network.state_dict())

    def load_weights(self, state_dict: dict) -> None:
        """Start from these weights, the target network included (a fresh target would bootstrap
        from a random network)."""
        self.q_network.load_state_dict(state_dict)
        self.sync_target()

    def set_learning(self, learning_rate: float) -> None:
        for group in self.optimizer.param_groups:
            group["lr"] = learning_rate

    @torch.no_grad()
    def td_target(
        self, rewards: np.ndarray, next_obs: np.ndarray, terminals: np.ndarray, next_masks: np.ndarray
    ) -> torch.Tensor:
        """r + γ · max over the next state's *feasible* actions of the target network's Q (the
        online network's without one); r alone after a terminal, or where nothing is feasible."""
        next_q = (self.target or self.q_network)(torch.from_numpy(next_obs))
        next_q = next_q.masked_fill(~torch.from_numpy(next_masks), -torch.inf).max(dim=1).values
        next_q = torch.where(torch.isfinite(next_q), next_q, torch.zeros_like(next_q))
        return torch.from_numpy(rewards) + self.config.gamma * next_q * (1.0 - torch.from_numpy(terminals))

    def update(self, batch_size: int, rng: np.random.Generator) -> float:
        """One gradient step on a batch from the replay buffer; returns the loss."""
        obs, actions, rewards, next_obs, terminals, next_masks = self.buffer.sample(batch_size, rng)
        td_target = self.td_target(rewards, next_obs, terminals, next_masks)
        q = self.q_network(torch.from_numpy(obs)).gather(1, torch.from_numpy(actions)[:, None])[:, 0]
        loss = F.smooth_l1_loss(q, td_target)  # Huber
        self.optimizer.zero_grad()
        loss.backward()
        self.optimizer.step()
        self.updates += 1
        if self.updates % self.config.target_update_interval == 0:
            self.sync_target()
        return loss.item()


def linear_schedule(start: float, end: float, duration: int, t: int) -> float:
    slope = (end - start) / max(duration, 1)
    return max(slope * t + start, end) if end < start else min(slope * t + start, end)


@dataclass
class EpisodeRecord:
    meal: int
    steps: int
    reward: float
    wrong: int
    wrong_support: int
    completed: bool
    actions: list[int] = field(default_factory=list)  # performed, in order
    wrong_moment: int = 0  # of the wrong: a step of the meal, taken before it was due
    max_abs_q: float = 0.0  # the largest |Q(s, a)| over the feasible actions of the states visited
    td_loss: float = float("nan")  # mean Huber TD loss of the episode's updates (nan: none)
    # Where the agent's choice differs from the base policy's in the same state, how the person
    # would judge each (KitchenEnv.preview): (what changed it, base's judgement, agent's) → count.
    changes: Counter = field(default_factory=Counter)
    asked: int = 0  # rules the agent proposed to the person in the episode (tmo.suggestions)
    rejected: int = 0  # and those the person refused

    @property
    def worse_timed(self) -> int:
        """Steps taken early where the base's choice was due (in either support type)."""
        return sum(n for (_, b, a), n in self.changes.items() if a == "early" and b in DUE)

    @property
    def better_timed(self) -> int:
        return sum(n for (_, b, a), n in self.changes.items() if b == "early" and a in DUE)

    @property
    def errors(self) -> int:
        """Corrections the person had to give."""
        return self.wrong + self.wrong_support

    @property
    def weighted_errors(self) -> float:
        """The known implementation's count: a wrong support type is half an error."""
        return self.wrong + 0.5 * self.wrong_support


def run_episodes(
    model: DQN,
    agent,  # tmo.learning.agents: base, overlay or shield
    env,
    meals: Sequence,
    episodes: int,
    rng: np.random.Generator,
    *,
    learn: bool,
    epsilon: Callable[[int], float] | float = 0.0,
    batch_size: int | None = None,
    on_episode: Callable[[EpisodeRecord], None] | None = None,
    shuffle: bool = True,
) -> list[EpisodeRecord]:
    """Play `episodes` episodes cycling through `meals` (an epoch is one pass in a fresh shuffled
    order), learning from every step when `learn`. Returns one record per episode."""
    config = model.config
    batch_size = batch_size or config.batch_size
    schedule = epsilon if callable(epsilon) else (lambda _t, e=epsilon: e)
    records: list[EpisodeRecord] = []
    order: list[int] = []
    step = 0
    for _ in range(episodes):
        if not order:  # a new epoch
            order = list(rng.permutation(len(meals))) if shuffle else list(range(len(meals)))
        meal = meals[order.pop(0)]
        obs, info = env.reset(seed=int(rng.integers(2**31)), options={"meal": meal})
        record = EpisodeRecord(info["meal"], 0, 0.0, 0, 0, False)
        asked, rejected = agent.asked, agent.rejected
        losses: list[float] = []
        while True:
            feasible = info["action_mask"].astype(bool)
            decision = agent.decide(obs, feasible, rng, schedule(step))
            record.max_abs_q = max(record.max_abs_q, float(np.abs(decision.q_values[feasible]).max()))
            if decision.action != decision.base_action and not decision.explored and env.pending is None:
                judged = (decision.via, env.preview(decision.base_action), env.preview(decision.action))
                record.changes[judged] += 1
            next_obs, reward, terminated, truncated, info = env.step(decision.action)
            performed = info["performed"]  # the person's correction, when one was pending
            agent.observe(obs, info)
            if learn and (config.replay_corrections or not info["forced"]):
                model.buffer.add(
                    obs, performed, reward, next_obs, terminated, info["action_mask"].astype(bool)
                )
                if (
                    len(model.buffer) >= max(config.learning_starts, batch_size)
                    and step % config.train_frequency == 0
                ):
                    losses.append(model.update(batch_size, rng))
            record.actions.append(performed)
            record.reward += reward
            obs, step = next_obs, step + 1
            if terminated or truncated:
                record.steps = info["step"]
                record.wrong, record.wrong_support = info["errors"]["wrong"], info["errors"]["wrong_support"]
                record.wrong_moment = env.wrong_moment
                record.completed = bool(terminated and not info["unrecoverable"])
                break
        record.asked, record.rejected = agent.asked - asked, agent.rejected - rejected
        if losses:
            record.td_loss = float(np.mean(losses))
        records.append(record)
        if on_episode is not None:
            on_episode(record)
    return records


def exploration(config: DQNConfig, total_steps: int) -> Callable[[int], float]:
    """ε for step t: linear from epsilon_start to epsilon_end over exploration_fraction of training."""
    duration = int(config.exploration_fraction * total_steps)
    return lambda t: linear_schedule(config.epsilon_start, config.epsilon_end, duration, t)

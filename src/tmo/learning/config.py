"""Every hyperparameter of the DQN and its training, with its default and where that comes from."""

from __future__ import annotations

from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class DQNConfig:
    # The network. The paper: "an MLP with a single hidden layer" (§4.1). The known
    # implementation: two hidden layers of 32 with ReLU. We follow the implementation, whose
    # numbers the reproduction compares against; (32,) gives the paper's architecture.
    hidden_layers: tuple[int, ...] = (32, 32)
    # Optimisation, from the known implementation: Huber loss, Adam, lr 0.002, γ 0.99, batch 64,
    # replay of 50,000 transitions.
    learning_rate: float = 0.002
    gamma: float = 0.99
    batch_size: int = 64
    buffer_size: int = 50_000
    # A target network, synced every 500 updates (CleanRL's interval). The known implementation
    # has none, and without one Q-learning here diverges: max |Q| passes 10⁶ within 50 episodes
    # although |Q| ≤ 1/(1 − γ) = 100 for any policy (docs/learning.md). `known_implementation()`
    # turns it off again.
    target_network: bool = True
    target_update_interval: int = 500
    learning_starts: int = 64  # first update once a batch can be drawn (ours)
    train_frequency: int = 1  # gradient steps after every environment step (CleanRL: 1 for simple tasks)
    # ε-greedy exploration over the feasible actions, decayed linearly (CleanRL's schedule; the
    # known implementation's is not documented): from 1.0 to 0.05 over the first half of training.
    epsilon_start: float = 1.0
    epsilon_end: float = 0.05
    exploration_fraction: float = 0.5
    # Retraining on new meals (Fig. 4): the known implementation's batch 32, lr 0.002. We act
    # greedily while retraining (ε 0): the person's corrections are the new information.
    retrain_batch_size: int = 32
    retrain_learning_rate: float = 0.002
    retrain_epsilon: float = 0.0
    # The known implementation multiplies the retraining learning rate by 0.9 after every
    # episode; we keep it constant (1.0), a choice measured in docs/learning.md.
    retrain_lr_decay: float = 1.0
    # Episode caps, from the known implementation: 45 steps in training, 50 in testing.
    train_step_cap: int = 45
    test_step_cap: int = 50
    goal_conditioned: bool = False
    # Beyond the paper: two observation features remembering the support type (do, say) of the
    # last step the person accepted that had one — what the observation otherwise never records.
    support_memory: bool = False
    # How the simulated person picks a correction after a completely wrong step: any valid next
    # step at random ("any", ours) or the next step of one ordering it holds ("ordering", the
    # known implementation's).
    corrections: str = "any"
    # Store the person's corrective action, performed at the step after a wrong one, as a
    # transition to learn from (ours and, we read, the known implementation's). False learns
    # only from the robot's own choices and their rewards: an ablation.
    replay_corrections: bool = True
    seed: int = 0

    def __post_init__(self) -> None:
        """Refuse settings no training can run with, naming the setting (a checkpoint's too)."""
        layers = self.hidden_layers
        if not layers or not all(isinstance(h, int) and 1 <= h <= 4096 for h in layers) or len(layers) > 8:
            raise ValueError(f"hidden_layers must be 1 to 8 layers of 1 to 4096 units, got {layers!r}")
        checks = {
            "learning_rate": 0 < self.learning_rate <= 1,
            "retrain_learning_rate": 0 < self.retrain_learning_rate <= 1,
            "gamma": 0 <= self.gamma < 1,
            "batch_size": 1 <= self.batch_size <= 100_000,
            "retrain_batch_size": 1 <= self.retrain_batch_size <= 100_000,
            "buffer_size": 1 <= self.buffer_size <= 10_000_000,
            "target_update_interval": self.target_update_interval >= 1,
            "learning_starts": self.learning_starts >= 0,
            "train_frequency": self.train_frequency >= 1,
            "epsilon_start": 0 <= self.epsilon_start <= 1,
            "epsilon_end": 0 <= self.epsilon_end <= 1,
            "exploration_fraction": 0 <= self.exploration_fraction <= 1,
            "retrain_epsilon": 0 <= self.retrain_epsilon <= 1,
            "retrain_lr_decay": 0 < self.retrain_lr_decay <= 1,
            "train_step_cap": 1 <= self.train_step_cap <= 10_000,
            "test_step_cap": 1 <= self.test_step_cap <= 10_000,
        }
        bad = [name for name, ok in checks.items() if not ok]
        if bad:
            raise ValueError(", ".join(f"{name} = {getattr(self, name)!r} is out of range" for name in bad))
        if self.corrections not in ("any", "ordering"):
            raise ValueError(f"corrections must be 'any' or 'ordering', got {self.corrections!r}")

    @classmethod
    def known_implementation(cls, **changes) -> DQNConfig:
        """The known implementation's settings where they differ from ours: no target network, no
        ε-greedy exploration (the person's corrections explore), retraining lr × 0.9 per episode,
        corrections from one ordering the person holds.
        Its Q-learning diverges; this keeps that reproducible."""
        values = {
            "target_network": False,
            "epsilon_start": 0.0,
            "epsilon_end": 0.0,
            "retrain_lr_decay": 0.9,
            "corrections": "ordering",
        }
        return cls(**{**values, **changes})

    @property
    def q_bound(self) -> float:
        """No return can exceed this in size: every reward lies in [−1, 1], so |Q| ≤ 1/(1 − γ)."""
        return 1.0 / (1.0 - self.gamma)

    def to_dict(self) -> dict:
        data = asdict(self)
        data["hidden_layers"] = list(self.hidden_layers)
        return data

    @classmethod
    def from_dict(cls, data: dict) -> DQNConfig:
        known = {f for f in cls.__dataclass_fields__}
        unknown = set(data) - known
        if unknown:
            raise ValueError(f"unknown DQN settings {sorted(unknown)}")
        values = dict(data)
        if "hidden_layers" in values:
            values["hidden_layers"] = tuple(int(h) for h in values["hidden_layers"])
        return cls(**values)

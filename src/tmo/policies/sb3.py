"""Steer a stable-baselines3 model with an overlay stack: a DQN through its Q-values, a policy-
gradient model (PPO, A2C) with a Discrete action space through its action logits.

    from stable_baselines3 import PPO
    from tmo.policies.sb3 import SteeredPolicy

    steered = SteeredPolicy(PPO.load("ppo_kitchen"), stack)
    action, shaped = steered.act(obs, feasible=info["action_mask"].astype(bool))

Importing this module imports torch; the rest of the library core does not.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tmo.overlays import OverlayStack, Shaped
from tmo.policies.policy import OverlayPolicy


class SteeredPolicy:
    """An SB3 model's output, shaped by `stack` on every decision."""

    def __init__(self, model: Any, stack: OverlayStack, temperature: float = 1.0):
        import torch  # noqa: F401  (SB3 models are torch modules)

        self.model = model
        self.stack = stack
        if hasattr(model, "q_net"):  # DQN and its relatives
            self.output = "q_values"
        elif hasattr(model.policy, "get_distribution"):
            self.output = "logits"
        else:
            raise TypeError(
                f"cannot steer {type(model).__name__}: it has neither a Q-network nor a distribution"
            )
        self.policy = OverlayPolicy(stack, self.output, temperature)

    def values(self, observation: np.ndarray) -> np.ndarray:
        """Q-values (DQN) or action logits (PPO, A2C) for one observation."""
        import torch

        with torch.no_grad():
            tensor, _ = self.model.policy.obs_to_tensor(observation)
            if self.output == "q_values":
                out = self.model.q_net(tensor)
            else:
                distribution = self.model.policy.get_distribution(tensor).distribution
                if not hasattr(distribution, "logits"):
                    raise TypeError(
                        "only a Discrete action space (a categorical distribution) can be steered"
                    )
                out = distribution.logits
        return out.cpu().numpy().reshape(-1).astype(np.float64)

    def distribution(
        self, state: Any, observation: np.ndarray, feasible: np.ndarray | None = None, trace: bool = False
    ) -> Shaped:
        """π̂ for one observation; `state` is what the stack's predicates read (often the observation)."""
        return self.policy.distribution(state, self.values(observation), feasible, trace)

    def act(
        self,
        observation: np.ndarray,
        feasible: np.ndarray | None = None,
        rng: np.random.Generator | None = None,
        state: Any = None,
    ) -> tuple[int, Shaped]:
        """Greedy (or sampled, with `rng`) action of the shaped distribution."""
        shaped = self.distribution(observation if state is None else state, observation, feasible)
        return (shaped.greedy() if rng is None else shaped.sample(rng)), shaped

    def predict(
        self, observation: np.ndarray, deterministic: bool = True, action_masks: np.ndarray | None = None
    ):
        """SB3's predict signature, for code that expects one: (action, None)."""
        rng = None if deterministic else np.random.default_rng()
        action, _ = self.act(
            observation, None if action_masks is None else np.asarray(action_masks, bool), rng
        )
        return np.int64(action), None

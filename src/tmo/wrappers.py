"""Gymnasium wrappers that carry the rules to algorithms that read action masks.

    env = OverlayMask(gym.make("Taxi-v4"), stack)
    model = MaskablePPO("MlpPolicy", env)      # learns and acts within the rules
    env.action_masks()                          # the env's own mask ∧ what the rules allow

An action is *removed outright* in a state when the overlays leave it probability 0 whatever the
policy prefers: applied to the uniform distribution over the feasible actions, it ends at 0. A
prohibit of degree 1, a permit of degree 0 and the source of a degree-1 moving transfer do
that; soft degrees do not (they reweight, and a masking algorithm cannot). So MaskablePPO, or
anything else that reads `action_masks()`, obeys the hard part of the rules with no other change;
`tmo.policies.sb3.SteeredPolicy` applies all of them to a trained policy's output.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import gymnasium as gym
import numpy as np

from tmo.errors import PolicyInputError
from tmo.overlays import OverlayStack
from tmo.overlays.masks import checked_mask


class OverlayMask(gym.Wrapper):
    """`action_masks()` = the env's mask ∧ the actions the rules do not remove outright; every
    `reset` and `step` info carries `info["overlays"]`: that mask, the overlays active and dropped,
    the actions removed, and the trace of the rules on the next decision."""

    def __init__(
        self, env: gym.Env, stack: OverlayStack, state_of: Callable[[gym.Env, Any], Any] | None = None
    ):
        """`state_of(env, observation)`: what the predicates read (default: the observation), so
        that a predicate can read the env's own state: `lambda env, obs: env.unwrapped.s`."""
        super().__init__(env)
        n = getattr(env.action_space, "n", None)
        if n is None:
            raise PolicyInputError(f"OverlayMask needs a Discrete action space, got {env.action_space!r}")
        if int(n) != stack.domain.n_actions:
            raise PolicyInputError(
                f"the env has {int(n)} actions but the stack's domain {stack.domain.name!r} has "
                f"{stack.domain.n_actions}"
            )
        self.stack = stack
        self.state_of = state_of
        self._n = int(n)
        self._observation: Any = None
        self._env_mask: np.ndarray | None = None
        self._decision: dict[str, Any] | None = None

    def reset(self, **kwargs: Any) -> tuple[Any, dict[str, Any]]:
        observation, info = self.env.reset(**kwargs)
        return observation, self._observed(observation, info)

    def step(self, action: Any) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        observation, reward, terminated, truncated, info = self.env.step(action)
        return observation, reward, terminated, truncated, self._observed(observation, info)

    def action_masks(self) -> np.ndarray:
        """The mask for the next decision (Boolean, one per action)."""
        if self._decision is None:
            raise gym.error.ResetNeeded("call reset() before action_masks()")
        return self._decision["mask"]

    def _observed(self, observation: Any, info: dict[str, Any]) -> dict[str, Any]:
        self._observation = observation
        self._env_mask = self._own_mask(info)
        self._decision = self._decide()
        return {**info, "overlays": self._decision}

    def _own_mask(self, info: dict[str, Any]) -> np.ndarray:
        method = getattr(self.env, "action_masks", None) or getattr(self.env.unwrapped, "action_masks", None)
        if method is not None:
            mask = method()
        elif "action_mask" in info:  # Gymnasium's toy-text envs report it in info (int8)
            mask = info["action_mask"]
        else:
            return np.ones(self._n, dtype=bool)
        return checked_mask(np.asarray(mask), (self._n,))

    def _decide(self) -> dict[str, Any]:
        feasible = self._env_mask
        state = self._observation if self.state_of is None else self.state_of(self.env, self._observation)
        if not feasible.any():  # nothing is possible (a terminal state, say): nothing to remove
            return {"mask": feasible.copy(), "active": (), "dropped": (), "removed": [], "trace": None}
        uniform = np.where(feasible, 0.0, -np.inf)
        shaped = self.stack.apply(state, uniform, feasible, trace=True)
        mask = feasible & (shaped.probs > 0.0)
        removed = [str(self.stack.domain.actions[i]) for i in np.flatnonzero(feasible & ~mask)]
        return {
            "mask": mask,
            "active": shaped.active,
            "dropped": shaped.dropped,
            "removed": removed,
            "trace": shaped.trace,
        }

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

from collections import OrderedDict
from collections.abc import Callable, Hashable
from typing import Any

import gymnasium as gym
import numpy as np

from tmo.errors import PolicyInputError
from tmo.overlays import OverlayStack
from tmo.overlays.masks import checked_mask
from tmo.overlays.trace import Trace

_REMEMBERED = 4096  # decisions kept, by state and env mask


class OverlayMask(gym.Wrapper):
    """`action_masks()` = the env's mask ∧ the actions the rules do not remove outright; every
    `reset` and `step` info carries `info["overlays"]`: that mask, the overlays active and
    dropped, and the actions removed. The trace of the rules on the decision is recorded only
    when asked for: `trace=True` puts it in every info, `trace()` gives the current decision's.

    A decision is remembered per state (and env mask) while the stack is unchanged, when the
    state can be a key — hashable, or a numpy array — so a state seen before costs a look-up:
    this assumes the predicates are functions of the state they read (`remember=False` if not:
    noisy classifiers, say)."""

    def __init__(
        self,
        env: gym.Env,
        stack: OverlayStack,
        state_of: Callable[[gym.Env, Any], Any] | None = None,
        *,
        trace: bool = False,
        remember: bool = True,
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
        self.tracing = trace
        self.remember = remember
        self._n = int(n)
        self._state: Any = None
        self._env_mask: np.ndarray | None = None
        self._decision: dict[str, Any] | None = None
        self._trace: Trace | None = None
        self._decisions: OrderedDict[tuple, dict[str, Any]] = OrderedDict()
        self._version = stack.version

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

    def trace(self) -> Trace | None:
        """What each rule does in the current decision (None when nothing is feasible), recorded
        now, on demand, from the state and mask the decision was made for."""
        if self._decision is None:
            raise gym.error.ResetNeeded("call reset() before trace()")
        if self.stack.version != self._version:
            raise PolicyInputError(
                "the rules changed after this decision was made: its trace is gone "
                "(OverlayMask(..., trace=True) records one with every decision)"
            )
        if self._trace is None and self._env_mask.any():
            self._trace = self._shaped(trace=True).trace
        return self._trace

    def _observed(self, observation: Any, info: dict[str, Any]) -> dict[str, Any]:
        self._state = observation if self.state_of is None else self.state_of(self.env, observation)
        self._env_mask = self._own_mask(info)
        self._trace = None
        self._decision = self._decide()
        decision = self._decision
        if self.tracing:
            decision = {**decision, "trace": self.trace()}
        return {**info, "overlays": decision}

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
        if self.stack.version != self._version:  # the rules changed: nothing remembered holds
            self._decisions.clear()
            self._version = self.stack.version
        key = self._key()
        decision = self._decisions.get(key) if key is not None else None
        if decision is not None:
            self._decisions.move_to_end(key)
            return decision
        feasible = self._env_mask
        if not feasible.any():  # nothing is possible (a terminal state, say): nothing to remove
            decision = {"mask": feasible.copy(), "active": (), "dropped": (), "removed": []}
        else:
            shaped = self._shaped(trace=False)
            mask = feasible & (shaped.probs > 0.0)
            removed = [str(self.stack.domain.actions[i]) for i in np.flatnonzero(feasible & ~mask)]
            decision = {"mask": mask, "active": shaped.active, "dropped": shaped.dropped, "removed": removed}
        if key is not None:
            self._decisions[key] = decision
            if len(self._decisions) > _REMEMBERED:
                self._decisions.popitem(last=False)
        return decision

    def _shaped(self, trace: bool):
        feasible = self._env_mask
        uniform = np.where(feasible, 0.0, -np.inf)
        return self.stack.apply(self._state, uniform, feasible, trace=trace)

    def _key(self) -> tuple | None:
        """The state and env mask as a key, or None when the state cannot be one."""
        if not self.remember:
            return None
        state = self._state
        if isinstance(state, np.ndarray):
            state = (state.dtype.str, state.shape, state.tobytes())
        elif not isinstance(state, Hashable):
            return None
        try:
            hash(state)
        except TypeError:  # a tuple holding a list, say
            return None
        return state, self._env_mask.tobytes()

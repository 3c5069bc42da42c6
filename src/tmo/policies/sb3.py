"""Steer a stable-baselines3 (or sb3-contrib) model with an overlay stack: DQN and QR-DQN through
their Q-values, PPO, A2C and MaskablePPO (any Discrete-action policy with a distribution) through
their action logits.

    from stable_baselines3 import PPO
    from stable_baselines3.common.evaluation import evaluate_policy
    from tmo.policies.sb3 import SteeredPolicy

    steered = SteeredPolicy(PPO.load("ppo_taxi"), stack)
    evaluate_policy(steered, vec_env)                 # SB3 calls steered.predict(...)
    action, shaped = steered.act(obs, feasible=mask)  # one decision, with its trace

`predict` has SB3's signature and contract — one observation or a VecEnv's batch, `state` and
`episode_start` passed through (these models are not recurrent), `(actions, state)` returned —
and a batch goes through the stack's batch path. What the stack's predicates read is the
observation, or `state_of(observation)`, or what `overlay_states=` gives. Masks may be Boolean
or 0/1 integers (Gymnasium's int8); with `env=`, the env's own `action_masks()` are used whenever
`predict` is not given masks. Importing this module imports torch; the rest of the core does not.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from tmo.errors import PolicyInputError
from tmo.overlays import OverlayStack, Shaped
from tmo.overlays.masks import checked_mask
from tmo.policies.policy import OverlayPolicy


class SteeredPolicy:
    """An SB3 model's output, shaped by `stack` on every decision."""

    def __init__(
        self,
        model: Any,
        stack: OverlayStack,
        temperature: float = 1.0,
        *,
        env: Any = None,
        state_of: Callable[[Any], Any] | None = None,
        seed: int | None = None,
    ):
        """`env`: a Gymnasium env or VecEnv whose `action_masks()` to use when `predict` gets no
        masks. `state_of(observation)`: what the predicates read for one observation (default:
        the observation itself). `seed`: of the sampling when `deterministic=False`."""
        import torch  # noqa: F401  (SB3 models are torch modules)

        self.model = model
        self.stack = stack
        space = getattr(model, "action_space", None)
        if space is None or not hasattr(space, "n"):
            raise TypeError(
                f"cannot steer {type(model).__name__}: only a model with a Discrete action space can be "
                f"steered, and it has {space!r}"
            )
        self.n_actions, self.start = int(space.n), int(getattr(space, "start", 0))
        if self.n_actions != stack.domain.n_actions:
            raise PolicyInputError(
                f"the model {type(model).__name__} has {self.n_actions} actions but the stack's domain "
                f"{stack.domain.name!r} has {stack.domain.n_actions}: build the domain from the model's "
                "action space (Domain.from_space)"
            )
        policy = model.policy
        if hasattr(policy, "q_net"):  # DQN
            self.output, self._net = "q_values", policy.q_net
        elif hasattr(policy, "quantile_net"):  # QR-DQN: Q is the mean of the quantiles
            self.output, self._net = "q_values", policy.quantile_net
        elif hasattr(policy, "get_distribution"):  # PPO, A2C, MaskablePPO
            self.output, self._net = "logits", None
        else:
            raise TypeError(
                f"cannot steer {type(model).__name__}: it has neither a Q-network nor a distribution"
            )
        self.policy = OverlayPolicy(stack, self.output, temperature)
        self.env = env
        self.state_of = state_of
        self.rng = np.random.default_rng(seed)

    # -- the base policy's output -------------------------------------------------------

    def values(self, observation: Any) -> np.ndarray:
        """Q-values or action logits: (A,) for one observation, (B, A) for a VecEnv's batch."""
        values, vectorized = self._values(observation)
        return values if vectorized else values[0]

    def _values(self, observation: Any) -> tuple[np.ndarray, bool]:
        import torch

        policy = self.model.policy
        with torch.no_grad():
            tensor, vectorized = policy.obs_to_tensor(observation)
            if self.output == "q_values":
                out = self._net(tensor)
                if out.ndim == 3:  # quantiles (B, n_quantiles, A)
                    out = out.mean(dim=1)
            else:
                distribution = policy.get_distribution(tensor).distribution
                if not hasattr(distribution, "logits"):
                    raise TypeError(
                        "only a Discrete action space (a categorical distribution) can be steered"
                    )
                out = distribution.logits
        values = out.cpu().numpy().astype(np.float64).reshape(-1, self.n_actions)
        return values, bool(vectorized)

    # -- decisions --------------------------------------------------------------------------

    def distribution(
        self, state: Any, observation: Any, feasible: np.ndarray | None = None, trace: bool = False
    ) -> Shaped:
        """π̂ for one observation; `state` is what the stack's predicates read."""
        return self.policy.distribution(state, self.values(observation), feasible, trace)

    def act(
        self,
        observation: Any,
        feasible: np.ndarray | None = None,
        rng: np.random.Generator | None = None,
        state: Any = None,
    ) -> tuple[int, Shaped]:
        """One decision: the greedy (or, with `rng`, a sampled) action index of the shaped
        distribution — an index into the domain, 0-based even when the space's `start` is not —
        and the distribution. `state`: what the predicates read (default: see `state_of`)."""
        shaped = self.distribution(
            self._state(observation) if state is None else state, observation, feasible
        )
        return (shaped.greedy() if rng is None else shaped.sample(rng)), shaped

    def predict(
        self,
        observation: Any,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = False,
        action_masks: np.ndarray | None = None,
        overlay_states: Sequence[Any] | Any = None,
    ) -> tuple[np.ndarray, Any]:
        """SB3's `predict`: actions for one observation or a VecEnv's batch, and `state` as given
        (the recurrent state, which these models do not have). `deterministic=False` samples the
        shaped distribution. `overlay_states`: what the predicates read, one per observation."""
        del episode_start  # no recurrent state to reset
        values, vectorized = self._values(observation)
        rows = values.shape[0]
        masks = self._masks(action_masks, rows)
        observations = list(observation) if vectorized else [observation]
        if overlay_states is None:
            states = [self._state(o) for o in observations]
        else:
            states = list(overlay_states) if vectorized else [overlay_states]
        if len(states) != rows:
            raise PolicyInputError(f"{len(states)} overlay states for {rows} observations")
        if rows == 1:
            probs = self.policy.distribution(states[0], values[0], None if masks is None else masks[0]).probs[
                None
            ]
        else:
            probs = self.policy.distributions(states, values, masks).probs
        if deterministic:
            chosen = probs.argmax(axis=1)
        else:
            chosen = np.array([self.rng.choice(self.n_actions, p=row) for row in probs])
        actions = chosen.astype(np.int64) + self.start
        return (actions if vectorized else actions[0]), state

    def _state(self, observation: Any) -> Any:
        return observation if self.state_of is None else self.state_of(observation)

    def _masks(self, given: np.ndarray | None, rows: int) -> np.ndarray | None:
        masks = given
        if masks is None and self.env is not None:
            masks = _env_masks(self.env)
        if masks is None:
            return None
        return checked_mask(np.asarray(masks).reshape(rows, self.n_actions), (rows, self.n_actions))


def _env_masks(env: Any) -> np.ndarray | None:
    """The env's `action_masks()`: a Gymnasium env's (through wrappers), or every env's of a VecEnv."""
    if hasattr(env, "num_envs") and hasattr(env, "env_method"):  # a VecEnv
        if not env.has_attr("action_masks"):
            return None
        return np.stack(env.env_method("action_masks"))
    method = getattr(env, "action_masks", None)
    if method is None and hasattr(env, "unwrapped"):
        method = getattr(env.unwrapped, "action_masks", None)
    return None if method is None else np.asarray(method())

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
and a batch goes through the stack's batch path. `deterministic=False` samples the shaped
distribution (`exploration="shaped"`, the default: for a DQN that is a softmax over Q-values at
the policy's temperature, *not* SB3's ε-greedy); `exploration="model"` explores as the model
itself does — a DQN ε-greedily with its own `exploration_rate` (a random action among those
the rules leave possible, else the shaped distribution's best), any other model by sampling its
shaped distribution. A Task's policy (an object with `output` and `values(observation)`,
tmo.tasks.TaskPolicy) can be steered the same way.

`save(path)` writes the model as SB3 does (`path.zip`) and the rules beside it
(`path.rules.json`, tmo.overlays.saved); `SteeredPolicy.load(path, domain, model_class)` reads
both back. What the stack's predicates read is the
observation, or `state_of(observation)`, or what `overlay_states=` gives. Masks may be Boolean
or 0/1 integers (Gymnasium's int8); with `env=`, the env's own `action_masks()` are used whenever
`predict` is not given masks. Importing this module imports torch; the rest of the core does not.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from tmo.errors import PolicyInputError
from tmo.overlays import OverlayStack, Shaped
from tmo.overlays.masks import checked_mask
from tmo.policies.activity import Activity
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
        exploration: str = "shaped",
        record: bool = False,
    ):
        """`env`: a Gymnasium env or VecEnv whose `action_masks()` to use when `predict` gets no
        masks. `state_of(observation)`: what the predicates read for one observation (default:
        the observation itself). `seed`: of the sampling when `deterministic=False`.
        `exploration`: "shaped" or "model" (see the module's doc). `record`: keep what the
        overlays do over every `predict` in `activity` (tmo.policies.activity), for an evaluation."""
        if exploration not in ("shaped", "model"):
            raise ValueError(f"exploration is 'shaped' or 'model', got {exploration!r}")
        self.model = model
        self.stack = stack
        self.exploration = exploration
        self.env = env
        self.state_of = state_of
        self.rng = np.random.default_rng(seed)
        self.activity = Activity() if record else None
        if _is_task_policy(model):  # a Task's policy: its values are the base output
            self.n_actions, self.start = stack.domain.n_actions, 0
            self.output, self._net = model.output, None
            self.policy = OverlayPolicy(stack, self.output, temperature)
            return
        import torch  # noqa: F401  (SB3 models are torch modules)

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

    # -- the base policy's output -------------------------------------------------------

    def values(self, observation: Any) -> np.ndarray:
        """Q-values or action logits: (A,) for one observation, (B, A) for a VecEnv's batch."""
        values, vectorized = self._values(observation)
        return values if vectorized else values[0]

    def _values(self, observation: Any) -> tuple[np.ndarray, bool]:
        if _is_task_policy(self.model):
            values = np.asarray(self.model.values(observation), dtype=np.float64)
            return values.reshape(-1, self.n_actions), values.ndim == 2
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
        if self.activity is not None:  # one traced decision per row, to see which rules acted
            shaped = self._traced(states, values, masks)
            for one in shaped:
                self.activity.add(one)
            probs = np.stack([one.probs for one in shaped])
        elif rows == 1:
            probs = self.policy.distribution(states[0], values[0], None if masks is None else masks[0]).probs[
                None
            ]
        else:
            probs = self.policy.distributions(states, values, masks).probs
        if deterministic:
            chosen = probs.argmax(axis=1)
        elif self.exploration == "model" and hasattr(self.model, "exploration_rate"):
            chosen = np.array([self._epsilon_greedy(row) for row in probs])
        else:
            chosen = np.array([self.rng.choice(self.n_actions, p=row) for row in probs])
        actions = chosen.astype(np.int64) + self.start
        return (actions if vectorized else actions[0]), state

    def decisions(self, observation: Any, action_masks: np.ndarray | None = None) -> list[Shaped]:
        """The shaped decision, with its trace, for each observation of a batch (or the one)."""
        values, vectorized = self._values(observation)
        observations = list(observation) if vectorized else [observation]
        masks = self._masks(action_masks, values.shape[0])
        return self._traced([self._state(o) for o in observations], values, masks)

    def _traced(self, states: Sequence[Any], values: np.ndarray, masks: np.ndarray | None) -> list[Shaped]:
        return [
            self.policy.distribution(state, row, None if masks is None else masks[i], trace=True)
            for i, (state, row) in enumerate(zip(states, values, strict=True))
        ]

    def _epsilon_greedy(self, probs: np.ndarray) -> int:
        """A DQN's own exploration, within what the rules leave possible."""
        if self.rng.random() < float(self.model.exploration_rate):
            return int(self.rng.choice(np.flatnonzero(probs > 0)))
        return int(probs.argmax())

    def _state(self, observation: Any) -> Any:
        return observation if self.state_of is None else self.state_of(observation)

    def _masks(self, given: np.ndarray | None, rows: int) -> np.ndarray | None:
        masks = given
        if masks is None and self.env is not None:
            masks = _env_masks(self.env)
        if masks is None:
            return None
        return checked_mask(np.asarray(masks).reshape(rows, self.n_actions), (rows, self.n_actions))

    # -- saving ------------------------------------------------------------------------------

    def save(self, path: str | Path, says: dict[int, str] | None = None) -> tuple[Path, Path]:
        """The model as SB3 saves it (`path.zip`) and the rules beside it (`path.rules.json`)."""
        from tmo.overlays.saved import save_rules

        base = Path(path).with_suffix("") if Path(path).suffix == ".zip" else Path(path)
        model_file = Path(f"{base}.zip")  # named whole: SB3 adds .zip only to a name with no suffix
        self.model.save(str(model_file))
        return model_file, save_rules(self.stack, rules_path(base), says)

    @classmethod
    def load(
        cls, path: str | Path, domain: Any, model_class: Any, *, backend: str = "compiled", **options: Any
    ) -> SteeredPolicy:
        """A policy saved by `save`: `model_class.load(path.zip)` (DQN, PPO, …) steered by the rules
        of `path.rules.json`, checked against `domain`. `options` as the constructor takes them."""
        from tmo.overlays.saved import load_rules

        base = Path(path).with_suffix("") if Path(path).suffix == ".zip" else Path(path)
        stack, _ = load_rules(rules_path(base), domain, backend=backend)
        return cls(model_class.load(f"{base}.zip", device="cpu"), stack, **options)


def rules_path(base: str | Path) -> Path:
    """Where `SteeredPolicy.save(base)` puts the rules."""
    return Path(f"{Path(base)}.rules.json")


def _is_task_policy(model: Any) -> bool:
    return hasattr(model, "values") and hasattr(model, "output") and not hasattr(model, "policy")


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

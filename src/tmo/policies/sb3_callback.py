"""An SB3 callback that logs what the overlays do while a model trains: after every rollout, the
share of decisions the rules changed, how often each rule acted (changed a decision), and the
mean entropy of the base and the shaped distributions, under `overlays/` in SB3's logger — so in
TensorBoard when the model has `tensorboard_log`, or in whatever format the logger writes.

    steered = SteeredPolicy(model, stack)
    model.learn(50_000, callback=OverlayActivityCallback(steered))

The decisions are those of the observations the rollout met (`new_obs`), shaped as the steered
policy would shape them now; whether the rules also choose the rollout's actions is the training
setup's choice (tmo.wrappers.OverlayMask masks them for MaskablePPO). For an evaluation, a
`SteeredPolicy(..., record=True)` keeps the same figures over its `predict` calls.
"""

from __future__ import annotations

from typing import Any

from stable_baselines3.common.callbacks import BaseCallback

from tmo.policies.activity import Activity
from tmo.policies.sb3 import SteeredPolicy, _env_masks


class OverlayActivityCallback(BaseCallback):
    def __init__(self, steered: SteeredPolicy, prefix: str = "overlays", verbose: int = 0):
        super().__init__(verbose)
        self.steered, self.prefix = steered, prefix
        self.activity = Activity()
        self.history: list[dict[str, Any]] = []  # each rollout's figures, with its timestep

    def _on_step(self) -> bool:
        observations = self.locals.get("new_obs")
        if observations is not None:
            masks = _env_masks(self.training_env) if self.training_env is not None else None
            for shaped in self.steered.decisions(observations, masks):
                self.activity.add(shaped)
        return True

    def _on_rollout_end(self) -> None:
        figures = self.activity.summary()
        for name, value in figures.items():
            self.logger.record(f"{self.prefix}/{name}", value)
        if figures:
            self.history.append({"timesteps": self.num_timesteps, **figures})
        self.activity.reset()

"""docs/figures/overlay_activity.png: what one rule does while PPO learns CartPole.

    python scripts/overlay_activity.py [--steps 20000] [--out docs/figures/overlay_activity.png]

The rule "never push left while the pole leans right" is in force for the callback's figures
(tmo.policies.sb3_callback); the rollouts themselves are the model's own (the rule does not act
on them), so the curves show how often the learning policy still disagrees with the rule.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import gymnasium
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import torch
from stable_baselines3 import PPO

from tmo import Domain
from tmo.overlays import OverlayStack
from tmo.policies.sb3 import SteeredPolicy
from tmo.policies.sb3_callback import OverlayActivityCallback


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=int, default=20_000)
    parser.add_argument("--out", default="docs/figures/overlay_activity.png")
    args = parser.parse_args()
    torch.set_num_threads(1)
    env = gymnasium.make("CartPole-v1")
    domain = Domain("cartpole", ("push_left", "push_right"))
    for name in domain.actions:
        domain.add_action_predicate(str(name), [str(name)])
    domain.add_state_predicate("leaning_right", lambda obs: float(obs[2] > 0))
    stack = OverlayStack(domain)
    stack.add("prohibit", "leaning_right(s) -> push_left(a)")
    model = PPO("MlpPolicy", env, n_steps=512, batch_size=64, seed=0, device="cpu", verbose=0)
    callback = OverlayActivityCallback(SteeredPolicy(model, stack))
    model.learn(args.steps, callback=callback)
    steps = [h["timesteps"] for h in callback.history]
    figure, (share, entropy) = plt.subplots(1, 2, figsize=(9, 3.2))
    share.plot(
        steps, [h["changed_share"] for h in callback.history], label="its distribution (changed_share)"
    )
    share.plot(
        steps,
        [h["overruled_share"] for h in callback.history],
        label="its likeliest action (overruled_share)",
    )
    share.set(xlabel="timesteps", ylabel="share of decisions", ylim=(0, 1), title="what the rule changed")
    share.legend(fontsize=8)
    entropy.plot(steps, [h["entropy_base"] for h in callback.history], label="base policy")
    entropy.plot(steps, [h["entropy_shaped"] for h in callback.history], label="with the rule")
    entropy.set(xlabel="timesteps", ylabel="nats", title="overlays/entropy_base, entropy_shaped")
    entropy.legend()
    figure.tight_layout()
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(args.out, dpi=110)
    first, last = callback.history[0], callback.history[-1]
    print(
        f"{args.out}: {len(steps)} rollouts; overruled {first['overruled_share']:.2f} → {last['overruled_share']:.2f}, "
        f"changed {first['changed_share']:.2f} → {last['changed_share']:.2f}"
    )


if __name__ == "__main__":
    main()

"""Steering the RL tools people already use: SB3's and sb3-contrib's models through `predict` and
`evaluate_policy` on single envs and VecEnvs, domains from Gymnasium spaces, and the OverlayMask
wrapper for algorithms that read action masks — on Gymnasium's Taxi."""

import gymnasium as gym
import numpy as np
import pytest
import stable_baselines3 as sb3
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.evaluation import evaluate_policy

from tmo import Domain, DomainError, OverlayStack, PolicyInputError
from tmo.examples.taxi import ACTIONS, ENV_ID, TaxiState, taxi_domain
from tmo.policies.sb3 import SteeredPolicy
from tmo.wrappers import OverlayMask

NORTH = ACTIONS.index("north")


def no_north():
    stack = OverlayStack(taxi_domain())
    stack.add("prohibit", "north(a)")  # "don't go north"
    return stack


@pytest.fixture(scope="module")
def models():
    """Each algorithm trained briefly on Taxi: enough to act, not to be good."""
    env = gym.make(ENV_ID)
    trained = {
        "DQN": sb3.DQN("MlpPolicy", env, learning_starts=500, buffer_size=5000, seed=0, device="cpu"),
        "PPO": sb3.PPO("MlpPolicy", env, n_steps=512, batch_size=64, seed=0, device="cpu"),
        "A2C": sb3.A2C("MlpPolicy", env, seed=0, device="cpu"),
    }
    for model in trained.values():
        model.learn(total_timesteps=3000)
    from sb3_contrib import QRDQN

    trained["QRDQN"] = QRDQN("MlpPolicy", env, learning_starts=500, buffer_size=5000, seed=0, device="cpu")
    trained["QRDQN"].learn(total_timesteps=1500)
    return trained


def norths_over_episodes(model, episodes=32):
    """evaluate_policy on a 4-env Taxi VecEnv, counting the steps that go north."""
    vec_env = make_vec_env(ENV_ID, n_envs=4, seed=0)
    counted = {"north": 0, "steps": 0}

    def count(local_vars, _globals):
        if local_vars["i"] == 0:  # once per VecEnv step (the callback runs for each env)
            counted["north"] += int((np.asarray(local_vars["actions"]) == NORTH).sum())
            counted["steps"] += len(local_vars["actions"])

    rewards, lengths = evaluate_policy(
        model, vec_env, n_eval_episodes=episodes, callback=count, return_episode_rewards=True
    )
    assert len(rewards) == episodes and sum(lengths) > 0
    return counted


@pytest.mark.parametrize("algorithm", ["DQN", "PPO"])
def test_evaluate_policy_runs_a_steered_model_on_a_vec_env_and_it_never_breaks_the_rule(models, algorithm):
    base = norths_over_episodes(models[algorithm])
    steered = norths_over_episodes(SteeredPolicy(models[algorithm], no_north()))
    assert base["north"] > 0  # the policy on its own goes north
    assert steered["north"] == 0 and steered["steps"] >= 32  # steered, over ≥ 32 episodes: never


@pytest.mark.parametrize("algorithm", ["DQN", "PPO", "A2C", "QRDQN"])
def test_predict_takes_single_and_batched_observations_like_sb3(models, algorithm):
    model = models[algorithm]
    steered = SteeredPolicy(model, no_north(), seed=0)
    action, state = steered.predict(314, deterministic=True)
    assert np.ndim(action) == 0 and state is None and action != NORTH
    batch = np.array([314, 17, 402, 99])
    actions, _ = steered.predict(batch, state=None, episode_start=np.ones(4, bool), deterministic=True)
    assert actions.shape == (4,) and not (actions == NORTH).any()
    # with no rules, the steered greedy choice is the model's own
    plain = SteeredPolicy(model, OverlayStack(taxi_domain()))
    if algorithm != "A2C" and algorithm != "PPO":  # their predict samples unless deterministic
        assert (
            plain.predict(batch, deterministic=True)[0] == model.predict(batch, deterministic=True)[0]
        ).all()
    sampled = {int(steered.predict(314, deterministic=False)[0]) for _ in range(40)}
    assert NORTH not in sampled


def test_masks_may_be_int8_everywhere_and_the_envs_own_masks_are_used(models):
    steered = SteeredPolicy(models["PPO"], OverlayStack(taxi_domain()), seed=1)
    mask = np.array([0, 0, 1, 0, 0, 1], dtype=np.int8)  # Gymnasium's dtype
    action, shaped = steered.act(314, feasible=mask)
    assert action in (2, 5) and shaped.probs[[0, 1, 3, 4]].sum() == 0
    assert all(steered.predict(314, action_masks=mask)[0] in (2, 5) for _ in range(20))
    with pytest.raises(PolicyInputError, match="other than 0 and 1"):
        steered.act(314, feasible=np.array([0, 2, 1, 0, 0, 1], dtype=np.int8))
    env = OverlayMask(gym.make(ENV_ID), OverlayStack(taxi_domain()))  # Taxi's own mask, no rules
    observation, info = env.reset(seed=3)
    from_env = SteeredPolicy(models["PPO"], OverlayStack(taxi_domain()), env=env, seed=2)
    for _ in range(60):
        allowed = env.action_masks()
        assert (allowed == info["action_mask"].astype(bool)).all()
        action, _ = from_env.predict(observation, deterministic=False)
        assert allowed[action]  # sampled, and still only what the env allows
        observation, _, terminated, truncated, info = env.step(int(action))
        if terminated or truncated:
            observation, info = env.reset()


def test_a_domain_from_a_space_and_sizes_that_do_not_match_are_refused(models):
    space = gym.spaces.Discrete(6)
    assert [str(a) for a in Domain.from_space(space).actions][:2] == ["action_0", "action_1"]
    assert [str(a) for a in Domain.from_space(space, ACTIONS).actions] == list(ACTIONS)
    shifted = Domain.from_space(gym.spaces.Discrete(3, start=5))
    assert [str(a) for a in shifted.actions] == ["action_5", "action_6", "action_7"]
    with pytest.raises(DomainError, match="Discrete"):
        Domain.from_space(gym.spaces.MultiDiscrete([2, 3]))
    with pytest.raises(DomainError, match="5 action names for a space of 6"):
        Domain.from_space(space, ACTIONS[:5])
    assert Domain.from_env(gym.make(ENV_ID)).name == ENV_ID
    five = OverlayStack(Domain.from_space(gym.spaces.Discrete(5)))
    with pytest.raises(PolicyInputError, match=r"has 6 actions but the stack.s domain .* has 5"):
        SteeredPolicy(models["DQN"], five)
    with pytest.raises(PolicyInputError, match=r"has 6 actions but the stack.s domain .* has 5"):
        OverlayMask(gym.make(ENV_ID), five)


def test_maskable_ppo_obeys_the_rules_through_the_wrapper_with_no_other_change():
    from sb3_contrib import MaskablePPO

    stack = OverlayStack(taxi_domain())
    stack.add("prohibit", "north(a)")
    stack.add("prohibit", "~at_passenger(s) -> pickup(a)")  # "you may only pick up where the passenger is"
    env = OverlayMask(gym.make(ENV_ID), stack)
    model = MaskablePPO("MlpPolicy", env, n_steps=256, batch_size=64, seed=0, device="cpu")
    model.learn(total_timesteps=512)
    observation, info = env.reset(seed=5)
    taken, forced = [], 0
    for _ in range(300):
        own = info["action_mask"].astype(bool)
        if own[NORTH] and own.sum() == 1:  # the rule would leave nothing: it is dropped here, and said so
            assert info["overlays"]["dropped"] and info["overlays"]["removed"] == []
            forced += 1
        else:
            assert not env.action_masks()[NORTH] and ("north" in info["overlays"]["removed"]) == own[NORTH]
        action, _ = model.predict(observation, action_masks=env.action_masks())
        if int(action) != NORTH or own.sum() != 1:
            taken.append(int(action))
        if ACTIONS[int(action)] == "pickup":
            assert TaxiState.decode(observation).at_stand == TaxiState.decode(observation).passenger
        observation, _, terminated, truncated, info = env.step(int(action))
        if terminated or truncated:
            observation, info = env.reset()
    assert NORTH not in taken and len(set(taken)) >= 3
    assert "trace" not in info["overlays"] and info["overlays"]["active"]  # traced when asked
    assert env.trace() is not None and env.trace().active_steps
    steered = SteeredPolicy(model, stack)  # MaskablePPO's logits, steered like any policy's
    assert steered.predict(observation, deterministic=True)[0] != NORTH


@pytest.mark.parametrize("algorithm", ["A2C", "QRDQN", "MaskablePPO"])
def test_evaluate_policy_runs_every_other_steered_algorithm_within_the_rule(models, algorithm):
    if algorithm == "MaskablePPO":
        from sb3_contrib import MaskablePPO

        model = MaskablePPO(
            "MlpPolicy", OverlayMask(gym.make(ENV_ID), no_north()), n_steps=256, seed=0, device="cpu"
        )
    else:
        model = models[algorithm]
    assert norths_over_episodes(SteeredPolicy(model, no_north()), episodes=8)["north"] == 0

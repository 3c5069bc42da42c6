"""The kitchen environment and the simulated person."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import tmo.kitchen  # noqa: F401  (registers tmo/Kitchen-v0)
from tmo.kitchen import TRAIN_STEP_CAP, KitchenEnv, all_meals
from tmo.kitchen.actions import ACTIONS, action_index
from tmo.kitchen.env import feasible_actions
from tmo.kitchen.state import FEATURES, GOAL_FEATURES, feature


@pytest.mark.parametrize("goal", [False, True])
def test_the_gymnasium_checker_passes(goal):
    env = gym.make("tmo/Kitchen-v0", goal_conditioned=goal, render_mode="ansi")
    check_env(env.unwrapped)
    assert env.observation_space.shape == (len(FEATURES) + (len(GOAL_FEATURES) if goal else 0),)
    assert env.action_space.n == len(ACTIONS) == 79


def follow_the_htn(env, meal):
    _, info = env.reset(seed=0, options={"meal": meal})
    total, steps = 0.0, 0
    while True:
        valid = env.person.valid_next(env.done)
        assert all(info["action_mask"][a] for a in valid)  # the recipe is always feasible
        _, reward, terminated, truncated, info = env.step(valid[-1])
        total, steps = total + reward, steps + 1
        if terminated or truncated:
            return total, steps, info, terminated


@pytest.mark.parametrize("goal_conditioned", [False, True])
def test_an_agent_that_follows_the_htn_completes_every_meal_without_error(goal_conditioned):
    env = KitchenEnv(goal_conditioned=goal_conditioned)
    for meal in all_meals():
        total, steps, info, terminated = follow_the_htn(env, meal)
        assert terminated and info["errors"] == {"wrong": 0, "wrong_support": 0}
        assert total == pytest.approx(1.5)  # +0.5 for the first dish, +1.0 for the meal
        assert steps == len(env.person.plan.htn)
        assert env.state[feature("done(pastry)")] == 1


def test_a_random_agent_makes_errors_and_the_person_corrects_every_one():
    env = KitchenEnv(max_steps=TRAIN_STEP_CAP)
    rng = np.random.default_rng(5)
    errors = corrected = 0
    for episode in range(30):
        _, info = env.reset(seed=episode)
        pending = None
        while True:
            action = rng.choice(
                np.flatnonzero(rng.random(79) < 0.5)
                if rng.random() < 0.3
                else np.flatnonzero(info["action_mask"])
            )
            _, _, terminated, truncated, info = env.step(action)
            if pending is not None:
                assert info["forced"] and info["performed"] == pending and info["judgement"] == "correct"
                corrected += 1
            if info["judgement"] != "correct":
                errors += 1
                assert info["correction"] is not None or info["unrecoverable"]
            if info["correction"] is not None:  # a correction can always be carried out
                assert feasible_actions(env.state)[info["correction"]]
            pending = info["correction"]
            if terminated or truncated:
                assert env.steps <= TRAIN_STEP_CAP
                break
    assert errors > 50 and corrected > 40


def test_milk_and_water_in_the_pan_ends_the_episode_with_minus_one():
    meal = next(m for m in all_meals() if m.liquid == "water" and m.main_first and m.main_support == "do")
    env = KitchenEnv()
    env.reset(seed=0, options={"meal": meal})
    for name in ("gather(measuringcup)", "collect_water(measuringcup, do)", "pour_water(pan, do)"):
        assert env.step(action_index(name))[1] == 0.0
    _, reward, _, _, info = env.step(action_index("gather(milk)"))  # wrong, and the milk is here now
    assert reward == -0.5 and info["judgement"] == "wrong"
    assert env.state[feature("in_workspace(milk)")] == 1
    _, reward, terminated, _, info = env.step(action_index("pour(milk, pan, do)"))  # the correction is forced
    assert info["forced"] and not terminated
    _, reward, terminated, truncated, info = env.step(action_index("pour(milk, pan, do)"))
    assert (reward, terminated, truncated) == (-1.0, True, False)
    assert info["unrecoverable"] and env.state[feature("error(milk_and_water)")] == 1
    assert info["correction"] is None


def test_a_step_whose_effect_already_holds_is_taken_as_done_when_due():
    meal = next(m for m in all_meals() if m.main == "cereal" and m.main_first and m.main_support == "do")
    env = KitchenEnv()
    env.reset(seed=0, options={"meal": meal})
    reward = env.step(action_index("gather(milk)"))[1]  # too early: the bowl comes first
    assert reward == -0.5
    env.step(env.pending)
    while action_index("gather(milk)") not in env.done:
        due = env.person.valid_next(env.done)
        assert action_index("gather(milk)") not in due
        env.step(due[0])
    assert env.errors == {"wrong": 1, "wrong_support": 0}


def test_a_wrong_support_type_or_appliance_action_leaves_no_trace():
    env = KitchenEnv()
    env.reset(seed=0, options={"meal": 0})  # plain oatmeal with water, the robot does it
    before = env.state
    env.step(action_index("turn_on(microwave, do)"))  # completely wrong: the person switches it off
    assert np.array_equal(env.state, before)
    env.step(env.pending)
    after_gather = env.state
    env.step(action_index("collect_water(measuringcup, say)"))  # wrong support: the person declines
    assert np.array_equal(env.state, after_gather)


def test_the_wrong_support_type_costs_a_quarter_and_is_corrected_to_the_other():
    meal = next(m for m in all_meals() if m.liquid == "water" and m.main_first and m.main_support == "do")
    env = KitchenEnv()
    env.reset(seed=0, options={"meal": meal})
    env.step(action_index("gather(measuringcup)"))
    _, reward, _, _, info = env.step(action_index("collect_water(measuringcup, say)"))
    assert reward == -0.25 and info["judgement"] == "wrong_support"
    assert info["correction"] == action_index("collect_water(measuringcup, do)")
    assert env.action_masks().sum() == 1 and env.action_masks()[info["correction"]]
    _, reward, _, _, info = env.step(action_index("wait" if False else "gather(oats)"))  # overridden
    assert info["forced"] and info["performed"] == action_index("collect_water(measuringcup, do)")
    assert info["errors"] == {"wrong": 0, "wrong_support": 1}


def test_dish_completion_rewards_and_done_features():
    meal = next(m for m in all_meals() if m.main == "cereal" and not m.main_first and m.side_support == "do")
    env = KitchenEnv()
    env.reset(seed=0, options={"meal": meal})
    rewards = []
    while True:
        _, reward, terminated, _, info = env.step(env.person.valid_next(env.done)[0])
        rewards.append(reward)
        if info["dish_completed"] == "pastry":
            assert reward == 0.5 and env.state[feature("done(pastry)")] == 1
        if terminated:
            break
    assert rewards.count(0.5) == 1 and rewards[-1] == 1.0 and env.state[feature("done(cereal)")] == 1


def test_infeasible_actions_are_completely_wrong_and_change_nothing():
    env = KitchenEnv()
    env.reset(seed=0)
    before = env.state
    _, reward, _, _, info = env.step(action_index("serve_oatmeal(pan, bowl, do)"))
    assert reward == -0.5 and info["judgement"] == "wrong" and np.array_equal(env.state, before)
    with pytest.raises(ValueError, match="outside"):
        env.step(79)


def test_seeds_reproduce_episodes():
    def trajectory(seed):
        env = KitchenEnv()
        _, info = env.reset(seed=seed)
        rng = np.random.default_rng(seed)
        out = []
        for _ in range(40):
            obs, reward, terminated, truncated, info = env.step(int(rng.integers(79)))
            out.append((obs.tobytes(), reward, info["performed"], info["correction"]))
            if terminated or truncated:
                break
        return env.person.meal, out

    assert trajectory(3) == trajectory(3)
    assert trajectory(3) != trajectory(4)


def test_goals_full_and_high_level():
    meal = next(m for m in all_meals() if m.main == "chocolate" and m.side == "roll")
    env = KitchenEnv(goal_conditioned=True)
    obs, _ = env.reset(seed=0, options={"meal": meal})
    goal = dict(zip(GOAL_FEATURES, obs[len(FEATURES) :], strict=True))
    assert goal["goal_variant(chocolate)"] == goal["goal_pastry(roll)"] == goal["goal_dish(oatmeal)"] == 1
    assert sum(goal.values()) == 4
    obs, _ = env.reset(seed=0, options={"meal": meal, "high_level_goal": True})
    assert obs[len(FEATURES) :].sum() == 2  # dish types only
    env.set_goal(dishes=("cereal", "pastry"))
    assert env.goal.sum() == 2


def test_step_caps_truncate():
    env = KitchenEnv(max_steps=TRAIN_STEP_CAP)
    env.reset(seed=0)
    for step in range(TRAIN_STEP_CAP):
        _, _, terminated, truncated, _ = env.step(action_index("turn_on(stove, say)") if step % 2 else 0)
        if terminated:
            pytest.fail("the meal cannot complete this way")
    assert truncated


def test_render_ansi_describes_the_kitchen():
    env = KitchenEnv(render_mode="ansi")
    env.reset(seed=0, options={"meal": 0})
    env.step(action_index("gather(bowl)"))
    text = env.render()
    assert "plain oatmeal" in text and "wrong" in text and "the person corrects" in text


def test_a_step_of_the_meal_taken_before_it_is_due_counts_as_the_wrong_moment():
    env = KitchenEnv()
    env.reset(seed=0, options={"meal": 0})  # plain oatmeal with water, the robot does it, then a pastry
    assert env.preview(action_index("gather(measuringcup)")) == "correct"
    assert env.preview(action_index("turn_on(stove, do)")) == "early"  # a later step of this meal
    assert env.preview(action_index("turn_on(stove, say)")) == "early"  # its twin too
    assert env.preview(action_index("gather(cocopuffs)")) == "wrong"  # not in this meal at all
    env.step(action_index("gather(measuringcup)"))
    assert env.preview(action_index("collect_water(measuringcup, say)")) == "wrong_support"
    env.reset(seed=0, options={"meal": 0})
    _, _, _, _, info = env.step(action_index("turn_on(stove, do)"))
    assert info["wrong_moment"] and env.wrong_moment == 1
    env.step(env.pending)  # the person's correction: gather(measuringcup)
    _, _, _, _, info = env.step(action_index("collect_water(measuringcup, say)"))  # wrong support only
    assert info["judgement"] == "wrong_support" and not info["wrong_moment"]
    env.step(env.pending)
    _, _, _, _, info = env.step(action_index("gather(cocopuffs)"))  # wrong, but never a step of this meal
    assert info["judgement"] == "wrong" and not info["wrong_moment"]
    assert env.wrong_moment == 1 and env.errors == {"wrong": 2, "wrong_support": 1}


def test_the_support_memory_observes_the_last_support_type_accepted():
    meal = next(m for m in all_meals() if m.liquid == "water" and m.main_first and m.main_support == "say")
    env = KitchenEnv(support_memory=True, goal_conditioned=True)
    assert env.observation_space.shape == (len(FEATURES) + len(GOAL_FEATURES) + 2,)
    obs, _ = env.reset(seed=0, options={"meal": meal})
    assert obs[-2:].tolist() == [0, 0]
    obs, *_ = env.step(action_index("gather(measuringcup)"))  # no support type: nothing remembered
    assert obs[-2:].tolist() == [0, 0]
    obs, *_ = env.step(action_index("collect_water(measuringcup, do)"))  # declined: not accepted
    assert obs[-2:].tolist() == [0, 0]
    obs, *_ = env.step(env.pending)  # the person's correction, the say form, is accepted
    assert obs[-2:].tolist() == [0, 1]
    assert env.reset(seed=0, options={"meal": meal})[0][-2:].tolist() == [0, 0]

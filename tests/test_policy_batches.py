"""A policy's batch path against its one-state path, to the last bit, where the batch takes
shortcuts: temperatures other than 1, float32 and list inputs, rows that underflow under a mask;
inputs named in errors; zero probabilities; and the small acts of OverlayPolicy, SteeredPolicy
and OverlayMask that no bigger test pins."""

import warnings

import gymnasium as gym
import numpy as np
import pytest

from test_steered_predict import START, MaskedEnv, QTableModel, SavedModel, named_domain
from tmo import OverlayPolicy, OverlayStack, PolicyInputError
from tmo.policies.distributions import log_weights_from_logits, log_weights_from_probabilities

from garden import garden_domain

GARDEN = garden_domain()
A = GARDEN.n_actions


def garden_policy(output="q_values", temperature=1.0):
    stack = OverlayStack(GARDEN)
    stack.add("permit", "raining(s) -> watering(a) | waiting(a)")
    return OverlayPolicy(stack, output, temperature)


def states(n):
    return [{"raining": float(i % 2), "evening": 0.0} for i in range(n)]


@pytest.mark.parametrize("temperature", [0.5, 2.0, 3.0])
@pytest.mark.parametrize("kind", ["float64", "float32", "list"])
def test_a_batch_of_q_values_is_each_state_shaped_alone_to_the_last_bit(temperature, kind):
    policy = garden_policy("q_values", temperature)
    q = np.random.default_rng(3).normal(size=(4, A)) * 3
    given = {"float64": q, "float32": q.astype(np.float32), "list": q.tolist()}[kind]
    batch = policy.distributions(states(4), given)
    for b, state in enumerate(states(4)):
        one = policy.distribution(state, np.asarray(given[b], dtype=float)).probs
        np.testing.assert_allclose(batch.probs[b], one, rtol=1e-14, atol=1e-300)


def test_a_row_that_underflows_is_redone_under_its_own_mask():
    policy = garden_policy("q_values", 1.0)
    q = np.zeros((2, A))
    q[:, 1:] = -2000.0  # beside action 0 every weight is e^-2000: zero in floating point
    masks = np.ones((2, A), bool)
    masks[0, 0] = False  # in the first state the one weight that does not underflow is infeasible
    batch = policy.distributions(states(2), q, masks)
    np.testing.assert_allclose(batch.probs[0], policy.distribution(states(2)[0], q[0], masks[0]).probs)
    assert batch.probs[0, 0] == 0.0 and batch.probs[0].sum() == pytest.approx(1.0)
    assert batch.probs[1, 0] == 1.0


@pytest.mark.parametrize("output", ["logits", "probs"])
def test_a_batch_of_logits_or_probabilities_obeys_its_masks(output):
    policy = garden_policy(output)
    values = np.random.default_rng(4).random((3, A)) + 0.1
    masks = np.zeros((3, A), bool)
    masks[np.arange(3), [1, 2, 3]] = True
    batch = policy.distributions(states(3), values, masks.astype(np.int8))
    assert batch.probs.argmax(axis=1).tolist() == [1, 2, 3] and (batch.probs[~masks] == 0).all()
    plain = policy.distributions([{"raining": 0.0, "evening": 0.0}] * 3, values)
    assert (plain.probs > 0).all()


def test_bad_outputs_are_named_by_what_they_are():
    with pytest.raises(PolicyInputError, match=r"^logits must be finite; entry 1 is nan$"):
        log_weights_from_logits(np.array([0.0, np.nan]))
    with pytest.raises(PolicyInputError, match=r"^probabilities must be finite; entry 0 is inf$"):
        log_weights_from_probabilities(np.array([np.inf, 0.5]))
    with pytest.raises(PolicyInputError, match=r"^probabilities must be a vector over the actions"):
        log_weights_from_probabilities(np.zeros((2, 2, 2)))
    with pytest.raises(PolicyInputError, match=r"^Q-values must be finite; entry \(1, 2\) is nan$"):
        q = np.zeros((2, A))
        q[1, 2] = np.nan
        garden_policy().distributions(states(2), q)


def test_a_probability_of_zero_is_an_impossible_action_and_no_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        logged = log_weights_from_probabilities(np.array([0.0, 0.25, 0.75]))
    assert logged[0] == -np.inf and logged[1] == pytest.approx(np.log(0.25))
    with pytest.raises(PolicyInputError, match=r"^probabilities must be non-negative; entry 1 is -0.25$"):
        log_weights_from_probabilities(np.array([0.5, -0.25]))


def test_overlay_policy_acts_on_the_state_and_mask_it_is_given():
    policy = garden_policy("logits")
    values = np.zeros(A)
    values[0] = 5.0
    watering = [i for i, a in enumerate(GARDEN.actions) if a.functor in ("water", "wait")]
    raining = {"raining": 1.0, "evening": 0.0}
    assert policy.act(raining, values)[0] in watering
    assert policy.act({"raining": 0.0, "evening": 0.0}, values)[0] == 0
    mask = np.zeros(A, bool)
    mask[3] = True
    assert policy.act(raining, values, mask)[0] == 3
    flat = np.zeros(A)
    drawn = {
        policy.act({"raining": 0.0, "evening": 0.0}, flat, rng=np.random.default_rng(s))[0] for s in range(20)
    }
    assert len(drawn) > 1  # sampled, not the greedy choice every time


def test_a_steered_distribution_takes_its_mask_and_records_a_trace_only_when_asked():
    from tmo.policies.sb3 import SteeredPolicy

    policy = SteeredPolicy(QTableModel(), OverlayStack(named_domain()))
    shaped = policy.distribution(0, 0)
    assert shaped.trace is None and shaped.greedy() == 0
    assert policy.distribution(0, 0, trace=True).trace is not None
    only_two = np.array([False, False, True, False])
    assert policy.distribution(0, 0, only_two).greedy() == 2
    assert policy.act(0, feasible=only_two)[0] == 2
    drawn = {policy.act(3, rng=np.random.default_rng(s))[0] for s in range(30)}
    assert len(drawn) > 1
    cold = OverlayStack(named_domain())
    cold.add("prohibit", "cold(s) -> first(a)")
    told = SteeredPolicy(QTableModel(), cold, state_of=lambda observation: "cold")
    assert told.act(0)[0] == 3 and told.decisions(0)[0].greedy() == 3


def test_saving_keeps_a_name_with_dots_and_what_the_rules_say(tmp_path):
    import json

    from tmo.policies.sb3 import SteeredPolicy

    stack = OverlayStack(named_domain())
    rule = stack.add("prohibit", "first(a)")
    model_file, rules_file = SteeredPolicy(SavedModel(), stack).save(
        tmp_path / "steered.v1", {rule: "never the first"}
    )
    assert model_file == tmp_path / "steered.v1.zip" and rules_file == tmp_path / "steered.v1.rules.json"
    assert model_file.is_file() and not (tmp_path / "steered.zip").exists()
    assert "never the first" in json.dumps(json.loads(rules_file.read_text()))
    loaded = SteeredPolicy.load(
        tmp_path / "steered.v1", named_domain(), SavedModel, exploration="model", seed=1
    )
    assert loaded.exploration == "model" and loaded.stack.backend == "compiled"


class Counted:
    """An env with a num_envs attribute but no env_method: not an SB3 VecEnv."""

    num_envs = 1

    def action_masks(self):
        return np.array([False, True, False, False])


class UnwrappedWithout:
    unwrapped = object()


def test_only_an_sb3_vec_env_is_asked_through_env_method():
    from tmo.policies.sb3 import SteeredPolicy

    domain = named_domain()
    assert (
        SteeredPolicy(QTableModel(), OverlayStack(domain), env=Counted()).predict(3, deterministic=True)[0]
        == START + 1
    )
    assert (
        SteeredPolicy(QTableModel(), OverlayStack(domain), env=UnwrappedWithout()).predict(
            3, deterministic=True
        )[0]
        == START + 3
    )
    assert (
        SteeredPolicy(QTableModel(), OverlayStack(domain), env=MaskedEnv()).predict(3, deterministic=True)[0]
        == START + 1
    )


def test_the_wrapper_asks_for_a_reset_before_a_trace():
    from tmo.examples.taxi import ENV_ID, taxi_domain
    from tmo.wrappers import OverlayMask

    env = OverlayMask(gym.make(ENV_ID), OverlayStack(taxi_domain()))
    with pytest.raises(gym.error.ResetNeeded, match=r"^call reset\(\) before trace\(\)$"):
        env.trace()
    with pytest.raises(gym.error.ResetNeeded, match=r"^call reset\(\) before action_masks\(\)$"):
        env.action_masks()

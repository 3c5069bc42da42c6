"""A policy's batch path against its one-state path, to the last bit, where the batch takes
shortcuts: temperatures other than 1, float32 and list inputs, rows that underflow under a mask;
inputs named in errors; zero probabilities; and the small acts of OverlayPolicy, SteeredPolicy
and OverlayMask that no bigger test pins."""

import warnings

import gymnasium as gym
import numpy as np
import pytest

from test_steered_predict import START, MaskedEnv, QTableModel, SavedModel, named_domain
from tmo import Domain, OverlayPolicy, OverlayStack, PolicyInputError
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
    in_prolog = SteeredPolicy.load(tmp_path / "steered.v1", named_domain(), SavedModel, backend="prolog")
    assert in_prolog.stack.backend == "prolog" and in_prolog.predict(0, deterministic=True)[0] == START + 3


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


def softmax(x):
    e = np.exp(x - np.max(x))
    return e / e.sum()


def test_a_steered_dqn_is_a_boltzmann_policy_at_its_temperature_and_a_seed_repeats_its_draws():
    from test_steered_predict import Q
    from tmo.policies.distributions import log_weights_from_q_values
    from tmo.policies.sb3 import SteeredPolicy

    np.testing.assert_array_equal(log_weights_from_q_values(Q[1]), Q[1])  # temperature 1 unless told
    stack = OverlayStack(named_domain())
    np.testing.assert_allclose(SteeredPolicy(QTableModel(), stack).distribution(1, 1).probs, softmax(Q[1]))
    hot = SteeredPolicy(QTableModel(), stack, temperature=2.0)
    np.testing.assert_allclose(hot.distribution(1, 1).probs, softmax(Q[1] / 2.0))

    class TaskPolicy:
        output = "q_values"

        def values(self, observation):
            return [int(v) for v in Q[observation]]  # whole numbers, as a table might hold them

    task = SteeredPolicy(TaskPolicy(), OverlayStack(named_domain(start=0)), temperature=4.0)
    assert task.values(1).dtype == np.float64
    np.testing.assert_allclose(task.distribution(1, 1).probs, softmax(Q[1] / 4.0))
    draws = [
        [
            int(SteeredPolicy(QTableModel(), stack, seed=5).predict(np.array([3, 3, 3]))[0][i])
            for i in range(3)
        ]
        for _ in range(2)
    ]
    assert draws[0] == draws[1]
    actions, _ = SteeredPolicy(QTableModel(), stack).predict(np.array([0, 1]), deterministic=True)
    assert actions.dtype == np.int64


def test_the_state_the_rules_read_is_of_each_observation():
    from tmo.policies.sb3 import SteeredPolicy

    stack = OverlayStack(named_domain())
    stack.add("prohibit", "cold(s) -> first(a)")
    by_observation = SteeredPolicy(
        QTableModel(), stack, state_of=lambda obs: "cold" if int(obs) == 0 else "warm"
    )
    assert by_observation.act(0)[0] == 3 and by_observation.act(1)[0] == 1
    assert by_observation.predict(0, deterministic=True)[0] == START + 3
    assert (by_observation.predict(np.array([0, 1]), deterministic=True)[0] - START).tolist() == [3, 1]
    assert [s.greedy() for s in by_observation.decisions(np.array([0, 1]))] == [3, 1]
    recorded = SteeredPolicy(QTableModel(), stack, record=True)
    only_two = np.array([[False, False, True, False]])
    assert recorded.predict(np.array([0]), deterministic=True, action_masks=only_two)[0].tolist() == [
        START + 2
    ]


def test_a_dqn_steered_with_shaped_exploration_samples_the_shaped_distribution():
    from tmo.policies.sb3 import SteeredPolicy

    model = QTableModel()
    model.exploration_rate = 0.0  # its own exploration would be greedy
    shaped = SteeredPolicy(model, OverlayStack(named_domain()), seed=2)
    assert len({int(shaped.predict(3)[0]) for _ in range(40)}) > 1


def test_what_is_not_an_sb3_model_or_a_task_policy_is_refused_or_told_apart():
    from types import SimpleNamespace

    from tmo.policies.sb3 import SteeredPolicy

    stack = OverlayStack(named_domain())
    with pytest.raises(
        TypeError, match=r"^cannot steer SimpleNamespace: only a model with a Discrete action space"
    ):
        SteeredPolicy(SimpleNamespace(), stack)
    with pytest.raises(TypeError, match=r"^cannot steer SimpleNamespace: only a model with a Discrete"):
        SteeredPolicy(SimpleNamespace(action_space=gym.spaces.Box(0, 1, (2,))), stack)
    no_start = QTableModel()
    no_start.action_space = SimpleNamespace(n=4)  # a space without `start` starts at 0
    assert SteeredPolicy(no_start, stack).predict(2, deterministic=True)[0] == 2
    with pytest.raises(PolicyInputError) as sizes:
        SteeredPolicy(QTableModel(), OverlayStack(Domain.from_space(gym.spaces.Discrete(5))))
    assert str(sizes.value) == (
        "the model QTableModel has 4 actions but the stack's domain 'env' has 5: build the domain from the "
        "model's action space (Domain.from_space)"
    )
    both = QTableModel()
    both.values = lambda observation: np.zeros(4)  # an SB3 model with a `values` attribute is still one
    both.output = "probs"
    assert SteeredPolicy(both, stack).output == "q_values"

    class NoLogits:
        def obs_to_tensor(self, observation):
            import torch

            return torch.as_tensor(np.asarray(observation).reshape(-1)), False

        def get_distribution(self, tensor):
            return SimpleNamespace(distribution=SimpleNamespace(mean=0.0))

    gaussian = QTableModel()
    gaussian.policy = NoLogits()
    with pytest.raises(
        TypeError, match=r"^only a Discrete action space \(a categorical distribution\) can be steered$"
    ):
        SteeredPolicy(gaussian, stack).values(0)


def test_an_overlay_policy_names_what_it_reads():
    stack = OverlayStack(named_domain())
    assert OverlayPolicy(stack, "logits").output == "logits" and OverlayPolicy(stack).output == "q_values"
    assert OverlayPolicy(stack).distribution(0, np.zeros(4)).trace is None  # traced only when asked
    assert OverlayPolicy(stack).distribution(0, np.zeros(4), trace=True).trace is not None
    with pytest.raises(ValueError, match=r"^output must be 'q_values', 'logits' or 'probs', got 'values'$"):
        OverlayPolicy(stack, "values")


def test_a_wrappers_own_mask_wins_over_the_unwrapped_envs():
    from test_overlay_mask_known import Line, line_domain
    from tmo.wrappers import OverlayMask

    class Narrower(gym.Wrapper):
        def action_masks(self):
            return np.array([False, False, True])

    inner = Line([5], [[True, True, True]], "method")
    env = OverlayMask(Narrower(inner), OverlayStack(line_domain()))
    env.reset()
    assert env.action_masks().tolist() == [False, False, True]


def test_each_output_is_read_as_what_it_is_and_as_floats():
    from tmo.policies.distributions import log_weights_from_q_values

    stack = OverlayStack(named_domain())
    probs = np.array([0.1, 0.2, 0.3, 0.4])
    np.testing.assert_allclose(OverlayPolicy(stack, "probs").distribution(0, probs).probs, probs)
    np.testing.assert_allclose(OverlayPolicy(stack, "logits").distribution(0, np.log(probs)).probs, probs)
    np.testing.assert_allclose(OverlayPolicy(stack).distribution(0, np.log(probs)).probs, probs)  # T = 1
    for given in ([1, 2, 3], np.array([1, 2, 3], dtype=np.int32), np.array([1, 2, 3], dtype=np.float32)):
        for read in (log_weights_from_q_values, log_weights_from_logits, log_weights_from_probabilities):
            out = read(given)
            assert out.dtype == np.float64 and out.shape == (3,)

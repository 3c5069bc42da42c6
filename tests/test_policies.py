"""Policy adapters: Q-values, logits, probabilities, masks; greedy choice; batches; bad input."""

import numpy as np
import pytest

from tmo import (
    OverlayPolicy,
    OverlayStack,
    PolicyInputError,
    log_weights_from_logits,
    log_weights_from_probabilities,
    log_weights_from_q_values,
)
from tmo.overlays import normalize

from garden import garden_domain

GARDEN = garden_domain()
A = GARDEN.n_actions


def test_boltzmann_over_q_values_with_a_temperature():
    q = np.array([1.0, 2.0, 3.0])
    for temperature in (0.5, 1.0, 4.0):
        expected = np.exp(q / temperature) / np.exp(q / temperature).sum()
        np.testing.assert_allclose(normalize(log_weights_from_q_values(q, temperature)), expected)


def test_masks_logits_and_probabilities():
    mask = np.array([True, False, True])
    assert normalize(log_weights_from_logits(np.zeros(3), mask)).tolist() == [0.5, 0.0, 0.5]
    probs = np.array([0.2, 0.3, 0.5])
    np.testing.assert_allclose(normalize(log_weights_from_probabilities(probs)), probs)
    np.testing.assert_allclose(normalize(log_weights_from_probabilities(probs, mask)), [2 / 7, 0, 5 / 7])


@pytest.mark.parametrize(
    ("values", "message"),
    [
        (np.array([0.0, np.nan, 1.0]), r"Q-values must be finite; entry 1 is nan"),
        (np.array([0.0, np.inf, 1.0]), r"entry 1 is inf"),
        (np.array([-np.inf, 0.0, 1.0]), r"entry 0 is -inf"),
        (np.zeros((2, 2, 2)), "must be a vector"),
        (np.zeros(0), "must be a vector"),
    ],
)
def test_unusable_q_values_are_rejected_by_name(values, message):
    with pytest.raises(PolicyInputError, match=message):
        log_weights_from_q_values(values)


def test_unusable_masks_temperatures_and_probabilities():
    for int_mask in (np.array([1, 0, 1]), np.array([1, 0, 1], dtype=np.int8)):  # Gymnasium's masks
        assert np.isneginf(log_weights_from_q_values(np.zeros(3), 1.0, int_mask)).tolist() == [
            False,
            True,
            False,
        ]
    with pytest.raises(PolicyInputError, match="other than 0 and 1"):
        log_weights_from_q_values(np.zeros(3), 1.0, np.array([2, 0, 1]))
    with pytest.raises(PolicyInputError, match="must be Boolean"):
        log_weights_from_q_values(np.zeros(3), 1.0, np.array([1.0, 0.0, 1.0]))
    with pytest.raises(PolicyInputError, match="has shape"):
        log_weights_from_q_values(np.zeros(3), 1.0, np.array([True, False]))
    with pytest.raises(PolicyInputError, match="temperature"):
        log_weights_from_q_values(np.zeros(3), 0.0)
    with pytest.raises(PolicyInputError, match="non-negative"):
        log_weights_from_probabilities(np.array([0.5, -0.1, 0.6]))


def test_the_policy_checks_lengths_and_an_empty_mask():
    policy = OverlayPolicy(OverlayStack(GARDEN))
    with pytest.raises(PolicyInputError, match="shape"):
        policy.distribution({}, np.zeros(A + 1))
    with pytest.raises(PolicyInputError, match="no feasible action"):
        policy.distribution({}, np.zeros(A), np.zeros(A, dtype=bool))
    with pytest.raises(PolicyInputError, match="Q-values must be finite"):
        policy.distribution({}, np.full(A, np.nan))


def test_greedy_choice_respects_the_overlays():
    stack = OverlayStack(GARDEN)
    policy = OverlayPolicy(stack)
    q = np.zeros(A)
    q[GARDEN.index("water(rose, robot)")] = 5.0
    q[GARDEN.index("water(tomato, robot)")] = 4.0
    assert policy.act({}, q)[0] == GARDEN.index("water(rose, robot)")
    stack.add("prohibit", "flower(a)")
    assert policy.act({}, q)[0] == GARDEN.index("water(tomato, robot)")
    stack.add("transfer", "same_task(a1, a2) & by_person(a1)")
    assert policy.act({}, q)[0] == GARDEN.index("water(tomato, person)")
    action, shaped = policy.act({}, q, rng=np.random.default_rng(0))
    assert shaped.probs[action] > 0 and GARDEN.actions[action].args[-1:] != ("robot",)


def test_sampling_is_seeded():
    policy = OverlayPolicy(OverlayStack(GARDEN))
    draws = [
        [policy.act({}, np.zeros(A), rng=np.random.default_rng(7))[0] for _ in range(5)] for _ in range(2)
    ]
    assert draws[0] == draws[1]


@pytest.mark.parametrize("output", ["q_values", "logits", "probs"])
def test_batched_policy_outputs_equal_one_by_one(output):
    stack = OverlayStack(GARDEN)
    stack.add("permit", "raining(s) -> watering(a) | waiting(a)")
    stack.add("transfer", "evening(s) -> same_task(a1, a2) & by_person(a1)")
    policy = OverlayPolicy(stack, output, temperature=0.5)
    rng = np.random.default_rng(1)
    states = [{"raining": float(rng.random() < 0.5), "evening": float(rng.random() < 0.5)} for _ in range(8)]
    values = rng.random((8, A)) if output == "probs" else rng.normal(size=(8, A))
    masks = rng.random((8, A)) < 0.8
    masks[:, 0] = True
    batch = policy.distributions(states, values, masks)
    for b, state in enumerate(states):
        np.testing.assert_allclose(
            batch.probs[b], policy.distribution(state, values[b], masks[b]).probs, atol=1e-12
        )


def test_batched_q_values_underflow_is_redone_exactly():
    stack = OverlayStack(GARDEN)
    stack.add("permit", "charging(a)")
    policy = OverlayPolicy(stack, "q_values", temperature=1e-3)
    q = np.zeros((2, A))
    q[:, GARDEN.index("wait")] = 10.0  # everything else at e^-10000 of wait
    batch = policy.distributions([{}, {}], q)
    assert batch.probs[:, GARDEN.index("charge")].tolist() == [1.0, 1.0]
    assert batch.dropped == {}


def test_batched_q_values_are_checked_like_single_ones():
    policy = OverlayPolicy(OverlayStack(GARDEN))
    q = np.zeros((3, A))
    for bad, shown in ((np.nan, "nan"), (-np.inf, "-inf"), (np.inf, "inf")):
        q[1, 2] = bad
        with pytest.raises(PolicyInputError, match=rf"entry \(1, 2\) is {shown}"):
            policy.distributions([{}, {}, {}], q)
    with pytest.raises(PolicyInputError, match="states × actions"):
        policy.distributions([{}, {}], np.zeros((3, A)))

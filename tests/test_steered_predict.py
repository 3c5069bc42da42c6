"""SteeredPolicy.predict against known Q-values: the masks given for a batch are obeyed row by row,
masks given to `predict` win over the env's own, a `Discrete(n, start=k)` space gets its offset
back, and Domain.from_env keeps the caller's names. A stand-in for an SB3 model with a Q-table."""

from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
import torch

from tmo import Domain, OverlayStack, PolicyInputError
from tmo.policies.sb3 import SteeredPolicy

START = 10
Q = np.array(  # Q[observation]: the best action is 0, 1, 2, 3 for observations 0, 1, 2, 3
    [[4.0, 1.0, 2.0, 3.0], [1.0, 4.0, 2.0, 3.0], [1.0, 2.0, 4.0, 3.0], [1.0, 2.0, 3.0, 4.0]]
)


class QTablePolicy:
    """What SteeredPolicy reads of an SB3 DQN's policy: `obs_to_tensor` and `q_net`."""

    def obs_to_tensor(self, observation):
        array = np.asarray(observation)
        return torch.as_tensor(array.reshape(-1)), array.ndim == 1

    def q_net(self, tensor):
        return torch.as_tensor(Q[tensor.numpy()])


class QTableModel:
    def __init__(self, start=START):
        self.action_space = gym.spaces.Discrete(4, start=start)
        self.policy = QTablePolicy()


class MaskedEnv:
    """An env whose own mask allows only actions 0 and 1."""

    def action_masks(self):
        return np.array([True, True, False, False])


def steered(start=START, **options):
    domain = Domain.from_space(gym.spaces.Discrete(4, start=start))
    return SteeredPolicy(QTableModel(start), OverlayStack(domain), **options)


def test_a_space_that_starts_at_k_gets_actions_from_k():
    policy = steered(seed=0)
    space = gym.spaces.Discrete(4, start=START)
    assert policy.predict(2, deterministic=True)[0] == START + 2
    actions, _ = policy.predict(np.array([0, 1, 2, 3]), deterministic=True)
    assert actions.tolist() == [START, START + 1, START + 2, START + 3]
    sampled = [int(policy.predict(3, deterministic=False)[0]) for _ in range(30)]
    assert all(space.contains(a) for a in sampled) and len(set(sampled)) > 1
    assert steered(start=0).predict(2, deterministic=True)[0] == 2
    index, _ = policy.act(2)  # `act` gives the domain's index, 0-based
    assert index == 2


@pytest.mark.parametrize("deterministic", [True, False])
def test_the_masks_of_a_batch_are_obeyed_row_by_row(deterministic):
    policy = steered(seed=1)
    batch = np.array([0, 1, 2, 3])
    masks = np.array(  # each row allows one action, never the row's best
        [[False, False, False, True], [True, False, False, False], [False, True, False, False],
         [False, False, True, False]]
    )  # fmt: skip
    for _ in range(10):
        actions, _ = policy.predict(batch, deterministic=deterministic, action_masks=masks)
        assert (actions - START).tolist() == [3, 0, 1, 2]
    two = masks[:2].astype(np.int8)  # Gymnasium's dtype, a batch of two
    assert (policy.predict(batch[:2], deterministic=True, action_masks=two)[0] - START).tolist() == [3, 0]


def test_masks_given_to_predict_win_over_the_envs_own():
    policy = steered(env=MaskedEnv(), seed=2)
    only_three = np.array([False, False, False, True])
    assert policy.predict(0, deterministic=True, action_masks=only_three)[0] == START + 3
    assert policy.predict(3, deterministic=True)[0] == START + 1  # the env's: 0 or 1, and Q prefers 1
    batch = np.array([2, 3])
    given = np.array([[False, False, True, False], [False, False, True, False]])
    assert (policy.predict(batch, deterministic=True, action_masks=given)[0] - START).tolist() == [2, 2]


class Named(gym.Env):
    action_space = gym.spaces.Discrete(3)
    observation_space = gym.spaces.Discrete(1)

    def get_action_meanings(self):
        return ["NOOP", "FIRE", "LEFT"]


def test_a_domain_from_an_env_keeps_the_callers_names_and_else_the_envs():
    assert [str(a) for a in Domain.from_env(Named(), ["wait", "shoot", "turn"]).actions] == [
        "wait",
        "shoot",
        "turn",
    ]
    assert [str(a) for a in Domain.from_env(Named()).actions] == ["noop", "fire", "left"]


def named_domain(start=START):
    domain = Domain.from_space(gym.spaces.Discrete(4, start=start))
    domain.add_action_predicate("first", lambda t: str(t) == f"action_{start}")
    domain.add_state_predicate("cold", lambda s: float(s == "cold"))
    return domain


def test_the_rules_read_what_overlay_states_or_state_of_give():
    stack = OverlayStack(named_domain())
    stack.add("prohibit", "cold(s) -> first(a)")
    policy = SteeredPolicy(QTableModel(), stack)
    assert policy.predict(0, deterministic=True)[0] == START  # the observation 0 is not "cold"
    assert policy.predict(0, deterministic=True, overlay_states="cold")[0] == START + 3
    actions, _ = policy.predict(np.array([0, 0]), deterministic=True, overlay_states=["cold", "warm"])
    assert actions.tolist() == [START + 3, START]
    with pytest.raises(PolicyInputError, match=r"^1 overlay states for 2 observations$"):
        policy.predict(np.array([0, 0]), overlay_states=["cold"])
    cold = SteeredPolicy(QTableModel(), stack, state_of=lambda observation: "cold")
    assert cold.predict(0, deterministic=True)[0] == START + 3
    assert cold.act(0)[0] == 3 and cold.act(0, state="warm")[0] == 0


def test_decisions_and_a_recorded_activity_say_which_rule_acted():
    stack = OverlayStack(named_domain())
    rule = stack.add("prohibit", "first(a)")
    policy = SteeredPolicy(QTableModel(), stack, record=True, seed=0)
    policy.predict(np.array([0, 1, 2]), deterministic=True)
    assert policy.activity.decisions == 3 and policy.activity.by_rule[rule] == 3
    assert policy.activity.overruled == 1  # only observation 0 preferred the first action
    shaped = policy.decisions(np.array([0, 1]))
    assert len(shaped) == 2 and all(s.trace is not None and s.probs[0] == 0.0 for s in shaped)
    masked = policy.decisions(0, action_masks=np.array([False, True, False, False]))
    assert len(masked) == 1 and masked[0].greedy() == 1
    assert SteeredPolicy(QTableModel(), stack).activity is None


def test_a_dqns_own_exploration_stays_within_what_the_rules_leave():
    stack = OverlayStack(named_domain())
    stack.add("prohibit", "first(a)")
    model = QTableModel()
    model.exploration_rate = 1.0
    explorer = SteeredPolicy(model, stack, exploration="model", seed=3)
    seen = {int(explorer.predict(0)[0]) for _ in range(60)}
    assert seen == {START + 1, START + 2, START + 3}  # at random, never the prohibited action
    model.exploration_rate = 0.0
    assert {int(explorer.predict(2)[0]) for _ in range(10)} == {START + 2}  # greedy
    with pytest.raises(ValueError, match=r"^exploration is 'shaped' or 'model', got 'eps'$"):
        SteeredPolicy(model, stack, exploration="eps")


class LogitsPolicy:
    """An actor-critic's policy: a categorical distribution with logits."""

    def obs_to_tensor(self, observation):
        return QTablePolicy().obs_to_tensor(observation)

    def get_distribution(self, tensor):
        class Categorical:
            logits = torch.as_tensor(Q[tensor.numpy()])

        class Wrapped:
            distribution = Categorical()

        return Wrapped()


class QuantilePolicy:
    """QR-DQN's policy: (B, n_quantiles, A) quantiles whose mean is the Q-table."""

    def obs_to_tensor(self, observation):
        return QTablePolicy().obs_to_tensor(observation)

    def quantile_net(self, tensor):
        q = torch.as_tensor(Q[tensor.numpy()])
        return torch.stack([q - 1.0, q + 3.0], dim=1)


def test_logits_and_quantiles_are_read_as_their_models_give_them():
    model = QTableModel()
    model.policy = LogitsPolicy()
    policy = SteeredPolicy(model, OverlayStack(named_domain()))
    assert policy.output == "logits"
    np.testing.assert_allclose(policy.values(1), Q[1])
    np.testing.assert_allclose(policy.values(np.array([1, 2])), Q[[1, 2]])
    np.testing.assert_allclose(policy.distribution(1, 1).probs, np.exp(Q[1]) / np.exp(Q[1]).sum())
    model.policy = QuantilePolicy()
    quantiles = SteeredPolicy(model, OverlayStack(named_domain()))
    assert quantiles.output == "q_values"
    np.testing.assert_allclose(quantiles.values(2), Q[2] + 1.0)
    np.testing.assert_allclose(quantiles.values(np.array([0, 3])), Q[[0, 3]] + 1.0)


def test_a_task_policy_is_steered_through_its_values():
    class TaskPolicy:
        output = "q_values"

        def values(self, observation):
            return Q[np.asarray(observation)]

    stack = OverlayStack(named_domain(start=0))
    stack.add("prohibit", "first(a)")
    policy = SteeredPolicy(TaskPolicy(), stack)
    assert policy.start == 0 and policy.predict(0, deterministic=True)[0] == 3
    assert policy.predict(np.array([0, 1]), deterministic=True)[0].tolist() == [3, 1]


def test_what_cannot_be_steered_is_refused_by_name():
    class Boxed:
        action_space = gym.spaces.Box(0, 1, (2,))
        policy = QTablePolicy()

    with pytest.raises(TypeError, match=r"^cannot steer Boxed: only a model with a Discrete action space"):
        SteeredPolicy(Boxed(), OverlayStack(named_domain()))
    with pytest.raises(PolicyInputError, match="the model QTableModel has 4 actions but the stack's domain"):
        SteeredPolicy(QTableModel(), OverlayStack(Domain.from_space(gym.spaces.Discrete(5))))
    blind = QTableModel()
    blind.policy = object()
    with pytest.raises(
        TypeError, match=r"^cannot steer QTableModel: it has neither a Q-network nor a distribution$"
    ):
        SteeredPolicy(blind, OverlayStack(named_domain()))


class VecEnvLike:
    """What SteeredPolicy reads of an SB3 VecEnv: its envs' masks through env_method."""

    num_envs = 2

    def has_attr(self, name):
        return name == "action_masks"

    def env_method(self, name):
        assert name == "action_masks"
        return [np.array([False, False, True, False]), np.array([True, False, False, False])]


class Wrapped:
    """A Gymnasium wrapper whose mask is its unwrapped env's."""

    unwrapped = MaskedEnv()


def test_the_envs_own_masks_come_from_a_vec_env_or_through_wrappers():
    policy = steered(env=VecEnvLike())
    assert (policy.predict(np.array([3, 3]), deterministic=True)[0] - START).tolist() == [2, 0]
    through = steered(env=Wrapped())
    assert through.predict(3, deterministic=True)[0] == START + 1
    maskless = steered(env=object())
    assert maskless.predict(3, deterministic=True)[0] == START + 3


class SavedModel(QTableModel):
    """Saves as SB3 does: `save(path)` writes path.zip if the name has no suffix, else path as
    named (so "steered.v1" is written as steered.v1); `load(path, device=)` reads it back."""

    def save(self, path):
        named = Path(path) if Path(path).suffix else Path(f"{path}.zip")
        named.write_text(str(self.action_space.start))

    @classmethod
    def load(cls, path, device):
        assert device == "cpu" and str(path).endswith(".zip")
        with open(path) as handle:
            return cls(int(handle.read()))


def test_a_steered_policy_saves_its_model_and_rules_side_by_side(tmp_path):
    from tmo.policies.sb3 import rules_path

    stack = OverlayStack(named_domain())
    stack.add("prohibit", "first(a)")
    model_file, rules_file = SteeredPolicy(SavedModel(), stack).save(tmp_path / "steered.zip")
    assert model_file == tmp_path / "steered.zip" and rules_file == tmp_path / "steered.rules.json"
    assert rules_path(tmp_path / "steered") == rules_file and model_file.is_file() and rules_file.is_file()
    for given in (tmp_path / "steered", tmp_path / "steered.zip"):
        loaded = SteeredPolicy.load(given, named_domain(), SavedModel, seed=0)
        assert [str(e.overlay) for e in loaded.stack] == [str(e.overlay) for e in stack]
        assert loaded.predict(0, deterministic=True)[0] == START + 3 and loaded.rng is not None

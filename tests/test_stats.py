"""The reproduction's statistics (tmo.experiments.stats) on synthetic data with known answers."""

import numpy as np
import pytest
from scipy import stats as scipy_stats

from tmo.experiments.stats import compare, interval, over_trainings, paired, per_training


def rows_of(trainings: dict[tuple[int, str, int], dict[str, list[float]]]) -> list[dict]:
    """One row per meal: {(seed, family, size): {agent: [errors per meal]}}."""
    out = []
    for (seed, family, size), agents in trainings.items():
        for agent, errors in agents.items():
            out += [
                {
                    "seed": seed,
                    "family": family,
                    "training_meals": size,
                    "agent": agent,
                    "meal": m,
                    "errors": e,
                }
                for m, e in enumerate(errors)
            ]
    return out


def test_an_interval_is_the_t_interval_of_the_values():
    result = interval([1.0, 2.0, 3.0])
    # mean 2, sd 1, t(0.975, 2) = 4.302653: half-width 4.302653 / √3
    assert result.mean == 2.0 and result.n == 3
    assert result.high - result.mean == pytest.approx(4.302653 / np.sqrt(3), rel=1e-6)
    assert interval([5.0]).cell() == "5.00" and interval([]).n == 0


def test_the_unit_is_the_training_not_the_meal():
    # Three trainings, very unequal in size: the mean is the mean of their means, and n is 3.
    rows = rows_of(
        {
            (0, "goal", 10): {"base": [10.0] * 2},
            (1, "goal", 10): {"base": [4.0] * 100},
            (2, "goal", 10): {"base": [1.0, 3.0] * 50},
        }
    )
    assert per_training(rows, agent="base") == {
        (0, "goal", 10): 10.0,
        (1, "goal", 10): 4.0,
        (2, "goal", 10): 2.0,
    }
    result = over_trainings(rows, agent="base")
    assert result.n == 3 and result.mean == pytest.approx((10 + 4 + 2) / 3)
    # pooled by seed alone: each seed's configurations first
    rows += rows_of({(0, "goal", 25): {"base": [0.0] * 2}})
    assert per_training(rows, ("seed",), agent="base")[(0,)] == pytest.approx(5.0)


def test_a_paired_test_is_computed_paired():
    """Trainings that differ by a lot between them and by 1 within them: paired, the difference
    is certain; a test that ignored the pairing would see nothing."""
    offsets = np.array([0.0, 10.0, 20.0, 30.0, 40.0])
    noise = np.array([0.1, -0.1, 0.05, -0.05, 0.0])
    a = {(s, "goal", 10): float(o + 1 + e) for s, o, e in zip(range(5), offsets, noise, strict=True)}
    b = {(s, "goal", 10): float(o) for s, o in zip(range(5), offsets, strict=True)}
    result = paired(a, b)
    assert result.n == 5 and result.diff == pytest.approx(1.0)
    expected = scipy_stats.ttest_rel(list(a.values()), list(b.values()))
    assert result.p == pytest.approx(expected.pvalue, rel=1e-9) and result.p < 1e-5
    unpaired = scipy_stats.ttest_ind(list(a.values()), list(b.values()), equal_var=False).pvalue
    assert unpaired > 0.5
    assert result.low < 1.0 < result.high and result.high - result.low < 0.3


def test_a_paired_p_value_has_its_textbook_value():
    # differences 1, 2, 3, 4: mean 2.5, sd 1.29099, t = 3.873 on 3 degrees of freedom, p = 0.0305
    result = paired({k: float(k) for k in range(1, 5)}, {k: 0.0 for k in range(1, 5)})
    assert result.diff == 2.5 and result.p == pytest.approx(0.0305, abs=2e-4)
    assert paired({1: 3.0, 2: 5.0}, {1: 2.0, 2: 4.0}).p == 0.0  # the same difference in every unit
    assert paired({1: 2.0, 2: 4.0}, {1: 2.0, 2: 4.0}).p == 1.0
    assert np.isnan(paired({1: 2.0}, {1: 1.0}).p) and paired({1: 2.0}, {2: 1.0}).n == 0


def test_agents_are_paired_by_training_and_families_by_seed_and_size():
    rows = rows_of(
        {
            (seed, family, size): {
                "base": [10.0 + seed + (2 if family == "no_goal" else 0)] * 3,
                "overlay": [4.0 + seed + (1 if family == "no_goal" else 0)] * 3,
            }
            for seed in range(3)
            for family in ("goal", "no_goal")
            for size in (10, 25)
        }
    )
    agents = compare(rows, {"agent": "overlay"}, {"agent": "base"})
    assert agents.n == 12 and agents.diff == pytest.approx(-6.5)  # −6 with the goal, −7 without
    families = compare(rows, {"family": "goal"}, {"family": "no_goal"}, agent="base")
    assert families.n == 6 and families.diff == pytest.approx(-2.0) and families.p == 0.0
    by_seed = compare(rows, {"agent": "overlay"}, {"agent": "base"}, keys=("seed",))
    assert by_seed.n == 3 and by_seed.diff == pytest.approx(-6.5)

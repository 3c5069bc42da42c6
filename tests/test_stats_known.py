"""The report's statistics at their edges, on data with known answers: interval and paired-test
bounds with a spread other than 1 and two units, the cells and texts the report prints, units of
any key, the column a statistic reads, and the golden-figure check in both directions."""

import math

import pytest
from scipy import stats as scipy_stats

from golden_figures import figures_off
from test_stats import rows_of
from tmo.experiments.stats import Interval, compare, describe_meals, interval, over_trainings, paired

T3 = scipy_stats.t.ppf(0.975, 3)  # 3.182446…
T1 = scipy_stats.t.ppf(0.975, 1)  # 12.7062…


def test_an_interval_over_two_values_with_a_spread_of_two():
    result = interval([1.0, 5.0])  # mean 3, sd 2√2, half = t(1) · 2√2 / √2 = 2 t(1)
    assert result.n == 2 and result.mean == 3.0
    assert result.low == pytest.approx(3.0 - 2 * T1) and result.high == pytest.approx(3.0 + 2 * T1)
    assert result.half == pytest.approx(2 * T1)
    assert interval([2, 4, 6, 8]).high == pytest.approx(5.0 + T3 * math.sqrt(20 / 3) / 2)  # whole numbers too


def test_an_interval_of_one_value_is_the_value_and_of_none_is_nan():
    assert interval([7.0]) == Interval(7.0, 7.0, 7.0, 1)
    empty = interval([])
    assert empty.n == 0 and all(math.isnan(v) for v in (empty.mean, empty.low, empty.high))


def test_the_cells_the_report_prints():
    assert interval([]).cell() == "–"
    assert interval([2.0]).cell() == "2.00"
    assert interval([1.0, 5.0]).cell() == f"3.00 [{3 - 2 * T1:.2f}, {3 + 2 * T1:.2f}]"


def test_a_paired_interval_has_the_t_bounds_of_its_differences():
    # differences 1, 2, 3, 4: mean 2.5, sd √(5/3), half = t(3) · sd / 2
    result = paired({k: float(k) for k in range(1, 5)}, {k: 0.0 for k in range(1, 5)})
    half = T3 * math.sqrt(5 / 3) / 2
    assert result.low == pytest.approx(2.5 - half) and result.high == pytest.approx(2.5 + half)
    assert (
        result.text() == f"+2.50 [{2.5 - half:+.2f}, {2.5 + half:+.2f}], p = {result.p:.2g} over 4 trainings"
    )
    assert result.text("seeds").endswith("over 4 seeds")


def test_one_pair_gives_its_difference_and_no_test_and_none_gives_nan():
    one = paired({1: 3.0}, {1: 1.0})
    assert (one.diff, one.low, one.high, one.n) == (2.0, 2.0, 2.0, 1) and math.isnan(one.p)
    assert one.text() == "+2.00 (1 training, no test)" and one.text("seeds") == "+2.00 (1 seed, no test)"
    none = paired({1: 3.0}, {2: 1.0})
    assert none.n == 0 and all(math.isnan(v) for v in (none.diff, none.low, none.high, none.p))
    assert none.text() == "no shared units"
    same = paired({1: 3.0, 2: 5.0}, {1: 1.0, 2: 3.0})  # no spread: the difference is its own bounds
    assert (same.diff, same.low, same.high, same.p, same.n) == (2.0, 2.0, 2.0, 0.0, 2)
    assert same.text() == "+2.00 [+2.00, +2.00], p = 0 over 2 trainings"  # two pairs are a test


def test_units_may_be_keyed_by_anything_hashable():
    a = {1: 3.0, "one": 5.0, (1, "goal"): 4.0}
    b = {1: 1.0, "one": 2.0, (1, "goal"): 3.0}
    assert paired(a, b).diff == pytest.approx(2.0) and paired(a, b).n == 3


def test_a_statistic_reads_the_column_it_is_given():
    rows = rows_of({(s, "goal", 10): {"base": [float(s)] * 2} for s in range(3)})
    for row in rows:
        row["steps"] = 10.0 + row["errors"]
    assert over_trainings(rows, value="steps").mean == pytest.approx(11.0)
    assert over_trainings(rows, value="errors", agent="base").mean == pytest.approx(1.0)
    assert over_trainings(rows, value="steps", agent="other").n == 0
    both = rows_of({(s, "goal", 10): {"base": [0.0], "overlay": [float(s)]} for s in range(3)})
    for row in both:
        row["steps"] = 100.0 if row["agent"] == "overlay" else 40.0
    assert compare(both, {"agent": "overlay"}, {"agent": "base"}, value="steps").diff == pytest.approx(60.0)
    assert compare(both, {"agent": "overlay"}, {"agent": "base"}).diff == pytest.approx(1.0)


def test_a_key_either_side_fixes_is_left_out_of_the_unit():
    rows = rows_of(
        {(s, f, size): {"base": [10.0 * (f == "goal") + size]} for s in range(2) for f in ("goal", "no_goal")
         for size in (10, 20)}
    )  # fmt: skip
    # goal at every size against no_goal at size 10 only: the unit is the seed alone
    result = compare(rows, {"family": "goal"}, {"family": "no_goal", "training_meals": 10})
    assert result.n == 2 and result.diff == pytest.approx(10.0 + 15.0 - 10.0)


def test_meals_are_described_not_tested():
    rows = rows_of({(0, "goal", 10): {"base": [1.0, 2.0, 6.0], "overlay": [4.0]}})
    assert describe_meals(rows, agent="base") == {"meals": 3, "mean": 3.0, "sd": pytest.approx(math.sqrt(7))}
    one = describe_meals(rows, agent="overlay")
    assert one["meals"] == 1 and one["mean"] == 4.0 and math.isnan(one["sd"])
    none = describe_meals(rows, agent="shield")
    assert none["meals"] == 0 and math.isnan(none["mean"]) and math.isnan(none["sd"])
    assert describe_meals(rows)["meals"] == 4
    two = rows_of({(0, "goal", 10): {"base": [1.0, 3.0]}})
    assert describe_meals(two) == {"meals": 2, "mean": 2.0, "sd": pytest.approx(math.sqrt(2))}


def test_the_golden_check_reports_a_figure_that_falls_as_well_as_one_that_rises():
    golden = {"fig3/goal/base": 5.0, "fig3/goal/overlay": 2.0, "case A/base": 3.0}
    assert figures_off(golden, dict(golden), 0.0) == {}
    fell = {**golden, "fig3/goal/overlay": 0.5}
    rose = {**golden, "fig3/goal/base": 6.5}
    assert figures_off(golden, fell, 1.0) == {"fig3/goal/overlay": (2.0, 0.5)}
    assert figures_off(golden, rose, 1.0) == {"fig3/goal/base": (5.0, 6.5)}
    assert figures_off(golden, {**golden, "case A/base": 2.0}, 1.0) == {}  # within the tolerance, exactly
    assert figures_off(golden, {**golden, "case A/base": 2.0}, 0.0) == {"case A/base": (3.0, 2.0)}

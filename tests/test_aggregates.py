"""Holm's adjustment, the sign test, and the rliable aggregates (common.multiple_testing,
common.aggregates): known answers and cross-checks against scipy."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy import stats

from common.aggregates import interquartile_mean, probability_of_improvement, stratified_bootstrap
from common.multiple_testing import holm, holm_verdict, sign_test_p


def test_holm_on_a_hand_computed_example():
    """Sorted 0.005, 0.01, 0.03, 0.04 of m = 4: 4 x 0.005, 3 x 0.01, 2 x 0.03, then 1 x 0.04 lifted to the
    running maximum 0.06."""
    adjusted = holm({"a": 0.01, "b": 0.04, "c": 0.03, "d": 0.005})
    assert adjusted == pytest.approx({"a": 0.03, "b": 0.06, "c": 0.06, "d": 0.02})


@given(st.lists(st.floats(0, 1), min_size=1, max_size=30))
def test_holm_never_lowers_a_p_value_keeps_the_order_and_stops_at_one(ps):
    adjusted = holm(dict(enumerate(ps)))
    for i, p in enumerate(ps):
        assert p <= adjusted[i] <= 1.0
        assert adjusted[i] <= min(1.0, len(ps) * p) + 1e-12  # at most Bonferroni's
    for i in range(len(ps)):
        for j in range(len(ps)):
            if ps[i] < ps[j]:
                assert adjusted[i] <= adjusted[j]


def test_the_sign_test_is_scipys_binomial_test_on_the_signs_with_zeros_dropped():
    nine_of_ten = [1.0] * 9 + [-math.inf]
    assert sign_test_p(nine_of_ten) == pytest.approx(2 * 11 / 1024)
    assert sign_test_p(nine_of_ten + [0.0, 0.0]) == sign_test_p(nine_of_ten)
    assert sign_test_p([0.0] * 10) == 1.0
    mixed = [0.3, -0.1, 2.0, 5.0, -4.0, 1.0, 1.0]
    assert sign_test_p(mixed) == pytest.approx(stats.binomtest(5, 7, 0.5).pvalue)
    with pytest.raises(ValueError):
        sign_test_p([1.0, math.nan])


def test_holms_verdict_needs_both_the_level_and_the_medians_sign():
    assert holm_verdict(0.03, 0.2, 15) == "holds"
    assert holm_verdict(0.03, -0.2, 15) == "fails"
    assert holm_verdict(0.06, 0.2, 15).startswith("not resolved after Holm over 15")
    assert holm_verdict(0.01, 0.0, 15).startswith("not resolved")


@given(st.lists(st.floats(-1e6, 1e6), min_size=1, max_size=60))
def test_the_interquartile_mean_is_scipys_quarter_trimmed_mean(values):
    assert interquartile_mean(values) == pytest.approx(stats.trim_mean(values, 0.25), rel=1e-9, abs=1e-6)


def test_an_infinite_score_moves_the_interquartile_mean_only_from_the_middle_half():
    assert interquartile_mean([1.0, 2.0, 3.0, math.inf]) == 2.5
    assert math.isinf(interquartile_mean([1.0, math.inf, math.inf, math.inf]))


def test_the_probability_of_improvement_counts_pairs_ties_half_and_averages_tasks():
    assert probability_of_improvement([[1.0, 2.0]], [[1.5, 3.0]]) == 0.75
    assert probability_of_improvement([[1.0]], [[1.0]]) == 0.5
    assert probability_of_improvement([[1.0], [5.0]], [[2.0], [4.0]]) == 0.5
    x, y = [[0.1, 0.5, math.inf], [2.0, 3.0]], [[0.4, math.inf, 0.2], [1.0, 9.0]]
    assert probability_of_improvement(x, y) + probability_of_improvement(y, x) == pytest.approx(1.0)


def test_the_stratified_bootstrap_resamples_within_each_task_and_repeats_from_its_seed():
    low_task, high_task = np.arange(10.0)[:, None], 100 + np.arange(10.0)[:, None]

    def first_task_mean(tasks):
        return float(tasks[0].mean())

    def rng():
        return np.random.default_rng(7)

    lo, hi = stratified_bootstrap(first_task_mean, [low_task, high_task], 500, rng())
    assert 0 <= lo < 4.5 < hi <= 9  # never a row of the other task
    assert (lo, hi) == stratified_bootstrap(first_task_mean, [low_task, high_task], 500, rng())
    assert stratified_bootstrap(lambda t: 3.0, [low_task], 100, rng()) == (3.0, 3.0)

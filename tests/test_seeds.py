"""common.seeds: the interval is Student's t, claims are judged on a seed's values as on the tables."""

import math

import pytest
from scipy import stats

from common.seeds import claim_holds, judged_rows, mean_interval, summary

CLAIM = {"id": "fast", "holds_if": "n <= 20", "margin": "20 - n",
         "uses": {"n": {"table": "tables/t.csv", "row": "near", "column": "iterations"}}}  # fmt: skip


def test_mean_interval_is_the_t_interval_and_leaves_out_nan():
    values = [1.0, 2.0, 4.0, math.nan]
    mean, lo, hi = mean_interval(values)
    half = stats.t.ppf(0.975, 2) * stats.tstd([1.0, 2.0, 4.0]) / math.sqrt(3)
    assert mean == pytest.approx(7 / 3) and (lo, hi) == pytest.approx((7 / 3 - half, 7 / 3 + half))
    assert math.isnan(mean_interval([3.0])[1])


def test_claims_are_judged_per_seed_and_counted_in_the_summary():
    rows = [{"seed": s, "x": float(s), "tables": {"tables/t.csv": {"near": {"iterations": 10 * s}}}}
            for s in (3, 1, 2)]  # fmt: skip
    judged = judged_rows(rows, [CLAIM])
    assert [r["seed"] for r in judged] == [1, 2, 3]
    assert [r["holds_fast"] for r in judged] == [True, True, False]
    assert claim_holds(CLAIM, rows[0]["tables"]) is False
    s = {r["quantity"]: r for r in summary(judged, [CLAIM])}
    assert s["claim fast"]["mean"] == pytest.approx(2 / 3) and s["x"]["median"] == 2.0
    assert [r["margin_fast"] for r in judged] == [10.0, 0.0, -10.0]
    assert s["margin fast"]["mean"] == 0.0 and s["margin fast"]["verdict"] == "not resolved at 3 seeds"

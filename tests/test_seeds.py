"""common.seeds: the intervals against their closed forms and an independent computation, claims judged
on a seed's values and its runs' outcomes, and summaries that a runaway cannot move and that print no NaN
or infinity."""

import math

import numpy as np
import pytest
from scipy import stats

from common.outcomes import outcome
from common.seeds import (
    SUMMARY_COLUMNS,
    claim_holds,
    hold_interval,
    judge_claim,
    judged_rows,
    mean_interval,
    median_interval,
    median_ranks,
    over_seeds,
    summary,
)

WHERE = {"table": "tables/t.csv", "row": "near", "column": "iterations"}
CLAIM = {"id": "fast", "holds_if": "n <= 20", "margin": "20 - n", "uses": {"n": WHERE}}


def seed_row(seed: int, iterations: float, run: str = "settled", x: float | None = None) -> dict:
    result = outcome(run, "why" if run != "settled" else "")
    return {"seed": seed, "x": float(seed) if x is None else x,
            "tables": {"tables/t.csv": {"near": {"iterations": iterations}}},
            "outcomes": {"tables/t.csv": {"near": result}}}  # fmt: skip


def test_mean_interval_is_the_t_interval_and_leaves_out_nan():
    values = [1.0, 2.0, 4.0, math.nan]
    mean, lo, hi = mean_interval(values)
    half = stats.t.ppf(0.975, 2) * stats.tstd([1.0, 2.0, 4.0]) / math.sqrt(3)
    assert mean == pytest.approx(7 / 3) and (lo, hi) == pytest.approx((7 / 3 - half, 7 / 3 + half))
    assert math.isnan(mean_interval([3.0])[1])


@pytest.mark.parametrize(("n", "ranks", "coverage"), [
    (10, (2, 9), 1 - 2 * 11 / 1024), (11, (2, 10), 1 - 2 * 12 / 2048), (6, (1, 6), 1 - 2 / 64),
    (20, (6, 15), None),
])  # fmt: skip
def test_the_medians_interval_is_the_order_statistics_of_the_binomial_closed_form(n, ranks, coverage):
    """1 - 2 P(B <= j - 1), B ~ Binomial(n, 1/2): 11 / 1024 of ten draws lie at or below one point."""
    j, k, got = median_ranks(n)
    assert (j, k) == ranks and got >= 0.95
    if coverage is not None:
        assert got == pytest.approx(coverage)
    assert 1 - 2 * stats.binom.cdf(j, n, 0.5) < 0.95  # one rank further in would not reach 95 %
    assert median_ranks(5) is None  # five draws: even the extremes cover only 1 - 2 / 32


def test_the_medians_interval_covers_the_median_at_its_level_on_a_skewed_distribution():
    """Distribution-free: a lognormal's median exp(0) = 1 falls outside in at most 1 - coverage of draws."""
    rng = np.random.default_rng(0)
    draws = rng.lognormal(0.0, 2.0, (4000, 10))
    inside = [lo <= 1.0 <= hi for lo, hi in (median_interval(d)[1:3] for d in draws)]
    assert np.mean(inside) == pytest.approx(1 - 2 * 11 / 1024, abs=0.01)


def test_a_runaway_moves_the_mean_anywhere_and_the_median_not_at_all():
    tame = [0.1, 0.2, 0.15, 0.3, 0.25, 0.12, 0.18, 0.22, 0.28, 0.2]
    wild = [*tame[:9], -1e46]
    assert median_interval(wild)[:3] == median_interval([*tame[:9], -math.inf])[:3]
    assert median_interval(wild)[1] == pytest.approx(0.1) and mean_interval(wild)[0] < -1e44
    with pytest.raises(ValueError, match="NaN"):
        median_interval([0.1, math.nan])


@pytest.mark.parametrize(("k", "n"), [(0, 10), (7, 10), (10, 10), (3, 11)])
def test_the_hold_interval_is_clopper_pearsons_beta_quantiles(k, n):
    """Cross-check against the closed form, the beta distribution's quantiles, not scipy's binomtest."""
    low = 0.0 if k == 0 else stats.beta.ppf(0.025, k, n - k + 1)
    high = 1.0 if k == n else stats.beta.ppf(0.975, k + 1, n - k)
    assert hold_interval(k, n) == pytest.approx((low, high))


def test_a_diverged_run_fails_a_claim_unless_the_claim_says_otherwise():
    row = seed_row(1, 10.0, "diverged")
    judged = judge_claim(CLAIM, row)
    assert not judged["holds"] and judged["margin"] == -math.inf and judged["status"] == "diverged"
    assert claim_holds(CLAIM, row["tables"])  # on its numbers alone it would hold
    lenient = {**CLAIM, "if_diverged": {"counts": "holds", "quote": "q", "why": "w"}}
    assert judge_claim(lenient, row)["holds"] and judge_claim(lenient, row)["margin"] == math.inf
    assert not judge_claim(lenient, seed_row(1, 10.0, "failed"))["holds"]  # a failed run has no response
    no_value = judge_claim(CLAIM, seed_row(1, math.nan))
    assert not no_value["holds"] and no_value["status"] == "no value" and no_value["margin"] == -math.inf


def test_claims_over_seeds_count_holds_list_lost_seeds_and_decide_by_the_medians_interval():
    rows = [seed_row(s, 10.0) for s in range(1, 19)]
    rows += [seed_row(19, 10.0, "diverged"), seed_row(20, math.nan)]
    s = over_seeds(CLAIM, rows)
    assert (s["held"], s["seeds"], s["diverged_at"], s["no_value_at"]) == (18, 20, [19], [20])
    assert s["median"] == 10.0 and s["median_ci_low"] == 10.0 and s["verdict"] == "holds"
    assert s["mean"] == 10.0  # the finite margins of the judged seeds only
    worse = [seed_row(s, 10.0) for s in range(1, 8)] + [seed_row(s, 10.0, "diverged") for s in (8, 9, 10)]
    assert over_seeds(CLAIM, worse)["verdict"] == "not resolved at 10 seeds"  # x(2) is minus infinity


def test_the_sweep_tables_say_what_happened_instead_of_printing_nan_or_infinity():
    rows = [seed_row(3, 30.0), seed_row(1, 10.0, x=math.inf), seed_row(2, 10.0, "diverged", x=math.nan)]
    judged = judged_rows(rows, [CLAIM])
    assert [r["seed"] for r in judged] == [1, 2, 3]
    assert [r["holds_fast"] for r in judged] == [True, False, False]
    assert [r["margin_fast"] for r in judged] == [10.0, "diverged run", -10.0]
    assert [r["x"] for r in judged] == ["unbounded", "no value", 3.0]
    assert [r["runs_without_numbers"] for r in judged] == ["none", "near (diverged)", "none"]
    s = {r["quantity"]: r for r in summary(rows, [CLAIM])}
    assert all(tuple(r) == SUMMARY_COLUMNS for r in s.values())  # one set of columns, numbers and claims
    assert s["claim fast"]["mean"] == pytest.approx(1 / 3) and "diverged at 2" in s["claim fast"]["verdict"]
    assert s["x"]["median"] == 3.0 and s["x"]["verdict"] == "no value at seeds 2; unbounded at seeds 1"
    assert s["margin fast"]["median_ci_low"] == "no 95 % interval at these seeds"
    for r in [*judged, *s.values()]:
        for v in r.values():
            assert not (isinstance(v, float) and not math.isfinite(v)), r


def test_a_margin_inside_the_claims_resolution_is_unresolved_and_no_hold():
    """With a resolution of 2 iterations, 19 iterations (margin 1) says nothing: unresolved, not a hold;
    15 (margin 5) holds and 25 (margin -5) fails as without it; an expression over the uses works too."""
    claim = CLAIM | {"resolution": {"value": 2, "why": "one sample each way"}}
    at = {n: judge_claim(claim, seed_row(1, n)) for n in (19.0, 15.0, 25.0)}
    assert (at[19.0]["status"], at[19.0]["holds"], at[19.0]["margin"]) == ("unresolved", False, 1.0)
    assert (at[15.0]["status"], at[15.0]["holds"]) == ("judged", True)
    assert (at[25.0]["status"], at[25.0]["holds"]) == ("judged", False)
    relative = CLAIM | {"resolution": {"value": "0.1 * n", "why": "a tenth of the count"}}
    assert judge_claim(relative, seed_row(1, 18.5))["status"] == "unresolved"  # |1.5| < 1.85
    assert judge_claim(relative, seed_row(1, 17.0))["status"] == "judged"  # |3| > 1.7
    s = over_seeds(claim, [seed_row(1, 19.0), seed_row(2, 15.0), seed_row(3, 25.0)])
    assert (s["held"], s["unresolved_at"]) == (1, [1])


def test_identical_runs_are_a_tie_that_keeps_the_claims_verdict():
    """A claim comparing two rows with ``tie_if`` a == b: equal values are a tie (status tie, held as its
    holds_if says, counted among the tied seeds), unequal ones judged as usual."""
    uses = {"a": WHERE, "b": {**WHERE, "row": "far"}}
    claim = {"id": "similar", "uses": uses, "holds_if": "abs(a - b) <= 1", "margin": "1 - abs(a - b)",
             "tie_if": "a == b"}  # fmt: skip

    def row(seed, a, b):
        values = {"near": {"iterations": a}, "far": {"iterations": b}}
        return {"seed": seed, "tables": {"tables/t.csv": values}}

    tied, apart = judge_claim(claim, row(1, 3.0, 3.0)), judge_claim(claim, row(2, 3.0, 3.5))
    assert (tied["status"], tied["holds"]) == ("tie", True) and "identical" in tied["reason"]
    assert (apart["status"], apart["holds"]) == ("judged", True)
    s = over_seeds(claim, [row(1, 3.0, 3.0), row(2, 3.0, 3.5)])
    assert (s["held"], s["tied_at"]) == (2, [1])

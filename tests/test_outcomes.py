"""common.outcomes: what a run's outcome is, on known runs; only a solver's or a numerical error becomes a
failed outcome, every other exception still stops the row."""

import math

import numpy as np
import pytest

from common.finite import NonFiniteError, SolverFailure
from common.outcomes import Bound, guarded, judge_run, kept_out, outcome, worst

BOUND = Bound("the tip's distance [mm]", 10.0, "the arm's length")


def test_a_run_inside_its_bound_is_settled_not_settled_or_completed():
    inside = np.array([0.0, 5.0, -9.9, 10.0])
    assert judge_run(inside, BOUND, settled=True)["outcome"] == "settled"
    unsettled = outcome("not settled", "outside its band at the last sample")
    assert judge_run(inside, BOUND, settled=False) == unsettled
    assert judge_run(inside, BOUND, settled=None) == outcome("completed")


@pytest.mark.parametrize("beyond", [[1.0, 10.5, 3.0], [1.0, -1e47], [1.0, math.nan], [math.inf]])
def test_a_run_that_leaves_its_bound_or_reports_no_number_is_diverged_and_says_where(beyond):
    result = judge_run(np.array(beyond), BOUND, settled=True)
    assert result["outcome"] == "diverged"
    assert "the tip's distance [mm] passed 10 (the arm's length) at sample" in result["reason"]


def test_only_a_solvers_or_a_numerical_error_is_a_failed_run():
    def raises(error):
        raise error

    for error in (NonFiniteError("u is not finite"), SolverFailure("OSQP failed: max iter"),
                  np.linalg.LinAlgError("singular"), FloatingPointError("overflow")):  # fmt: skip
        value, failed = guarded(raises, error)
        assert value is None and failed["outcome"] == "failed" and str(error) in failed["reason"]
    for error in (ValueError("bad config"), KeyError("plant.k"), TypeError("a bug")):
        with pytest.raises(type(error)):
            guarded(raises, error)
    assert guarded(lambda a, b=0: a + b, 1, b=2) == (3, None)


def test_a_run_without_numbers_keeps_none_and_the_worst_outcome_wins():
    metrics = {"rmse": 1.5, "overshoot": 3.0}
    assert kept_out(metrics, outcome("settled")) == metrics
    assert all(math.isnan(v) for v in kept_out(metrics, outcome("diverged", "x")).values())
    runs = [outcome("completed"), outcome("diverged", "a"), outcome("not settled", "b")]
    assert worst(runs)["reason"] == "a" and worst([*runs, outcome("failed", "c")])["outcome"] == "failed"
    with pytest.raises(ValueError, match="outcome must be one of"):
        outcome("exploded")

"""Tests that read the workflow's outputs for paper 2 (run `snakemake all` first)."""

import numpy as np
import pytest
from rerun.chunk import RrdReader

from common.recording import read_scalars
from common.simulate import Trajectory
from common.tables import read_table


@pytest.fixture
def results(results_of):
    return results_of("p2_narx_fuzzy")


def test_regression_r_is_computed_from_the_estimates(results):
    est = dict(np.load(results / "runs" / "narx_estimates.npz"))
    rows = {r["row"]: r for r in read_table(results / "tables" / "narx_fit.csv")}
    for i, axis in enumerate("xyz"):
        m, e = est["validation_measured"][2:, i], est["validation_free_run"][2:, i]
        assert float(rows[f"validation_free_run_{axis}"]["R"]) == pytest.approx(
            np.corrcoef(m, e)[0, 1], abs=1e-4
        )
        rmse = np.sqrt(np.mean((m - e) ** 2))
        assert float(rows[f"validation_free_run_{axis}"]["rmse_mm"]) == pytest.approx(rmse, rel=1e-3)


def test_servo_goals_stay_in_the_identified_range(results):
    for path in (results / "runs").glob("control_*.npz"):
        u = Trajectory.load(path).u[:-1]
        assert u.min() >= 0.0 - 1e-9 and u.max() <= 100.0 + 1e-9


def test_arm_recording_has_the_backbone_in_3d(results):
    path = results / "recordings" / "control_arm_near_fuzzy.rrd"
    scalars = read_scalars(path)
    traj = Trajectory.load(results / "runs" / "control_arm_near_fuzzy.npz")
    np.testing.assert_allclose(scalars["/near_target/arm_fuzzy/x_mm"], traj.y[:, 0])
    entities = {c.entity_path for c in RrdReader(path).stream()}
    assert "/near_target/arm_fuzzy/arm/backbone" in entities

"""Tests that read the workflow's outputs for paper 1 (run `snakemake all` first)."""

import numpy as np
import pytest
from rerun.chunk import RrdReader

from common.config import load_paper_config
from common.recording import read_scalars
from common.simulate import Trajectory
from common.tables import read_table
from papers.p1_kmpc import experiments as ex


@pytest.fixture
def results(results_of):
    return results_of("p1_kmpc")


@pytest.fixture
def cfg(repo):
    return load_paper_config(repo / "papers" / "p1_kmpc")


def test_table2_is_what_the_runs_give(results, cfg):
    table = {r["row"]: r for r in read_table(results / "tables" / "table2_angle_error.csv")}
    for m in ex.COSINE_METHODS:
        stats = ex.error_stats(ex.tracking_errors(Trajectory.load(results / "runs" / f"cosine_{m}.npz")))
        assert float(table[f"slack_{m}"]["mean_abs_error_rad"]) == pytest.approx(
            stats["mean_abs_error_rad"], rel=1e-3
        )


def test_motor_angles_stay_in_the_identified_range(results, cfg):
    for name in ("cosine_kmpc", "targets_kmpc"):
        u = Trajectory.load(results / "runs" / f"{name}.npz").u[:-1, 0]
        assert np.abs(u).max() <= cfg["mpc"]["u_max_rad"] + 1e-9


def test_recordings_hold_the_angle_the_motor_and_the_arc_in_3d(results, cfg):
    path = results / "recordings" / "cosine_kmpc.rrd"
    scalars = read_scalars(path)
    traj = Trajectory.load(results / "runs" / "cosine_kmpc.npz")
    np.testing.assert_allclose(scalars["/cosine/kmpc/angle_rad"], traj.y[:, 0])
    np.testing.assert_allclose(scalars["/cosine/kmpc/motor_angle_rad"], traj.u[:-1, 0])
    entities = {chunk.entity_path for chunk in RrdReader(path).stream()}
    assert {"/cosine/kmpc/arm/backbone", "/cosine/kmpc/arm/tip"} <= entities
    reader = RrdReader(path)
    assert reader.blueprints(), "a blueprint is sent with every recording"


def test_seed_sweep_covers_eleven_seeds(results, cfg):
    rows = read_table(results / "tables" / "seed_sweep.csv")
    assert [int(r["seed"]) for r in rows] == list(range(cfg["seed"], cfg["seed"] + 11))


def test_seed_summary_counts_the_seed_rows_and_feeds_the_robustness_claim(results):
    rows = read_table(results / "tables" / "seed_sweep.csv")
    summary = {r["row"]: r for r in read_table(results / "tables" / "seed_sweep_summary.csv")}
    for key, s in summary.items():
        holds = [r[key] == "True" for r in rows]
        assert int(s["default_seed_holding"]) == holds[0]
        assert int(s["other_seeds_holding"]) == sum(holds[1:])
    claims = {c["id"]: c for c in read_table(results / "claims.csv")}
    robust = (
        int(summary["kmpc_lt_nn_lt_method1"]["default_seed_holding"]) == 1
        and int(summary["kmpc_lt_nn_lt_method1"]["other_seeds_holding"]) >= 9
    )
    assert (claims["slack_ordering_over_seeds"]["holds"] == "True") is robust


def test_inverse_map_table_matches_the_analysis_the_figure_draws(results):
    analysis = dict(np.load(results / "runs" / "analysis.npz"))
    table = {r["row"]: r for r in read_table(results / "tables" / "inverse_maps.csv")}
    maps = {k.removeprefix("inverse_"): v for k, v in analysis.items() if k.startswith("inverse_")}
    for row in ex.inverse_map_summary(maps):
        got = float(table[row["row"]]["rms_from_loop_midline_rad"])
        assert got == pytest.approx(row["rms_from_loop_midline_rad"], rel=1e-3)


def test_ablation_table_has_both_data_sets_every_method_and_the_bound(results):
    rows = {r["row"]: r for r in read_table(results / "tables" / "ablation_excitation.csv")}
    methods = ("nn", "kmpc", "kmpc_first_input")
    expected = {f"{d}_{m}" for d in ("eq29_sweep", "random_steps") for m in methods}
    assert set(rows) == expected | {"plant_equations_branch_oracle"}
    table2 = {r["row"]: r for r in read_table(results / "tables" / "table2_angle_error.csv")}
    for m in ("nn", "kmpc"):  # the sweep rows are the default runs of Table II
        assert float(rows[f"eq29_sweep_{m}"]["mean_abs_error_rad"]) == pytest.approx(
            float(table2[f"slack_{m}"]["mean_abs_error_rad"]), rel=1e-9
        )

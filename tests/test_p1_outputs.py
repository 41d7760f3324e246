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


def test_the_seed_sweep_reproduces_the_config_seeds_tables_and_judges_each_claim(results, cfg, repo):
    import yaml

    from papers.p1_kmpc.registry import SWEEP_SEEDS

    rows = {int(r["seed"]): r for r in read_table(results / "tables" / "seed_sweep.csv")}
    assert sorted(rows) == list(SWEEP_SEEDS)
    at_config = rows[cfg["seed"]]  # the sweep's row of the config's seed is the workflow's main run
    table2 = {r["row"]: r for r in read_table(results / "tables" / "table2_angle_error.csv")}
    for name, r in table2.items():
        assert float(at_config[f"{name}_mean_abs_error_rad"]) == pytest.approx(
            float(r["mean_abs_error_rad"]), rel=1e-9
        )
    fig11 = {r["row"]: r for r in read_table(results / "tables" / "fig11_targets.csv")}
    for m in ex.TARGET_METHODS:
        assert float(at_config[f"fig11_{m}_max_angle_error"]) == pytest.approx(
            float(fig11[m]["max_angle_error"])
        )
    ident = {r["quantity"]: r["value"] for r in read_table(results / "tables" / "identification.csv")}
    ridge_row = next(k for k in ident if k.startswith("ridge chosen"))
    assert float(at_config["ridge"]) == float(ident[ridge_row])
    claims = yaml.safe_load((repo / "papers" / "p1_kmpc" / "published.yaml").read_text())["claims"]
    judged = {r["id"]: r["holds"] for r in read_table(results / "claims.csv")}
    for c in claims:
        assert at_config[f"holds_{c['id']}"] == judged[c["id"]], c["id"]
    # seeds vary it (two columns: at the table's four digits one can repeat over thirty seeds)
    nn = {(r["slack_nn_mean_abs_error_rad"], r["slack_nn_std_abs_error_rad"]) for r in rows.values()}
    assert len(nn) == len(rows)


def test_identification_ablation_holds_the_method_and_shows_eq27s_duplicate(results, repo):
    """The method's row (eq. 27, the config's ridge rule) is the identified model; eq. 27's lift duplicates
    x (rank one short of its columns), the min-max one does not."""
    rows = {r["row"]: r for r in read_table(results / "tables" / "ablation_identification.csv")}
    assert set(rows) == {
        f"{n}_{r}" for n in ("max_abs", "min_max") for r in ("held_out_repetition", "smallest_stable")
    }
    fig8 = {r["row"]: float(r["value"]) for r in read_table(results / "tables" / "fig8_fig9_kmpc.csv")}
    rule = load_paper_config(repo / "papers" / "p1_kmpc")["identification"]["ridge_rule"]
    method = rows[f"max_abs_{rule}"]
    assert float(method["one_step_error_min_rad"]) == pytest.approx(fig8["one_step_error_min_rad"])
    table2 = {r["row"]: r for r in read_table(results / "tables" / "table2_angle_error.csv")}
    assert float(method["kmpc_mean_abs_error_rad"]) == pytest.approx(
        float(table2["slack_kmpc"]["mean_abs_error_rad"])
    )
    for name, r in rows.items():
        short = int(r["lifted_columns"]) - int(r["lifted_rank"])
        assert short == (1 if name.startswith("max_abs") else 0), name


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

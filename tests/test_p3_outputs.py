"""Tests that read the workflow's outputs for paper 3 (run `snakemake all` or `bash run.sh test` first)."""

import json

import numpy as np
import pytest

from common.recording import read_scalars
from common.simulate import Trajectory
from common.tables import read_table
from papers.p3_dc_motor.experiments import closed_loop_metrics, open_loop_errors, transient_end
from papers.p3_dc_motor.registry import CONTROLLERS, PREDICTORS


@pytest.fixture
def results(results_of):
    return results_of("p3_dc_motor")


@pytest.fixture
def cfg(repo):
    from common.config import load_paper_config

    return load_paper_config(repo / "papers" / "p3_dc_motor")


def test_table2_is_what_the_closed_loop_runs_give(results, cfg):
    rows = read_table(results / "tables" / "table2_closed_loop.csv")
    table = {(r["controller"], r["predictor"]): r for r in rows}
    paper = cfg["mpc"]["paper_controller"]
    for controller in CONTROLLERS:
        for name in PREDICTORS:
            traj = Trajectory.load(results / "runs" / f"mpc_{controller}_{name}.npz")
            row = table[controller, name]
            assert (row["run"] == name) == (controller == paper)  # the comparison reads the paper's rows
            for key, value in closed_loop_metrics(traj, cfg["stepinfo"]).items():
                assert float(row[key]) == pytest.approx(value, rel=1e-3, nan_ok=True)


def test_open_loop_rmse_is_read_on_the_validation_run_not_the_identification_data(results, cfg):
    table = {r["predictor"]: r for r in read_table(results / "tables" / "open_loop_rmse.csv")}
    validation = Trajectory.load(results / "data" / "validation_step.npz")
    identification = Trajectory.load(results / "data" / "step_response.npz")
    assert not np.array_equal(validation.y, identification.y)
    with np.load(results / "runs" / "open_loop.npz") as run:
        np.testing.assert_array_equal(run["y"], validation.y[:, 0])
        t_settle = transient_end(run["t"], run["y"], cfg["validation"]["settling_threshold"])
        for name in PREDICTORS:
            errors = open_loop_errors(run["t"], run["y"], run[name], t_settle)
            for key, value in errors.items():
                assert float(table[name][key]) == pytest.approx(value, rel=1e-3)


def test_mpc_runs_respect_the_input_bounds_and_reach_the_reference(results, cfg):
    for run in (f"mpc_{c}_{p}" for c in CONTROLLERS for p in PREDICTORS):
        traj = Trajectory.load(results / "runs" / f"{run}.npz")
        u = traj.u[:-1, 0]
        assert u.min() >= cfg["mpc"]["u_min_v"] - 1e-6 and u.max() <= cfg["mpc"]["u_max_v"] + 1e-6
        late = traj.y[traj.t >= 5.0, 0]
        assert abs(late.mean() - cfg["mpc"]["reference_rpm"]) < 2.0, run  # offset-free on average


def test_koopman_models_read_the_state_out_of_the_lift(results):
    for name in ("Koopman_1", "Koopman_2", "Koopman_3"):
        model = json.loads((results / "models" / f"{name}.json").read_text())
        C = np.array(model["C"])
        assert C[0, 0] == 1.0 and np.all(C[0, 1:] == 0.0)
    assert np.array(json.loads((results / "models" / "Koopman_2.json").read_text())["A"]).shape == (3, 3)


def test_recordings_hold_the_runs(results):
    for controller in CONTROLLERS:
        for name in PREDICTORS:
            scalars = read_scalars(results / "recordings" / f"mpc_{controller}_{name}.rrd")
            traj = Trajectory.load(results / "runs" / f"mpc_{controller}_{name}.npz")
            base = f"/mpc_{controller}/{name}"
            np.testing.assert_allclose(scalars[f"{base}/speed_rpm"], traj.y[:, 0])
            np.testing.assert_allclose(scalars[f"{base}/input_v"], traj.u[:-1, 0])
            assert f"{base}/output_speed_rpm" in scalars
    open_loop = read_scalars(results / "recordings" / "open_loop.rrd")
    assert {f"/open_loop/speed/{n}_rpm" for n in ("motor", *PREDICTORS)} <= set(open_loop)


def test_the_seed_sweep_reproduces_the_config_seeds_tables_and_judges_each_claim(results, cfg, repo):
    import yaml

    rows = {int(r["seed"]): r for r in read_table(results / "tables" / "seed_sweep.csv")}
    assert len(rows) >= 10
    at_config = rows[cfg["seed"]]  # the sweep's row of the config's seed is the workflow's main run
    table2 = {r["run"]: r for r in read_table(results / "tables" / "table2_closed_loop.csv")}
    open_loop = {r["predictor"]: r for r in read_table(results / "tables" / "open_loop_rmse.csv")}
    for name in PREDICTORS:
        rmse = float(table2[name]["rmse_rpm"])
        assert float(at_config[f"{name}_rmse_rpm"]) == pytest.approx(rmse, rel=1e-3)
        assert float(at_config[f"{name}_open_loop_rmse_rpm"]) == pytest.approx(
            float(open_loop[name]["rmse_rpm"]), rel=1e-3
        )
    claims = yaml.safe_load((repo / "papers" / "p3_dc_motor" / "published.yaml").read_text())["claims"]
    judged = {r["id"]: r["holds"] for r in read_table(results / "claims.csv")}
    for c in claims:
        assert at_config[f"holds_{c['id']}"] == judged[c["id"]], c["id"]
    assert len({r["Koopman_3_open_loop_rmse_rpm"] for r in rows.values()}) == len(rows)  # seeds vary it


def test_every_mpc_run_of_a_seed_runs_on_one_bench_draw(results, cfg):
    """mpc.draws shared: Table II's runs, every predictor under every controller, share the supply and
    friction drawn for the seed (the paper's one motor), and the two step runs have draws of their own."""
    assert cfg["mpc"]["draws"] == "shared"
    rows = {r["run"]: r for r in read_table(results / "tables" / "bench_conditions.csv")}
    def drawn(name):
        return rows[name]["supply_voltage_v"], rows[name]["friction_scale"]

    runs = [n for n in rows if n.startswith("mpc_")]
    assert len(runs) == len(CONTROLLERS) * len(PREDICTORS)
    mpc = {drawn(n) for n in runs}
    assert len(mpc) == 1
    steps = {drawn(n) for n in ("step_response", "validation_step")}
    assert len(steps) == 2 and not steps & mpc


def test_the_open_loop_on_the_identification_record_is_each_models_own_fit(results, cfg):
    """open_loop_identification_rmse: each model driven by the identification run's own input, scored by
    ``open_loop_errors`` on that run with its own transient end (recomputed here from the saved run and
    models)."""
    from papers.p3_dc_motor.predictors import load_predictor

    run = Trajectory.load(results / "data" / "step_response.npz")
    t, y = run.t, run.y[:, 0]
    t_settle = transient_end(t, y, cfg["validation"]["settling_threshold"])
    table = {r["predictor"]: r for r in read_table(results / "tables" / "open_loop_identification_rmse.csv")}
    for name in PREDICTORS:
        *_, simulate = load_predictor(results / "models" / f"{name}.json")
        ours = open_loop_errors(t, y, simulate(y[0], run.u[:-1, 0]), t_settle)
        for column, value in ours.items():
            assert float(table[name][column]) == pytest.approx(value, rel=1e-3), (name, column)

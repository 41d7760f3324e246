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


@pytest.mark.parametrize("prefix", ["test", "validation", "arx_test"])
def test_regression_r_is_computed_from_the_estimates(results, prefix):
    """Every record's rows (and the ARX baseline's) are their estimates' RMSE and R."""
    est = dict(np.load(results / "runs" / "narx_estimates.npz"))
    rows = {r["row"]: r for r in read_table(results / "tables" / "narx_fit.csv")}
    for i, axis in enumerate("xyz"):
        m, e = est[f"{prefix}_measured"][2:, i], est[f"{prefix}_free_run"][2:, i]
        r = float(rows[f"{prefix}_free_run_{axis}"]["R"])
        assert r == pytest.approx(np.corrcoef(m, e)[0, 1], abs=1e-4)
        rmse = np.sqrt(np.mean((m - e) ** 2))
        assert float(rows[f"{prefix}_free_run_{axis}"]["rmse_mm"]) == pytest.approx(rmse, rel=1e-3)


def test_the_test_record_is_a_draw_of_its_own(results):
    """The errors are reported on a record neither the training nor its stop saw: the same design, drawn
    from its own streams, so its excitation differs from the other two records'."""
    records = {n: dict(np.load(results / "data" / f"{n}.npz")) for n in ("training", "validation", "test")}
    assert all(len(r["q"]) == len(records["test"]["q"]) for r in records.values())
    assert not np.allclose(records["test"]["q"], records["validation"]["q"])
    assert not np.allclose(records["test"]["q"], records["training"]["q"])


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


def test_the_paper_network_is_cascade_forward_and_trained_on_all_2798_pairs(results):
    from common.nn import FittedNet

    net = FittedNet.load(results / "models" / "narx.json")
    assert net.W0 is not None and net.W0.shape == (3, 18)
    structure = {r["row"]: r for r in read_table(results / "tables" / "table2_narx_structure.csv")}
    assert int(float(structure["training_samples"]["value"])) == 2798
    ablation = {r["variant"]: r for r in read_table(results / "tables" / "ablation_narx.csv")}
    assert set(ablation) == {"paper", "feedforward", "random_division"}
    assert ablation["paper"]["network"] == "cascade" and ablation["feedforward"]["network"] == "feedforward"


def test_the_controllers_gain_ranges_are_zti_of_the_tabled_ultimate_gains(results, repo):
    from common.config import load_paper_config
    from common.nn import FittedNet
    from papers.p2_narx_fuzzy import experiments as ex

    cfg = load_paper_config(repo / "papers" / "p2_narx_fuzzy")
    net = FittedNet.load(results / "models" / "narx.json")
    table = {r["row"]: r for r in read_table(results / "tables" / "ultimate_gain.csv")}
    q_home, x_home = ex.home_of(cfg, net)
    pid = ex.controller(cfg, net, x_home, "fuzzy")
    c = cfg["control"]
    for i, axis in enumerate("xyz"):
        row = table[f"{axis}, controller ({c['ultimate_cycle']}, {c['ultimate_gain']})"]
        assert pid.kp_range[0][i] == pytest.approx(float(row["Kp_min"]), rel=1e-3)
        assert pid.kd_range[1][i] == pytest.approx(float(row["Kd_max"]), rel=1e-3)


def test_the_seed_sweep_has_ten_seeds_and_judges_every_claim_at_each(results, repo):
    import yaml

    rows = read_table(results / "tables" / "seed_sweep.csv")
    assert len(rows) >= 10 and len({r["seed"] for r in rows}) == len(rows)
    claims = yaml.safe_load((repo / "papers" / "p2_narx_fuzzy" / "published.yaml").read_text())["claims"]
    summary = {r["quantity"]: r for r in read_table(results / "tables" / "seed_summary.csv")}
    for c in claims:
        held = sum(r[f"holds_{c['id']}"] == "True" for r in rows)
        assert float(summary[f"claim {c['id']}"]["mean"]) == pytest.approx(held / len(rows))
    from common.config import load_paper_config

    seed = load_paper_config(repo / "papers" / "p2_narx_fuzzy")["seed"]
    default = next(r for r in rows if int(r["seed"]) == seed)  # the config's seed: the tables' runs
    fit = {r["row"]: r for r in read_table(results / "tables" / "narx_fit.csv")}
    rmse = float(fit["test_free_run_x"]["rmse_mm"])
    assert float(default["free_run_rmse_x_mm"]) == pytest.approx(rmse, rel=1e-3)


def test_the_common_range_comes_from_the_smallest_ku_the_relay_found_on_the_arm(results, repo):
    """The controller's Ku and Tu (the config's default rule) are the smallest Ku among the axes on which the
    relay on the arm found a cycle, with that axis' Tu, for all three axes; every found cycle is tabled
    against the excitation's band."""
    from common.config import load_paper_config

    cfg = load_paper_config(repo / "papers" / "p2_narx_fuzzy")
    c = cfg["control"]
    assert (c["ultimate_cycle"], c["ultimate_gain"]) == ("relay_arm", "common")
    rows = read_table(results / "tables" / "ultimate_gain.csv")
    arm = [r for r in rows if r["source"] == "relay on the arm" and r["found"] == "True"]
    assert arm, "the relay found no cycle on the arm"
    smallest = min(arm, key=lambda r: float(r["Ku"]))
    used = [r for r in rows if r["source"].startswith("controller")]
    assert len(used) == 3
    for r in used:
        assert float(r["Ku"]) == pytest.approx(float(smallest["Ku"]))
        assert float(r["Tu_s"]) == pytest.approx(float(smallest["Tu_s"]))
    band = cfg["excitation"]["max_frequency_hz"]
    for r in arm:
        assert (r["above_band"] == "True") == (1.0 / float(r["Tu_s"]) > band)


def test_the_far_target_the_loops_ran_to_is_the_tabled_one_and_far_from_the_training_record(results):
    """The far loops' reference is the targets table's far row, and that row lies farther from the
    training record's tips than the near one (reachable: distance 0 to the arm's reach)."""
    targets = {r["row"]: r for r in read_table(results / "tables" / "targets.csv")}
    for name in ("near", "far"):
        run = Trajectory.load(results / "runs" / f"control_narx_{name}_fuzzy.npz")
        tabled = [float(targets[name][f"{a}_mm"]) for a in "xyz"]
        np.testing.assert_allclose(run.r[0], tabled, rtol=1e-3)
    assert float(targets["far"]["to_training_mm"]) > 10 * float(targets["near"]["to_training_mm"])
    assert float(targets["far"]["to_reachable_mm"]) < 1e-3


def test_the_far_approach_table_runs_the_figure_14_loop_on_the_line_to_the_far_target(results):
    """far_approach.csv's targets lie on the line from the model's home tip to the far target at the
    configured fractions, and its last row (fraction 1) is the far loop of Fig. 14 itself: the same
    target and the same run as control_response's narx_far_fuzzy and narx_far_fixed rows."""
    rows = read_table(results / "tables" / "far_approach.csv")
    far = {r["row"]: r for r in read_table(results / "tables" / "targets.csv")}["far"]
    end = np.array([float(far[f"{a}_mm"]) for a in "xyz"])
    start = Trajectory.load(results / "runs" / "control_narx_far_fuzzy.npz").y[0]
    response = {r["row"]: r for r in read_table(results / "tables" / "control_response.csv")}
    for r in rows:
        point = np.array([float(r[f"{a}_mm"]) for a in "xyz"])
        # the loop starts from the measured tip at home; the line starts from the model's steady tip there
        along = np.dot(point - start, end - start) / np.dot(end - start, end - start)
        assert abs(along - float(r["fraction"])) < 0.05
        if float(r["fraction"]) == 1.0:
            np.testing.assert_allclose(point, end, rtol=1e-6)
            same = response[f"narx_far_{r['gains']}"]
            for column in ("goals_on_limit_steps", "final_error_x_mm", "x_overshoot_pct"):
                assert float(r[column]) == pytest.approx(float(same[column]), rel=1e-9, abs=1e-12)

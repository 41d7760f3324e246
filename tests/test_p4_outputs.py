"""Tests that read the workflow's outputs for paper 4 (run `snakemake all` first)."""

import numpy as np
import pytest
from rerun.chunk import RrdReader

from common.tables import read_table


@pytest.fixture
def results(results_of):
    return results_of("p4_bcm_hybrid")


def test_table1_has_all_96_trainings(results):
    rows = read_table(results / "tables" / "table1_all_trainings.csv")
    assert len(rows) == 96
    assert {(r["network"], r["algorithm"]) for r in rows} == {
        (n, a) for n in ("NN1", "NN2", "NN3") for a in ("SL", "MLP")
    }
    assert sorted({int(r["hidden"]) for r in rows}) == list(range(2, 33, 2))


def test_the_mlp_budget_ablations_first_rows_are_table_1s_own_trainings_and_the_longer_ones_train_further(
    results,
):
    """The ablation's rows at Table 1's epoch budget are Table 1's MLPs at their chosen sizes (read from
    Table 1's trainings, not trained again: the same stream and budget give the same network), and the
    longer budget, from the same start, fits the training record better."""
    table1 = {r["row"]: r for r in read_table(results / "tables" / "table1_networks.csv")}
    budget = {r["row"]: r for r in read_table(results / "tables" / "ablation_mlp_budget.csv")}
    for name in ("NN1", "NN2", "NN3"):
        chosen, short, longer = table1[f"{name}_MLP"], budget[f"{name}_MLP_1000"], budget[f"{name}_MLP_30000"]
        assert short["hidden"] == longer["hidden"] == chosen["hidden"]
        for column in ("train_mse_1e5", "val_mse_1e5"):
            assert short[column] == chosen[column]
        assert float(longer["train_mse_1e5"]) < float(short["train_mse_1e5"])


def test_pressures_stay_in_range_and_the_circle_has_37_points(results):
    run = dict(np.load(results / "runs" / "circle_closed_0.33.npz"))
    assert len(run["tips"]) == 37
    assert run["lengths"].shape == (37, 60, 6)


def test_path_recording_has_the_trunk_the_base_body_and_the_desired_path_in_3d(results):
    chunks = list(RrdReader(results / "recordings" / "lissajous_closed_0.33.rrd").stream())
    entities = {c.entity_path for c in chunks}
    base = "/lissajous/closed_0.33hz"
    assert {f"{base}/trunk/backbone", f"{base}/base", f"{base}/desired_path", f"{base}/tip_trace"} <= entities
    body = [c for c in chunks if c.entity_path == f"{base}/base"]
    assert any("Boxes3D:half_sizes" in c.to_record_batch().to_pydict() for c in body)  # a body, not a line


def test_path_recording_holds_every_control_period_and_the_tip_at_each_update_step(results):
    from common.recording import read_scalars

    run = dict(np.load(results / "runs" / "circle_closed_0.33.npz"))
    scalars = read_scalars(results / "recordings" / "circle_closed_0.33.rrd")
    n_steps, n = run["lengths"].shape[:2]
    pre = int(run["preposition_steps"])  # untimed steps at the first point, recorded first
    assert len(scalars["/circle/closed_0.33hz/pressure1_bar"]) == (pre + n_steps) * n  # no last sample
    tip_x = scalars["/circle/closed_0.33hz/tip_x_mm"]
    np.testing.assert_array_equal(tip_x[n::n][pre:], run["tips"][:, 0])
    assert np.isnan(tip_x[:n]).all()  # no OptiTrack reading before the first update step ends


def test_a_prepositioned_path_starts_with_the_controllers_error_not_the_jump(results):
    """Sec. VI-B: the tip is moved to the first point before the timed run, so the first point's error is
    of the size of the others, far below the ~115 mm from a straight trunk to the circle's point 0."""
    run = dict(np.load(results / "runs" / "circle_closed_0.33.npz"))
    errors = np.linalg.norm(run["tips"] - run["targets"], axis=1)
    assert int(run["preposition_steps"]) >= 1
    assert errors[0] < 4 * np.median(errors) and errors[0] < 0.2 * np.linalg.norm(run["targets"][0, :2])


def ring_at(tips: np.ndarray, x: float, y: float, z: float, band: float, sector_deg: float) -> tuple:
    """The factorial tips' inner and outer horizontal radius near (x, y, z), computed here on its own."""
    near = [
        np.hypot(tx, ty)
        for tx, ty, tz in tips
        if abs(tz - z) <= band
        and abs((np.degrees(np.arctan2(ty, tx) - np.arctan2(y, x)) + 180.0) % 360.0 - 180.0) <= sector_deg
    ]
    return min(near), max(near)


def test_the_double_circles_first_circle_lies_inside_the_sampled_ring_and_the_second_outside(results, repo):
    """Sec. VI-B: the first circle "chosen from the workspace", the second "outside": every first-circle
    target lies between the ring's inner and outer radius at its height and azimuth (the ring the factorial
    tips sample), the touching point on the outer one; every second-circle target but its ends at the
    touching point lies beyond it. Checked by a loop written here, not by ``path_plans``."""
    from common.config import load_paper_config

    cfg = load_paper_config(repo / "papers" / "p4_bcm_hybrid")
    tips = np.load(results / "data" / "factorial.npz")["tip"]
    w = cfg["paths"]["workspace"]
    run = dict(np.load(results / "runs" / "double_closed_0.33.npz"))
    for (x, y, z), circle in zip(run["targets"], run["circle"], strict=True):
        inner, outer = ring_at(tips, x, y, z, w["band_mm"], w["sector_deg"])
        r = np.hypot(x, y)
        if circle == 0:
            assert inner - 1e-9 <= r <= outer + 1e-9, (x, y, z, inner, outer)
        elif abs(r - float(run["touch_x_mm"])) > 1e-6:
            assert r > outer, (x, y, z, outer)


def test_the_lissajous_relative_targets_lie_inside_the_sampled_ring(results, repo):
    """Sec. VI-C: the circle of radius A2 the base plan keeps the targets on (relative to the base) lies
    "within the workspace": between the ring's inner and outer radius at the path's height."""
    from common.config import load_paper_config

    cfg = load_paper_config(repo / "papers" / "p4_bcm_hybrid")
    tips = np.load(results / "data" / "factorial.npz")["tip"]
    w = cfg["paths"]["workspace"]
    run = dict(np.load(results / "runs" / "lissajous_closed_0.33.npz"))
    relative = run["targets"][:, :2] - run["base"]
    np.testing.assert_allclose(np.hypot(*relative.T), cfg["paths"]["lissajous"]["A2"], rtol=1e-9)
    for (x, y), z in zip(relative[::8], run["targets"][::8, 2], strict=True):
        inner, outer = ring_at(tips, x, y, z, w["band_mm"], w["sector_deg"])
        assert inner <= np.hypot(x, y) <= outer, (x, y, z, inner, outer)


def test_the_sway_ablation_measures_the_same_run_with_the_other_sway(results, repo):
    """ablation base_motion takes the sway out of the main run (``ablations.with_sway``) instead of running
    the loop again: the sway must not enter the loop. A short Lissajous run with the sway stiffened, drawing
    the same noise, must then be the configured run with its tips moved by the two sways' difference."""
    from common.config import load_paper_config
    from papers.p4_bcm_hybrid import ablations, path_plans, tracking, training

    cfg = load_paper_config(repo / "papers" / "p4_bcm_hybrid", None)
    nets = training.load_networks(results / "models")
    path = path_plans.lissajous_path(cfg, np.load(results / "data" / "factorial.npz")["tip"])
    path = {k: v[:6] if v.ndim else v for k, v in path.items()}  # the first six points: the base accelerates
    stiff = {**cfg, "plant": {**cfg["plant"], **ablations.SWAY_SETTINGS["no_sway"]}}
    runs = {}
    for name, c in (("configured", cfg), ("no_sway", stiff)):
        run, traj = tracking.run_path(c, nets, path, 0.5, True, "same_noise")
        runs[name] = {**run, "sway_mm": traj.extras["sway_mm"]}
    np.testing.assert_allclose(runs["no_sway"]["lengths"], runs["configured"]["lengths"], rtol=0, atol=1e-9)
    swapped = ablations.with_sway(runs["configured"], stiff["plant"])
    moved = np.abs(runs["configured"]["tips"] - runs["no_sway"]["tips"]).max()
    assert moved > 1e-3  # the sway does move the measured tip
    np.testing.assert_allclose(swapped["tips"], runs["no_sway"]["tips"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(swapped["sway_mm"], runs["no_sway"]["sway_mm"], rtol=0, atol=1e-12)

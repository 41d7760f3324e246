import numpy as np
import pytest

from common.config import load_paper_config
from papers.p1_kmpc import experiments as ex
from papers.p1_kmpc.methods import Method1


@pytest.fixture
def cfg(repo):
    return load_paper_config(repo / "papers" / "p1_kmpc")


def test_method1_inverts_the_tight_geometry_of_eq_6():
    m = Method1(wire_offset_mm=4.0, reel_radius_mm=6.0)
    assert m.step(None, [-0.3])[0] == pytest.approx(0.2)


@pytest.mark.parametrize("state, slack", [("tight", False), ("slack", True)])
def test_selective_scheme_switches_on_a_slack_plant_and_not_on_a_tight_one(cfg, state, slack):
    traj, ctl = ex.run_selective(cfg, state)
    assert ctl.wires_slack is slack
    assert ctl.modes[0] == "probe"
    assert ("kmpc" in ctl.modes) is slack and ("method1" in ctl.modes) is not slack
    assert ("collect" in ctl.modes) is slack
    errors = np.abs(ex.tracking_errors(traj))
    assert np.nanmean(errors) < 0.06  # it tracks the cosine once set up


def test_kmpc_predictor_is_stable_and_full_rank_on_the_sweep(cfg):
    sweep = ex.collect_sweep(cfg, "slack")
    model = ex.fit_model(cfg, sweep)
    x, _ = ex.identification_pairs(sweep)
    Z = model.lift(x[:-1, None])
    assert Z.shape[1] == 29 and np.linalg.matrix_rank(Z) == 29
    assert np.abs(model.eigenvalues).max() < 1.0


def test_kmpc_command_forgets_the_measured_angle_but_the_first_input_does_not(cfg):
    """The README's reason K-MPC ties with the NN: after Fig. 9's receding steps on a stable predictor the
    command is the model's equilibrium input for r, whatever angle the tube was measured at; the plain
    first input of one solve does depend on it."""
    sweep = ex.collect_sweep(cfg, "slack")
    model = ex.fit_model(cfg, sweep)
    receding, first = ex.kmpc(cfg, model), ex.controller_for(cfg, "kmpc_first_input", model)
    for r in (-0.25, 0.0, 0.2):
        commands = [receding.step([r + dy], [r])[0] for dy in (-0.15, 0.0, 0.15)]
        assert np.ptp(commands) < 1e-6
        first_inputs = [first.step([r + dy], [r])[0] for dy in (-0.15, 0.15)]
        assert abs(first_inputs[1] - first_inputs[0]) > 1e-3


def test_an_inverse_that_knows_the_loop_and_sees_the_tube_tracks_to_the_camera_noise(cfg):
    """The bound in the ablation table: the loop's branches from the plant's equations, chosen by the
    measured side, put the tube on the cosine to within a few camera-noise levels (~2e-3 rad)."""
    errors = np.abs(ex.tracking_errors(ex.run_cosine(cfg, "branch_oracle", "slack")))
    assert errors.mean() < 5e-3
    assert np.abs(ex.tracking_errors(ex.run_cosine(cfg, "method1", "slack"))).mean() > 10 * errors.mean()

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


def test_eq27_lift_starts_with_the_state_itself_and_duplicates_it(cfg):
    """Eq. (27): e [x, P_1(x / e), ..., P_28(x / e)] with e = max |x|: the first observable is x exactly (C
    picks it), the second e P_1(x / e) is x again, so the lift is one rank short of its 29 columns."""
    sweep = ex.collect_sweep(cfg, "slack")
    model = ex.fit_model(cfg, sweep)
    x, _ = ex.identification_pairs(sweep)
    Z = model.lift(x[:, None])
    np.testing.assert_array_equal(Z[:, 0], x)
    np.testing.assert_allclose(Z[:, 1], x, rtol=1e-15, atol=0)
    e = np.abs(x).max()
    np.testing.assert_allclose(Z[:, 2], e * (3 * (x / e) ** 2 - 1) / 2, atol=1e-15)
    assert Z.shape[1] == 29 and np.linalg.matrix_rank(Z) == 28
    assert model.C @ model.lift_state([0.123]) == pytest.approx(0.123, abs=0)


def test_the_duplicate_observable_leaves_the_minimum_norm_fit_unchanged(cfg):
    """Eq. (18)'s pseudo-inverse on the rank-deficient eq. (27) lift predicts what the same lift without the
    duplicate column predicts (min-norm least squares splits the weight; the fit is the same)."""
    from common.koopman import Dictionary, UserDefined, edmd_with_input

    sweep = ex.collect_sweep(cfg, "slack")
    x, u = ex.identification_pairs(sweep)
    ours = ex.fit_model(
        {
            **cfg,
            "identification": {
                **cfg["identification"],
                "ridge_rule": "held_out_repetition",
                "ridge_grid": [0.0],
            },
        },
        sweep,
    )
    full = ours.lift
    without = Dictionary([UserDefined(lambda X: full(X)[:, 2:])])
    other = edmd_with_input(x[:-1, None], x[1:, None], u[:, None], without)
    X, U = x[:-1, None], u[:, None]
    np.testing.assert_allclose(ours.one_step(X, U), other.one_step(X, U), atol=1e-9)


def test_the_ridge_rule_reads_the_identification_sweep_alone(cfg):
    """The ridge is chosen from the sweep's repetitions only: the rule gets the identification section and
    the sweep, nothing of the cosine, targets or MPC (a missing section would be a KeyError), and returns
    the same ridge; the rule is the same at every seed (held-out repetitions, config's grid)."""
    sweep = ex.collect_sweep(cfg, "slack")
    alone = {"identification": cfg["identification"]}
    assert ex.fit_model(alone, sweep).ridge == ex.fit_model(cfg, sweep).ridge
    assert ex.fit_model(alone, sweep).ridge in cfg["identification"]["ridge_grid"]


def test_the_smallest_stable_rule_says_when_no_ridge_of_its_grid_is_stable(cfg):
    """The min-max lift at ridge 0.1 has an unstable A: the rule raises NoStableRidge (the seed row then
    records no ridge for it), and picks that ridge once the grid holds a stable one."""
    from papers.p1_kmpc.methods import NoStableRidge, choose_ridge

    sweep = ex.collect_sweep(cfg, "slack")
    ident = {**cfg["identification"], "lift_normalisation": "min_max", "ridge_rule": "smallest_stable"}
    with pytest.raises(NoStableRidge):
        choose_ridge(sweep["measured"], sweep["u"][1:], {**ident, "ridge_grid": [0.1]})
    assert choose_ridge(sweep["measured"], sweep["u"][1:], {**ident, "ridge_grid": [0.1, 1.0]}) == 1.0


def test_kmpc_command_forgets_the_measured_angle_but_the_first_input_does_not(cfg):
    """Why K-MPC ties with the NN: after Fig. 9's receding steps, each re-lifting the model's next angle,
    the command no longer depends on the angle the tube was measured at; the plain first input of one
    solve does, and so does the command when the lifted state propagates between the steps (the
    reading ``verification.relift: false``)."""
    sweep = ex.collect_sweep(cfg, "slack")
    model = ex.fit_model(cfg, sweep)
    receding, first = ex.kmpc(cfg, model), ex.controller_for(cfg, "kmpc_first_input", model)
    for r in (-0.25, 0.0, 0.2):
        commands = [receding.step([r + dy], [r])[0] for dy in (-0.15, 0.0, 0.15)]
        assert np.ptp(commands) < 1e-6
        first_inputs = [first.step([r + dy], [r])[0] for dy in (-0.15, 0.15)]
        assert abs(first_inputs[1] - first_inputs[0]) > 1e-3
    propagated = ex.kmpc({**cfg, "verification": {**cfg["verification"], "relift": False}}, model)
    commands = [propagated.step([0.2 + dy], [0.2])[0] for dy in (-0.15, 0.15)]
    assert abs(commands[1] - commands[0]) > 1e-4


def test_an_inverse_that_knows_the_loop_and_sees_the_tube_tracks_to_the_camera_noise(cfg):
    """The bound in the ablation table: the loop's branches from the plant's equations, chosen by the
    measured side, put the tube on the cosine to within a few camera-noise levels (~2e-3 rad)."""
    errors = np.abs(ex.tracking_errors(ex.run_cosine(cfg, "branch_oracle", "slack")))
    assert errors.mean() < 5e-3
    assert np.abs(ex.tracking_errors(ex.run_cosine(cfg, "method1", "slack"))).mean() > 10 * errors.mean()

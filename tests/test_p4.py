"""Paper 4: kinematics (eq. 2 and its inverse, eq. 3 against Webster and Jones), the plant's physics
(total length, hysteresis memory, saturation) and the PI's convergence on the linear model of eq. (25)."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from common.config import load_paper_config
from common.kinematics import cc_transform
from papers.p4_bcm_hybrid.control import CascadedPI, arc_to_nn, nn_to_arc
from papers.p4_bcm_hybrid.kinematics import arc_parameters, bellow_lengths, forward, segment_transform
from papers.p4_bcm_hybrid.plant import PneumaticTrunk, make_plant, saturate

#: the configured trunk's parameters; tests vary one of them
TRUNK = make_plant(load_paper_config(Path(__file__).parents[1] / "papers" / "p4_bcm_hybrid")["plant"]).p


def random_arcs(rng, n):
    return np.column_stack(
        [rng.uniform(90, 130, n), rng.uniform(-np.pi, np.pi, n), rng.uniform(1e-4, 8e-3, n)]
    )


def test_arc_parameters_to_lengths_to_arc_parameters_round_trips(rng):
    arcs = random_arcs(rng, 500)
    back = arc_parameters(bellow_lengths(arcs, 25.0), 25.0)
    np.testing.assert_allclose(back[:, 0], arcs[:, 0], atol=1e-9)
    np.testing.assert_allclose(np.angle(np.exp(1j * (back[:, 1] - arcs[:, 1]))), 0.0, atol=1e-9)
    np.testing.assert_allclose(back[:, 2], arcs[:, 2], rtol=1e-9)


def test_segment_position_matches_webster_and_jones(rng):
    for s, beta, kappa in random_arcs(rng, 100):
        theta = kappa * s
        wj = cc_transform([theta * np.cos(beta), theta * np.sin(beta)], s)
        T = segment_transform((s, beta, kappa))
        np.testing.assert_allclose(T[:3, 3], wj[:3, 3], atol=1e-9)
        np.testing.assert_allclose(T[:3, 2], wj[:3, 2], atol=1e-12)  # the tangent at the head
        np.testing.assert_allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3), atol=1e-12)


def test_network_arc_coding_round_trips(rng):
    arcs = random_arcs(rng, 200)
    np.testing.assert_allclose(nn_to_arc(arc_to_nn(arcs))[:, [0, 2]], arcs[:, [0, 2]], rtol=1e-12)


def test_the_central_wire_conserves_the_total_length(rng):
    p = TRUNK
    trunk = PneumaticTrunk(p, 0.05)
    trunk.reset(rng)
    for pressures in rng.uniform(0, 2, size=(50, 6)):
        trunk.hold(pressures, 60)
        s1, s2 = trunk.lengths[:3].mean(), trunk.lengths[3:].mean()
        assert s1 + s2 == pytest.approx(p.total_length_mm, abs=1e-9)


def test_hysteresis_gives_different_lengths_for_the_same_pressure_from_different_histories():
    p = dataclasses.replace(TRUNK, length_noise_mm=0.0)
    target = np.full(6, 1.0)
    lengths = []
    for before in (np.zeros(6), np.full(6, 2.0)):
        trunk = PneumaticTrunk(p, 0.05)
        trunk.reset(np.random.default_rng(0))
        trunk.hold(np.r_[before[:3], np.zeros(3)], 100)
        lengths.append(trunk.hold(np.r_[target[:3], np.zeros(3)], 100))
    assert np.abs(lengths[0] - lengths[1]).max() > 0.5  # mm: the memory of the earlier pressure


def test_saturation_of_eq_11_keeps_every_pressure_in_range(rng):
    for p_hat in rng.uniform(-3, 6, size=(500, 6)):
        p, eps = saturate(p_hat, 2.0)
        assert np.all(p >= 0.0) and np.all(p <= 2.0 + 1e-12)
        if np.max(p_hat) > 2.0:
            assert eps == pytest.approx(2.0 / np.max(p_hat))
            np.testing.assert_allclose(p, np.maximum(p_hat, 0) * eps)


def test_pi_converges_on_the_linear_model_of_eq_25_when_condition_43_holds(rng, monkeypatch):
    """The forward network replaced by the linear model's steady-state gain J = C (I - A)^-1 B."""
    J = np.diag(rng.uniform(10, 20, 6))
    import papers.p4_bcm_hybrid.control as control

    monkeypatch.setattr(control, "input_jacobian", lambda net, p: J.copy())
    a = 0.9  # x(t+1) = A x + B P, l = C x with A = a I, B = (1 - a) J, C = I
    pi = CascadedPI(None, eta=0.01, w_p=4e-5, w_i=1e-8, k0=0.02, p_max=1e9, rule="reset")
    x = np.zeros(6)
    l_d = rng.uniform(1, 5, 6)  # reachable with pressures >= 0
    p = np.zeros(6)
    pi.start_step(l_d, x, p, 1.0)
    assert pi.checks[-1]["cond43"] < 1.0 and pi.checks[-1]["cond44"] <= 1.0
    for _ in range(2000):
        p = pi.step(x, p)
        x = a * x + (1 - a) * J @ p
    np.testing.assert_allclose(x, l_d, atol=1e-3)


def test_forward_kinematics_composes_the_segments():
    arcs = [(110.0, 0.3, 0.004), (105.0, -1.0, 0.006)]
    fk = forward(arcs)
    np.testing.assert_allclose(fk["T2"], segment_transform(arcs[0]) @ segment_transform(arcs[1]), atol=1e-12)
    np.testing.assert_allclose(fk["x2p"], segment_transform(arcs[1])[:3, 3])


def test_the_accumulating_rule_with_eta_zero_keeps_the_gains_fixed(rng, monkeypatch):
    """Eq. (19) with eta = 0 changes nothing: K_P stays K_P0 = k0 J^+ and K_I stays 0 over many update
    steps; with eta > 0 the gains accumulate (K <- K + dK)."""
    import papers.p4_bcm_hybrid.control as control

    J = np.diag(rng.uniform(10, 20, 6))
    monkeypatch.setattr(control, "input_jacobian", lambda net, p: J.copy())
    moved = {}
    for eta in (0.0, 0.01):
        pi = CascadedPI(None, eta=eta, w_p=4e-5, w_i=1e-8, k0=0.02, p_max=1e9)
        p, x = np.zeros(6), np.zeros(6)
        for _ in range(5):
            pi.start_step(rng.uniform(1, 5, 6), x, p, 1.0)
            for _ in range(10):
                p = pi.step(x, p)
                x = 0.9 * x + 0.1 * J @ p
        if eta == 0.0:
            np.testing.assert_array_equal(pi.K_P, pi.K_P0)
            np.testing.assert_array_equal(pi.K_I, np.zeros((6, 6)))
        moved[eta] = pi.checks[-1]["K_P_moved_rel"]
    assert moved[0.0] == 0.0 < moved[0.01]


def test_rigid_body_centroids_lie_on_the_backbone_within_the_marker_noise(rng):
    """Sec. V: each rigid body's centroid is a backbone point (base, hub, tip); with the paper's 0.137 mm
    mean marker error the centroids scatter about it by sigma / sqrt(3) per axis, no more."""
    trunk = make_plant(load_paper_config(Path(__file__).parents[1] / "papers" / "p4_bcm_hybrid")["plant"])
    trunk.reset(rng)
    sigma = trunk.p.marker_sigma_mm
    for p in rng.uniform(0, 1.8, (20, 6)):
        trunk.hold(p, 60)
        fk = forward(trunk.arcs)
        points = np.array([np.zeros(3), fk["x1"], fk["x2"]])
        np.testing.assert_allclose(trunk.rigid_bodies(noisy=False).mean(axis=1), points, atol=1e-9)
        offset = trunk.rigid_bodies().mean(axis=1) - points
        assert np.abs(offset).max() < 5 * sigma / np.sqrt(3)


def test_the_posture_from_the_rigid_bodies_recomposes_the_tip(rng):
    """x2 = f(x1, x2') (eqs. 4-7): the postures the rigid bodies give recompose the tip exactly when
    noise-free (the hub's orientation is that of the arc to x1, eq. 3)."""
    from papers.p4_bcm_hybrid.kinematics import compose_postures, posture_from_rigid_bodies

    trunk = make_plant(load_paper_config(Path(__file__).parents[1] / "papers" / "p4_bcm_hybrid")["plant"])
    trunk.reset(rng)
    for p in rng.uniform(0, 1.8, (20, 6)):
        trunk.hold(p, 60)
        q = posture_from_rigid_bodies(trunk.rigid_bodies(noisy=False))
        np.testing.assert_allclose(compose_postures(q["x1"][None], q["x2p"][None])[0], q["x2"], atol=1e-9)


def test_base_acceleration_sways_the_tip_and_the_sway_dies_out(rng):
    """The sway mode: a base step makes the tip swing (it lags, then rings), and it decays with the damping;
    the base itself arrives where commanded."""
    trunk = make_plant(load_paper_config(Path(__file__).parents[1] / "papers" / "p4_bcm_hybrid")["plant"])
    trunk.reset(rng)
    trunk.move_base([20.0, 0.0])
    sway = []
    for _ in range(400):
        trunk.step(np.zeros(6))
        sway.append(trunk.sway_xy[0])
    assert min(sway) < -0.1  # the tip lags the accelerating base
    assert abs(sway[-1]) < 1e-2 * abs(min(sway))
    np.testing.assert_allclose(trunk.base_xy, [20.0, 0.0], atol=1e-3)


def test_the_integral_restarts_at_each_update_step_only_in_that_reading(rng, monkeypatch):
    """controller.integral: run_long sums e from the run's start (eq. 15 as read); per_update_step from
    each update step's start. Both rules accumulate the same errors within a step."""
    import papers.p4_bcm_hybrid.control as control

    J = np.diag(rng.uniform(10, 20, 6))
    monkeypatch.setattr(control, "input_jacobian", lambda net, p: J.copy())
    sums = {}
    for integral in ("run_long", "per_update_step"):
        pi = CascadedPI(None, eta=0.0, w_p=4e-5, w_i=1e-8, k0=0.02, p_max=1e9, integral=integral)
        p, x = np.zeros(6), np.zeros(6)
        for _ in range(3):
            pi.start_step(np.full(6, 2.0), x, p, 1.0)
            for _ in range(4):
                p = pi.step(x, p)
        sums[integral] = pi.e_int.copy()
    np.testing.assert_allclose(sums["per_update_step"], 4 * 2.0 * np.ones(6))  # one step's four samples
    np.testing.assert_allclose(sums["run_long"], 12 * 2.0 * np.ones(6))  # all three steps'
    with pytest.raises(ValueError, match="unknown integral"):
        CascadedPI(None, eta=0.0, w_p=0, w_i=0, k0=0.02, p_max=1.0, integral="sometimes")


def test_the_controller_leaves_eq11_to_the_valves_unless_it_clips_per_channel(monkeypatch):
    """With ``saturation: eq11`` the cascaded PI returns P_hat as it is and the valves' eq. (11) scales
    every channel by the one factor P_allowable / P_max (epsilon < 1); ``per_channel`` clips each channel
    first, so eq. (11) has nothing to scale (epsilon 1). Either way the integral is held while saturated."""
    import papers.p4_bcm_hybrid.control as control

    monkeypatch.setattr(control, "input_jacobian", lambda net, p: np.eye(6))
    out = {}
    for saturation in ("eq11", "per_channel"):
        pi = CascadedPI(None, eta=0.0, w_p=0.0, w_i=0.0, k0=0.5, p_max=2.0, saturation=saturation)
        pi.start_step(np.zeros(6), np.zeros(6), np.ones(6), 1.0)
        l_a = -np.array([3.0, 1.0, 0.5, -4.0, 1.0, 0.0])  # errors e = l_d - l_a = -l_a
        out[saturation] = pi.step(l_a, np.ones(6))  # P_hat = 1 + 0.5 e
        np.testing.assert_array_equal(pi.e_int, np.zeros(6))  # saturated: the integral held
    p_hat = 1.0 + 0.5 * np.array([3.0, 1.0, 0.5, -4.0, 1.0, 0.0])
    np.testing.assert_allclose(out["eq11"], p_hat)
    applied, eps = saturate(out["eq11"], 2.0)
    assert eps == pytest.approx(2.0 / 2.5)
    np.testing.assert_allclose(applied, np.maximum(p_hat, 0.0) * 2.0 / 2.5)  # one factor for all channels
    applied, eps = saturate(out["per_channel"], 2.0)
    assert eps == 1.0
    np.testing.assert_allclose(applied, np.clip(p_hat, 0.0, 2.0))


def test_eq9_output_change_term_enters_the_sl_gradient_as_written(rng):
    """W2 of the H-O sub-network zeroes the gradient of eq. (9)'s risk 1/2 ||T - Ha W2||^2 + 1/2 lambda
    (||W2||^2 + sum_l ||r_(l+1) - r_l||^2), computed here by central differences on the risk itself;
    without the Delta Omega term that gradient is not zero at the plain damped least squares."""
    from papers.p4_bcm_hybrid.networks import sl_output_weights

    Ha = np.hstack([rng.uniform(0, 1, (40, 5)), np.ones((40, 1))])
    T = rng.normal(size=(40, 2))
    lam = 0.3

    def risk(W):
        r = Ha @ W
        return 0.5 * np.sum((T - r) ** 2) + 0.5 * lam * (np.sum(W**2) + np.sum(np.diff(r, axis=0) ** 2))

    def gradient(W, h=1e-6):
        g = np.zeros_like(W)
        for idx in np.ndindex(W.shape):
            d = np.zeros_like(W)
            d[idx] = h
            g[idx] = (risk(W + d) - risk(W - d)) / (2 * h)
        return g

    np.testing.assert_allclose(gradient(sl_output_weights(Ha, T, lam, output_change=True)), 0.0, atol=1e-6)
    assert np.abs(gradient(sl_output_weights(Ha, T, lam, output_change=False))).max() > 1e-2


def test_p0_selection_returns_the_in_range_solution_of_least_pressure_variation():
    """A known answer: linear pressures P = A x + b over parameters x whose solutions for the target are
    C x = d. The selection must return the QP's solution min ||P - reference||^2, C x = d, 0 <= P <= 2,
    solved independently by cvxpy; here the nearest solution to the reference is out of range, so the
    answer lies on the range's edge, and the network's own set (x0) is out of range too."""
    import cvxpy as cp

    from papers.p4_bcm_hybrid.control import least_variation_pressures

    A = np.array([[1.0, 0.0, 0.5], [0.0, 1.0, 0.5], [1.0, 1.0, 0.0], [0.5, 0.0, 1.0]])
    b = np.array([0.2, -0.1, 0.0, 0.3])
    C, d = np.array([[1.0, -1.0, 0.5]]), np.array([0.4])
    reference = np.array([3.5, 0.0, 1.0, 3.5])
    x0 = np.array([0.4, 0.0, 0.0])
    assert np.min(A @ x0 + b) < 0.0  # the start's set is out of range
    x = cp.Variable(3)
    P = A @ x + b
    cp.Problem(cp.Minimize(cp.sum_squares(P - reference)), [C @ x == d, P >= 0, P <= 2]).solve()
    chosen = least_variation_pressures(lambda X: X @ A.T + b, lambda X: X @ C.T - d, x0, reference, 2.0,
                                       bounds=[(-5.0, 5.0)] * 3)  # fmt: skip
    assert chosen.feasible
    np.testing.assert_allclose(chosen.pressures, P.value, atol=1e-5)
    free = cp.Variable(3)
    cp.Problem(cp.Minimize(cp.sum_squares(A @ free + b - reference)), [C @ free == d]).solve()
    assert np.max(A @ free.value + b) > 2.0  # the range is what moved the answer


def test_batched_arcs_take_the_same_values_with_or_without_a_straight_row(rng):
    """arcs_to_points and segment_frames compute only the bent case when no row is straight: a bent row's
    arc and frame are the same, bit for bit, in a batch that has a straight row (the general case)."""
    from papers.p4_bcm_hybrid.kinematics import arcs_to_points, segment_frames

    points = np.vstack([rng.uniform(-40, 40, (5, 3)) + [0, 0, 100], [0.0, 0.0, 107.0]])
    arcs = arcs_to_points(points)
    np.testing.assert_array_equal(arcs_to_points(points[:5]), arcs[:5])
    np.testing.assert_array_equal(arcs[5], [107.0, 0.0, 0.0])
    R, p = segment_frames(arcs)
    R_bent, p_bent = segment_frames(arcs[:5])
    np.testing.assert_array_equal(R_bent, R[:5])
    np.testing.assert_array_equal(p_bent, p[:5])
    np.testing.assert_allclose(p, points, atol=1e-9)  # eq. (3) inverts arcs_to_points


@pytest.mark.parametrize("select", ["nearest_network", "nearest_previous"])
def test_the_run_time_ik_batches_its_differences_without_changing_the_posture(rng, select):
    """The run-time IK readings hand least_squares' forward differences to one batched evaluation
    (``workers``): a batch's rows are the single postures' residuals bit for bit, so the solver sees the
    same Jacobian and returns the posture its own differences give, to the last bit."""
    from scipy.optimize import least_squares

    from common.nn import MinMax
    from papers.p4_bcm_hybrid.control import HybridIK
    from papers.p4_bcm_hybrid.networks import SigmoidNet

    lo = np.array([-40.0, -40.0, 80.0, -40.0, -40.0, 80.0])  # NN_1's output range: the postures' bounds
    hi = np.array([40.0, 40.0, 125.0, 40.0, 40.0, 125.0])
    tips = MinMax(np.array([-60.0, -60.0, 150.0]), np.array([60.0, 60.0, 240.0]))
    nn1 = SigmoidNet(rng.normal(size=(4, 8)), rng.normal(size=(9, 6)), tips, MinMax(lo, hi))
    ik = HybridIK(nn1, nn1, nn1, d=10.0, total_length=220.0, select=select)
    Q = rng.uniform(lo, hi, size=(7, 6))
    tip = np.array([12.0, -8.0, 205.0])
    batched = ik.reach_residuals(Q, tip)
    for q, row in zip(Q, batched, strict=True):
        np.testing.assert_array_equal(ik.reach_residual(q, tip), row)
    previous = rng.uniform(lo, hi)
    anchor = previous if select == "nearest_previous" else nn1.predict(tip[None, :])[0]
    weight = np.sqrt(ik.penalty)
    own = least_squares(lambda q: np.r_[ik.reach_residual(q, tip), weight * (q - anchor)],
                        np.clip(anchor, lo, hi), bounds=(lo, hi), xtol=1e-10).x  # fmt: skip
    np.testing.assert_array_equal(ik.posture(tip, previous), own)


def test_the_trunk_never_reaches_past_its_physical_bound_and_comes_within_reach_of_it():
    """Property: at random pressures (full pressure among them) the tip, sway taken out, stays within both
    segments at full extension plus the marker radius; the bound is not loose by more than a factor of two."""
    from papers.p4_bcm_hybrid.plant import reach_bound, tip_from_base

    cfg = load_paper_config(Path(__file__).parents[1] / "papers" / "p4_bcm_hybrid")
    trunk = make_plant(cfg["plant"])
    trunk.reset(np.random.default_rng(3))
    states = []
    for p in [np.full(6, 2.0), *np.random.default_rng(4).uniform(0.0, 2.0, (30, 6))]:
        for _ in range(20):
            trunk.step(p)
        states.append(trunk.true_state)
    distance = tip_from_base({k: np.array([s[k] for s in states]) for k in ("tip_mm", "base_mm", "sway_mm")})
    limit = reach_bound(trunk.p).limit
    assert np.all(distance <= limit) and distance.max() > limit / 2


def test_table1s_sl_and_mlp_of_one_size_start_from_the_same_weights():
    """Common random numbers in Table 1: by default a size's SL and MLP trainings draw from one stream, and
    both trainers draw W1 first (SL's first round keeps it; an MLP that does not learn keeps it too);
    the reading ``own`` gives each algorithm its own stream."""
    from common.workflow import rng_for
    from papers.p4_bcm_hybrid.networks import train_mlp_momentum, train_separate_learning
    from papers.p4_bcm_hybrid.training import initial_stream

    cfg = load_paper_config("papers/p4_bcm_hybrid")
    assert initial_stream(cfg, "NN2", "SL", 8) == initial_stream(cfg, "NN2", "MLP", 8)
    own = {**cfg, "networks": {**cfg["networks"], "init_draws": "own"}}
    assert initial_stream(own, "NN2", "SL", 8) != initial_stream(own, "NN2", "MLP", 8)
    X, T = np.random.default_rng(0).uniform(size=(40, 3)), np.random.default_rng(1).uniform(size=(40, 3))
    stream = initial_stream(cfg, "NN2", "SL", 8)
    sl, _ = train_separate_learning(X, T, 8, rng_for(1, stream), iterations=1, keep="last")
    mlp, _ = train_mlp_momentum(X, T, 8, rng_for(1, stream), learning_rate=0.0, momentum=0.0, epochs=1)
    np.testing.assert_array_equal(sl.W1, mlp.W1)


def test_ring_clearance_is_a_loop_over_every_tip_at_every_point(rng):
    """``ring_clearance`` leaves out the tips outside every point's height band before it compares them:
    its values equal, bit for bit, a loop written here over every tip for each point, at points of several
    heights (some with no tip near: minus infinity)."""
    from papers.p4_bcm_hybrid.path_plans import ring_clearance

    tips = np.column_stack([rng.uniform(-150, 150, (3000, 2)), rng.uniform(120, 200, 3000)])
    points = np.column_stack([rng.uniform(-120, 120, 40), rng.uniform(-120, 120, 40),
                              rng.choice([110.0, 140.0, 165.5, 199.0, 230.0], 40)])  # fmt: skip
    band, sector = 5.0, 10.0
    expected = []
    for x, y, z in points:
        near = []
        for tx, ty, tz in tips:
            off = (np.arctan2(ty, tx) - np.arctan2(y, x) + np.pi) % (2 * np.pi) - np.pi
            if abs(tz - z) <= band and abs(off) <= np.deg2rad(sector):
                near.append(np.hypot(tx, ty))
        r = np.hypot(x, y)
        expected.append(min(r - min(near), max(near) - r) if near else -np.inf)
    got = ring_clearance(points, tips, band, sector)
    assert np.isneginf(got).any() and np.isfinite(got).any()
    np.testing.assert_array_equal(got, expected)


def test_a_seed_rows_path_is_placed_once_and_each_run_gets_its_own_arrays(rng):
    """``sweep.placed_path`` places a path once per row (its later runs read the kept one, equal to a fresh
    placement), hands each run copies, and raises an unplaceable path's ``OutsideWorkspace`` every time."""
    from papers.p4_bcm_hybrid import path_plans
    from papers.p4_bcm_hybrid.sweep import placed_path

    cfg = load_paper_config(Path(__file__).parents[1] / "papers" / "p4_bcm_hybrid")
    r, a = 150.0 * np.sqrt(rng.uniform(0, 1, 4000)), rng.uniform(-np.pi, np.pi, 4000)
    tips = np.column_stack([r * np.cos(a), r * np.sin(a), rng.uniform(150, 180, 4000)])  # a full disc
    placed = {}
    first = placed_path(placed, "lissajous", cfg, tips)
    first["targets"][:] = 0.0  # a run's copy: changing it changes nothing kept
    again, fresh = placed_path(placed, "lissajous", cfg, tips), path_plans.lissajous_path(cfg, tips)
    assert set(again) == set(fresh)
    for key in fresh:
        np.testing.assert_array_equal(again[key], fresh[key])
    on_axis = np.column_stack([np.zeros(50), np.zeros(50), np.linspace(150, 180, 50)])  # no ring to hold it
    for _ in range(2):
        with pytest.raises(path_plans.OutsideWorkspace):
            placed_path(placed, "double", cfg, on_axis)
    assert isinstance(placed["double"], path_plans.OutsideWorkspace)

"""The OSQP fast path against cvxpy (Clarabel, an interior-point solver) stating the same problem."""

import sys

import cvxpy as cp
import numpy as np
import pytest

from common.mpc import (
    KalmanMPCController,
    LinearMPC,
    PolishNoticeFilter,
    output_disturbance_kalman,
    prediction_matrices,
)


def reference_solution(A, B, C, N, Q, R, umin, umax, ymin, ymax, z0, r, d, rho, rho1):
    n, m = B.shape
    U = cp.Variable((N, m))
    eps = cp.Variable(nonneg=True)
    z = z0
    cost, cons = 0, [U >= umin, U <= umax]
    for i in range(N):
        z = A @ z + B @ U[i]
        y = C @ z + d
        cost += Q * cp.sum_squares(y - r) + R * cp.sum_squares(U[i])
        cons += [y <= ymax + eps, y >= ymin - eps]
    cost += rho * cp.square(eps) + rho1 * eps
    cp.Problem(cp.Minimize(cost), cons).solve(solver=cp.CLARABEL, tol_gap_abs=1e-10, tol_gap_rel=1e-10,
                                               tol_feas=1e-10)  # fmt: skip
    return U.value


def random_model(rng, n):
    A = rng.normal(size=(n, n))
    A *= 0.98 / max(abs(np.linalg.eigvals(A)))
    return A, rng.normal(size=(n, 1)), np.eye(1, n)


@pytest.mark.parametrize("n", [3, 30])
def test_fast_path_first_input_equals_cvxpy_with_active_bounds(rng, n):
    A, B, C = random_model(rng, n)
    N, Q, R = 20, 5.0, 0.1
    mpc = LinearMPC(A, B, C, N, Q, R, u_min=-0.5, u_max=0.5, y_min=-1.0, y_max=1.0, soft_quadratic=1e3,
                    soft_linear=1e3)  # fmt: skip
    active_u = active_y = 0
    for trial in range(8):
        z0 = rng.normal(size=n) * 2
        r = rng.uniform(-1.5, 1.5)
        d = rng.uniform(-0.2, 0.2)
        U = mpc.solve_sequence(z0, r, d)
        ref = reference_solution(A, B, C, N, Q, R, -0.5, 0.5, -1.0, 1.0, z0, np.array([r]), d, 1e3, 1e3)
        assert abs(U[0, 0] - ref[0, 0]) < 1e-5, f"trial {trial}"
        active_u += np.any(np.isclose(np.abs(U), 0.5, atol=1e-6))
        y = mpc.predict(z0, U, d)
        active_y += np.any(np.abs(y) > 1.0 - 1e-6)
    assert active_u > 0 and active_y > 0  # the comparison exercised both kinds of bound


def test_unconstrained_solution_is_the_closed_form(rng):
    A, B, C = random_model(rng, 4)
    N, Q, R = 10, 2.0, 0.5
    mpc = LinearMPC(A, B, C, N, Q, R, u_min=-1e6, u_max=1e6)
    z0, r = rng.normal(size=4), 0.3
    Phi, Gamma = prediction_matrices(A, B, C, N)
    H = Q * Gamma.T @ Gamma + R * np.eye(N)
    U_star = np.linalg.solve(H, Q * Gamma.T @ (r - Phi @ z0))
    np.testing.assert_allclose(mpc.solve_sequence(z0, r)[:, 0], U_star, atol=1e-6)


def test_a_solve_with_no_active_bound_prints_nothing_and_other_output_passes(rng, capsys):
    A, B, C = random_model(rng, 4)
    mpc = LinearMPC(A, B, C, 10, 2.0, 0.5, u_min=-1e6, u_max=1e6)  # polishing on, no bound active
    for _ in range(3):
        mpc.solve_sequence(rng.normal(size=4), 0.3)
    assert capsys.readouterr().out == ""  # osqp 1.x writes its polish notice here on each such solve
    stream = PolishNoticeFilter(sys.stdout)
    stream.write(PolishNoticeFilter.NOTICE)
    stream.write("OSQP warning: anything else\n")
    assert capsys.readouterr().out == "OSQP warning: anything else\n"


def test_prediction_matrices_match_simulation(rng):
    A, B, C = random_model(rng, 5)
    Phi, Gamma = prediction_matrices(A, B, C, 7)
    z0, U = rng.normal(size=5), rng.normal(size=7)
    z, ys = z0, []
    for u in U:
        z = A @ z + B[:, 0] * u
        ys.append(C @ z)
    np.testing.assert_allclose(Phi @ z0 + Gamma @ U, np.concatenate(ys), atol=1e-12)


def test_soft_output_bounds_keep_an_infeasible_problem_solvable():
    """y must exceed 5 but the input can give at most 1: the slack takes the violation, OSQP solves."""
    mpc = LinearMPC([[0.5]], [[1.0]], [[1.0]], 5, 1.0, 0.0, u_min=0, u_max=1, y_min=5, y_max=10)
    u = mpc.solve(np.array([0.0]), 7.0)
    assert u[0] == pytest.approx(1.0, abs=1e-6)
    assert mpc.last_status.startswith("solved")


def test_bad_horizon_is_refused():
    with pytest.raises(ValueError, match="horizon"):
        LinearMPC([[1.0]], [[1.0]], [[1.0]], 0, 1.0, 1.0, 0, 1)


def matlab_reference(A, B, C, N, Nc, Q, R_du, umin, umax, ymin, ymax, rho, z0, r, d, u_prev):
    """MATLAB's problem stated move by move in cvxpy: Nc moves, the input held after them."""
    du = cp.Variable(Nc)
    eps = cp.Variable(nonneg=True)
    z, u, cost, cons = z0, u_prev, rho * cp.square(eps), []
    for i in range(N):
        if i < Nc:
            u = u + du[i]
        cons += [u >= umin, u <= umax]
        z = A @ z + B[:, 0] * u
        y = C[0] @ z + d
        cost += Q * cp.square(y - r)
        cons += [y <= ymax + eps, y >= ymin - eps]
    cost += R_du * cp.sum_squares(du)
    cp.Problem(cp.Minimize(cost), cons).solve(solver=cp.CLARABEL, tol_gap_abs=1e-10, tol_gap_rel=1e-10,
                                               tol_feas=1e-10)  # fmt: skip
    return u_prev + du.value[0]


def test_move_form_with_a_control_horizon_equals_cvxpy_with_active_bounds(rng):
    A, B, C = random_model(rng, 3)
    N, Nc, Q, R_du = 10, 2, 1.0, 0.01
    mpc = LinearMPC(A, B, C, N, Q, 0.0, u_min=-0.5, u_max=0.5, y_min=-1.0, y_max=1.0, soft_quadratic=1e3,
                    soft_linear=0.0, moves="increments", control_horizon=Nc, R_du=R_du)  # fmt: skip
    active = 0
    for trial in range(8):
        z0, r, d, u_prev = rng.normal(size=3) * 2, rng.uniform(-1.5, 1.5), rng.uniform(-0.2, 0.2), 0.1
        U = mpc.solve_sequence(z0, r, d, u_prev)
        ref = matlab_reference(A, B, C, N, Nc, Q, R_du, -0.5, 0.5, -1.0, 1.0, 1e3, z0, r, d, u_prev)
        assert abs(U[0, 0] - ref) < 1e-5, f"trial {trial}"
        assert np.all(U[Nc:, 0] == U[Nc - 1, 0])  # held after the control horizon
        active += np.any(np.isclose(np.abs(U), 0.5, atol=1e-6))
    assert active > 0


def test_unconstrained_move_form_is_its_closed_form(rng):
    """MATLAB's default problem with no bound active: du* = (S'G'QGS + R_du I)^-1 S'G'Q (r - free)."""
    A, B, C = random_model(rng, 4)
    N, Nc, Q, R_du = 10, 2, 1.0, 0.01
    mpc = LinearMPC(A, B, C, N, Q, 0.0, u_min=-1e6, u_max=1e6, moves="increments", control_horizon=Nc,
                    R_du=R_du)  # fmt: skip
    z0, r, d, u_prev = rng.normal(size=4), 0.3, 0.05, -0.2
    Phi, Gamma = prediction_matrices(A, B, C, N)
    S = np.tril(np.ones((N, N)))[:, :Nc]  # u_i = u_prev + sum_{j <= min(i, Nc - 1)} du_j
    free = Phi @ z0 + d + Gamma @ np.full(N, u_prev)
    GS = Gamma @ S
    du = np.linalg.solve(Q * GS.T @ GS + R_du * np.eye(Nc), Q * GS.T @ (r - free))
    np.testing.assert_allclose(mpc.solve_sequence(z0, r, d, u_prev)[:, 0], u_prev + S @ du, atol=1e-6)


def test_rate_weight_needs_the_move_form_and_a_valid_control_horizon():
    with pytest.raises(ValueError, match="increments"):
        LinearMPC([[0.5]], [[1.0]], [[1.0]], 5, 1.0, 0.0, 0, 1, R_du=0.1)
    with pytest.raises(ValueError, match="control_horizon"):
        LinearMPC([[0.5]], [[1.0]], [[1.0]], 5, 1.0, 0.0, 0, 1, moves="increments", control_horizon=6)


def test_default_estimator_gain_is_the_scalar_riccati_solution():
    """Unit-variance integrated disturbance and measurement noise, no noise on the plant model's states:
    the plant block of M is zero and the disturbance gain is p / (p + 1) with p^2 = p + 1."""
    _, _, _, M = output_disturbance_kalman(np.diag([0.5, -0.2]), np.ones((2, 1)), [[1.0, 0.0]])
    golden = (1 + np.sqrt(5)) / 2
    np.testing.assert_allclose(M.ravel(), [0.0, 0.0, golden / (golden + 1)], atol=1e-12)
    _, _, _, M = output_disturbance_kalman([[0.5]], [[1.0]], [[1.0]], disturbance_variance=0.01)
    p = (0.01 + np.sqrt(0.01**2 + 4 * 0.01)) / 2
    assert M[1, 0] == pytest.approx(p / (p + 1), rel=1e-12)


def test_kalman_mpc_tracks_without_offset_on_a_plant_whose_gain_is_wrong():
    """Model gain 1, plant gain 1.5: the output-disturbance estimate removes the offset."""
    mpc = LinearMPC([[0.5]], [[0.5]], [[1.0]], 10, 1.0, 0.0, u_min=-10, u_max=10, moves="increments",
                    control_horizon=2, R_du=0.01)  # fmt: skip
    ctrl = KalmanMPCController(mpc)
    x, y = 0.0, 0.0
    for _ in range(80):
        u = ctrl.step([y], 1.0)[0]
        x = 0.5 * x + 0.75 * u
        y = x
    assert y == pytest.approx(1.0, abs=1e-4)
    assert ctrl.disturbance[0] == pytest.approx(y - mpc.C[0] @ ctrl._x_pred[:1], abs=0.05)


def test_a_move_form_controller_moves_from_the_input_it_applied_last():
    """MPCController with moves='increments': each solve is the QP from the previous step's input, so its
    inputs equal LinearMPC.solve with u_prev tracked by hand (0 before the first step)."""
    from common.mpc import MPCController

    class Identity:
        def reset(self):
            pass

        def __call__(self, y):
            return np.asarray(y, float)

        def applied(self, u):
            pass

    mpc = LinearMPC([[0.5]], [[0.5]], [[1.0]], 10, 1.0, 0.0, u_min=-10, u_max=10, moves="increments",
                    control_horizon=2, R_du=0.1)  # fmt: skip
    ctrl, reference = MPCController(mpc, Identity(), offset_free=False), LinearMPC(
        [[0.5]], [[0.5]], [[1.0]], 10, 1.0, 0.0, u_min=-10, u_max=10, moves="increments", control_horizon=2,
        R_du=0.1)  # fmt: skip
    y, u_prev = 0.0, np.zeros(1)
    for _ in range(5):
        u = ctrl.step([y], 1.0)
        expected = reference.solve(np.array([y]), 1.0, 0.0, u_prev)
        np.testing.assert_allclose(u, expected, atol=1e-9)
        u_prev, y = u, 0.5 * y + 0.5 * float(u[0])

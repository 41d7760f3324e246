"""The OSQP fast path against cvxpy (Clarabel, an interior-point solver) stating the same problem."""

import cvxpy as cp
import numpy as np
import pytest

from common.mpc import LinearMPC, prediction_matrices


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

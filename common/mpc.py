"""Linear MPC for z+ = A z + B u, y = C z + d with box bounds on u and y, on OSQP (docs/ARCHITECTURE.md,
"Interfaces").

The problem (p3 eq. 4, p1 eq. 28), over a horizon of N steps from the current lifted state z0:

    min_{u_0..u_{N-1}, eps}  sum_{i=1..N} ||y_i - r_i||_Q^2 + sum_{i=0..N-1} ||u_i||_R^2
                             + rho eps^2 + rho1 eps
    s.t.  z_{i+1} = A z_i + B u_i,  y_i = C z_i + d,
          u_min <= u_i <= u_max,
          y_min - eps <= y_i <= y_max + eps,  eps >= 0.

``d`` is a constant output offset (an estimated output disturbance; zero if none). The output bounds
are *soft*: one slack ``eps`` shared by all of them, with an exact (linear) plus a quadratic penalty,
so the QP stays feasible when the model cannot keep y in bounds; the input bounds are hard.

Condensed: the states are eliminated, y = Phi z0 + Gamma U + d, so the QP has only N m + 1 variables.
P and the constraint matrix are built once; per step only q, l, u change, and OSQP warm-starts.
Polishing (on by default) makes an active-set solution exact; osqp 1.x prints a line on every solve
that ends with no active bound, whatever ``verbose`` says (osqp issue #785), so a problem whose bounds
are rarely active is better solved with ``polish=False`` and a tight ``eps``.
"""

from __future__ import annotations

import numpy as np
import osqp
import scipy.sparse as sp

_SOLVED = (osqp.SolverStatus.OSQP_SOLVED, osqp.SolverStatus.OSQP_SOLVED_INACCURATE)


def prediction_matrices(A, B, C, horizon: int):
    """Phi (N p x n) and Gamma (N p x N m) with [y_1; ...; y_N] = Phi z0 + Gamma [u_0; ...; u_{N-1}]."""
    n, m = B.shape
    p = C.shape[0]
    Phi = np.zeros((horizon * p, n))
    Gamma = np.zeros((horizon * p, horizon * m))
    CAk = C.copy()  # C A^k
    impulse = []  # C A^k B
    for i in range(horizon):
        impulse.append(CAk @ B)
        CAk = CAk @ A
        Phi[i * p : (i + 1) * p] = CAk
    for i in range(horizon):
        for j in range(i + 1):
            Gamma[i * p : (i + 1) * p, j * m : (j + 1) * m] = impulse[i - j]
    return Phi, Gamma


class LinearMPC:
    """Condensed, warm-started OSQP MPC. ``solve(z0, r, d)`` returns the first input u_0."""

    def __init__(
        self,
        A,
        B,
        C,
        horizon: int,
        Q,
        R,
        u_min,
        u_max,
        y_min=None,
        y_max=None,
        soft_quadratic: float = 1e4,
        soft_linear: float = 1e4,
        eps: float = 1e-8,
        max_iter: int = 20000,
        polish: bool = True,
    ):
        if horizon < 1:
            raise ValueError(f"horizon must be >= 1, got {horizon}")
        A, B, C = (np.atleast_2d(np.asarray(M, float)) for M in (A, B, C))
        n, m = B.shape
        p = C.shape[0]
        self.A, self.B, self.C, self.N, self.m, self.p = A, B, C, horizon, m, p
        Q = np.atleast_2d(np.asarray(Q, float)) * np.eye(p) if np.ndim(Q) < 2 else np.asarray(Q, float)
        R = np.atleast_2d(np.asarray(R, float)) * np.eye(m) if np.ndim(R) < 2 else np.asarray(R, float)
        self.u_min = np.broadcast_to(np.asarray(u_min, float), (m,))
        self.u_max = np.broadcast_to(np.asarray(u_max, float), (m,))
        if np.any(self.u_min > self.u_max):
            raise ValueError("u_min must not exceed u_max")
        self.Q, self.R, self.soft_quadratic, self.soft_linear = Q, R, soft_quadratic, soft_linear
        self.soft = y_min is not None or y_max is not None
        self.y_min = np.broadcast_to(np.asarray(-np.inf if y_min is None else y_min, float), (p,))
        self.y_max = np.broadcast_to(np.asarray(np.inf if y_max is None else y_max, float), (p,))

        self.Phi, self.Gamma = prediction_matrices(A, B, C, horizon)
        Qbar = np.kron(np.eye(horizon), Q)
        Rbar = np.kron(np.eye(horizon), R)
        H = self.Gamma.T @ Qbar @ self.Gamma + Rbar
        self._G = 2.0 * self.Gamma.T @ Qbar  # q_U = G (Phi z0 + d - r)
        nu = horizon * m
        nv = nu + (1 if self.soft else 0)
        P = np.zeros((nv, nv))
        P[:nu, :nu] = 2.0 * H
        rows = [np.hstack([np.eye(nu), np.zeros((nu, nv - nu))])]
        if self.soft:
            P[nu, nu] = 2.0 * soft_quadratic
            ones = np.ones((horizon * p, 1))
            rows += [np.hstack([self.Gamma, -ones]), np.hstack([self.Gamma, ones]), np.eye(1, nv, nu)]
        self._q_tail = np.array([soft_linear]) if self.soft else np.empty(0)
        Acon = np.vstack(rows)
        self._nu = nu
        self._solver = osqp.OSQP()
        self._solver.setup(
            P=sp.triu(sp.csc_matrix(P)).tocsc(),
            q=np.zeros(nv),
            A=sp.csc_matrix(Acon),
            l=np.full(Acon.shape[0], -np.inf),
            u=np.full(Acon.shape[0], np.inf),
            eps_abs=eps,
            eps_rel=eps,
            polishing=polish,
            warm_starting=True,
            max_iter=max_iter,
            verbose=False,
        )
        # The per-step vectors, preallocated; l and u hold [u bounds; y upper rows; y lower rows; eps >= 0].
        big = osqp.constant("OSQP_INFTY")  # OSQP's infinity: bounds beyond it are clipped here, once
        ny = horizon * p
        self._q = np.zeros(nv)
        self._q[nu:] = self._q_tail
        self._l = np.full(Acon.shape[0], -big)
        self._u = np.full(Acon.shape[0], big)
        self._l[:nu], self._u[:nu] = np.tile(self.u_min, horizon), np.tile(self.u_max, horizon)
        if self.soft:
            self._l[-1] = 0.0
        self._y_hi = np.minimum(np.tile(self.y_max, horizon), big)
        self._y_lo = np.maximum(np.tile(self.y_min, horizon), -big)
        self._rows_hi = slice(nu, nu + ny)
        self._rows_lo = slice(nu + ny, nu + 2 * ny)
        # The extension object under osqp.OSQP: its public solve() rebuilds a namespace of every info
        # field on each call, which costs more than the QP itself here (osqp pinned in requirements.lock).
        self._ext = self._solver._solver
        self.last_status = ""

    def qp_vectors(self, z0, r, d=0.0):
        """q, l, u of the QP for this step; r and d are scalars, p-vectors, or one per step (N, p).

        Written for speed (this is the per-step hot path): reshapes and broadcasting, no tiling.
        """
        free = (self.Phi @ z0).reshape(self.N, self.p) + d  # outputs with U = 0: Phi z0 + d
        self._q[: self._nu] = self._G @ (free - r).reshape(-1)
        if self.soft:
            free = free.reshape(-1)
            np.subtract(self._y_hi, free, out=self._u[self._rows_hi])
            np.subtract(self._y_lo, free, out=self._l[self._rows_lo])
        return self._q, self._l, self._u

    def solve_sequence(self, z0, r, d=0.0) -> np.ndarray:
        """The optimal input sequence, shape (N, m), warm-started from the previous solution."""
        q, lo, hi = self.qp_vectors(z0, r, d)
        self._ext.update_data_vec(q=q, l=lo, u=hi)
        self._ext.solve()
        info = self._ext.info
        self.last_status = info.status
        if info.status_val not in _SOLVED:
            raise RuntimeError(f"OSQP failed: {info.status}")
        x = self._ext.solution.x
        return x[: self._nu].reshape(self.N, self.m)

    def solve(self, z0, r, d=0.0) -> np.ndarray:
        """First input u_0 of the optimal sequence (receding horizon)."""
        return self.solve_sequence(z0, r, d)[0]

    def predict(self, z0, U, d=0.0) -> np.ndarray:
        """Predicted outputs y_1..y_N, shape (N, p), for an input sequence U of shape (N, m)."""
        y = self.Phi @ np.asarray(z0, float) + self.Gamma @ np.asarray(U, float).reshape(-1)
        return y.reshape(self.N, self.p) + np.asarray(d, float)


class MPCController:
    """Receding-horizon controller (Controller interface): z0 from the measurement, then ``LinearMPC``.

    ``state`` builds z0 from what is measured (a Koopman lift, or past outputs and inputs) and is told
    each applied input. With ``offset_free``, the constant output disturbance d = y_k - C z_hat(k|k-1)
    (the last one-step prediction error, as in DMC) is added to every predicted output, so a model whose
    gain is off still tracks without offset; MATLAB's MPC block adds an output-integrator disturbance by
    default for the same reason.
    """

    def __init__(self, mpc: LinearMPC, state, offset_free: bool = True):
        self.mpc, self.state, self.offset_free = mpc, state, offset_free
        self.reset()

    def reset(self) -> None:
        self.state.reset()
        self._z_pred: np.ndarray | None = None
        self.disturbance = np.zeros(self.mpc.p)
        self.inaccurate_solves = 0

    def step(self, y, r) -> np.ndarray:
        y = np.atleast_1d(np.asarray(y, float))
        z = self.state(y)
        if self.offset_free and self._z_pred is not None:
            self.disturbance = y - self.mpc.C @ self._z_pred
        u = self.mpc.solve(z, r, self.disturbance)
        if self.mpc.last_status != "solved":
            self.inaccurate_solves += 1
        self.state.applied(u)
        self._z_pred = self.mpc.A @ z + self.mpc.B @ u
        return u

"""Linear MPC for z+ = A z + B u, y = C z + d with box bounds on u and y, on OSQP (docs/ARCHITECTURE.md,
"Interfaces").

The problem (p3 eq. 4, p1 eq. 28), over a horizon of N steps from the current lifted state z0:

    min_{u_0..u_{N-1}, eps}  sum_{i=1..N} ||y_i - r_i||_Q^2 + sum_{i=0..N-1} ||u_i||_R^2
                             + rho eps^2 + rho1 eps
    s.t.  z_{i+1} = A z_i + B u_i,  y_i = C z_i + d,
          u_min <= u_i <= u_max,
          y_min - eps <= y_i <= y_max + eps,  eps >= 0.

``d`` is a constant output offset (an estimated output disturbance; zero if none).

With ``moves="increments"`` the decision variables are MATLAB's (MPC Toolbox, "Optimization Problem"):
the input moves du_0..du_{Nc-1} over a control horizon Nc <= N, the input held after it, so that
u_i = u_prev + sum_{j <= min(i, Nc - 1)} du_j, and the cost gains sum_i ||du_i||_{R_du}^2 (the input
weight R then weighs u_i itself, MATLAB's default being 0). MATLAB squares its weights: its default
rate weight 0.1 is R_du = 0.01 here. The output bounds
are *soft*: one slack ``eps`` shared by all of them, with an exact (linear) plus a quadratic penalty,
so the QP stays feasible when the model cannot keep y in bounds; the input bounds are hard.

Condensed: the states are eliminated, y = Phi z0 + Gamma U + d, so the QP has only N m + 1 variables.
P and the constraint matrix are built once; per step only q, l, u change, and OSQP warm-starts.
Polishing (on by default) makes an active-set solution exact. osqp 1.x writes a notice to Python's
``sys.stdout`` on every solve that ends with no active bound, whatever ``verbose`` says (osqp issue #785);
``solve_sequence`` drops that one line (``PolishNoticeFilter``) and passes every other one through.
"""

from __future__ import annotations

import sys

import numpy as np

from common.finite import SolverFailure

# osqp, scipy.sparse and scipy.linalg are imported where a controller is built, not here: the rules that
# import this module for its predictors (figures, tables, identification) do not pay their start-up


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


class PolishNoticeFilter:
    """A stand-in for ``sys.stdout`` while OSQP solves: osqp 1.x's unguarded "no active set" polish notice
    (osqp issue #785) is dropped, every other write goes on to the stream it wraps."""

    NOTICE = "Polishing not needed - no active set detected at optimal point\n"

    def __init__(self, stream):
        self.stream = stream

    def write(self, text: str) -> int:
        return len(text) if text == self.NOTICE else self.stream.write(text)

    def flush(self) -> None:
        self.stream.flush()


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
        moves: str = "inputs",
        control_horizon: int | None = None,
        R_du=0.0,
    ):
        if horizon < 1:
            raise ValueError(f"horizon must be >= 1, got {horizon}")
        control_horizon = horizon if control_horizon is None else int(control_horizon)
        if not 1 <= control_horizon <= horizon:
            raise ValueError(f"control_horizon must be in 1..horizon ({horizon}), got {control_horizon}")
        if moves not in ("inputs", "increments"):
            raise ValueError(f"moves must be 'inputs' or 'increments', got {moves!r}")
        if moves == "inputs" and np.any(np.asarray(R_du) != 0):
            raise ValueError("R_du weighs input moves: it needs moves='increments'")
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
        self.Nc = control_horizon
        # U = S v + E u_prev: v the decision variables (inputs, or moves), held after the control horizon
        held = np.minimum(np.arange(horizon)[:, None], control_horizon - 1)
        cols = np.arange(control_horizon)[None, :]
        S1 = (cols <= held) if moves == "increments" else (cols == held)
        self.S = np.kron(S1.astype(float), np.eye(m))
        self.S_is_identity = moves == "inputs" and control_horizon == horizon
        self.E = np.kron(np.ones((horizon, 1)), np.eye(m)) if moves == "increments" else None
        Qbar = np.kron(np.eye(horizon), Q)
        Rbar = np.kron(np.eye(horizon), R)
        R_du = np.atleast_2d(np.asarray(R_du, float)) * np.eye(m) if np.ndim(R_du) < 2 else np.asarray(R_du)
        self.R_du = R_du
        GS = self.Gamma @ self.S
        H = GS.T @ Qbar @ GS + self.S.T @ Rbar @ self.S + np.kron(np.eye(control_horizon), R_du)
        self._G = 2.0 * GS.T @ Qbar  # q_v = G (Phi z0 + d - r [+ Gamma E u_prev]) [+ RE u_prev]
        if self.E is not None:
            self._GE = self.Gamma @ self.E
            self._RE = 2.0 * self.S.T @ Rbar @ self.E
        nu = control_horizon * m
        nv = nu + (1 if self.soft else 0)
        P = np.zeros((nv, nv))
        P[:nu, :nu] = 2.0 * H
        rows = [np.hstack([self.S, np.zeros((horizon * m, nv - nu))])]
        if self.soft:
            P[nu, nu] = 2.0 * soft_quadratic
            ones = np.ones((horizon * p, 1))
            rows += [np.hstack([GS, -ones]), np.hstack([GS, ones]), np.eye(1, nv, nu)]
        self._q_tail = np.array([soft_linear]) if self.soft else np.empty(0)
        Acon = np.vstack(rows)
        import osqp
        import scipy.sparse as sp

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
        nU = horizon * m
        self._U_lo, self._U_hi = np.tile(self.u_min, horizon), np.tile(self.u_max, horizon)
        self._l[:nU], self._u[:nU] = self._U_lo, self._U_hi
        if self.soft:
            self._l[-1] = 0.0
        self._y_hi = np.minimum(np.tile(self.y_max, horizon), big)
        self._y_lo = np.maximum(np.tile(self.y_min, horizon), -big)
        self._rows_u = slice(0, nU)
        self._rows_hi = slice(nU, nU + ny)
        self._rows_lo = slice(nU + ny, nU + 2 * ny)
        # The extension object under osqp.OSQP: its public solve() rebuilds a namespace of every info
        # field on each call, which costs more than the QP itself here (osqp pinned in requirements.lock).
        self._ext = self._solver._solver
        self._solved = (osqp.SolverStatus.OSQP_SOLVED, osqp.SolverStatus.OSQP_SOLVED_INACCURATE)
        self.last_status = ""

    def qp_vectors(self, z0, r, d=0.0, u_prev=None):
        """q, l, u of the QP for this step; r and d are scalars, p-vectors, or one per step (N, p);
        ``u_prev`` (the input applied last) is needed with ``moves="increments"`` only.

        Written for speed (this is the per-step hot path): reshapes and broadcasting, no tiling.
        """
        free = (self.Phi @ z0).reshape(self.N, self.p) + d  # outputs with v = 0: Phi z0 + d
        if self.E is not None:
            if u_prev is None:
                raise ValueError("moves='increments' needs u_prev, the input applied last")
            u_prev = np.broadcast_to(np.asarray(u_prev, float), (self.m,))
            free = free + (self._GE @ u_prev).reshape(self.N, self.p)
            held = np.tile(u_prev, self.N)
            np.subtract(self._U_lo, held, out=self._l[self._rows_u])
            np.subtract(self._U_hi, held, out=self._u[self._rows_u])
        self._q[: self._nu] = self._G @ (free - r).reshape(-1)
        if self.E is not None:
            self._q[: self._nu] += self._RE @ u_prev
        if self.soft:
            free = free.reshape(-1)
            np.subtract(self._y_hi, free, out=self._u[self._rows_hi])
            np.subtract(self._y_lo, free, out=self._l[self._rows_lo])
        return self._q, self._l, self._u

    def inputs_of(self, v, u_prev=None) -> np.ndarray:
        """The input sequence U (N, m) of decision variables v (inputs, or moves from u_prev)."""
        U = self.S @ np.asarray(v, float)
        if self.E is not None:
            U = U + self.E @ np.broadcast_to(np.asarray(u_prev, float), (self.m,))
        return U.reshape(self.N, self.m)

    def solve_sequence(self, z0, r, d=0.0, u_prev=None) -> np.ndarray:
        """The optimal input sequence, shape (N, m), warm-started from the previous solution."""
        q, lo, hi = self.qp_vectors(z0, r, d, u_prev)
        self._ext.update_data_vec(q=q, l=lo, u=hi)
        stdout, sys.stdout = sys.stdout, PolishNoticeFilter(sys.stdout)
        try:
            self._ext.solve()
        finally:
            sys.stdout = stdout
        info = self._ext.info
        self.last_status = info.status
        if info.status_val not in self._solved:
            raise SolverFailure(f"OSQP failed: {info.status}")
        v = self._ext.solution.x[: self._nu]
        if self.S_is_identity:
            return v.reshape(self.N, self.m)
        return self.inputs_of(v, u_prev)

    def solve(self, z0, r, d=0.0, u_prev=None) -> np.ndarray:
        """First input u_0 of the optimal sequence (receding horizon)."""
        return self.solve_sequence(z0, r, d, u_prev)[0]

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
        self.u_prev = np.zeros(self.mpc.m)  # the input applied last: what a move-form QP moves from
        self.inaccurate_solves = 0

    def step(self, y, r) -> np.ndarray:
        y = np.atleast_1d(np.asarray(y, float))
        z = self.state(y)
        if self.offset_free and self._z_pred is not None:
            self.disturbance = y - self.mpc.C @ self._z_pred
        u = self.mpc.solve(z, r, self.disturbance, self.u_prev)
        self.u_prev = np.asarray(u, float).copy()
        if self.mpc.last_status != "solved":
            self.inaccurate_solves += 1
        self.state.applied(u)
        self._z_pred = self.mpc.A @ z + self.mpc.B @ u
        return u


def output_disturbance_kalman(A, B, C, disturbance_variance: float = 1.0, noise_variance: float = 1.0):
    """MATLAB MPC's default state estimator for a plant model (A, B, C) with one measured output per row
    of C (MPC Toolbox, "Controller State Estimation"): each measured output gets an output disturbance
    d modelled as integrated white noise (d+ = d + w), each measurement white noise v; the noise
    inputs enter the disturbance and noise models only, not the plant model's states. The steady-state
    Kalman filter of the augmented model xa = [z; d], y = C z + d + v, in its "current" form
    xa(k|k) = xa(k|k-1) + M (y_k - Ca xa(k|k-1)).

    Returns (Aa, Ba, Ca, M). With a stable plant model the plant block of M is zero (its states are not
    excited by any noise, so the filter runs them open loop from the inputs) and the disturbance gain
    solves p^2 = q (p + r) for the prior variance p: M_d = p / (p + r), 0.618 for unit variances.
    """
    from scipy.linalg import solve_discrete_are

    A, B, C = (np.atleast_2d(np.asarray(M, float)) for M in (A, B, C))
    n, ny = A.shape[0], C.shape[0]
    Aa = np.block([[A, np.zeros((n, ny))], [np.zeros((ny, n)), np.eye(ny)]])
    Ba = np.vstack([B, np.zeros((ny, B.shape[1]))])
    Ca = np.hstack([C, np.eye(ny)])
    G = np.vstack([np.zeros((n, ny)), np.eye(ny)])
    Rv = noise_variance * np.eye(ny)
    P = solve_discrete_are(Aa.T, Ca.T, disturbance_variance * G @ G.T, Rv)  # prior covariance
    M = P @ Ca.T @ np.linalg.inv(Ca @ P @ Ca.T + Rv)
    return Aa, Ba, Ca, M


class KalmanMPCController:
    """Receding horizon as MATLAB's MPC block runs by default: the plant model's states and the output
    disturbance are estimated from the measured output alone (``output_disturbance_kalman``), starting
    from the nominal state 0 and the nominal input 0; the QP then predicts y = C z + d with d held over
    the horizon, and its input moves count from the input applied last."""

    def __init__(self, mpc: LinearMPC, disturbance_variance: float = 1.0, noise_variance: float = 1.0):
        self.mpc = mpc
        self.Aa, self.Ba, self.Ca, self.M = output_disturbance_kalman(
            mpc.A, mpc.B, mpc.C, disturbance_variance, noise_variance
        )
        self.n = mpc.A.shape[0]
        self.reset()

    def reset(self) -> None:
        self._x_pred = np.zeros(self.Aa.shape[0])
        self.u_prev = np.zeros(self.mpc.m)
        self.disturbance = np.zeros(self.mpc.p)
        self.inaccurate_solves = 0

    def step(self, y, r) -> np.ndarray:
        y = np.atleast_1d(np.asarray(y, float))
        x = self._x_pred + self.M @ (y - self.Ca @ self._x_pred)
        z, self.disturbance = x[: self.n], x[self.n :]
        u = self.mpc.solve(z, r, self.disturbance, self.u_prev)
        if self.mpc.last_status != "solved":
            self.inaccurate_solves += 1
        self._x_pred = self.Aa @ x + self.Ba @ u
        self.u_prev = u
        return u

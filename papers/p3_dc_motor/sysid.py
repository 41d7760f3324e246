"""Transfer-function estimation in the manner of MATLAB's ``tfest`` and its use as an MPC predictor.

MATLAB's ``tfest(iddata(y, u, Ts), np, nz)`` fits a *continuous* transfer function with np poles and nz
zeros to sampled data by nonlinear least squares on the simulation (output) error, the input held
between samples (zero-order hold). ``tfest_2p0z`` does that for np = 2, nz = 0, which is the case p3 uses;
no Python library offers an output-error continuous TF fit, so it is written here on
``scipy.optimize.least_squares`` and ``scipy.signal`` (imported where they are used: most of p3's rules
import this module without fitting or simulating a TF).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class ContinuousTF:
    """G(s) = num(s) / den(s), coefficients highest power first."""

    num: np.ndarray
    den: np.ndarray

    def discretize(self, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """Zero-order-hold equivalent (num_d, den_d) in z, highest power first, den_d[0] = 1."""
        from scipy import signal

        num_d, den_d, _ = signal.cont2discrete((self.num, self.den), dt, method="zoh")
        num_d = np.atleast_2d(num_d)[0]
        return num_d / den_d[0], den_d / den_d[0]

    def simulate(self, u: np.ndarray, dt: float) -> np.ndarray:
        """Response at the sample times to the sampled input u held by a ZOH, starting at rest."""
        from scipy import signal

        num_d, den_d = self.discretize(dt)
        return signal.lfilter(num_d, den_d, np.asarray(u, float))

    @property
    def poles(self) -> np.ndarray:
        return np.roots(self.den)

    @property
    def dc_gain(self) -> float:
        return float(self.num[-1] / self.den[-1])


def tfest_2p0z(u: np.ndarray, y: np.ndarray, dt: float) -> ContinuousTF:
    """Fit G(s) = b0 / (s^2 + a1 s + a0) to (u, y) by output-error nonlinear least squares.

    ``y[k]`` is measured at k dt with ``u[k]`` applied from k dt on; the fit starts from rest (y = 0
    before the data, as for a step from standstill). The start point is two real poles at 1/tau and
    10/tau, tau the time the response takes to 63 % of its final value, with the data's DC gain.
    The parameters are log a1, log a0 (so the fit stays stable) and b0.
    """
    from scipy import optimize

    u = np.asarray(u, float).reshape(-1)
    y = np.asarray(y, float).reshape(-1)
    if u.shape != y.shape:
        raise ValueError(f"u and y must have the same length, got {u.size} and {y.size}")
    gain = y[-1] / u[-1] if u[-1] != 0 else 1.0
    k63 = int(np.argmax(np.abs(y) >= 0.632 * np.abs(y[-1])))
    tau = max(k63, 1) * dt
    p1, p2 = 1.0 / tau, 10.0 / tau

    def model(theta):
        a1, a0 = np.exp(theta[:2])
        return ContinuousTF(num=np.array([theta[2]]), den=np.array([1.0, a1, a0]))

    def residual(theta):
        return model(theta).simulate(u, dt) - y

    theta0 = np.array([np.log(p1 + p2), np.log(p1 * p2), gain * p1 * p2])
    fit = optimize.least_squares(residual, theta0, x_scale="jac", xtol=1e-12, ftol=1e-12, gtol=1e-12)
    return model(fit.x)


def arx_state_space(num_d: np.ndarray, den_d: np.ndarray):
    """(A, B, C) of a discrete TF whose state is measured data: z_k = [y_k..y_{k-n+1}, u_{k-1}..u_{k-n+1}].

    For y_{k+1} = -a_1 y_k - ... - a_n y_{k-n+1} + b_1 u_k + ... + b_n u_{k-n+1} (a strictly proper
    TF, den_d = [1, a_1..a_n], num_d = [0, b_1..b_n]). The state needs no observer: it is built from
    the last n outputs and n - 1 inputs, as a Koopman lift is built from the measured output.
    """
    den_d = np.asarray(den_d, float)
    n = den_d.size - 1
    num_d = np.concatenate([np.zeros(n + 1 - np.size(num_d)), np.asarray(num_d, float)])
    if abs(num_d[0]) > 1e-12 * max(1.0, np.abs(num_d).max()):
        raise ValueError("arx_state_space needs a strictly proper TF (num_d[0] = 0)")
    a, b = den_d[1:], num_d[1:]
    dim = n + (n - 1)
    A = np.zeros((dim, dim))
    B = np.zeros((dim, 1))
    A[0, :n] = -a
    A[0, n:] = b[1:]
    B[0, 0] = b[0]
    A[1:n, : n - 1] = np.eye(n - 1)  # shift past outputs
    if n > 1:
        B[n, 0] = 1.0  # u_k becomes u_{k-1}
        for i in range(1, n - 1):  # shift past inputs
            A[n + i, n + i - 1] = 1.0
    C = np.zeros((1, dim))
    C[0, 0] = 1.0
    return A, B, C


class ArxState:
    """z_k = [y_k..y_{k-n+1}, u_{k-1}..u_{k-n+1}] from measurements, for ``arx_state_space`` models."""

    def __init__(self, order: int):
        self.n = int(order)

    def reset(self) -> None:
        self.ys = [0.0] * self.n  # at rest before the run
        self.us = [0.0] * (self.n - 1)

    def __call__(self, y) -> np.ndarray:
        self.ys = [float(np.asarray(y).reshape(-1)[0]), *self.ys[:-1]]
        return np.array(self.ys + self.us)

    def applied(self, u) -> None:
        if self.n > 1:
            self.us = [float(np.asarray(u).reshape(-1)[0]), *self.us[:-1]]

"""p4's hybrid IK (Fig. 8) and the cascaded PI of Sec. IV (eqs. 12-15, 22-23, convergence checks 43-44)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from common.nn import FittedNet, input_jacobian
from papers.p4_bcm_hybrid.kinematics import bellow_lengths
from papers.p4_bcm_hybrid.networks import SigmoidNet


def arc_to_nn(arc: np.ndarray) -> np.ndarray:
    """(s, beta, kappa) -> (s, kappa s cos beta, kappa s sin beta): continuous where beta wraps or is
    undefined (straight segment), so that a network can learn it; ``nn_to_arc`` inverts it."""
    s, beta, kappa = np.moveaxis(np.asarray(arc, float), -1, 0)
    return np.stack([s, kappa * s * np.cos(beta), kappa * s * np.sin(beta)], axis=-1)


def nn_to_arc(v: np.ndarray) -> np.ndarray:
    s, bx, by = np.moveaxis(np.asarray(v, float), -1, 0)
    return np.stack([s, np.arctan2(by, bx), np.hypot(bx, by) / s], axis=-1)


@dataclass
class HybridIK:
    """Fig. 8: NN_1 tip x2 -> (x1, x2'); NN_2 x1 -> xi_1; NN_3 x2' -> xi_2; lengths by eq. (2) inverted.
    The total length is then restored to L (the central wire) by shifting both segments' lengths."""

    nn1: SigmoidNet
    nn2: SigmoidNet
    nn3: SigmoidNet
    d: float
    total_length: float

    def lengths(self, tip) -> np.ndarray:
        tip = np.atleast_2d(tip)
        poses = self.nn1.predict(tip)
        arc1 = nn_to_arc(self.nn2.predict(poses[:, :3]))
        arc2 = nn_to_arc(self.nn3.predict(poses[:, 3:]))
        lengths = np.hstack([bellow_lengths(arc1, self.d), bellow_lengths(arc2, self.d)])
        excess = (lengths[:, :3].mean(1) + lengths[:, 3:].mean(1) - self.total_length) / 2.0
        lengths = lengths - excess[:, None]
        return lengths[0] if len(lengths) == 1 else lengths


def length_jacobian(forward_net: FittedNet, pressures: np.ndarray, block_diagonal: bool) -> np.ndarray:
    """J = dl/dP (eq. 21) from the forward network. With ``block_diagonal`` the off-diagonal 3x3 blocks are
    zeroed as the paper states; but with the central wire (s1 + s2 = L) pressurising one segment does
    shorten the other, and the full J also carries the common mode (all six pressures together) that
    moves no length, which the pseudo-inverse then leaves alone (see README)."""
    J = input_jacobian(forward_net, np.asarray(pressures, float))
    if block_diagonal:
        J[:3, 3:] = 0.0
        J[3:, :3] = 0.0
    return J


class CascadedPI:
    """Eqs. (12)-(15): P_hat(t) = P_hat(t-1) + K_P e(t) + K_I e_I(t), e = l_d - l_a, every sample.

    At the start of each update step (Sec. VI-A: gains "adjusted at the start of each update step ...
    kept constant within an update step"): J = dl/dP from the forward network at the nominal pressures;
    K_P = K_P0 + dK_P and K_I = dK_I with dK_P, dK_I by eqs. (22)-(23) (W_P = w_p I, W_I = w_i I), taking
    the error the step starts with for e(t+n) (the error the nominal pressures leave) and the previous
    step's integral for e_I; the convergence conditions (43)-(44) are evaluated and kept in ``checks``.
    K_P0 = k0 J^+ (pseudo-inverse): a fraction k0 of the one-sample correction, chosen for critical
    damping of the incremental loop with the pressure lag a = exp(-dt / tau), k0 = (1 - a) / 4. The
    pressures stay in [0, p_max] and the integral is held while one is at a limit (anti-windup).
    """

    def __init__(
        self,
        forward_net: FittedNet,
        eta: float,
        w_p: float,
        w_i: float,
        k0: float,
        p_max: float,
        block_diagonal: bool = False,
    ):
        self.net, self.eta, self.w_p, self.w_i, self.k0, self.p_max = forward_net, eta, w_p, w_i, k0, p_max
        self.block_diagonal = block_diagonal
        self.e_int = np.zeros(6)
        self.checks: list[dict] = []

    def start_step(self, l_d, l_a, p_hat, epsilon: float) -> None:
        self.l_d = np.asarray(l_d, float)
        J = length_jacobian(self.net, p_hat, self.block_diagonal)
        H = J.T @ J
        e = self.l_d - np.asarray(l_a, float)
        self.K_P = (
            self.k0 * np.linalg.pinv(J, rcond=1e-2)
            + self.eta * epsilon * J.T @ (self.w_p * e)[:, None] @ e[None, :]
        )
        self.K_I = self.eta * epsilon * J.T @ (self.w_i * self.e_int)[:, None] @ self.e_int[None, :]  # eq. 23
        eta1, eta2 = self.eta * float(e @ e), self.eta * float(self.e_int @ self.e_int)
        eye = np.eye(6)
        self.checks.append(
            {
                "cond43": float(np.linalg.norm(eye - epsilon * eta1 * H.T * self.w_p, 2)),
                "cond44": float(np.linalg.norm(eye - epsilon * eta2 * H.T * self.w_i, 2)),
            }
        )
        self.e_int = np.zeros(6)

    def step(self, l_a, p_hat) -> np.ndarray:
        e = self.l_d - np.asarray(l_a, float)  # eq. 14
        p_new = np.asarray(p_hat, float) + self.K_P @ e + self.K_I @ (self.e_int + e)  # eqs. 12-13
        clipped = np.clip(p_new, 0.0, self.p_max)
        if np.array_equal(clipped, p_new):
            self.e_int = self.e_int + e  # eq. 15; held while a pressure is at its limit (anti-windup)
        return clipped

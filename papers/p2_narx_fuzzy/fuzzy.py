"""Fuzzy gain scheduling of a PID (p2 Sec. 4, eqs. 5-9, Tables 3-5), after Zhao, Tomizuka and Isaka (1993).

For each axis, e and de/dt (normalised by their ranges and clipped to [-1, 1]) fire seven triangular sets
NB..PB each; rule (i, j) proposes Kp' and Kd' in {S = 0, B = 1} and alpha in {2..5}; the outputs are the
firing-weighted averages (product inference, singleton consequents, as Zhao et al.). Then
Kp = Kp_min + (Kp_max - Kp_min) Kp', Kd likewise (eq. 6), Ki = Kp^2 / (alpha Kd) (eq. 9).
scikit-fuzzy's Mamdani control API does not compute this (its Kp' was off by up to 0.24 when tried),
so it is written here in numpy.
"""

from __future__ import annotations

import numpy as np

LABELS = ("NB", "NM", "NS", "ZO", "PS", "PM", "PB")
# Tables 3-5: rows e(t) NB..PB, columns de/dt NB..PB
KP_TABLE = """B B B B B B B
S B B B B B S
S S B B B S S
S S S B S S S
S S B B B S S
S B B B B B S
B B B B B B B"""
KD_TABLE = """S S S S S S S
B B S S S B B
B B B S B B B
B B B B B B B
B B B S B B B
B B S S S B B
S S S S S S S"""
ALPHA_TABLE = """2 2 2 2 2 2 2
3 3 2 2 2 3 3
4 3 3 2 3 3 4
5 4 3 3 3 4 5
4 3 3 2 3 3 4
3 3 2 2 2 3 3
2 2 2 2 2 2 2"""


def parse_table(text: str) -> np.ndarray:
    """A rule table as numbers: S -> 0, B -> 1, digits as they are."""
    words = {"S": 0.0, "B": 1.0}
    return np.array(
        [[words[c] if c in words else float(c) for c in row.split()] for row in text.splitlines()]
    )


KP_RULES, KD_RULES, ALPHA_RULES = (parse_table(t) for t in (KP_TABLE, KD_TABLE, ALPHA_TABLE))
CENTRES = np.linspace(-1.0, 1.0, 7)


def memberships(v: float) -> np.ndarray:
    """Degrees of the seven triangular sets (half-width 1/3, the outer ones open) at v in [-1, 1]."""
    v = float(np.clip(v, -1.0, 1.0))
    return np.maximum(0.0, 1.0 - np.abs(v - CENTRES) * 3.0)


def schedule(e_norm: float, de_norm: float) -> tuple[float, float, float]:
    """(Kp', Kd', alpha) for normalised e and de/dt: weighted average over the fired rules."""
    w = np.outer(memberships(e_norm), memberships(de_norm))
    total = w.sum()
    return (
        float((w * KP_RULES).sum() / total),
        float((w * KD_RULES).sum() / total),
        float((w * ALPHA_RULES).sum() / total),
    )


class TaskSpacePID:
    """Eqs. (5)-(9) per axis, gains fixed or fuzzy-scheduled, mapped to the six servos by a Jacobian.

    The PID's task-space output g(e) [mm] (eq. 7) moves the servos incrementally through the identified
    model's static Jacobian at the current goals and measurement, q(k) = q(k-1) + J^+ (g(k) - g(k-1))
    (damped pseudo-inverse), clipped to the identified servo range; the integral is held while clipped.
    The integral is accumulated as the sum of Ki e dt, so that a scheduled change of Ki does not kick
    the output (the usual form of a gain-scheduled PID).
    """

    def __init__(self, dt, kp_range, kd_range, e_range_mm, de_range_mm_s, jacobian, q_home, q_min, q_max,
                 fuzzy: bool = True, fixed_alpha: float = 3.0, damping: float = 1e-2):  # fmt: skip
        self.dt, self.fuzzy, self.fixed_alpha = dt, fuzzy, fixed_alpha
        self.kp_range, self.kd_range = kp_range, kd_range
        self.e_range, self.de_range = e_range_mm, de_range_mm_s
        self.jacobian, self.damping = jacobian, damping
        self.q_home, self.q_min, self.q_max = np.asarray(q_home, float), q_min, q_max
        self.reset()

    def reset(self) -> None:
        self.integral = np.zeros(3)
        self.e_prev: np.ndarray | None = None
        self.g_prev = np.zeros(3)
        self.q = self.q_home.copy()
        self.gains: list[np.ndarray] = []

    def gains_for(self, e: np.ndarray, de: np.ndarray) -> np.ndarray:
        """(3, 3): Kp, Ki, Kd per axis."""
        out = []
        e_range = np.broadcast_to(self.e_range, (3,))
        de_range = np.broadcast_to(self.de_range, (3,))
        for ei, dei, er, der in zip(e, de, e_range, de_range, strict=True):
            if self.fuzzy:
                kp_n, kd_n, alpha = schedule(ei / er, dei / der)
            else:
                kp_n, kd_n, alpha = 0.5, 0.5, self.fixed_alpha
            kp = self.kp_range[0] + (self.kp_range[1] - self.kp_range[0]) * kp_n
            kd = self.kd_range[0] + (self.kd_range[1] - self.kd_range[0]) * kd_n
            out.append([kp, kp**2 / (alpha * kd), kd])
        return np.array(out)

    def step(self, y, r) -> np.ndarray:
        y = np.asarray(y, float)
        e = np.asarray(r, float) - y  # eq. 8
        de = np.zeros(3) if self.e_prev is None else (e - self.e_prev) / self.dt
        self.e_prev = e
        K = self.gains_for(e, de)
        self.gains.append(K)
        trial = self.integral + K[:, 1] * e * self.dt  # the integral of Ki e: no bump when Ki changes
        g = K[:, 0] * e + trial + K[:, 2] * de  # eq. 7
        J = self.jacobian(self.q, y)
        J_pinv = J.T @ np.linalg.inv(J @ J.T + self.damping * np.eye(3))
        q = self.q + J_pinv @ (g - self.g_prev)
        if np.any((q < self.q_min) | (q > self.q_max)):
            g = K[:, 0] * e + self.integral + K[:, 2] * de  # hold the integral while saturated
            q = self.q + J_pinv @ (g - self.g_prev)
        else:
            self.integral = trial
        self.g_prev = g
        self.q = np.clip(q, self.q_min, self.q_max)
        return self.q.copy()

"""The study's textbook feedback baseline: a PI tuned by Skogestad's SIMC rule (S. Skogestad, "Simple analytic
rules for model reduction and PID controller tuning", J. Process Control 13 (2003) 291-309) from a
first-order-plus-dead-time model fitted to one step test, the same record p3's methods identify on (p3's
identification budget: ``siso.step_record``).

The fit is Smith's two-point method (Seborg, Edgar, Mellichamp, Process Dynamics and Control, Sec. 7.2): the
gain K from the settled change, tau = 1.5 (t63 - t28) and theta = t63 - tau from the times the output first
crosses 28.3 % and 63.2 % of that change. SIMC's "tight control" choice tau_c = theta gives
Kc = tau / (K (tau_c + theta)) and tau_I = min(tau, 4 (tau_c + theta)) (eqs. (22)-(23) of the paper). A
sampled PI holds each command one sample, which adds about half a sample to the loop's delay (the study's
reading, Astrom and Hagglund's rule of thumb): theta is taken as the fitted delay plus dt / 2, which also
keeps the gain finite where the fitted delay is zero.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: the share of the record at its end whose mean is the settled output
SETTLED_TAIL = 0.1


@dataclass(frozen=True)
class Fopdt:
    """A first-order-plus-dead-time model: gain [output per input], time constant and dead time [s]."""

    gain: float
    tau_s: float
    theta_s: float


class StepFitFailure(ValueError):
    """The step record gives no first-order model: the output did not move, or never crossed a level."""


def crossing_time(t: np.ndarray, y: np.ndarray, level: float) -> float:
    """The first time ``y`` reaches ``level`` (rising), interpolated linearly between samples."""
    above = np.flatnonzero(y >= level)
    if len(above) == 0 or above[0] == 0:
        raise StepFitFailure(f"the output never crosses {level:.4g} after the step")
    k = above[0]
    return float(t[k - 1] + (level - y[k - 1]) / (y[k] - y[k - 1]) * (t[k] - t[k - 1]))


def fopdt_step_fit(t: np.ndarray, y: np.ndarray, u_step: float) -> Fopdt:
    """Smith's two-point fit of a step from rest at t[0]: input change ``u_step``, measured output ``y``
    (its value at t[0] the output at rest; a falling response is fitted on -y with a negative gain)."""
    y = np.asarray(y, float)
    change = float(np.mean(y[-max(1, int(SETTLED_TAIL * len(y))) :]) - y[0])
    if change == 0 or u_step == 0:
        raise StepFitFailure("the step did not move the output")
    rise = (y - y[0]) * np.sign(change)
    t28, t63 = (crossing_time(t, rise, f * abs(change)) for f in (0.283, 0.632))
    tau = 1.5 * (t63 - t28)
    return Fopdt(gain=change / u_step, tau_s=tau, theta_s=max(t63 - tau - float(t[0]), 0.0))


def simc_gains(model: Fopdt, dt: float) -> tuple[float, float]:
    """SIMC's PI for ``model`` with tau_c = theta (theta the fitted delay plus half a sample):
    (Kc, tau_I [s])."""
    theta = model.theta_s + dt / 2
    kc = model.tau_s / (model.gain * 2 * theta)
    return kc, min(model.tau_s, 8 * theta)


class SimcPI:
    """A sampled PI, u(k) = u_rest + Kc (e(k) + dt / tau_I sum of e), clipped to the input range; the
    integral is not advanced at a sample where the command is clipped and the error would push it further
    out (conditional integration, the textbook anti-windup)."""

    def __init__(self, kc: float, tau_i: float, dt: float, u_rest: float, u_range: tuple[float, float]):
        self.kc, self.tau_i, self.dt, self.u_rest, self.u_range = kc, tau_i, dt, u_rest, u_range
        self.integral = 0.0

    def reset(self) -> None:
        self.integral = 0.0

    def step(self, y, r) -> np.ndarray:
        e = float(np.asarray(r).reshape(-1)[0]) - float(np.asarray(y).reshape(-1)[0])
        lo, hi = self.u_range
        u = self.u_rest + self.kc * (e + self.integral)
        if lo < u < hi or (u >= hi and self.kc * e < 0) or (u <= lo and self.kc * e > 0):
            self.integral += self.dt / self.tau_i * e
            u = self.u_rest + self.kc * (e + self.integral)
        return np.array([min(max(u, lo), hi)])

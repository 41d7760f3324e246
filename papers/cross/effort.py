"""What a controller spends beside the error it leaves: its commands' size, their motion from sample to
sample and how long they sit on the input limits, each in per cent of the plant's input range (the same
scale on every plant of a family), from a run's commands (``Trajectory.u``, the NaN after the last sample
dropped; the actuators' columns only, not p4's base)."""

from __future__ import annotations

import numpy as np

#: how close to a bound of the input range a command counts as on it, in units of the range
AT_LIMIT = 1e-6


def effort_metrics(u: np.ndarray, u_range: tuple[float, float], rest: np.ndarray, prefix: str = "") -> dict:
    """A run's effort, in % of the input range: ``command_rms_pct`` the RMS of the commands' distance from
    the plant's rest input ``rest`` over every sample and actuator, ``command_step_mean_pct`` the mean
    |u(k) - u(k-1)| over every step and actuator, and ``command_at_limits_pct`` the share of samples at
    which some actuator is on (or past) a bound of the range; names after ``prefix``."""
    lo, hi = u_range
    span = hi - lo
    u = np.asarray(u, float)[:-1, : len(np.atleast_1d(rest))]
    moved = (u - np.atleast_1d(rest)) / span * 100.0
    steps = np.abs(np.diff(u, axis=0)) / span * 100.0
    on_limit = np.any((u <= lo + AT_LIMIT * span) | (u >= hi - AT_LIMIT * span), axis=1)
    return {f"{prefix}command_rms_pct": float(np.sqrt(np.mean(moved**2))),
            f"{prefix}command_step_mean_pct": float(steps.mean()) if len(steps) else 0.0,
            f"{prefix}command_at_limits_pct": float(on_limit.mean() * 100.0)}  # fmt: skip

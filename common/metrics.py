"""Error and step-response metrics, defined once and named as the papers name them."""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np


def rmse(a, b) -> float:
    """Root mean square error sqrt(mean((a - b)^2)) over all samples (p3 "RMSE")."""
    e = np.asarray(a, float) - np.asarray(b, float)
    return float(np.sqrt(np.mean(e**2)))


def mean_abs_error(a, b) -> float:
    """Mean of |a - b| (p1 Table II)."""
    return float(np.mean(np.abs(np.asarray(a, float) - np.asarray(b, float))))


def std_abs_error(a, b) -> float:
    """Standard deviation of |a - b| as MATLAB's ``std`` computes it, the tool of p1's Table II: the
    sample form, N - 1 in the denominator (ddof = 1)."""
    return float(np.std(np.abs(np.asarray(a, float) - np.asarray(b, float)), ddof=1))


@dataclass(frozen=True)
class StepInfo:
    rise_time: float
    settling_time: float
    overshoot: float
    peak: float
    peak_time: float
    #: why the characteristics are NaN, where they cannot be computed ('' where they are)
    reason: str = ""

    def as_dict(self) -> dict:
        return asdict(self)


def _first_crossing(t, y, level):
    """First time y reaches ``level`` (y rising, in units normalised so the step is positive)."""
    above = np.nonzero(y >= level)[0]
    if above.size == 0:
        return np.nan
    k = above[0]
    if k == 0:
        return float(t[0])
    return float(t[k - 1] + (level - y[k - 1]) * (t[k] - t[k - 1]) / (y[k] - y[k - 1]))


def stepinfo(t, y, yfinal=None, yinit=None, settling_threshold=0.02, rise_limits=(0.1, 0.9)) -> StepInfo:
    """Step-response characteristics as MATLAB ``stepinfo(y, t, yfinal, yinit)`` defines them.

    - rise time: from the first crossing of yinit + 10 % of the step to the first crossing of 90 %,
      linearly interpolated between samples;
    - settling time: from t[0] until |y - yfinal| last leaves ``settling_threshold * |yfinal - yinit|``,
      interpolated on the last exit; 0 if it never leaves, NaN if it is outside at the last sample;
    - overshoot: 100 * (max excursion beyond yfinal) / |yfinal - yinit|, in percent, never negative.

    A step of no size (yfinal equals yinit: a loop stalled on stiction, whose last sample equals its
    first) has none of them: every field is NaN and ``reason`` says why (MATLAB returns NaN there too).

    Unlike python-control's ``step_info`` (sample-based, initial value assumed 0), the crossings are
    interpolated and ``yinit`` defaults to y[0], ``yfinal`` to the last sample.
    """
    t = np.asarray(t, float)
    y = np.asarray(y, float).reshape(-1)
    yinit = y[0] if yinit is None else float(yinit)
    yfinal = y[-1] if yfinal is None else float(yfinal)
    step = yfinal - yinit
    if step == 0:
        nan, why = float("nan"), f"the step has no size (yfinal = yinit = {yinit:.4g})"
        return StepInfo(nan, nan, nan, nan, nan, reason=why)
    s = (y - yinit) / step  # normalised: 0 at yinit, 1 at yfinal
    rise = _first_crossing(t, s, rise_limits[1]) - _first_crossing(t, s, rise_limits[0])
    err = np.abs(s - 1.0)
    outside = np.nonzero(err > settling_threshold)[0]
    if outside.size == 0:
        settling = 0.0
    elif outside[-1] == len(t) - 1:
        settling = np.nan
    else:
        k = outside[-1]
        # interpolate the last exit from the band between samples k (outside) and k + 1 (inside)
        e0, e1 = err[k], err[k + 1]
        settling = float(t[k] + (e0 - settling_threshold) * (t[k + 1] - t[k]) / (e0 - e1)) - t[0]
    k_peak = int(np.argmax(s))
    overshoot = max(0.0, 100.0 * (s[k_peak] - 1.0))
    return StepInfo(
        rise_time=float(rise),
        settling_time=float(settling),
        overshoot=float(overshoot),
        peak=float(y[k_peak]),
        peak_time=float(t[k_peak] - t[0]),
    )

"""The relay-feedback experiment that finds a loop's ultimate gain and period on the plant itself
(K. J. Astrom and T. Hagglund, "Automatic tuning of simple regulators with specifications on phase and
amplitude margins", Automatica 20(5), 1984), the test Ziegler-Nichols-type rules such as Zhao, Tomizuka
and Isaka's (1993) gain ranges are fed from on a rig.

A relay with hysteresis closes the loop, u = +d while e = r - y > eps, -d while e < -eps, unchanged
in between. The loop settles into a limit cycle near the frequency where the plant's phase is -180 deg;
the describing function of the relay gives Ku = 4 d / (pi sqrt(a^2 - eps^2)), a the output's amplitude,
and Tu is the cycle's period. The estimate neglects the output's harmonics: it is close for plants
that filter them out, and only an estimate otherwise.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RelayCycle:
    """The limit cycle a relay experiment found: Ku, Tu [s], the output's amplitude a and the number of
    whole cycles measured. ``detected``: at least three whole cycles and an amplitude at least twice the
    hysteresis, so that sqrt(a^2 - eps^2) is not dominated by the hysteresis (and the noise it is set
    against)."""

    ku: float
    tu_s: float
    amplitude: float
    cycles: int
    hysteresis: float

    @property
    def detected(self) -> bool:
        return self.cycles >= 3 and self.amplitude >= 2.0 * self.hysteresis


def relay_experiment(
    step: Callable[[float], float],
    y0: float,
    reference: float,
    amplitude: float,
    hysteresis: float,
    samples: int,
    dt: float,
    transient: float = 0.25,
) -> RelayCycle:
    """Run the relay loop for ``samples`` steps (``step(u) -> y`` advances the plant one ``dt`` under
    the relay's output u about the operating point) and measure the cycle after the first ``transient``
    fraction of the run: Tu the mean period between the relay's switches to +d, a half the output's
    peak-to-peak over those whole periods, Ku = 4 d / (pi sqrt(a^2 - eps^2)) (inf when a <= eps)."""
    if amplitude <= 0 or hysteresis < 0:
        raise ValueError(f"relay amplitude must be > 0 and hysteresis >= 0, got {amplitude}, {hysteresis}")
    u, y = amplitude, float(y0)
    us, ys = np.empty(samples), np.empty(samples)
    for k in range(samples):
        e = reference - y
        if e > hysteresis:
            u = amplitude
        elif e < -hysteresis:
            u = -amplitude
        us[k] = u
        y = float(step(u))
        ys[k] = y
    start = int(transient * samples)
    rises = start + 1 + np.nonzero(np.diff(us[start:]) > 0)[0]
    cycles = len(rises) - 1
    if cycles < 1:
        return RelayCycle(np.inf, np.nan, 0.0, 0, hysteresis)
    tu = float(np.mean(np.diff(rises))) * dt
    window = ys[rises[0] : rises[-1]]
    a = 0.5 * float(window.max() - window.min())
    ku = 4.0 * amplitude / (np.pi * np.sqrt(a**2 - hysteresis**2)) if a > hysteresis else np.inf
    return RelayCycle(float(ku), tu, a, cycles, hysteresis)

"""When the study accepts a relay experiment's limit cycle (``common.relay``) on a plant p2's method was not
tuned on: a declared reading per plant, both reported. ``hysteresis`` is p2's rule as the relay code has
it (at least three whole cycles and an output amplitude at least twice the hysteresis: ``RelayCycle.
detected``); ``noise_floor`` asks the same three cycles and an amplitude above what the output's noise
alone gives the same measure: half the peak-to-peak of the output on a quiet record, the plant held at home
with the relay off for as many samples as the relay runs, on the same plant draw and noise stream, after
the same transient share (``relay_experiment``'s)."""

from __future__ import annotations

import numpy as np

from common.relay import RelayCycle

#: the readings of a cycle's acceptance
RULES = ("hysteresis", "noise_floor")

#: why each reading rejects a cycle, for the failure the cell reports
REJECTED = {
    "hysteresis": "fewer than three cycles, or an output amplitude under twice its hysteresis",
    "noise_floor": "fewer than three cycles, or an output amplitude within the quiet output's noise",
}


def quiet_floor(outputs, transient: float = 0.25) -> float:
    """Half the peak-to-peak of ``outputs`` (the plant held at home, relay off) after the first
    ``transient`` share of them: the amplitude noise alone gives the relay's measure."""
    y = np.asarray(outputs, float)[int(transient * len(outputs)) :]
    return 0.5 * float(y.max() - y.min())


def accepted(cycle: RelayCycle, rule: str, floor: float) -> bool:
    """Whether ``cycle`` counts as an ultimate cycle under ``rule`` (``RULES``), with a finite Ku and Tu."""
    if rule not in RULES:
        raise ValueError(f"relay acceptance {rule!r}: one of {RULES}")
    found = cycle.detected if rule == "hysteresis" else cycle.cycles >= 3 and cycle.amplitude > floor
    return bool(found and np.isfinite(cycle.ku) and np.isfinite(cycle.tu_s))

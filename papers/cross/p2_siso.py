"""p2's method in its SISO form on a SISO plant: the NARX model of Sec. 3.3 identified from eq. (1)'s
multi-sine, and the fuzzy-scheduled PID of Sec. 4 (eqs. 5-9) with Zhao-Tomizuka-Isaka's gain ranges from
a relay experiment on the plant (p2's default ``control.ultimate_cycle: relay_arm``), mapped to the plant's
input through the identified model's static gain, as p2 maps its three axes to six servos through the
model's Jacobian.

What p2 states in its own rig's units and this module scales to the plant (``cross.p2`` in config.yaml,
each an assumption): the multi-sine's centre and amplitude (p2: the servos' range, 50 +- 50 deg: here the
middle of the input range +- half of it), its frequency band (p2: 0.02-0.5 Hz at 20 samples per second:
here the same fractions of the plant's sample rate), the relay's amplitude and hysteresis (p2: 5 mm and
1 mm about the tip: here fractions of the output range) and the operating point ("home": p2's
excitation centre, here the middle of the input range). Everything else is p2's config as it is: the
network (2 delays, 10 hidden, cascade, trainlm, validation stop on a separate record), the fuzzy
scheduler, eq. (7)'s integral, the anti-windup, the Jacobian damping.
"""

from __future__ import annotations

import numpy as np

from common.relay import relay_experiment
from common.workflow import rng_for
from papers.cross import relay_acceptance, siso
from papers.p2_narx_fuzzy.experiments import damped_pinv, gain_ranges, multisine, open_loop_record, train
from papers.p2_narx_fuzzy.fuzzy import TaskSpacePID
from papers.p2_narx_fuzzy.narx import static_gain
from papers.p3_dc_motor import experiments as p3


def excitation_cfg(plant, p2cfg: dict, band_scaled: bool) -> dict:
    """p2's ``excitation`` block on ``plant`` (a ``siso.SisoPlant`` or a ``task_space.TaskPlant``: its
    ``u_range`` and ``dt``): its sample count and sines as p2's, its centre and amplitude spanning the
    plant's input range, its band at p2's fractions of the sample rate (``band_scaled``) or in p2's hertz."""
    e, lo, hi = p2cfg["excitation"], *plant.u_range
    ratio = p2cfg["plant"]["sample_time_s"] / plant.dt if band_scaled else 1.0
    band = {
        "min_frequency_hz": e["min_frequency_hz"] * ratio,
        "max_frequency_hz": e["max_frequency_hz"] * ratio,
    }
    return {**e, "centre_deg": (lo + hi) / 2, "amplitude_deg": (hi - lo) / 2, **band}


def collect(plant: siso.SisoPlant, p2cfg: dict, scaling: dict, record: str) -> dict[str, np.ndarray]:
    """Eq. (1)'s multi-sine on the plant's input (``record``: 'training' or 'validation', independent
    draws, as p2 collects them), played as p2 plays it (``open_loop_record``: q and the outputs x)."""
    cfg = {
        "excitation": excitation_cfg(plant, p2cfg, scaling["band_scaled"]),
        "plant": {"sample_time_s": plant.dt},
    }
    q, _, _ = multisine(cfg, rng_for(plant.cfg["seed"], f"excitation_{record}"), inputs=1)
    return open_loop_record(plant.make(), q, rng_for(plant.cfg["seed"], f"camera_{record}"))


def excitation_record(plant: siso.SisoPlant, p2cfg: dict, p3cfg: dict, scaling: dict):
    """The plant's scaled excitation in place of p3's step (``recipes.step_excitation: multisine``): eq.
    (1)'s multi-sine over the input range (``collect``'s training record) with as many samples as p3's
    step record, as p3's fits read a record: the outputs y (m + 1) and the inputs u (m), u[k] moving y[k]
    to y[k + 1]."""
    n = p3.n_samples(p3cfg["collect"]["duration_s"], p3cfg["plant"]["sample_time_s"])
    record = collect(plant, {**p2cfg, "excitation": {**p2cfg["excitation"], "samples": n + 1}}, scaling,
                     "training")  # fmt: skip
    return record["x"][:, 0], record["q"][1:, 0]


def fit(plant: siso.SisoPlant, p2cfg: dict, scaling: dict):
    """Table II's NARX network in its SISO form (2 delays of one input and one output: 4 inputs, 10 hidden,
    one output), trained by p2's own ``train`` (``narx`` block: cascade, trainlm, the validation stop on the
    separate record); ``p2cfg`` carries the plant's seed."""
    records = (collect(plant, p2cfg, scaling, r) for r in ("training", "validation"))
    return train(p2cfg, *records)


def home_input(plant: siso.SisoPlant) -> np.ndarray:
    """The operating point's input: the middle of the input range (p2's home: the servos' range's)."""
    return np.array([sum(plant.u_range) / 2])


def home(plant: siso.SisoPlant, settle: int = 40):
    """The operating point: the input at the middle of its range, held ``settle`` samples (p2 settles its
    arm at the servos' home goals for 40 samples); (that input, the plant standing there, its output)."""
    q_home = home_input(plant)
    p = plant.make()
    p.reset(rng_for(plant.cfg["seed"], "home"))
    for _ in range(settle):
        y = p.step(q_home)
    return q_home, p, float(y[0])


def quiet_record(plant: siso.SisoPlant, samples: int) -> np.ndarray:
    """The output at home with the relay off, ``samples`` samples on the relay's plant draw and stream."""
    q_home, p, _ = home(plant)
    return np.array([p.step(q_home)[0] for _ in range(samples)])


def relay_cycle(plant: siso.SisoPlant, net, p2cfg: dict, scaling: dict):
    """The relay experiment on the plant at home, through the controller's damped inverse of the model's
    static gain there (p2's ``relay_cycles`` on one axis): its ``RelayCycle``."""
    c = p2cfg["control"]
    q_home, p, y0 = home(plant)
    Jp = damped_pinv(static_gain(net, q_home, np.array([y0])), c["jacobian_damping"])
    (lo, hi), span = plant.u_range, plant.y_range[1] - plant.y_range[0]

    def step(u):
        return p.step(np.clip(q_home + Jp[:, 0] * u, lo, hi))[0]

    d, eps = scaling["relay_amplitude"] * span, scaling["relay_hysteresis"] * span
    return relay_experiment(step, y0, y0, d, eps, c["relay_samples"], plant.dt)


def controller(plant: siso.SisoPlant, p2cfg: dict, scaling: dict, acceptance: str):
    """p2's fuzzy-scheduled PID on one axis: ZTI's ranges from the relay's Ku, Tu; e normalised by the
    training record's output extent, de/dt by that extent per Tu; the input through the damped inverse
    of the model's static gain at the current input and measurement, clipped to the input range. Beside
    it, what the relay measured (its cycles, its output's amplitude where it switched, and the quiet
    output's noise floor, in per cent of the output range); the cycle accepted by ``acceptance``
    (``relay_acceptance.RULES``)."""
    c = p2cfg["control"]
    net = fit(plant, p2cfg, scaling)
    cycle = relay_cycle(plant, net, p2cfg, scaling)
    ku, tu = cycle.ku, cycle.tu_s
    span = plant.y_range[1] - plant.y_range[0]
    floor = relay_acceptance.quiet_floor(quiet_record(plant, c["relay_samples"]))
    measured = {"relay_cycles": float(cycle.cycles), "relay_noise_floor_pct": 100.0 * floor / span}
    if cycle.cycles:  # a relay that never switched twice measured no amplitude
        measured["relay_output_amplitude_pct"] = 100.0 * cycle.amplitude / span
    if not relay_acceptance.accepted(cycle, acceptance, floor):
        why = relay_acceptance.REJECTED[acceptance]
        raise siso.IdentificationFailure(f"the relay found no ultimate cycle on the plant ({why})", measured)
    kp, kd = gain_ranges(ku, tu)
    e_range = net.y_map.hi - net.y_map.lo
    q_home = home_input(plant)
    jacobian = lambda q, x: static_gain(net, q, x)  # noqa: E731
    (u_lo, u_hi) = plant.u_range
    ctl = TaskSpacePID(plant.dt, kp, kd, e_range, e_range / tu, jacobian, q_home, u_lo, u_hi,
                       scheduler=c["scheduler"], fixed_alpha=c["fixed_alpha"], damping=c["jacobian_damping"],
                       integral=c["integral"], terms=c["terms"], anti_windup=c["anti_windup"],
                       axes=1, integral_scale=c["integral_scale"])  # fmt: skip
    return ctl, measured | {"ultimate_gain": float(ku), "ultimate_period_s": float(tu)}

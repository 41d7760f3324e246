"""p2's method on a task-space plant: Table II's NARX model (2 delays of six inputs and three outputs, 10
hidden, cascade, trainlm, the validation stop on a separate record) identified from eq. (1)'s multi-sine,
and the fuzzy-scheduled PID of Sec. 4 (eqs. 5-9) with Zhao-Tomizuka-Isaka's ranges from the relay
experiment on the plant (p2's default ``control.ultimate_cycle: relay_arm``, ``ultimate_gain: common``),
mapped to the six actuators through the damped inverse of the model's Jacobian.

On p2's arm it is p2's own pipeline, called as p2's rules call it (``experiments.collect``, ``train``,
``ultimate_gains``, ``controller``, ``run_control``). On another plant what p2 states in its rig's units is
scaled to the plant (each an assumption of the study): the multi-sine's centre and amplitude (p2: the
servos' range, 50 +- 50 deg; here the middle of the plant's input range +- half of it), its band at p2's
fractions of the sample rate (both plants sample at 0.05 s, so p2's hertz), the home (the middle of the
input range). The relay's +-5 mm and its 1 mm hysteresis are p2's as they are: both plants' tips are in
millimetres.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from common.nn import FittedNet
from common.relay import relay_experiment
from common.workflow import rng_for
from papers.cross import p2_siso, siso
from papers.cross.relay_acceptance import REJECTED, accepted, quiet_floor
from papers.cross.task_space import AtHome, TaskPlant
from papers.p2_narx_fuzzy import experiments as p2
from papers.p2_narx_fuzzy.fuzzy import TaskSpacePID
from papers.p2_narx_fuzzy.narx import static_gain


def on_plant_cfg(plant: TaskPlant, p2cfg: dict) -> dict:
    """p2's config with its excitation, sample time and servo range read on ``plant`` (p2's own on p2's
    arm): the multi-sine about the middle of the input range, spanning it, its band at p2's fractions of the
    sample rate."""
    if plant.paper == "p2_narx_fuzzy":
        return p2cfg
    lo, hi = plant.u_range
    excitation = p2_siso.excitation_cfg(plant, p2cfg, band_scaled=True)
    return {**p2cfg, "excitation": excitation, "plant": {"sample_time_s": plant.dt},
            "control": {**p2cfg["control"], "servo_min_deg": lo, "servo_max_deg": hi}}  # fmt: skip


def fit(plant: TaskPlant, cfg: dict, models=None):
    """The NARX network trained by p2's ``train`` on two independent multi-sine records of the plant (p2's
    ``collect`` on p2's arm); on p2's arm at p2's config seed, the one rule p2_identify trained so
    (``models``: its directory), read instead of trained again."""
    if models is not None:
        if plant.paper != "p2_narx_fuzzy":
            raise ValueError(f"p2's own NARX network is p2's arm's, not {plant.name}'s")
        return FittedNet.load(Path(models) / "narx.json")
    if plant.paper == "p2_narx_fuzzy":
        return p2.train(cfg, *(p2.collect(cfg, r) for r in ("training", "validation")))
    return p2.train(cfg, *(record(plant, cfg, r) for r in ("training", "validation")))


def record(plant: TaskPlant, cfg: dict, name: str) -> dict[str, np.ndarray]:
    """Eq. (1)'s multi-sine on the plant's six inputs (``name``: 'training' or 'validation', independent
    draws), played as p2 plays it (``open_loop_record``: q and the tips x)."""
    q, _, _ = p2.multisine(cfg, rng_for(cfg["seed"], f"excitation_{name}"), inputs=plant.inputs)
    return p2.open_loop_record(plant.make(), q, rng_for(cfg["seed"], f"camera_{name}"))


def home_input(plant: TaskPlant, cfg: dict) -> np.ndarray:
    """The servos' home goals (p2: the excitation's centre), on any plant the middle of its input range."""
    return np.full(plant.inputs, cfg["excitation"]["centre_deg"])


def ultimate(plant: TaskPlant, net, cfg: dict, acceptance: str) -> tuple[np.ndarray, np.ndarray, dict]:
    """Ku, Tu (arrays of 3) by p2's common rule and what the relay measured per axis. On p2's arm p2's own
    ``ultimate_gains`` (p2's acceptance); on another plant the same experiment: per axis, the plant settled
    at home (40 samples), the relay's +-d on that axis mapped through the damped inverse of the model's
    Jacobian at home, about the tip measured there (the Jacobian at the tip measured at home, as p2's
    ``relay_cycles`` takes it at home), a cycle accepted by ``acceptance`` (``relay_acceptance.RULES``,
    against the axis's quiet record on the same draw); the smallest Ku over the axes with a cycle, with its
    Tu. Per axis: the relay's cycles, its output's amplitude where it switched, the quiet noise floor."""
    c = cfg["control"]
    if plant.paper == "p2_narx_fuzzy":
        ku, tu = p2.ultimate_gains(cfg, net)
        return ku, tu, {"ultimate_gain": float(ku[0]), "ultimate_period_s": float(tu[0])}
    q_home = home_input(plant, cfg)
    y_home = AtHome(plant.make(), q_home).reset(rng_for(cfg["seed"], "home"))
    Jp = p2.damped_pinv(static_gain(net, q_home, y_home), c["jacobian_damping"])
    cycles, floors = [], []
    for axis in range(3):
        quiet = AtHome(plant.make(), q_home)
        quiet.reset(rng_for(cfg["seed"], f"relay_{plant.name}_{axis}"))
        floors.append(quiet_floor([quiet.step(q_home)[axis] for _ in range(c["relay_samples"])]))
        p = AtHome(plant.make(), q_home)
        y0 = p.reset(rng_for(cfg["seed"], f"relay_{plant.name}_{axis}"))[axis]

        def step(u, axis=axis, p=p):
            return p.step(np.clip(q_home + Jp[:, axis] * u, c["servo_min_deg"], c["servo_max_deg"]))[axis]

        cycles.append(relay_experiment(step, y0, y0, c["relay_amplitude_mm"], c["relay_hysteresis_mm"],
                                       c["relay_samples"], plant.dt))  # fmt: skip
    found = [i for i, (r, f) in enumerate(zip(cycles, floors, strict=True)) if accepted(r, acceptance, f)]
    measured = {"relay_axes_with_cycle": float(len(found))}
    for a, r, f in zip("xyz", cycles, floors, strict=True):
        measured |= {f"relay_cycles_{a}": float(r.cycles), f"relay_noise_floor_{a}_mm": f}
        if r.cycles:  # a relay that never switched twice measured no amplitude
            measured[f"relay_amplitude_{a}_mm"] = float(r.amplitude)
    if not found:
        why = REJECTED[acceptance]
        raise siso.IdentificationFailure(f"the relay found no ultimate cycle on any axis ({why})", measured)
    axis = min(found, key=lambda i: cycles[i].ku)
    ku, tu = cycles[axis].ku, cycles[axis].tu_s
    measured |= {"ultimate_gain": float(ku), "ultimate_period_s": float(tu)}
    return np.full(3, ku), np.full(3, tu), measured


def controller(plant: TaskPlant, cfg: dict, net, ku_tu) -> TaskSpacePID:
    """p2's fuzzy-scheduled PID (p2's ``controller`` with the config read on the plant)."""
    return p2.controller(cfg, net, None, "fuzzy", ku_tu)


def identified(plant: TaskPlant, p2cfg: dict, acceptance: str, models=None):
    """(the config read on the plant, the NARX network (``fit``), (Ku, Tu), what the identification
    measured); a relay cycle accepted by ``acceptance``."""
    cfg = on_plant_cfg(plant, p2cfg)
    net = fit(plant, cfg, models)
    ku, tu, measured = ultimate(plant, net, cfg, acceptance)
    return cfg, net, (ku, tu), measured


def at_home(plant: TaskPlant, cfg: dict) -> AtHome:
    """A fresh plant that settles at the home goals on reset, where p2's closed loops start."""
    return AtHome(plant.make(), home_input(plant, cfg))

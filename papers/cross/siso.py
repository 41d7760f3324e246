"""The SISO family of the method-by-plant study: p1's slack-wire manipulator (motor angle [rad] -> bending
angle [rad]) and p3's DC motor (voltage [V] -> measured output-shaft speed [RPM]), each with its paper's
task and metrics, the task both can run (a staircase over the output range), and the two identification
recipes (p1's eq. 29 sweep, p3's full-input step) scaled to a plant's input range.

Each plant is built by its own paper's ``make_plant`` from its own paper's config, so a method sees the
plant exactly as that paper's own runs see it; its ranges are the ones its paper states (p1: the motor
range +-pi/9 of Sec. IV-B and the bending limit +-pi/6 of Sec. IV-C; p3: u in [0, 12] V and x in
[0, 260] RPM of Sec. III-D).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from common.simulate import Trajectory, run_closed_loop, run_open_loop
from common.workflow import rng_for
from papers.p1_kmpc import experiments as p1
from papers.p1_kmpc.methods import sweep_signal
from papers.p1_kmpc.plant import make_plant as make_p1_plant
from papers.p3_dc_motor import experiments as p3
from papers.p3_dc_motor.plant import make_plant as make_p3_plant


class IdentificationFailure(ValueError):
    """A method's recipe gave no model or no tuning on this plant (the cell's result, not an error);
    ``measured``: what the recipe did measure, tabled with the failure."""

    def __init__(self, message: str, measured: dict[str, float]):
        super().__init__(message)
        self.measured = measured


@dataclass(frozen=True)
class SisoPlant:
    """One plant of the family: its factory, the ranges its paper states, its sample time and units, the
    config of its paper (at the cell's seed) and its own task's name."""

    name: str
    paper: str
    make: Callable[[], object]
    u_range: tuple[float, float]
    y_range: tuple[float, float]
    dt: float
    u_unit: str
    y_unit: str
    cfg: dict
    task: str

    def scaled(self, fraction: np.ndarray) -> np.ndarray:
        """Inputs at ``fraction`` (0 = the bottom of the input range, 1 = the top)."""
        lo, hi = self.u_range
        return lo + np.asarray(fraction, float) * (hi - lo)


def slack_wire(p1cfg: dict) -> SisoPlant:
    """p1's manipulator with slack wires (Table II's slack rows, where the methods differ)."""
    u_max, limit = p1cfg["mpc"]["u_max_rad"], p1cfg["plant"]["bend_limit_rad"]
    return SisoPlant("p1_slack_wire", "p1_kmpc", lambda: make_p1_plant(p1cfg["plant"], "slack"),
                     (-u_max, u_max), (-limit, limit), 1.0, "rad", "rad", p1cfg, "cosine")  # fmt: skip


def dc_motor(p3cfg: dict) -> SisoPlant:
    """p3's encoder gear motor behind its L298 driver."""
    m = p3cfg["mpc"]
    return SisoPlant("p3_dc_motor", "p3_dc_motor", lambda: make_p3_plant(p3cfg["plant"]),
                     (m["u_min_v"], m["u_max_v"]), (m["x_min_rpm"], m["x_max_rpm"]),
                     p3cfg["plant"]["sample_time_s"], "V", "RPM", p3cfg, "step")  # fmt: skip


PLANT_BUILDERS = {"p1_slack_wire": ("p1_kmpc", slack_wire), "p3_dc_motor": ("p3_dc_motor", dc_motor)}


def build_plant(name: str, paper_cfgs: dict, seed: int) -> SisoPlant:
    """The plant ``name`` from its paper's config (``paper_cfgs``: paper -> config) at ``seed``."""
    paper, builder = PLANT_BUILDERS[name]
    return builder({**paper_cfgs[paper], "seed": int(seed)})


# ---- identification recipes: each paper's own on its own plant, scaled to the input range on the other ----


def sweep_record(plant: SisoPlant, p1cfg: dict, hold_samples: int) -> dict[str, np.ndarray]:
    """p1 Sec. IV-C: eq. (29)'s sweep, played ``identification.repetitions`` times back to back from rest.
    On p1's plant exactly p1's own collection (``collect_sweep``); on another plant the sweep runs from
    the bottom of its input range to the top and back (81 commands), each command held ``hold_samples``
    samples and the output read at the end of the hold. The keys of p1's ``collect_repeated``."""
    if plant.paper == "p1_kmpc":
        return p1.collect_sweep(plant.cfg, "slack")
    u = plant.scaled((sweep_signal() + 20000) / 40000.0)
    reps, hold = p1cfg["identification"]["repetitions"], int(hold_samples)
    commands = np.repeat(np.tile(u, reps), hold)
    run = run_open_loop(plant.make(), commands, rng_for(plant.cfg["seed"], "sweep_slack"))
    measured = run.y[hold::hold, 0].reshape(reps, len(u))  # the output at the end of each command's hold
    return {"u": u, "measured": measured, "mean": measured.mean(axis=0)}


def step_record(plant: SisoPlant, p3cfg: dict) -> Trajectory:
    """p3 Sec. III-A: the full-input step from rest, as many samples as p3's record (10 s at 0.1 s). On
    p3's plant exactly p3's own collection (``collect_step``: full duty, recorded as 11.84 V); on another
    plant the top of its input range."""
    if plant.paper == "p3_dc_motor":
        return p3.collect_step(plant.cfg, "step_response")
    n = p3.n_samples(p3cfg["collect"]["duration_s"], p3cfg["plant"]["sample_time_s"])
    return run_open_loop(
        plant.make(), np.full(n, plant.u_range[1]), rng_for(plant.cfg["seed"], "step_response")
    )


# ---- tasks ----


def own_reference(plant: SisoPlant) -> np.ndarray:
    """The reference of the plant's own paper's task: p1's cosine of eq. (30) (72 steps), p3's 50 RPM step
    of Sec. IV (10 s), shape (n + 1, 1)."""
    if plant.task == "cosine":
        return p1.cosine_reference(plant.cfg)
    m = plant.cfg["mpc"]
    n = p3.n_samples(m["duration_s"], plant.dt)
    return np.full((n + 1, 1), m["reference_rpm"])


def staircase_reference(plant: SisoPlant, stairs: dict) -> np.ndarray:
    """The family's shared task: output levels at the fractions ``levels`` of the plant's output range,
    each held ``hold_samples`` samples, padded with one NaN (no command follows the last sample)."""
    lo, hi = plant.y_range
    levels = lo + np.asarray(stairs["levels"], float) * (hi - lo)
    return np.append(np.repeat(levels, int(stairs["hold_samples"])), np.nan)[:, None]


def run_task(plant: SisoPlant, controller, reference: np.ndarray, stream: str) -> Trajectory:
    """``controller`` on a fresh plant, tracking ``reference``; noise from the stream ``stream``."""
    return run_closed_loop(
        plant.make(), controller, reference, len(reference) - 1, rng_for(plant.cfg["seed"], stream)
    )


def task_stream(plant: SisoPlant, method: str) -> str:
    """The noise stream of a task run, named as the plant's paper names its own runs (``p1.run_stream``,
    ``p3.mpc_stream``: by default one stream for every method, the paper's one rig; with the method's name
    under the papers' ``own_draws`` reading): so a method on its own paper's plant runs exactly that
    paper's run, and every method on a plant meets the same draw."""
    if plant.task == "cosine":
        return p1.run_stream(plant.cfg["cosine"], "cosine_slack", method)
    return p3.mpc_stream(plant.cfg, plant.cfg["mpc"]["paper_controller"], method)


def staircase_stream(stairs: dict, method: str) -> str:
    """The noise stream of a staircase run: one per plant and seed, every method's run meeting the same
    draw (``stairs["draws"]`` ``shared``, the study's default: common random numbers), or one per method
    (``own``, a declared variant)."""
    return "staircase" if stairs["draws"] == "shared" else f"staircase_{method}"


def own_metrics(plant: SisoPlant, traj: Trajectory) -> dict[str, float]:
    """The plant's paper's metrics of its own task: p1 Table II's mean and std of |angle error| (the
    settled angle after each command against its reference), p3 Table II's rise, settling, overshoot and
    RMSE (MATLAB stepinfo, the measured speed), and beside them the settling time with the reference as
    the final value (``settling_time_to_reference_s``, p3's reading ``stepinfo_yfinal_reference``: with
    stepinfo's default, the last sample, the 2 % band sits wherever the last count falls, and the settling
    time is a draw on it, about 0.5 s or 9.9 s)."""
    if plant.task == "cosine":
        return p1.error_stats(p1.tracking_errors(traj))
    t, y, r, scfg = traj.t, traj.y[:, 0], traj.r[:, 0], plant.cfg["stepinfo"]
    to_reference = p3.step_metrics(t, y, r, scfg, yfinal="reference")["settling_time_s"]
    return p3.step_metrics(t, y, r, scfg) | {"settling_time_to_reference_s": to_reference}


def staircase_metrics(plant: SisoPlant, traj: Trajectory, stairs: dict) -> dict[str, float]:
    """Mean |error| over the staircase and at the end of each level, in per cent of the output range (the
    output after each command against the reference it aimed at, as p1's runs compare them)."""
    span = plant.y_range[1] - plant.y_range[0]
    e = np.abs(p1.tracking_errors(traj)) / span * 100.0
    hold = int(stairs["hold_samples"])
    return {
        "stairs_mean_abs_error_pct": float(np.mean(e)),
        "stairs_final_abs_error_pct": float(np.mean(e[hold - 1 :: hold])),
    }

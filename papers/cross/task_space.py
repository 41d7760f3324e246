"""The task-space family of the method-by-plant study: p2's two-section tendon arm (six servo goals [deg] ->
the camera's tip [mm]) and p4's pneumatic trunk (six pressures [bar] -> the OptiTrack tip [mm]), each with
its paper's task and metrics, and the task both can run (a staircase of tip targets the plant reaches).

Each plant is built by its own paper's ``make_plant`` from its own paper's config, as its paper's runs
build it; its input range is the one its paper states (p2: the servos' 0-100 deg of ``control``; p4: 0 to
``max_pressure_bar`` of Sec. IV-A), its sample time its paper's (both 0.05 s). The trunk is seen by a
task-space method through ``TipTrunk``: its tip measured every sample (p4's own controller reads the six
bellows lengths every sample and the tip once per update step, ``experiments.MobileTrunk``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from common.simulate import Trajectory, run_closed_loop, run_open_loop
from common.workflow import rng_for
from papers.p2_narx_fuzzy.plant import make_plant as make_p2_plant
from papers.p4_bcm_hybrid.plant import make_plant as make_p4_plant

TIP_SIGNALS = ("tip_x_mm", "tip_y_mm", "tip_z_mm")


@dataclass(frozen=True)
class TaskPlant:
    """One plant of the family: its factory (a plant whose output is the tip [mm] every sample), the input
    range its paper states (the same for its six actuators), its sample time and input unit, the config
    of its paper (at the cell's seed) and its own task's name."""

    name: str
    paper: str
    make: Callable[[], object]
    u_range: tuple[float, float]
    dt: float
    u_unit: str
    cfg: dict
    task: str
    inputs: int = 6

    def scaled(self, fraction) -> np.ndarray:
        """Inputs at ``fraction`` of the input range (0 = its bottom, 1 = its top)."""
        lo, hi = self.u_range
        return lo + np.asarray(fraction, float) * (hi - lo)


class TipTrunk:
    """p4's trunk as a task-space plant: the six pressure commands [bar] in (saturated by the valves as
    eqs. 10-11 say), the OptiTrack tip [mm] out every sample; its base stands still."""

    outputs = TIP_SIGNALS
    inputs = tuple(f"pressure{i}_bar" for i in range(1, 7))

    def __init__(self, trunk):
        self.trunk, self.dt = trunk, trunk.dt

    def reset(self, rng: np.random.Generator) -> np.ndarray:
        self.trunk.reset(rng)
        return self.trunk.tip()

    def step(self, p) -> np.ndarray:
        self.trunk.step(np.asarray(p, float))
        return self.trunk.tip()

    @property
    def true_state(self) -> dict[str, np.ndarray]:
        return self.trunk.true_state


def tendon_arm(p2cfg: dict) -> TaskPlant:
    """p2's arm with its six servos (Sec. 2)."""
    c = p2cfg["control"]
    return TaskPlant("p2_tendon_arm", "p2_narx_fuzzy", lambda: make_p2_plant(p2cfg["plant"]),
                     (c["servo_min_deg"], c["servo_max_deg"]), p2cfg["plant"]["sample_time_s"], "deg", p2cfg,
                     "near")  # fmt: skip


def trunk(p4cfg: dict) -> TaskPlant:
    """p4's two-segment trunk on its (still) base, six bellows."""
    c = p4cfg["plant"]
    return TaskPlant("p4_trunk", "p4_bcm_hybrid", lambda: TipTrunk(make_p4_plant(c)),
                     (0.0, c["max_pressure_bar"]), c["sample_time_s"], "bar", p4cfg, "circle")  # fmt: skip


PLANT_BUILDERS = {"p2_tendon_arm": ("p2_narx_fuzzy", tendon_arm), "p4_trunk": ("p4_bcm_hybrid", trunk)}


def build_plant(name: str, paper_cfgs: dict, seed: int) -> TaskPlant:
    """The plant ``name`` from its paper's config (``paper_cfgs``: paper -> config) at ``seed``."""
    paper, builder = PLANT_BUILDERS[name]
    return builder({**paper_cfgs[paper], "seed": int(seed)})


class AtHome:
    """A task plant that, on reset, settles at ``home`` (the inputs held ``settle`` samples) before the run
    starts, as p2 settles its arm at the servos' home goals before each closed loop (40 samples)."""

    def __init__(self, plant, home: np.ndarray, settle: int = 40):
        self.plant, self.home, self.settle = plant, np.asarray(home, float), int(settle)
        self.outputs, self.inputs, self.dt = plant.outputs, plant.inputs, plant.dt

    def reset(self, rng: np.random.Generator) -> np.ndarray:
        y = self.plant.reset(rng)
        for _ in range(self.settle):
            y = self.plant.step(self.home)
        return y

    def step(self, u) -> np.ndarray:
        return self.plant.step(u)

    @property
    def true_state(self):
        return self.plant.true_state


# ---- the shared task ----


def staircase_targets(plant: TaskPlant, stairs: dict) -> np.ndarray:
    """The shared task's targets [mm], one per row of ``stairs["inputs"]`` (fractions of the input range
    per actuator): the tip the plant settles at under those inputs, held ``hold_samples`` samples from
    rest, the mean of the last ten measurements. Every target is one the plant reaches, in its own units,
    whichever method then tracks it."""
    targets = []
    for i, fractions in enumerate(stairs["inputs"]):
        u = np.tile(plant.scaled(fractions), (int(stairs["hold_samples"]), 1))
        run = run_open_loop(plant.make(), u, rng_for(plant.cfg["seed"], f"staircase_target_{i}"))
        targets.append(run.y[-10:].mean(axis=0))
    return np.array(targets)


def staircase_reference(targets: np.ndarray, hold: int, pre: int) -> np.ndarray:
    """Each target held ``hold`` samples, after ``pre`` untimed holds of the first (as p4 pre-positions its
    paths), padded with one NaN row (no command follows the last sample)."""
    schedule = np.vstack([np.repeat(targets[:1], int(pre), axis=0), targets])
    return np.vstack([np.repeat(schedule, int(hold), axis=0), np.full((1, targets.shape[1]), np.nan)])


def staircase_metrics(tips: np.ndarray, targets: np.ndarray) -> dict[str, float]:
    """The tip's distance [mm] from each target at the end of its hold: the mean and the largest."""
    err = np.linalg.norm(np.asarray(tips, float) - targets, axis=1)
    return {"stairs_tip_error_mean_mm": float(err.mean()), "stairs_tip_error_max_mm": float(err.max())}


def run_task(plant_obj, controller, reference: np.ndarray, rng: np.random.Generator) -> Trajectory:
    """``controller`` on ``plant_obj`` tracking ``reference`` (one row per sample, the last one NaN)."""
    return run_closed_loop(plant_obj, controller, reference, len(reference) - 1, rng)

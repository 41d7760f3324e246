"""One cell of the task-space family: a method identified on p2's arm or p4's trunk by its own paper's recipe,
run on that plant's own task (p2's near target on the arm, p4's 0.33 Hz circle on the trunk) and on the
family's staircase of reachable tip targets, with each task's metrics.

As in the SISO family (``papers.cross.cells``), a method takes from the plant only what its paper's method
takes from its own rig: the identification data its recipe collects (scaled to the plant's input range)
and the measurement and reference each step; everything else is its own paper's config."""

from __future__ import annotations

import numpy as np

from common.simulate import Trajectory
from common.workflow import rng_for
from papers.cross import p2_task, p4_arm, p4_task, siso, task_space
from papers.cross.controllers import DoNothing
from papers.cross.registry import METHODS
from papers.p2_narx_fuzzy import experiments as p2
from papers.p4_bcm_hybrid import measures as p4_measures
from papers.p4_bcm_hybrid import path_plans as p4_path_plans


def samples_per_step(update_hz: float, dt: float) -> int:
    """Samples per update step at ``update_hz``, as p4's ``run_path`` counts them (3 s at "0.33 Hz")."""
    return int(1.0 / update_hz / dt + 1e-9)


def circle_reference(p4cfg: dict) -> tuple[np.ndarray, int, int]:
    """p4's own task for a controller that tracks tip targets: Sec. VI-A's circle, each point one update
    step at 0.33 Hz (as p4's ``run_path`` counts it) after p4's untimed steps at the first point; (the
    reference, samples per step, untimed steps)."""
    targets = p4_path_plans.circle_path(p4cfg)["targets"]
    n = samples_per_step(p4_task.OWN_RUN[1], p4cfg["plant"]["sample_time_s"])
    pre = p4cfg["paths"]["preposition_steps"]
    return task_space.staircase_reference(targets, n, pre), n, pre


def circle_metrics(p4cfg: dict, tips: np.ndarray) -> dict[str, float]:
    """p4's metrics of its circle (``path_tables.path_error_rows``' columns): e_n = (r_d - r_a) / r_d of
    the tip at the end of each update step (Sec. VI-A), its least, greatest, range, mean and mean |e_n|,
    and the tip's mean and largest distance from its targets [mm]."""
    c = p4cfg["paths"]["circle"]
    e = p4_measures.circle_error(tips, (0.0, 0.0), c["radius_mm"])
    err = np.linalg.norm(tips - p4_path_plans.circle_path(p4cfg)["targets"], axis=1)
    return {"e_min": float(e.min()), "e_max": float(e.max()), "e_range": float(e.max() - e.min()),
            "e_mean": float(e.mean()), "abs_e_mean": float(np.abs(e).mean()),
            "tip_error_mean_mm": float(err.mean()), "tip_error_max_mm": float(err.max())}  # fmt: skip


def staircase_schedule(targets: np.ndarray, stairs: dict) -> tuple[np.ndarray, int, int]:
    """The shared task's reference: each target held ``hold_samples``, after ``preposition_holds`` holds of
    the first (untimed, as p4 pre-positions its paths); (the reference, the hold, the untimed holds)."""
    hold, pre = int(stairs["hold_samples"]), int(stairs["preposition_holds"])
    return task_space.staircase_reference(targets, hold, pre), hold, pre


def timed_tips(traj: Trajectory, step: int, pre: int, count: int) -> np.ndarray:
    """The measured tip at the end of each timed step (after its last command), the untimed ones skipped."""
    return traj.y[step::step, -3:][pre : pre + count]


def p2_runs(plant: task_space.TaskPlant, p2cfg: dict, targets: np.ndarray, stairs: dict, models=None):
    """p2's NARX + fuzzy PID on ``plant``: (what the identification measured, {task: (run, metrics)}).
    ``models``: the directory of p2's own NARX network, read on p2's arm at p2's config seed."""
    cfg, net, ku_tu, measured = p2_task.identified(plant, p2cfg, models)
    own_name = METHODS["p2_fuzzy_pid"].own_name
    if plant.task == "near":  # p2's own closed loop on its own arm (rule p2_control's run)
        traj = p2.run_control(cfg, net, "arm", "near", "fuzzy", ku_tu)
        own = (traj, p2.response_metrics(traj, cfg["control"]["settle_band_mm"]))
    else:
        reference, n, pre = circle_reference(plant.cfg)
        ctl = p2_task.controller(plant, cfg, net, ku_tu)
        traj = task_space.run_task(p2_task.at_home(plant, cfg), ctl, reference,
                                   rng_for(plant.cfg["seed"], f"circle_{own_name}"))  # fmt: skip
        points = len(p4_path_plans.circle_path(plant.cfg)["targets"])
        own = (traj, circle_metrics(plant.cfg, timed_tips(traj, n, pre, points)))
    reference, hold, pre = staircase_schedule(targets, stairs)
    ctl = p2_task.controller(plant, cfg, net, ku_tu)
    traj = task_space.run_task(p2_task.at_home(plant, cfg), ctl, reference,
                               rng_for(plant.cfg["seed"], f"staircase_{own_name}"))  # fmt: skip
    stairs_run = (traj, task_space.staircase_metrics(timed_tips(traj, hold, pre, len(targets)), targets))
    return measured, {plant.task: own, "staircase": stairs_run}


def p4_runs(plant: task_space.TaskPlant, p4cfg: dict, cross: dict, targets: np.ndarray, models=None):
    """p4's hybrid IK and cascaded PI on ``plant``: (what the identification measured, {task: (run,
    metrics)}). On its trunk p4's own networks (``models``, at p4's config seed) or trained by p4's recipe;
    on p2's arm with p4's sensors, trained by p4's recipe on the arm (``p4_arm``)."""
    stairs = cross["task_staircase"]
    hold, pre = int(stairs["hold_samples"]), int(stairs["preposition_holds"])
    if plant.paper == "p4_bcm_hybrid":
        nets = p4_task.networks(plant.cfg, models)
        metrics, traj = p4_task.circle(plant, nets)
        tips, stairs_traj = p4_task.staircase(plant, nets, targets, hold, pre)
        measured = {}
    else:
        nets, measured = p4_arm.networks(plant, p4cfg)
        n = samples_per_step(cross["p4_on_arm"]["near_update_hz"], plant.dt)
        metrics, traj = p4_arm.near(plant, p4cfg, nets, n)
        tips, stairs_traj = p4_arm.staircase(plant, p4cfg, nets, targets, hold, pre)
    return measured, {plant.task: (traj, metrics),
                      "staircase": (stairs_traj, task_space.staircase_metrics(tips, targets))}  # fmt: skip


def rest_input(plant: task_space.TaskPlant) -> np.ndarray:
    """Where the plant's own paper leaves it at rest: p2's home goals on the arm (its closed loops start
    there), zero gauge pressure on the trunk (p4's paths start from it)."""
    if plant.paper == "p2_narx_fuzzy":
        return p2_task.home_input(plant, plant.cfg)
    return np.zeros(plant.inputs)


def do_nothing_runs(plant: task_space.TaskPlant, targets: np.ndarray, stairs: dict) -> dict:
    """The do-nothing baseline on ``plant``: the inputs held at rest (``rest_input``) through the plant's
    own task and the staircase, each scored by the task's metrics; {task: (run, metrics)}."""
    u = rest_input(plant)
    ctl = DoNothing(u)
    if plant.task == "near":  # p2's near target, from the arm settled at home as p2's loops start
        c = plant.cfg["control"]
        reference = np.tile(p2.target_of(plant.cfg, "near"), (c["iterations"] + 1, 1))
        traj = task_space.run_task(task_space.AtHome(plant.make(), u), ctl, reference,
                                   rng_for(plant.cfg["seed"], "near_do_nothing"))  # fmt: skip
        own = (traj, p2.response_metrics(traj, c["settle_band_mm"]))
    else:
        reference, n, pre = circle_reference(plant.cfg)
        traj = task_space.run_task(plant.make(), ctl, reference,
                                   rng_for(plant.cfg["seed"], "circle_do_nothing"))  # fmt: skip
        points = len(p4_path_plans.circle_path(plant.cfg)["targets"])
        own = (traj, circle_metrics(plant.cfg, timed_tips(traj, n, pre, points)))
    reference, hold, pre = staircase_schedule(targets, stairs)
    start = task_space.AtHome(plant.make(), u) if plant.task == "near" else plant.make()
    traj = task_space.run_task(start, ctl, reference, rng_for(plant.cfg["seed"], "staircase_do_nothing"))
    stairs_run = (traj, task_space.staircase_metrics(timed_tips(traj, hold, pre, len(targets)), targets))
    return {plant.task: own, "staircase": stairs_run}


def run_cell(method_name: str, plant_name: str, paper_cfgs: dict, cross: dict, seed: int,
             models=None) -> dict:  # fmt: skip
    """The cell at ``seed``: {"metrics": {...}, "runs": {task: Trajectory}, "failure": ''} (as
    ``cells.run_cell``); ``models``: the directory of the method's paper's own trained models, for its
    method on its own plant at the config seed (p2's NARX network on p2's arm, p4's networks on its
    trunk)."""
    plant = task_space.build_plant(plant_name, paper_cfgs, seed)
    stairs = cross["task_staircase"]
    targets = task_space.staircase_targets(plant, stairs)
    method = METHODS[method_name]
    if method.recipe == "none":
        runs = do_nothing_runs(plant, targets, stairs)
        return {"metrics": {k: v for _, m in runs.values() for k, v in m.items()},
                "runs": {task: traj for task, (traj, _) in runs.items()}, "failure": ""}  # fmt: skip
    cfg = {**paper_cfgs[method.paper], "seed": plant.cfg["seed"]}  # the method's config at the plant's seed
    try:
        if method.paper == "p2_narx_fuzzy":
            measured, runs = p2_runs(plant, cfg, targets, stairs, models)
        else:
            measured, runs = p4_runs(plant, cfg, cross, targets, models)
    except siso.IdentificationFailure as e:
        return {"metrics": e.measured, "runs": {}, "failure": f"identification: {e}"}
    metrics = dict(measured)
    for _, m in runs.values():
        metrics |= m
    return {"metrics": metrics, "runs": {task: traj for task, (traj, _) in runs.items()}, "failure": ""}

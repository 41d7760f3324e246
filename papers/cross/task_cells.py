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
from papers.cross import budgets, p2_task, p4_arm, p4_task, siso, task_space
from papers.cross.controllers import DoNothing
from papers.cross.effort import effort_metrics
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


#: the noise stream of each task-space task when every method meets the same draw (``draws: shared``, common
#: random numbers): the name its plant's own paper gives its run of the task (p4's circle and paths through
#: ``run_path``, p2's near target through ``run_control``); the staircase's is p4's name for a path
SHARED_STREAMS = {"circle": f"path_{p4_task.OWN_RUN[0]}", "near": "arm_near_fuzzy",
                  "staircase": "path_staircase"}  # fmt: skip


def task_stream(task: str, method: str, draws: str) -> str:
    """The noise stream of a task-space run: the plant's own for every method (``shared``, the study's
    default: a difference between two methods on a plant and seed is theirs, not the draws'), or one per
    method (``own``, a declared variant: the study's design before common random numbers)."""
    return SHARED_STREAMS[task] if draws == "shared" else f"{task}_{METHODS[method].own_name}"


def task_rng(plant: task_space.TaskPlant, task: str, method: str, draws: str) -> np.random.Generator:
    """The generator of a task-space run at the plant's seed (``task_stream``)."""
    return rng_for(plant.cfg["seed"], task_stream(task, method, draws))


def tip_tracker_runs(plant: task_space.TaskPlant, ctl_for, start_for, targets: np.ndarray, stairs: dict,
                     method: str, draws: str) -> dict:  # fmt: skip
    """A tip tracker away from p4's method (p2's fuzzy PID, the do-nothing baseline) on p4's circle (the
    trunk's own task) and on the staircase: {task: (run, metrics)}; ``ctl_for()`` and ``start_for()`` give
    a fresh controller and a fresh plant where the tracker starts for each run."""
    runs = {}
    if plant.task == "circle":
        reference, n, pre = circle_reference(plant.cfg)
        rng = task_rng(plant, "circle", method, draws)
        traj = task_space.run_task(start_for(), ctl_for(), reference, rng)
        points = len(p4_path_plans.circle_path(plant.cfg)["targets"])
        runs["circle"] = (traj, circle_metrics(plant.cfg, timed_tips(traj, n, pre, points)))
    reference, hold, pre = staircase_schedule(targets, stairs)
    traj = task_space.run_task(start_for(), ctl_for(), reference, task_rng(plant, "staircase", method, draws))
    tips = timed_tips(traj, hold, pre, len(targets))
    runs["staircase"] = (traj, task_space.staircase_metrics(tips, targets))
    return runs


def p2_runs(plant: task_space.TaskPlant, p2cfg: dict, cross: dict, targets: np.ndarray, models=None):
    """p2's NARX + fuzzy PID on ``plant``: (what the identification measured, {task: (run, metrics)}).
    ``models``: the directory of p2's own NARX network, read on p2's arm at p2's config seed."""
    stairs, draws = cross["task_staircase"], cross["task_space_draws"]
    cfg, net, ku_tu, measured = p2_task.identified(plant, p2cfg, cross["relay_acceptance"], models)
    def controller():
        return p2_task.controller(plant, cfg, net, ku_tu)

    def start():
        return p2_task.at_home(plant, cfg)

    runs = {}
    if plant.task == "near":  # p2's own closed loop on its own arm (rule p2_control's run: its own stream)
        traj = p2.run_control(cfg, net, "arm", "near", "fuzzy", ku_tu)
        runs["near"] = (traj, p2.response_metrics(traj, cfg["control"]["settle_band_mm"]))
    return measured, runs | tip_tracker_runs(plant, controller, start, targets, stairs, "p2_fuzzy_pid", draws)


def p4_runs(plant: task_space.TaskPlant, p4cfg: dict, cross: dict, targets: np.ndarray, models=None):
    """p4's hybrid IK and cascaded PI on ``plant``: (what the identification measured, {task: (run,
    metrics)}). On its trunk p4's own networks (``models``, at p4's config seed) or trained by p4's recipe,
    run as p4 runs its paths (its own streams); on p2's arm with p4's sensors, trained by p4's recipe on
    the arm (``p4_arm``)."""
    stairs, draws = cross["task_staircase"], cross["task_space_draws"]
    hold, pre = int(stairs["hold_samples"]), int(stairs["preposition_holds"])
    sets = cross["recipes"]["factorial_sets"]  # None: p4's whole campaign; at a budget, that many sets
    if plant.paper == "p4_bcm_hybrid":
        nets = p4_task.networks(plant.cfg, models, sets)
        metrics, traj = p4_task.circle(plant, nets)
        tips, stairs_traj = p4_task.staircase(plant, nets, targets, hold, pre)
        measured = {}
    else:
        nets, measured = p4_arm.networks(plant, p4cfg, sets)
        n = samples_per_step(cross["p4_on_arm"]["near_update_hz"], plant.dt)
        streams = {task: task_stream(task, "p4_hybrid_pi", draws) for task in ("near", "staircase")}
        metrics, traj = p4_arm.near(plant, p4cfg, nets, n, streams["near"])
        tips, stairs_traj = p4_arm.staircase(plant, p4cfg, nets, targets, hold, pre, streams["staircase"])
    return measured, {plant.task: (traj, metrics),
                      "staircase": (stairs_traj, task_space.staircase_metrics(tips, targets))}  # fmt: skip


def rest_input(plant: task_space.TaskPlant) -> np.ndarray:
    """Where the plant's own paper leaves it at rest: p2's home goals on the arm (its closed loops start
    there), zero gauge pressure on the trunk (p4's paths start from it)."""
    if plant.paper == "p2_narx_fuzzy":
        return p2_task.home_input(plant, plant.cfg)
    return np.zeros(plant.inputs)


def do_nothing_runs(plant: task_space.TaskPlant, targets: np.ndarray, stairs: dict, draws: str) -> dict:
    """The do-nothing baseline on ``plant``: the inputs held at rest (``rest_input``) through the plant's
    own task and the staircase, each scored by the task's metrics; {task: (run, metrics)}. On the arm it
    starts settled at home, as p2's loops start."""
    u = rest_input(plant)
    on_arm = plant.task == "near"

    def start():
        return task_space.AtHome(plant.make(), u) if on_arm else plant.make()

    runs = {}
    if on_arm:  # p2's near target
        c = plant.cfg["control"]
        reference = np.tile(p2.target_of(plant.cfg, "near"), (c["iterations"] + 1, 1))
        rng = task_rng(plant, "near", "do_nothing", draws)
        traj = task_space.run_task(start(), DoNothing(u), reference, rng)
        runs["near"] = (traj, p2.response_metrics(traj, c["settle_band_mm"]))
    return runs | tip_tracker_runs(plant, lambda: DoNothing(u), start, targets, stairs, "do_nothing", draws)


def run_cell(method_name: str, plant_name: str, paper_cfgs: dict, cross: dict, seed: int,
             models=None) -> dict:  # fmt: skip
    """The cell at ``seed``: {"metrics": {...}, "runs": {task: Trajectory}, "failure": ''} (as
    ``cells.run_cell``, with each run's effort: ``effort.effort_metrics``); ``models``: the directory of
    the method's paper's own trained models, for its
    method on its own plant at the config seed (p2's NARX network on p2's arm, p4's networks on its
    trunk)."""
    plant = task_space.build_plant(plant_name, paper_cfgs, seed)
    stairs = cross["task_staircase"]
    targets = task_space.staircase_targets(plant, stairs)
    method, draws = METHODS[method_name], cross["task_space_draws"]
    budget = budgets.budget_metric(method_name, plant_name, paper_cfgs, cross)
    measured = {}
    if method.recipe == "none":
        runs = do_nothing_runs(plant, targets, stairs, draws)
    else:
        cfg = {**paper_cfgs[method.paper], "seed": plant.cfg["seed"]}  # its config at the plant's seed
        try:
            if method.paper == "p2_narx_fuzzy":
                measured, runs = p2_runs(plant, cfg, cross, targets, models)
            else:
                measured, runs = p4_runs(plant, cfg, cross, targets, models)
        except siso.IdentificationFailure as e:
            return {"metrics": budget | e.measured, "runs": {}, "failure": f"identification: {e}"}
    metrics, rest = budget | measured, rest_input(plant)
    for task, (traj, m) in runs.items():
        metrics |= m | effort_metrics(traj.u, plant.u_range, rest, "stairs_" if task == "staircase" else "")
    return {"metrics": metrics, "runs": {task: traj for task, (traj, _) in runs.items()}, "failure": ""}

"""p4's method on a task-space plant: the hybrid inverse kinematics (NN_1 from the tip to the posture, NN_2
and NN_3 from it to each segment's arc, eq. (2)'s constant-curvature bellows lengths from the arcs), the
pressure network's nominal P0 of least variation (Sec. IV-B) and the Jacobian-tuned cascaded PI on the
measured lengths (eqs. 22-23), run as p4's ``PathTracker`` runs a path: one target per update step.

It is built on p4's trunk, from p4's own recipe (``campaign.factorial_data``, Table 1's separate-learning
size sweep and final networks, the two LM networks); on p2's arm the same method is ``p4_arm``'s.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from papers.cross import factorial
from papers.cross.task_space import TaskPlant
from papers.p4_bcm_hybrid import campaign as p4_campaign
from papers.p4_bcm_hybrid import path_plans as p4_path_plans
from papers.p4_bcm_hybrid import tracking as p4_tracking
from papers.p4_bcm_hybrid import training as p4_training
from papers.p4_bcm_hybrid.path_tables import path_error_rows
from papers.p4_bcm_hybrid.registry import LM_NETWORKS, NETWORKS

#: the run of p4's own task (``registry.RUNS``): the circle, closed loop, at the 0.33 Hz update rate
OWN_RUN = ("circle_closed_0.33", 0.33)


def factorial_data(p4cfg: dict, sets: int | None = None) -> dict[str, np.ndarray]:
    """p4's factorial campaign on its trunk (``campaign.factorial_data``), or at a budget the ``sets`` of its
    pressure sets ``factorial.design`` keeps, run and held out as p4 runs and holds out its own."""
    pressures = factorial.design(p4cfg["data"]["levels_bar"], sets, p4cfg["seed"])
    return p4_campaign.factorial_data(p4cfg, pressures)


def networks(p4cfg: dict, models: str | Path | None = None, sets: int | None = None) -> dict:
    """The networks p4's paths run: read from ``models`` (p4's own trained ones, where the cell is at p4's
    config seed), or trained at the config's seed by p4's recipe: the factorial campaign (of ``sets``
    pressure sets at a budget, ``factorial_data``), Table 1's separate-learning size sweep (the momentum
    MLPs of Table 1 pick no network and are not trained), the final SL networks at the best sizes, the LM
    pressure and forward networks."""
    if models is not None:
        if sets is not None:
            raise ValueError(f"p4's own networks learned its whole campaign, not a budget of {sets} sets")
        return p4_training.load_networks(models)
    campaign = factorial_data(p4cfg, sets)
    train, val = p4_campaign.factorial_split(campaign)
    trainings = [r for n in NETWORKS for r in p4_training.table1_trainings(p4cfg, train, val, n, "SL")]
    sizes = {
        name: row["hidden"]
        for (name, _), row in p4_training.best_sizes(p4_training.table1_order(trainings)).items()
    }
    nets = {n: p4_training.fit_sl_network(p4cfg, train, val, n, sizes[n]) for n in NETWORKS}
    return nets | {w: p4_training.fit_lm_network(p4cfg, campaign, w) for w in LM_NETWORKS}


def circle(plant: TaskPlant, nets: dict) -> tuple[dict[str, float], object]:
    """p4's own task, Sec. VI-A's circle tracked closed loop at 0.33 Hz (``run_path``, p4's noise stream):
    its path-error row (e_n range, mean, |e_n|, the tip's mean distance from its targets) and the run."""
    name, hz = OWN_RUN
    run, traj = p4_tracking.run_path(plant.cfg, nets, p4_path_plans.circle_path(plant.cfg), hz, True, name)
    (row,) = path_error_rows(plant.cfg, {name: run})
    keys = ("e_min", "e_max", "e_range", "e_mean", "abs_e_mean", "tip_error_mean_mm", "tip_error_max_mm")
    return {k: row[k] for k in keys}, traj


def staircase(plant: TaskPlant, nets: dict, targets: np.ndarray, hold: int, pre: int):
    """The shared task as p4 runs a path: each target one update step of ``hold`` samples, after ``pre``
    untimed steps at the first (the update rate 1 / (hold dt)); the tips at the end of each timed step and
    the run."""
    path = {"targets": targets, "base": np.zeros((len(targets), 2))}
    cfg = {**plant.cfg, "paths": {**plant.cfg["paths"], "preposition_steps": int(pre)}}
    run, traj = p4_tracking.run_path(cfg, nets, path, 1.0 / (hold * plant.dt), True, "staircase")
    return run["tips"], traj

"""Rule cross_figures: every method's response on each plant of its family (``registry.FIGURES``)."""

from pathlib import Path
from types import SimpleNamespace

import numpy as np

from common.plotting import draw_figures, new_figure, save_figure
from common.simulate import Trajectory
from common.workflow import rule_logger
from papers.cross.palette import COLORS
from papers.cross.registry import FAMILIES

TASKS = {"p1_slack_wire": "p1 eq. (30) cosine", "p3_dc_motor": "p3 Sec. IV, 50 RPM step"}
UNITS = {"p1_slack_wire": ("command", "bending angle [rad]"), "p3_dc_motor": ("time [s]", "speed [RPM]")}


def load_run(path: str):
    """A saved run, or the reason the cell has none (its identification failed at the config seed)."""
    with np.load(path) as f:
        if "failure" in f.files:
            return str(f["failure"])
    return Trajectory.load(path)


def siso_responses(d, out: Path) -> None:
    plants = FAMILIES["siso"]["plants"]
    fig, axes = new_figure(len(plants), 2, figsize=(10.0, 3.4 * len(plants)))
    for row, plant in zip(axes, plants, strict=True):
        for ax, task, title in ((row[0], "own", TASKS[plant]), (row[1], "stairs", "the staircase")):
            drawn_reference, failed = False, []
            for cell, run in d.runs[task].items():
                method, on = cell.split("@")
                if on != plant:
                    continue
                if isinstance(run, str):
                    failed.append(method)
                    continue
                x = np.arange(len(run.t)) if plant == "p1_slack_wire" else run.t
                if not drawn_reference:
                    ax.plot(x, run.r[:, 0], color="0.6", lw=2.4, label="reference")
                    drawn_reference = True
                ax.plot(x, run.y[:, 0], color=COLORS[method], lw=1.0, label=method)
            xlabel, ylabel = UNITS[plant]
            note = f" (no run: {', '.join(failed)})" if failed else ""
            ax.set(xlabel=xlabel, ylabel=ylabel, title=f"{plant}: {title}{note}")
        row[0].legend(loc="best", fontsize=7, ncol=2)
    fig.suptitle("Method-by-plant study: every SISO method on each SISO plant (config seeds)")
    save_figure(fig, out)


def _runs_on(runs: dict, plant: str):
    """(method, run) of every cell on ``plant`` with a run, and the methods without one."""
    drawn, failed = [], []
    for cell, run in runs.items():
        method, on = cell.split("@")
        if on == plant:
            (failed if isinstance(run, str) else drawn).append((method, run))
    return drawn, [m for m, _ in failed]


def task_space_responses(d, out: Path) -> None:
    """Top: p2's arm, x of the measured tip on p2's near target (Fig. 13), and the true tip's distance from
    the staircase's targets; bottom: p4's trunk, the measured tip's circle in the x-y plane (Fig. 13; p4's
    OptiTrack reads it once per update step), and the same distance."""
    arm, trunk = FAMILIES["task_space"]["plants"]
    fig, axes = new_figure(2, 2, figsize=(10.0, 7.4))
    for row, plant in zip(axes, (arm, trunk), strict=True):
        own, failed = _runs_on(d.runs["own"], plant)
        note = f" (no run: {', '.join(failed)})" if failed else ""
        ax = row[0]
        for i, (method, run) in enumerate(own):
            tip = run.y[:, -3:]  # the tip is the last three outputs of every task-space plant
            if plant == arm:
                if i == 0:
                    ax.plot(np.arange(len(run.t)), run.r[:, 0], color="0.6", lw=2.4, label="target")
                ax.plot(np.arange(len(run.t)), tip[:, 0], color=COLORS[method], lw=1.0, label=method)
            else:
                if i == 0:
                    ax.plot(run.r[:, 0], run.r[:, 1], color="0.6", lw=2.4, label="circle's targets")
                ax.plot(tip[:, 0], tip[:, 1], color=COLORS[method], lw=1.0, label=method)
        if plant == arm:
            ax.set(xlabel="iteration", ylabel="tip x [mm]", title=f"{plant}: p2 Fig. 13, near target{note}")
        else:
            ax.set(xlabel="tip x [mm]", ylabel="tip y [mm]",
                   title=f"{plant}: p4 Fig. 13, 0.33 Hz circle{note}")  # fmt: skip
            ax.set_aspect("equal", adjustable="datalim")
        ax.legend(loc="best", fontsize=7)
        ax = row[1]
        stairs, failed = _runs_on(d.runs["stairs"], plant)
        for method, run in stairs:  # the true tip: p4's measured one is held between update steps
            distance = np.linalg.norm(run.extras["tip_mm"] - run.r[:, :3], axis=1)
            ax.plot(run.t, distance, color=COLORS[method], lw=1.0, label=method)
        note = f" (no run: {', '.join(failed)})" if failed else ""
        ax.set(xlabel="time [s]", ylabel="true tip's distance from target [mm]", yscale="log",
               title=f"{plant}: the staircase of tip targets{note}")  # fmt: skip
        ax.legend(loc="best", fontsize=7)
    fig.suptitle("Method-by-plant study: every task-space method on each task-space plant (config seeds)")
    save_figure(fig, out)


def main(smk):
    log = rule_logger(smk)
    runs = {"own": dict(zip(smk.params.cells, map(load_run, smk.input.own), strict=True)),
            "stairs": dict(zip(smk.params.cells, map(load_run, smk.input.stairs), strict=True))}  # fmt: skip
    draw_figures(globals(), [smk.output.png], SimpleNamespace(runs=runs), log)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

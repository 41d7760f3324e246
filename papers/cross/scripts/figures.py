"""Rule cross_figures: every SISO method's response on each SISO plant (``registry.FIGURES``)."""

from pathlib import Path
from types import SimpleNamespace

import numpy as np

from common.plotting import draw_figures, new_figure, save_figure
from common.simulate import Trajectory
from common.workflow import rule_logger
from papers.cross.registry import METHODS, PLANTS

COLORS = {m: f"C{i}" for i, m in enumerate(METHODS)}
TASKS = {"p1_slack_wire": "p1 eq. (30) cosine", "p3_dc_motor": "p3 Sec. IV, 50 RPM step"}
UNITS = {"p1_slack_wire": ("command", "bending angle [rad]"), "p3_dc_motor": ("time [s]", "speed [RPM]")}


def load_run(path: str):
    """A saved run, or the reason the cell has none (its identification failed at the config seed)."""
    with np.load(path) as f:
        if "failure" in f.files:
            return str(f["failure"])
    return Trajectory.load(path)


def siso_responses(d, out: Path) -> None:
    fig, axes = new_figure(len(PLANTS), 2, figsize=(10.0, 3.4 * len(PLANTS)))
    for row, plant in zip(axes, PLANTS, strict=True):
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


def main(smk):
    log = rule_logger(smk)
    runs = {"own": dict(zip(smk.params.cells, map(load_run, smk.input.own), strict=True)),
            "stairs": dict(zip(smk.params.cells, map(load_run, smk.input.stairs), strict=True))}  # fmt: skip
    draw_figures(globals(), [smk.output.png], SimpleNamespace(runs=runs), log)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

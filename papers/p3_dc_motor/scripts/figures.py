"""Rule p3_figures: Figs. 7-11 of p3. One function per figure, named after
its file (``registry.FIGURES``); each draws from ``d`` (the step data, the open-loop run, the MPC runs)."""

from pathlib import Path
from types import SimpleNamespace

import numpy as np

from common.paper_values import published_numbers
from common.plotting import draw_figures, new_figure, save_figure
from common.simulate import Trajectory
from common.workflow import rule_logger
from papers.p3_dc_motor.registry import PREDICTORS

STYLE = {"Koopman_1": "C0", "Koopman_2": "C1", "Koopman_3": "C2", "TF": "C3"}


def fig07_step_response_data(d, out: Path) -> None:
    data = d.step
    fig, (ax_u, ax_y) = new_figure(2, 1, sharex=True, figsize=(6.4, 4.6))
    t_u = np.concatenate([[-0.5, 0.0], data.t[1:-1]])  # 0 V before the step at t = 0
    u = np.concatenate([[0.0], data.u[:-1, 0]])
    ax_u.step(t_u, u, where="post", color="k")
    ax_u.set_ylim(-0.5, 13.0)
    ax_u.set_ylabel("input voltage u [V]")
    ax_u.set_title("Fig. 7: input-output data of the step response (100 samples, 0.1 s)")
    ax_y.plot(data.t, data.y[:, 0], "k.-", ms=3, label="measured (edge count + low-pass)")
    ax_y.plot(data.t, data.extras["output_speed_rpm"], "C7--", label="true output-shaft speed")
    ax_y.set_xlabel("time [s]")
    ax_y.set_ylabel("angular velocity x [RPM]")
    ax_y.legend(loc="lower right")
    save_figure(fig, out)


def fig08_open_loop_prediction(d, out: Path) -> None:
    run = d.open_loop
    t, y = run["t"], run["y"]
    fig, (ax, zoom) = new_figure(1, 2, figsize=(8.0, 3.8), gridspec_kw={"width_ratios": [3, 2]})
    for a in (ax, zoom):
        a.plot(t, y, "k.-", lw=2.2, ms=4, label="motor, validation run (measured)")
        for name in PREDICTORS:
            a.plot(t, run[name], color=STYLE[name], label=name)
        a.set(xlabel="time [s]", ylabel="angular velocity [RPM]")
    zoom.set(xlim=(0, 1.5), title="first 1.5 s")
    ax.set_title("Fig. 8: open-loop predicted responses vs the true response")
    ax.legend(loc="lower right")
    save_figure(fig, out)


def fig09_open_loop_error(d, out: Path) -> None:
    run = d.open_loop
    t, y = run["t"], run["y"]
    fig, ax = new_figure()
    for name in PREDICTORS:
        ax.plot(t, y - run[name], color=STYLE[name], label=name)
    ax.axhline(0, color="k", lw=0.6)
    ax.set(
        xlabel="time [s]",
        ylabel="prediction error, true - model [RPM]",
        title="Fig. 9: open-loop prediction error",
    )
    ax.legend()
    save_figure(fig, out)


def fig10_mpc_tracking(d, out: Path) -> None:
    runs = d.runs
    fig, ax = new_figure()
    any_run = next(iter(runs.values()))
    ax.plot(any_run.t, any_run.r[:, 0], "k--", label="reference")
    for name, tr in runs.items():
        ax.plot(tr.t, tr.y[:, 0], color=STYLE[name], label=f"{name} (measured)")
        ax.plot(tr.t, tr.extras["output_speed_rpm"], ":", color=STYLE[name], lw=1.0)
    ax.plot([], [], "k:", lw=1.0, label="true shaft speed (dotted)")
    ax.set(
        xlabel="time [s]",
        ylabel="angular velocity [RPM]",
        title="Fig. 10: MPC-based tracking of angular velocity (MATLAB-default MPC)",
    )
    ax.legend(loc="lower right", fontsize=7)
    # the transient, where Table II's numbers are: each run beside the peak its paper row's overshoot gives
    zoom = ax.inset_axes([0.42, 0.42, 0.55, 0.36])
    reference = float(any_run.r[0, 0])
    for name, tr in runs.items():
        zoom.plot(tr.t, tr.y[:, 0], ".-", color=STYLE[name], ms=3, lw=1.0)
        overshoot = d.paper[f"table2.{name.lower()}.overshoot"]["value"]
        zoom.axhline(reference * (1 + overshoot / 100), color=STYLE[name], ls="--", lw=0.8)
    zoom.axhline(reference, color="k", ls="--", lw=0.8)
    zoom.set(xlim=(0, 1.0), title="first second: this replication (dots), paper's Table II peak (dashed)")
    zoom.title.set_fontsize(7)
    zoom.tick_params(labelsize=6)
    save_figure(fig, out)


def fig11_mpc_input(d, out: Path) -> None:
    runs = d.runs
    fig, ax = new_figure()
    for name, tr in runs.items():
        ax.step(tr.t[:-1], tr.u[:-1, 0], where="post", color=STYLE[name], label=name)
    ax.set(xlabel="time [s]", ylabel="input voltage [V]",
           title="Fig. 11: closed-loop input voltage (MATLAB-default MPC)")  # fmt: skip
    ax.set_ylim(-0.3, 12.3)
    ax.legend()
    save_figure(fig, out)


def main(smk):
    log = rule_logger(smk)
    with np.load(smk.input.open_loop) as run:
        open_loop = dict(run)
    data = SimpleNamespace(
        step=Trajectory.load(smk.input.data),
        open_loop=open_loop,
        runs={name: Trajectory.load(p) for name, p in zip(PREDICTORS, smk.input.runs, strict=True)},
        paper=published_numbers(smk.input.published),  # the values the figures draw beside ours
    )
    draw_figures(globals(), smk.output.png, data, log)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

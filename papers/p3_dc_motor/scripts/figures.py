"""Rule p3_figures: Figs. 7-11 of p3 from the workflow's data and runs."""

from pathlib import Path

import numpy as np

from common.plotting import new_figure, save_figure
from common.simulate import Trajectory
from common.workflow import rule_logger
from papers.p3_dc_motor.experiments import PREDICTORS

STYLE = {"Koopman_1": "C0", "Koopman_2": "C1", "Koopman_3": "C2", "TF": "C3"}


def fig07(data: Trajectory, out: Path) -> None:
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


def fig08_09(run, out08: Path, out09: Path) -> None:
    t, y = run["t"], run["y"]
    fig, (ax, zoom) = new_figure(1, 2, figsize=(8.0, 3.8), gridspec_kw={"width_ratios": [3, 2]})
    for a in (ax, zoom):
        a.plot(t, y, "k.-", lw=2.2, ms=4, label="true (motor, measured)")
        for name in PREDICTORS:
            a.plot(t, run[name], color=STYLE[name], label=name)
        a.set(xlabel="time [s]", ylabel="angular velocity [RPM]")
    zoom.set(xlim=(0, 1.5), title="first 1.5 s")
    ax.set_title("Fig. 8: open-loop predicted responses vs the true response")
    ax.legend(loc="lower right")
    save_figure(fig, out08)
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
    save_figure(fig, out09)


def fig10_11(runs: dict[str, Trajectory], out10: Path, out11: Path) -> None:
    fig, ax = new_figure()
    any_run = next(iter(runs.values()))
    ax.plot(any_run.t, any_run.r[:, 0], "k--", label="reference")
    for name, tr in runs.items():
        ax.plot(tr.t, tr.y[:, 0], color=STYLE[name], label=name)
    ax.set(
        xlabel="time [s]",
        ylabel="angular velocity [RPM]",
        title="Fig. 10: MPC-based tracking of angular velocity",
    )
    ax.legend(loc="lower right")
    save_figure(fig, out10)
    fig, ax = new_figure()
    for name, tr in runs.items():
        ax.step(tr.t[:-1], tr.u[:-1, 0], where="post", color=STYLE[name], label=name)
    ax.set(xlabel="time [s]", ylabel="input voltage [V]", title="Fig. 11: closed-loop input voltage")
    ax.set_ylim(-0.3, 12.3)
    ax.legend()
    save_figure(fig, out11)


def main(smk):
    log = rule_logger(smk)
    out = {Path(p).stem: Path(p) for p in smk.output if p.endswith(".png")}
    fig07(Trajectory.load(smk.input.data), out["fig07_step_response_data"])
    with np.load(smk.input.open_loop) as run:
        fig08_09(dict(run), out["fig08_open_loop_prediction"], out["fig09_open_loop_error"])
    runs = {name: Trajectory.load(p) for name, p in zip(PREDICTORS, smk.input.runs, strict=True)}
    fig10_11(runs, out["fig10_mpc_tracking"], out["fig11_mpc_input"])
    log.info("wrote %d figures", len(out))


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

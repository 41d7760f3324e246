"""Rule p1_figures: Figs. 4 and 6-11 of p1. One function per figure, named
after its file (``registry.FIGURES``); each draws from ``d`` (config sections, runs, sweeps, analysis)."""

from pathlib import Path
from types import SimpleNamespace

import numpy as np

from common.paper_values import published_numbers
from common.plotting import draw_figures, new_figure, save_figure
from common.simulate import Trajectory
from common.workflow import rule_logger
from papers.p1_kmpc import experiments as ex

LABEL = {"method1": "Method 1", "nn": "neural network", "kmpc": "K-MPC"}
COLOR = {"method1": "C0", "nn": "C1", "kmpc": "C2"}


def fig06_tight_validation(d, out):
    e = ex.tight_validation_errors(d.cfg, d.runs["fig6_tight_method1"])
    fig, ax = new_figure(2, 2, figsize=(8.0, 5.6))
    ax[0, 0].plot(e["motor"], e["theory"], "k-", label="theoretical (Method 1)")
    ax[0, 0].plot(e["motor"], e["measured"], "C0.", label="experimental (camera)")
    ax[0, 0].set(xlabel="motor angle [rad]", ylabel="deformation angle 2θ [rad]", title="(a) angle")
    ax[0, 1].plot(e["motor"], e["angle_error"], "C3.-")
    ax[0, 1].set(xlabel="motor angle [rad]", ylabel="|angle error| [rad]", title="(b) angle error")
    ax[1, 0].plot(e["p_theory"][:, 0], e["p_theory"][:, 1], "k-", label="theoretical")
    ax[1, 0].plot(e["p_measured"][:, 0], e["p_measured"][:, 1], "C0.", label="experimental")
    ax[1, 0].set(xlabel="x [mm]", ylabel="y [mm]", title="(c) distal position")
    ax[1, 1].plot(e["motor"], e["displacement_error"], "C3.-")
    ax[1, 1].set(xlabel="motor angle [rad]", ylabel="displacement error [mm]", title="(d) displacement error")
    for a in (ax[0, 0], ax[1, 0]):
        a.legend()
    fig.suptitle("Fig. 6: tight wires, Method 1")
    save_figure(fig, out)


def fig07_identification_data(d, out):
    fig, ax = new_figure()
    slack, tight = d.sweeps["slack"], d.sweeps["tight"]
    for rep in slack["measured"]:
        ax.plot(slack["u"], rep, color="C1", alpha=0.15, lw=0.8)
    ax.plot(slack["u"], slack["mean"], "C1.-", label="slack wires, mean of 9 sweeps (identification data)")
    ax.plot(tight["u"], tight["mean"], "C0--", lw=1.0, label="tight wires, same sweep")
    ax.set(xlabel="motor angle ΔM [rad]", ylabel="deformation angle 2θ [rad]",
           title="Fig. 7: data for nonlinear system identification (eq. 29 sweep)")  # fmt: skip
    ax.legend()
    save_figure(fig, out)


def fig08_one_step_prediction(d, out):
    analysis = d.analysis
    fig, (a, b) = new_figure(2, 1, sharex=True, figsize=(6.4, 4.8))
    k = np.arange(len(analysis["one_step_measured"]))
    a.plot(k, analysis["one_step_measured"], "k.-", ms=3, label="measured")
    a.plot(k, analysis["one_step_predicted"], "C2-", label="one-step prediction")
    a.set(ylabel="angle [rad]", title="Fig. 8: one-step prediction of the Koopman predictor")
    a.legend()
    b.plot(k, analysis["one_step_error"], "C3.-")
    b.set(xlabel="sample of the identification sweep", ylabel="prediction error [rad]")
    save_figure(fig, out)


def fig09_mpc_verification(d, out):
    cfg, analysis = d.cfg, d.analysis
    v = cfg["verification"]
    target_u = cfg["plant"]["wire_states"]["slack"]["slack_from_pair"]["motor_angle_rad"]
    fig, (a, b) = new_figure(2, 1, sharex=True, figsize=(6.4, 4.8))
    s = analysis["verification_state"]
    a.plot(np.arange(len(s)), s, "C2.-", label="predictive state")
    a.axhline(v["target_rad"], color="k", ls="--", label="reference state")
    a.set(ylabel="angle [rad]", title="Fig. 9: K-MPC verification on the identified model")
    a.legend()
    u = analysis["verification_input"]
    b.plot(np.arange(1, len(u) + 1), u, "C2.-", label="predictive input")
    b.axhline(target_u, color="k", ls="--", label="reference input (Fig. 9 data pair)")
    b.set(xlabel="receding step", ylabel="motor angle [rad]")
    b.legend()
    save_figure(fig, out)


def fig10_cosine_comparison(d, out):
    fig, ax = new_figure(3, 2, sharex=True, figsize=(8.0, 6.6))
    for row, m in enumerate(ex.COSINE_METHODS):
        tr = d.runs[f"cosine_{m}"]
        i = np.arange(1, len(tr.t))
        ax[row, 0].plot(i, tr.r[:-1, 0], "k--", label="objective (eq. 30)")
        ax[row, 0].plot(i, tr.y[1:, 0], ".-", color=COLOR[m], ms=3, label=LABEL[m])
        ax[row, 0].set(ylabel="angle [rad]")
        ax[row, 0].margins(y=0.35)  # headroom for the legend above the curves
        ax[row, 0].legend(loc="upper center", ncols=2, fontsize=7)
        ax[row, 1].plot(i, np.abs(ex.tracking_errors(tr)), ".-", color=COLOR[m], ms=3)
        ax[row, 1].set(ylabel="|error| [rad]")
    for a in ax[-1]:
        a.set_xlabel("step number")
    fig.suptitle("Fig. 10: slack wires, cosine reference: Method 1, neural network, K-MPC")
    save_figure(fig, out)


def fig10s_inverse_maps(d, out):
    """Supplement to Fig. 10: the three methods' commands over the slack loop (why K-MPC and the NN tie)."""
    fig, ax = new_figure()
    analysis = d.analysis
    r = analysis["inverse_reference"]
    slack = d.sweeps["slack"]
    ax.plot(slack["mean"], slack["u"], ".", color="0.6", ms=4, label="identification data (Fig. 7)")
    ax.plot(r, analysis["inverse_branch_rising"], "k-", lw=1.0, label="loop: motor turning up (plant)")
    ax.plot(r, analysis["inverse_branch_falling"], "k--", lw=1.0, label="loop: motor turning down (plant)")
    ax.plot(r, analysis["inverse_method1"], color=COLOR["method1"], label=LABEL["method1"])
    ax.plot(r, analysis["inverse_nn"], color=COLOR["nn"], label=LABEL["nn"])
    offset = float(analysis["inverse_offset_rad"])
    ax.plot(r, analysis["inverse_kmpc_from_above"], color=COLOR["kmpc"], lw=2.5, alpha=0.5,
            label=f"K-MPC, tube measured {offset:g} rad above r")  # fmt: skip
    ax.plot(r, analysis["inverse_kmpc_from_below"], ":", color="k", lw=1.2,
            label=f"K-MPC, tube measured {offset:g} rad below r")  # fmt: skip
    ax.set(xlabel="reference deformation angle r [rad]", ylabel="commanded motor angle ΔM [rad]",
           title="Fig. 10 (supplement): each method's command against the slack loop")  # fmt: skip
    ax.legend(fontsize=7)
    save_figure(fig, out)


def fig11_random_targets(d, out):
    cfg, runs = d.cfg, d.runs
    fig, ax = new_figure(2, 2, figsize=(8.0, 5.6))
    errs = {m: ex.target_errors(cfg, runs[f"targets_{m}"]) for m in ex.TARGET_METHODS}
    i = np.arange(1, cfg["targets"]["count"] + 1)
    ax[0, 0].plot(i, runs["targets_method1"].r[:-1, 0], "k*", label="target")
    for m in ex.TARGET_METHODS:
        tr = runs[f"targets_{m}"]
        ax[0, 0].plot(i, tr.y[1:, 0], "o", mfc="none", color=COLOR[m], label=LABEL[m])
        for a, key, unit in ((ax[0, 1], "angle", "rad"), (ax[1, 0], "x", "mm"), (ax[1, 1], "y", "mm")):
            paper = d.paper[f"fig11.{m}.max_{key}_error"]["value"]
            a.plot(i, errs[m][key], ".-", color=COLOR[m],
                   label=f"{LABEL[m]}, this replication: max {errs[m][key].max():.3g}")  # fmt: skip
            a.axhline(paper, color=COLOR[m], ls="--", lw=1.0, label=f"{LABEL[m]}, paper: max {paper:.4g}")
            a.set(xlabel="target", ylabel=f"|{key} error| [{unit}]")
    ax[0, 0].set(xlabel="target", ylabel="angle [rad]", title="(a) deformation angles")
    ax[0, 1].set_title("(b) angle error")
    ax[1, 0].set_title("(c) x position error")
    ax[1, 1].set_title("(d) y position error")
    for a in ax.flat:
        a.legend(fontsize=7)
    fig.suptitle("Fig. 11: slack wires, 21 random distal targets, Method 1 vs K-MPC")
    save_figure(fig, out)


def fig04_selective_scheme(d, out):
    fig, ax = new_figure(2, 1, sharex=False, figsize=(6.4, 5.0))
    for a, state in zip(ax, ("tight", "slack"), strict=True):
        tr = d.runs[f"selective_{state}"]
        k = np.arange(len(tr.t))
        a.plot(k, tr.y[:, 0], "C0-", lw=0.8, label="measured angle")
        a.plot(k[:-1], tr.r[:-1, 0], "k--", lw=0.8, label="reference")
        kmpc = tr.extras["mode_is_kmpc"] > 0
        a.fill_between(k, -0.6, 0.6, where=kmpc, color="C2", alpha=0.12, label="K-MPC in use")
        a.set(ylabel="angle [rad]", title=f"{state} wires", ylim=(-0.6, 0.6))
        a.legend(fontsize=7, loc="lower left")
    ax[-1].set_xlabel("step (probe, then identification sweep if slack, then the cosine reference)")
    fig.suptitle("Fig. 4: the selective scheme run end to end")
    save_figure(fig, out)


def main(smk):
    log = rule_logger(smk)
    data = SimpleNamespace(
        cfg=smk.params.cfg,
        runs={Path(p).stem: Trajectory.load(p) for p in smk.input.runs},
        sweeps={Path(p).stem.removeprefix("sweep_"): dict(np.load(p)) for p in smk.input.sweeps},
        analysis=dict(np.load(smk.input.analysis)),
        paper=published_numbers(smk.input.published),  # the values the figures draw beside ours
    )
    draw_figures(globals(), smk.output.png, data, log)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

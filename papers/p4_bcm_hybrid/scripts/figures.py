"""Rule p4_figures: Figs. 4, 12-20 of p4 (some of the paper's panels combined
into one figure). One function per figure, named after its file (``registry.FIGURES``)."""

from pathlib import Path
from types import SimpleNamespace

import numpy as np

from common.paper_values import published_numbers
from common.plotting import draw_figures, new_figure, save_figure
from common.workflow import rule_logger
from papers.p4_bcm_hybrid import measures

RATE_STYLE = {"0.5": "C3", "0.33": "C2", "0.2": "C0"}


def fig04_clusters(d, out):
    clusters = d.clusters
    fig, ax = new_figure()
    for i, tips in enumerate(clusters["tips"]):
        ax.plot(tips[:, 0], tips[:, 1], "o", mfc="none", label=f"P{i + 1}")
    ax.set(
        xlabel="tip x [mm]",
        ylabel="tip y [mm]",
        title="Fig. 4: four pressure sets, each from 10 random earlier states",
    )
    ax.axis("equal")
    ax.legend()
    save_figure(fig, out)


def fig12_workspace(d, out):
    factorial = d.factorial
    fig = new_figure(figsize=(6.0, 5.0))[0]
    fig.clf()
    ax = fig.add_subplot(projection="3d")
    t = factorial["tip"]
    ax.scatter(t[:, 0], t[:, 1], t[:, 2], s=1, c=t[:, 2], cmap="viridis")
    ax.set(
        xlabel="x [mm]",
        ylabel="y [mm]",
        zlabel="z [mm]",
        title="Fig. 12: workspace, 4^6 full-factorial pressures",
    )
    save_figure(fig, out)


def fig13_circle(d, out):
    runs, cfg = d.runs, d.cfg
    c = cfg["paths"]["circle"]
    fig, ax = new_figure(1, 4, figsize=(14.5, 3.8))
    desired = runs["circle_open_0.33"]["targets"]
    for a in ax[:2]:
        a.plot(desired[:, 0], desired[:, 1], "k--", label="desired")
        a.set(xlabel="x [mm]", ylabel="y [mm]")
        a.axis("equal")
    tips = runs["circle_open_0.33"]["tips"]
    ax[0].plot(tips[:, 0], tips[:, 1], "C7o-", ms=3, label="open loop, 0.33 Hz")
    ax[0].set_title("(a) open loop")
    for hz, color in RATE_STYLE.items():
        run = runs[f"circle_closed_{hz}"]
        ax[1].plot(
            run["tips"][:, 0], run["tips"][:, 1], "o-", color=color, ms=3, label=f"closed loop, {hz} Hz"
        )
        ax[2].plot(
            measures.circle_error(run["tips"], (0, 0), c["radius_mm"]),
            "o-",
            color=color,
            ms=3,
            label=f"{hz} Hz",
        )
    ax[2].plot(measures.circle_error(tips, (0, 0), c["radius_mm"]), "C7o-", ms=3, label="open loop")
    low, high = (d.paper[f"circle.0.33.{end}"]["value"] for end in ("e_min", "e_max"))
    ax[2].axhspan(low, high, color=RATE_STYLE["0.33"], alpha=0.12, label=f"paper, 0.33 Hz: {low} .. {high}")
    ax[1].set_title("(b) closed loop")
    ax[2].set(xlabel="point", ylabel="normalised radius error e_n", title="(c) e_n")
    zoom = ax[3]  # points 20-22, where the closed loops overlap
    window = []
    for hz, color in RATE_STYLE.items():
        e_n = measures.circle_error(runs[f"circle_closed_{hz}"]["tips"], (0, 0), c["radius_mm"])
        zoom.plot(np.arange(len(e_n)), e_n, "o-", color=color, ms=3)
        window += list(e_n[20:23])
    zoom.axhspan(low, high, color=RATE_STYLE["0.33"], alpha=0.12)
    pad = 0.2 * (max(window) - min(window)) + 1e-4
    zoom.set(xlim=(19.5, 22.5), ylim=(min(window) - pad, max(window) + pad), xticks=[20, 21, 22],
             xlabel="point", ylabel="e_n", title="(c) zoomed: points 20-22")  # fmt: skip
    for a in ax[:3]:
        a.legend(fontsize=7)
    fig.suptitle("Fig. 13: circular path (r 115 mm at z 165 mm)")
    save_figure(fig, out)


def fig14_circle_xy(d, out):
    runs = d.runs
    fig, ax = new_figure(2, 1, sharex=True, figsize=(6.4, 5.0))
    angle = np.arange(len(runs["circle_open_0.33"]["tips"])) * 10
    for k, a in enumerate(ax):
        a.plot(angle, runs["circle_open_0.33"]["targets"][:, k], "k--", label="desired")
        a.plot(angle, runs["circle_open_0.33"]["tips"][:, k], "C7.-", label="open loop")
        for hz, color in RATE_STYLE.items():
            a.plot(
                angle, runs[f"circle_closed_{hz}"]["tips"][:, k], ".-", color=color, label=f"closed, {hz} Hz"
            )
        a.set_ylabel(f"tip {'xy'[k]} [mm]")
    ax[-1].set_xlabel("angular position [deg]")
    ax[0].legend(fontsize=7, ncol=3)
    ax[0].set_title("Fig. 14: tip position along the circle, open vs closed loop")
    save_figure(fig, out)


def fig15_lengths(d, out):
    runs = d.runs
    fig, ax = new_figure(2, 3, sharex=True, figsize=(10.0, 5.0))
    for hz, style in (("0.33", "-"), ("0.5", "--")):
        run = runs[f"circle_closed_{hz}"]
        trace = np.vstack([run["lengths"][20], run["lengths"][21]])
        tau = np.arange(1, len(trace) + 1) / len(run["lengths"][20])
        for n in range(6):
            a = ax.flat[n]
            a.plot(tau, trace[:, n], style, color=RATE_STYLE[hz], label=f"{hz} Hz")
            a.plot([0, 1], [run["desired"][20, n]] * 2, "k:", lw=0.8)
            a.plot([1, 2], [run["desired"][21, n]] * 2, "k:", lw=0.8)
            a.set(title=f"bellow {n // 3 + 1}{n % 3 + 1}", ylabel="length [mm]")
    for a in ax[-1]:
        a.set_xlabel("normalised time tau = t / t_step")
    ax.flat[0].legend(fontsize=7)
    fig.suptitle("Fig. 15: actuator lengths from circle point 20 to 22 (dotted: desired)")
    save_figure(fig, out)


def fig16_17_double_circle(d, out):
    runs, cfg = d.runs, d.cfg
    path = runs["double_open_0.33"]  # its targets and base plan (placed on the sampled workspace)
    fig, ax = new_figure(1, 3, figsize=(11.0, 3.8))
    d = path["targets"]
    ax[0].plot(d[:, 0], d[:, 1], "k--", label="desired")
    ax[0].plot(path["base"][:, 0], path["base"][:, 1], "C1s-", ms=3, label="planned base position")
    ax[0].set(xlabel="x [mm]", ylabel="y [mm]", title="(16) path and base plan")
    ax[1].plot(d[:, 0], d[:, 1], "k--", label="desired")
    ax[1].plot(
        runs["double_open_0.33"]["tips"][:, 0],
        runs["double_open_0.33"]["tips"][:, 1],
        "C7.-",
        label="open, 0.33 Hz",
    )
    for hz in ("0.5", "0.33"):
        run = runs[f"double_closed_{hz}"]
        ax[1].plot(run["tips"][:, 0], run["tips"][:, 1], ".-", color=RATE_STYLE[hz], label=f"closed, {hz} Hz")
        errs = measures.path_errors(cfg, "double", run)
        ax[2].plot(np.r_[errs["first"], errs["second"]], ".-", color=RATE_STYLE[hz], label=f"closed, {hz} Hz")
    ax[1].set(xlabel="x [mm]", ylabel="y [mm]", title="(17a, b) tip paths")
    ax[2].set(xlabel="point", ylabel="e_n", title="(17c) normalised radius error")
    for a in ax[:2]:
        a.set_aspect("equal", adjustable="datalim")  # circles drawn round
    for a in ax:
        a.legend(fontsize=7)
    fig.suptitle(
        f"Figs. 16, 17: double circle at z = {float(path['z_mm']):.0f} mm touching at x = "
        f"{float(path['touch_x_mm']):.0f} mm, the workspace's "
        "reach; the second circle outside it (base moves)"
    )
    save_figure(fig, out)


def fig18_20_lissajous(d, out):
    runs, cfg = d.runs, d.cfg
    c = cfg["paths"]["lissajous"]
    path = runs["lissajous_closed_0.33"]  # its targets and base plan, as every Lissajous run has them
    fig, ax = new_figure(1, 3, figsize=(11.0, 3.8))
    d = path["targets"]
    ax[0].plot(d[:, 0], d[:, 1], "k--", label="Lissajous (eq. 47)")
    phi = np.linspace(0, 2 * np.pi, 100)
    ax[0].plot(c["A2"] * np.sin(phi), -c["A2"] * np.cos(phi), "C1:", label="reference circle r = A2")
    ax[0].plot(path["base"][:, 0], path["base"][:, 1], "C1s", ms=2, label="base position (Fig. 19)")
    ax[0].set(xlabel="x [mm]", ylabel="y [mm]", title="(18, 19) path and base motion")
    ax[1].plot(d[:, 0], d[:, 1], "k--", label="desired")
    for hz in ("0.5", "0.33"):
        run = runs[f"lissajous_closed_{hz}"]
        ax[1].plot(
            run["tips"][:, 0], run["tips"][:, 1], ".", ms=2, color=RATE_STYLE[hz], label=f"closed, {hz} Hz"
        )
        ax[2].plot(
            measures.path_errors(cfg, "lissajous", run)["lissajous"], color=RATE_STYLE[hz], label=f"{hz} Hz"
        )
    ax[2].plot(
        measures.path_errors(cfg, "lissajous", runs["lissajous_open_0.33"])["lissajous"],
        "C7",
        label="open, 0.33 Hz",
    )
    ax[1].set(xlabel="x [mm]", ylabel="y [mm]", title="(20a) tip path")
    ax[2].set(xlabel="point", ylabel="|e_n| (eq. 49)", title="(20b) absolute normalised error")
    for a in ax:
        a.legend(fontsize=7)
    fig.suptitle("Figs. 18-20: 1:2 Lissajous path with base motion")
    save_figure(fig, out)


def main(smk):
    log = rule_logger(smk)
    data = SimpleNamespace(
        cfg=smk.params.cfg,
        runs={Path(p).stem: dict(np.load(p)) for p in smk.input.runs},
        clusters=dict(np.load(smk.input.clusters)),
        factorial=dict(np.load(smk.input.factorial)),
        paper=published_numbers(smk.input.published),  # the values the figures draw beside ours
    )
    draw_figures(globals(), smk.output.png, data, log)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

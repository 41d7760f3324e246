# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Method by plant: each method on every plant of its family
#
# This notebook walks through what `snakemake cross_all` produced. The SISO family: p1's K-MPC, NN inverse
# and Method 1, p3's Koopman_1-3 and TF MPCs and p2's NARX + fuzzy PID, each identified on p1's slack-wire
# manipulator and on p3's DC motor by its own paper's recipe, then run on the plant's own task and on the
# staircase both plants share. The task-space family: p2's NARX + fuzzy PID and p4's hybrid IK + cascaded
# PI on p2's tendon arm and p4's trunk, on each plant's own task and a staircase of tip targets. It reads
# `results/` only; run the workflow first (`bash run.sh reproduce cross_all`); the
# seed sweep's tables (over the ten seeds) are committed, built by `bash run.sh sweep cross`.

# %%
import json

import numpy as np

from common.notebook import results_dir, show_figure, show_table
from common.recording import read_scalars
from common.simulate import Trajectory
from common.tables import read_table
from papers.cross.registry import CELLS

RES = results_dir("cross", needs="runs")

# %% [markdown]
# ## The cells
# Every method runs on every plant of its family (p1's Method 1, a static inverse from the rig's design
# data, is the motor's nameplate inverse there):

# %%
print(len(CELLS), "cells:", ", ".join(CELLS))

# %% [markdown]
# ## Every method's response (config seeds)
# Top: the wire, on p1's cosine and on the staircase. Bottom: the motor, on p3's 50 RPM step and on the
# staircase.

# %%
show_figure(RES, "siso_responses")

# %% [markdown]
# The task-space family. Top: p2's arm, the tip's x on p2's near target, and the tip's distance from the
# staircase's targets. Bottom: p4's trunk, the tip on p4's 0.33 Hz circle, and the same distance.

# %%
show_figure(RES, "task_space_responses")

# %% [markdown]
# ## Each plant's headline number, per method
# At the plant's own config seed, and the median over the ten seeds (the seed sweep). On its own paper's
# plant, a method's value is that paper's own result (the tests check it); the paper's published number
# is beside it.

# %%
rows = read_table(RES / "method_by_plant.csv")
summary = read_table(RES / "seed_summary.csv")
over = {(r["plant"], r["method"], r["metric"]): r["seed_median"] for r in summary}
headline = {
    "p1_slack_wire": "mean_abs_error_rad",
    "p3_dc_motor": "rmse_rpm",
    "p2_tendon_arm": "settling_iterations",
    "p4_trunk": "tip_error_mean_mm",
}
for r in rows:
    if r["metric"] == headline[r["plant"]]:
        own = f"   (paper, own rig: {r['own_paper_on_own_rig']})" if r["own_paper_on_own_rig"] else ""
        print(
            f"{r['plant']:14s} {r['method']:13s} {r['metric']:20s} {r['value']:>8s}",
            f" seeds: {over.get((r['plant'], r['method'], r['metric']), 'not swept')}{own}",
        )

# %% [markdown]
# ## What generalises
# Each claim at the config seeds and over the seeds (k of n seeds with the exact interval; the margin,
# positive where it holds, by its median and distribution-free interval), from the committed seed sweep:

# %%
show_table(RES, "claims")

# %% [markdown]
# ## Why: the variants
# Each variant changes one factor and reruns the cells it touches. The one to read first: K-MPC's command
# does not depend on the measured output (`command_per_measured_output` 0), so it cannot correct what its
# model misses; p3's MPCs correct it every step, under either of p3's readings of its MPC block.

# %%
show_table(RES, "variants")

# %% [markdown]
# ## One cell in detail: p3's Koopman_3 on the slack wire
# The saved run at the wire's config seed, and the same signals read back from its Rerun recording.

# %%
run = Trajectory.load(RES / "runs" / "p3_koopman_3@p1_slack_wire" / "own_task.npz")
errors = np.abs(run.y[1:, 0] - run.r[:-1, 0])
print(f"mean |angle error| {np.nanmean(errors):.4f} rad over {np.isfinite(errors).sum()} commands")
scalars = read_scalars(RES / "recordings" / "p3_koopman_3@p1_slack_wire.rrd")
print("recorded series:", sorted(scalars))
cell = json.loads((RES / "cells" / "p3_koopman_3@p1_slack_wire.json").read_text())
print("seeds run:", sorted(cell["seeds"], key=int))

# %% [markdown]
# ## A method on a rig fitted with its paper's sensors: p4's method on p2's arm
# p4's cascaded PI closes its loop on the actuators' lengths and NN_1 learns postures from marker
# triangles, so the arm is fitted with p4's tendon potentiometers and markers. On p2's near target the
# tip's error at the end splits into the IK's share (the arm's tip at the desired lengths) and the PI's
# (the lengths it leaves unreached):

# %%
cell_file = RES / "cells" / "p4_hybrid_pi@p2_tendon_arm.json"
seed, at_seed = next(iter(json.loads(cell_file.read_text())["seeds"].items()))
m = at_seed["metrics"]
run = Trajectory.load(RES / "runs" / "p4_hybrid_pi@p2_tendon_arm" / "own_task.npz")
end_error = np.linalg.norm(run.y[-1, -3:] - run.r[-1, :3])
print(f"seed {seed}: the measured tip ends {end_error:.2f} mm from the target; the IK's share")
print(f"  {m['ik_tip_error_mm']:.2f} mm, the lengths within {m['length_error_max_mm']:.3f} mm of the desired")

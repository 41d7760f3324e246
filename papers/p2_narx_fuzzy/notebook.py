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
# # Paper 2: NARX identification and fuzzy-scheduled PID of a simulated two-section tendon arm
#
# What `snakemake p2_all` produced: the multi-sine excitation and the workspace it covers (Figs. 4, 5),
# the NARX model on the fresh validation record (Figs. 10-12, Table II), and the fuzzy-scheduled PID
# on the model and on the arm for the near and the far target (Figs. 13, 14). Reads `results/` only.

# %%
import copy

import matplotlib.pyplot as plt
import numpy as np

from common.config import load_paper_config
from common.nn import FittedNet
from common.notebook import published, results_dir, show_figure, show_plot, show_table
from common.recording import read_scalars
from common.simulate import Trajectory
from papers.p2_narx_fuzzy.experiments import response_metrics, run_control

RES = results_dir("p2_narx_fuzzy")


# %% [markdown]
# ## Excitation and workspace (Figs. 4, 5)

# %%
show_figure(RES, "fig04_excitation")
show_figure(RES, "fig05_workspace")
training = dict(np.load(RES / "data" / "training.npz"))
print(
    "tip range over the training record [mm]:",
    training["x"].min(axis=0).round(1),
    training["x"].max(axis=0).round(1),
)

# %% [markdown]
# ## The NARX model (Table II, Figs. 10-12)

# %%
show_table(RES, "table2_narx_structure")
show_table(RES, "narx_fit")
show_table(RES, "ablation_narx")  # the plain feed-forward net and the random division beside it
for stem in ("fig10_narx_x", "fig11_narx_y", "fig12_narx_z"):
    show_figure(RES, stem)

# %% [markdown]
# ## Fuzzy-scheduled PID (Figs. 13, 14)
# Kmin and Kmax come from Zhao, Tomizuka and Isaka's rule on an ultimate gain and period, which a relay
# experiment finds on the simulated arm, axis by axis through the controller's pseudo-inverse at home
# (x and y cycle at the arm's bending mode, about 7 samples; z, straight at home, gives no cycle). The
# smallest Ku, with its Tu, sets the one range of eq. (6). The identified model, relayed or linearised,
# answers within a sample and cycles at 2 samples: faster than anything in the excitation's band.

# %%
show_table(RES, "ultimate_gain")
show_table(RES, "targets")
show_figure(RES, "fig13_control_near")
show_figure(RES, "fig14_control_far")
show_table(RES, "control_response")

# %% [markdown]
# ## Rerun one closed loop with a parameter of your own
# The saved NARX model (`models/narx.json`) closes Fig. 13's loop again, here in the notebook: the fuzzy
# PID towards the near target on the model, once as configured and once with eq. (9)'s integral gain Ki
# scaled by `INTEGRAL_SCALE`: change it and rerun the cell. The paper's settling count (read from
# `published.yaml`) is marked; the committed results are not touched.

# %%
INTEGRAL_SCALE = 0.5  # config control.integral_scale: 1 is eq. (9) as written

cfg = load_paper_config(RES.parents[1] / "papers" / "p2_narx_fuzzy")
changed = copy.deepcopy(cfg)
changed["control"]["integral_scale"] = INTEGRAL_SCALE
net = FittedNet.load(RES / "models" / "narx.json")
band = cfg["control"]["settle_band_mm"]
fig, ax = plt.subplots(figsize=(8, 3.5))
for label, run_cfg in (("as configured (Ki as eq. 9)", cfg), (f"Ki x {INTEGRAL_SCALE}", changed)):
    traj = run_control(run_cfg, net, "narx", "near", "fuzzy")
    m = response_metrics(traj, band)
    ax.plot(traj.y[:, 0] - traj.r[:, 0], label=f"{label}: x settles at iteration "
            f"{m['settling_iterations']:.0f}, overshoot {m['x_overshoot_pct']:.1f} %")
ax.axhspan(-band, band, color="0.9", label=f"settled: within {band} mm")
paper_iterations = published(RES)["control.near_iterations"]["value"]
ax.axvline(paper_iterations, color="C3", ls="--",
           label=f"paper: settled in about {paper_iterations} iterations")
ax.set(xlabel="iteration (0.05 s each)", ylabel="x error on the model [mm]",
       title="Fig. 13 (near target, on the NARX model), rerun here")
ax.legend(fontsize=7)
show_plot(fig)

# %% [markdown]
# ## Over ten seeds
# Each seed draws new excitations, camera noise and network weights; the claims are judged at each.

# %%
show_table(RES, "seed_summary")

# %% [markdown]
# ## Published vs reproduced

# %%
show_table(RES, "comparison")
show_table(RES, "claims")

# %% [markdown]
# ## Recordings
# `rerun results/p2_narx_fuzzy/recordings/control_arm_near_fuzzy.rrd` replays the arm in 3-D.

# %%
scalars = read_scalars(RES / "recordings" / "control_arm_near_fuzzy.rrd")
run = Trajectory.load(RES / "runs" / "control_arm_near_fuzzy.npz")
assert np.allclose(scalars["/near_target/arm_fuzzy/x_mm"], run.y[:, 0])
print(sorted(scalars)[:6], "...")


# %% [markdown]
# ## Every claim and check row under each declared reading
# What the text leaves open, or states two ways, is declared in `published.yaml` (`readings:`) and run
# through the seed row at the config's seed; the matrix sets the rows side by side (`discriminates`: does
# any reading or assumption variant change the row's verdict). The README cites these readings by id
# wherever it gives a cause.

# %%
show_table(RES, "readings")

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
# # Paper 4: hybrid IK and a Jacobian-tuned cascaded PI on a simulated pneumatic trunk
#
# What `snakemake p4_all` produced: the hysteresis clusters (Fig. 4) and the workspace (Fig. 12), the SL and
# MLP networks (Table 1), the FK / IK accuracy (Table 2), and the three paths open and closed loop
# (Figs. 13-20). Reads `results/` only.

# %%
import copy

import matplotlib.pyplot as plt
import numpy as np

from common.config import load_paper_config
from common.notebook import published, results_dir, show_figure, show_plot, show_table
from papers.p4_bcm_hybrid import campaign, path_plans, tracking, training
from papers.p4_bcm_hybrid.measures import path_errors

RES = results_dir("p4_bcm_hybrid")

# %% [markdown]
# ## Hysteresis and workspace (Figs. 4, 12)

# %%
show_figure(RES, "fig04_clusters")
clusters = dict(np.load(RES / "data" / "clusters.npz"))
spread = [np.ptp(t, axis=0).max() for t in clusters["tips"]]
print("largest spread of each cluster [mm]:", np.round(spread, 1))
show_figure(RES, "fig12_workspace")

# %% [markdown]
# ## Networks and accuracy (Tables 1, 2)

# %%
show_table(RES, "table1_networks")
show_table(RES, "table2_accuracy")

# %% [markdown]
# ## Paths (Figs. 13-20)

# %%
for stem in (
    "fig13_circle",
    "fig14_circle_xy",
    "fig15_lengths",
    "fig16_17_double_circle",
    "fig18_20_lissajous",
):
    show_figure(RES, stem)
show_table(RES, "path_errors")
show_table(RES, "update_rate_reductions")

# %% [markdown]
# ## The readings beside the method (README)
# Training poses from the OptiTrack's rigid bodies or from PCC of the lengths; eq. (9)'s posture
# selection; eq. (19)'s accumulating gains against re-tuning from scratch each step, with the block-diagonal
# or the full Jacobian (the gain drift the seed row does not compute); the sway of the base's motion; the
# paper's error measures beside the previous readings; Table 1's MLPs with a longer epoch budget. Every
# reading of the text, the pressure estimate's and the paths' placement among them, is in the readings
# matrix at the end.

# %%
for stem in (
    "ablation_training_poses",
    "ablation_posture",
    "ablation_gains",
    "ablation_base_motion",
    "ablation_error_measures",
    "ablation_mlp_budget",
):
    show_table(RES, stem)

# %% [markdown]
# ## Rerun one closed loop with a parameter of your own
# The saved networks (`models/`) track Fig. 13's circle at 0.33 Hz again, here in the notebook, once as
# configured and once with the cascaded PI's base gain k0 (K_P0 = k0 J^+) set to `BASE_GAIN`: change it and
# rerun the cell (a few seconds each). The paper's e_n band (+-0.035, read from `published.yaml`) is
# marked; the committed results are not touched.

# %%
BASE_GAIN = 0.04  # config controller.k0: 0.02 as configured

cfg = load_paper_config(RES.parents[1] / "papers" / "p4_bcm_hybrid")
changed = copy.deepcopy(cfg)
changed["controller"]["k0"] = BASE_GAIN
nets = training.load_networks(RES / "models")
circle = path_plans.PATHS["circle"](cfg, campaign.factorial_data(cfg)["tip"])
fig, ax = plt.subplots(figsize=(8, 3.5))
for label, run_cfg in ((f"as configured (k0 {cfg['controller']['k0']})", cfg), (f"k0 {BASE_GAIN}", changed)):
    run, _ = tracking.run_path(run_cfg, nets, circle, 0.33, True, "circle_closed_0.33")
    e_n = path_errors(run_cfg, "circle", run)["circle"]
    ax.plot(np.arange(1, len(e_n) + 1), e_n, marker=".",
            label=f"{label}: mean |e_n| {np.abs(e_n).mean():.4f}")
paper = published(RES)
low, high = paper["circle.0.33.e_min"]["value"], paper["circle.0.33.e_max"]["value"]
ax.axhspan(low, high, color="C3", alpha=0.12, label=f"paper: e_n within {low} .. {high} (Fig. 13(c))")
ax.set(xlabel="circle point", ylabel="e_n = (r_d - r_a) / r_d",
       title="Fig. 13(c) (0.33 Hz, closed loop), rerun here")
ax.legend(fontsize=7)
show_plot(fig)


# %% [markdown]
# ## Published vs reproduced

# %%
show_table(RES, "comparison")
show_table(RES, "claims")


# %% [markdown]
# ## Every claim and check row under each declared reading
# What the text leaves open, or states two ways, is declared in `published.yaml` (`readings:`) and run
# through the seed row at the config's seed; the matrix sets the rows side by side (`discriminates`: does
# any reading or assumption variant change the row's verdict). The README cites these readings by id
# wherever it gives a cause.

# %%
show_table(RES, "readings")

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
from pathlib import Path

import numpy as np
from IPython.display import Image, Markdown, display

from common.recording import read_scalars
from common.simulate import Trajectory

ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "Snakefile").exists())
RES = ROOT / "results" / "p2_narx_fuzzy"


def show(name):
    display(Markdown((RES / "tables" / f"{name}.md").read_text()))


def figure(stem):
    display(Image(filename=str(RES / "figures" / f"{stem}.png")))


# %% [markdown]
# ## Excitation and workspace (Figs. 4, 5)

# %%
figure("fig04_excitation")
figure("fig05_workspace")
training = dict(np.load(RES / "data" / "training.npz"))
print(
    "tip range over the training record [mm]:",
    training["x"].min(axis=0).round(1),
    training["x"].max(axis=0).round(1),
)

# %% [markdown]
# ## The NARX model (Table II, Figs. 10-12)

# %%
show("table2_narx_structure")
show("narx_fit")
for stem in ("fig10_narx_x", "fig11_narx_y", "fig12_narx_z"):
    figure(stem)

# %% [markdown]
# ## Fuzzy-scheduled PID (Figs. 13, 14)

# %%
figure("fig13_control_near")
figure("fig14_control_far")
show("control_response")

# %% [markdown]
# ## Published vs reproduced

# %%
display(Markdown((RES / "comparison.md").read_text()))
display(Markdown((RES / "claims.md").read_text()))

# %% [markdown]
# ## Recordings
# `rerun results/p2_narx_fuzzy/recordings/control_arm_near_fuzzy.rrd` replays the arm in 3-D.

# %%
scalars = read_scalars(RES / "recordings" / "control_arm_near_fuzzy.rrd")
run = Trajectory.load(RES / "runs" / "control_arm_near_fuzzy.npz")
assert np.allclose(scalars["/near_target/arm_fuzzy/x_mm"], run.y[:, 0])
print(sorted(scalars)[:6], "...")

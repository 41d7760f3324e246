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
# # Paper 1: Koopman MPC with Legendre lifting, on a simulated slack-wire continuum manipulator
#
# A walk through what `snakemake p1_all` produced: the plant's two wire states (Figs. 6, 7), the
# Koopman predictor (Fig. 8) and its MPC verification (Fig. 9), the comparison of Method 1, the NN and
# K-MPC on slack wires (Fig. 10, Table II, Fig. 11), the selective scheme (Fig. 4), and the published-vs-
# reproduced table. It reads `results/` only; run `bash run.sh reproduce p1_all` first.

# %%
import copy

import matplotlib.pyplot as plt
import numpy as np

from common.config import load_paper_config
from common.koopman import KoopmanPredictor
from common.notebook import published, results_dir, show_figure, show_plot, show_table
from common.recording import read_scalars
from common.simulate import Trajectory
from papers.p1_kmpc.experiments import run_cosine, tracking_errors

RES = results_dir("p1_kmpc")


# %% [markdown]
# ## One plant, two wire states
# Tight wires (slack length 0) give the near-linear map of Fig. 6; slack wires give the loop of Fig. 7:
# both wires slack at once near zero, where friction holds the tube, and a narrow loop at large motor
# angles, where the springback wins over friction.

# %%
show_figure(RES, "fig06_tight_validation")
show_table(RES, "fig6_tight_validation")
show_figure(RES, "fig07_identification_data")
sweep = dict(np.load(RES / "data" / "sweep_slack.npz"))
up, down = sweep["true"][0, :41], sweep["true"][0, 40:][::-1]
print(f"loop height of the true angle at zero motor angle: {down[20] - up[20]:.3f} rad")

# %% [markdown]
# ## The Koopman predictor (Figs. 8, 9)

# %%
show_table(RES, "identification")
show_figure(RES, "fig08_one_step_prediction")
show_figure(RES, "fig09_mpc_verification")
show_table(RES, "fig8_fig9_kmpc")

# %% [markdown]
# The readings beside the method: eq. (27)'s normalisation by the maximum (the method; its first two
# observables coincide, so the lift is one rank short and eq. (18)'s pseudo-inverse resolves it) or
# min-max onto [-1, 1]; the ridge as eq. (18) needs it, the smallest giving a stable A (the method:
# none where the pseudo-inverse's A is stable), or by the held-out repetition. Then the camera chain's
# noise, from none to the noisy end of both assumed ranges.

# %%
show_table(RES, "ablation_identification")
show_table(RES, "ablation_camera")

# %% [markdown]
# ## Slack wires: Method 1, NN and K-MPC (Fig. 10, Table II), random targets (Fig. 11)

# %%
show_figure(RES, "fig10_cosine_comparison")
show_table(RES, "table2_angle_error")
show_table(RES, "seed_sweep")
show_table(RES, "seed_summary")
show_figure(RES, "fig11_random_targets")
show_table(RES, "fig11_targets")

# %% [markdown]
# ## Why K-MPC and the NN tie here
# Each method's command as a function of the reference, drawn over the slack loop's two branches (from
# the plant's equations). K-MPC is asked twice, with the tube measured 0.1 rad above and below r: after
# Fig. 9's receding steps, each re-lifting the model's predicted angle, both commands are the same (with
# the lifted state propagated instead, the reading `propagate_lifted_state`, they are not). Like the NN
# and Method 1, K-MPC is then a static inverse r -> u, and a static inverse can at best sit on the loop's
# midline, half a loop width from the branch the motor needs.

# %%
show_figure(RES, "fig10s_inverse_maps")
show_table(RES, "inverse_maps")

# %% [markdown]
# Is it the data? Both models identified again from random motor steps, and a bound: the inverse that
# knows the plant's branches and picks one from the measured side. The measurement carries what is
# needed; a predictor affine in u (a lift of x alone) cannot express the friction's stick band.

# %%
show_table(RES, "ablation_excitation")

# %% [markdown]
# ## Rerun one closed loop with a parameter of your own
# The saved K-MPC predictor (`models/kmpc.json`) tracks Fig. 10's cosine on the slack wires again, here in
# the notebook, once as configured and once with eq. (28)'s input weight R set to `INPUT_WEIGHT`: change it
# and rerun the cell. The paper's Table II mean error for K-MPC (read from `published.yaml`) is marked; the
# committed results are not touched.

# %%
INPUT_WEIGHT = 0.01  # config mpc.R: 0.1 as configured

cfg = load_paper_config(RES.parents[1] / "papers" / "p1_kmpc")
changed = copy.deepcopy(cfg)
changed["mpc"]["R"] = INPUT_WEIGHT
model = KoopmanPredictor.load(RES / "models" / "kmpc.json")
fig, ax = plt.subplots(figsize=(8, 3.5))
for label, run_cfg in ((f"as configured (R {cfg['mpc']['R']})", cfg), (f"R {INPUT_WEIGHT}", changed)):
    errors = np.abs(tracking_errors(run_cosine(run_cfg, "kmpc", "slack", kmpc_model=model)))
    ax.plot(np.arange(1, len(errors) + 1), errors, marker=".", label=f"{label}: mean {errors.mean():.4f} rad")
paper_mean = published(RES)["table2.slack_kmpc.mean"]["value"]
ax.axhline(paper_mean, color="C3", ls="--", label=f"paper: K-MPC's mean error {paper_mean} rad (Table II)")
ax.set(xlabel="step of the cosine (eq. 30)", ylabel="|angle error| [rad]",
       title="Fig. 10 (K-MPC, slack wires), rerun here")
ax.legend(fontsize=7)
show_plot(fig)


# %% [markdown]
# ## The selective scheme (Fig. 4)

# %%
show_figure(RES, "fig04_selective_scheme")
show_table(RES, "selective_scheme")

# %% [markdown]
# ## Published vs reproduced, and the claims

# %%
show_table(RES, "comparison")
show_table(RES, "claims")

# %% [markdown]
# ## Recordings
# `rerun results/p1_kmpc/recordings/cosine_kmpc.rrd` replays the run with the arc in 3-D. Read back:

# %%
scalars = read_scalars(RES / "recordings" / "cosine_kmpc.rrd")
run = Trajectory.load(RES / "runs" / "cosine_kmpc.npz")
assert np.allclose(scalars["/cosine/kmpc/angle_rad"], run.y[:, 0])
print(sorted(scalars))


# %% [markdown]
# ## Every claim and check row under each declared reading
# What the text leaves open, or states two ways, is declared in `published.yaml` (`readings:`) and run
# through the seed row at the config's seed; the matrix sets the rows side by side (`discriminates`: does
# any reading or assumption variant change the row's verdict). The README cites these readings by id
# wherever it gives a cause.

# %%
show_table(RES, "readings")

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
# # Paper 3: Koopman models and MPC for an encoder DC motor, re-run on a simulated motor
#
# This notebook walks through what `snakemake p3_all` produced: the step data, the four predictors
# (Koopman_1, _2, _3 of Table I and the `tfest` TF), their open-loop validation against a second run of
# the motor (Figs. 8, 9), the MPC runs with MATLAB's default MPC block and with eq. (4) as written
# (Figs. 10, 11, Table II) and the published-vs-reproduced comparison. It reads `results/` only;
# run the workflow first (`bash run.sh reproduce p3_all`).

# %%
import copy
import json

import matplotlib.pyplot as plt
import numpy as np

from common.config import load_paper_config
from common.notebook import published, results_dir, show_figure, show_plot, show_table, solver_output_silenced
from common.recording import read_scalars
from common.simulate import Trajectory
from common.tables import read_table
from papers.p3_dc_motor.experiments import closed_loop_metrics, run_mpc
from papers.p3_dc_motor.predictors import load_predictor

RES = results_dir("p3_dc_motor")


# %% [markdown]
# ## The plant and its measured speed (Fig. 7)
# The motor is simulated from its electrical and mechanical equations (see `plant.py`); the measured
# speed comes from the blocks of Sec. II-E: edges counted, the count differenced over k = 0.1 s, scaled
# to RPM, low-pass filtered. Its roughness is the count's quantisation, 60 / (480 x 0.1) = 1.25 RPM per
# edge, not added noise. Each run draws its own supply voltage and friction from the seed:

# %%
data = Trajectory.load(RES / "data" / "step_response.npz")
show_figure(RES, "fig07_step_response_data")
unfiltered = data.extras["unfiltered_rpm"]
print("distinct unfiltered speeds in the last 5 s [RPM]:", np.unique(unfiltered[data.t >= 5]))
show_table(RES, "bench_conditions")

# %% [markdown]
# ## The four predictors (Table I and the TF)

# %%
show_table(RES, "table1_observables")
show_table(RES, "tf_model")
for name in ("Koopman_1", "Koopman_2", "Koopman_3"):
    model = json.loads((RES / "models" / f"{name}.json").read_text())
    print(name, "A =", np.round(np.array(model["A"]), 4).tolist())

# %% [markdown]
# ## Open-loop validation (Figs. 8, 9)
# "The same input voltage is applied to all the models along with the DC motor": the models are compared
# with a second step run of the motor, not with the record they were fitted on. The ablation shows
# what each reading gives.

# %%
show_figure(RES, "fig08_open_loop_prediction")
show_figure(RES, "fig09_open_loop_error")
show_table(RES, "open_loop_rmse")
show_table(RES, "ablation_open_loop")

# %% [markdown]
# ## MPC tracking of 50 RPM (Figs. 10, 11, Table II)

# %%
show_figure(RES, "fig10_mpc_tracking")
show_figure(RES, "fig11_mpc_input")
show_table(RES, "table2_closed_loop")
show_table(RES, "ablation_table2_metrics")

# %% [markdown]
# The 2 % settling band around 50 RPM is +-1 RPM, narrower than one encoder count (1.25 RPM) at this
# window, and stepinfo's default final value is the last sample, itself off by up to a count. The true
# shaft speed (recorded beside it) leads the measured one by the chain's delay and overshoots far more:

# %%
run = Trajectory.load(RES / "runs" / "mpc_matlab_default_TF.npz")
fig, ax = plt.subplots(figsize=(6.4, 3.2))
ax.plot(run.t, run.y[:, 0], label="measured (TF predictor)")
ax.plot(run.t, run.extras["output_speed_rpm"], "--", label="true shaft speed")
ax.axhspan(49, 51, color="0.9", label="2 % band")
ax.set(xlabel="time [s]", ylabel="speed [RPM]", ylim=(0, 100))
ax.legend()
plt.show()

# %% [markdown]
# ## Rerun one closed loop with a parameter of your own
# The saved TF predictor (`models/TF.json`) runs Fig. 10's MPC again, here in the notebook, once as
# configured and once with the MATLAB-default block's prediction horizon set to `HORIZON`: change it and
# rerun the cell. The paper's Table II values for the TF (read from `published.yaml`) are marked; the
# committed results are not touched.

# %%
HORIZON = 20  # MATLAB's default block predicts 10 steps (config mpc.controllers.matlab_default.horizon)

cfg = load_paper_config(RES.parents[1] / "papers" / "p3_dc_motor")
changed = copy.deepcopy(cfg)
changed["mpc"]["controllers"]["matlab_default"]["horizon"] = HORIZON
parts = load_predictor(RES / "models" / "TF.json")  # its predictor_parts: A, B, C, state, simulator
paper = published(RES)
fig, ax = plt.subplots(figsize=(8, 3.5))
for label, run_cfg in (("as configured (horizon 10)", cfg), (f"horizon {HORIZON}", changed)):
    with solver_output_silenced():
        traj, _ = run_mpc(run_cfg, "matlab_default", "TF", parts)
    m = closed_loop_metrics(traj, run_cfg["stepinfo"])
    ax.plot(traj.t, traj.y[:, 0], label=f"{label}: rise {m['rise_time_s']:.3f} s, overshoot "
            f"{m['overshoot_pct']:.1f} %, RMSE {m['rmse_rpm']:.2f} RPM")
reference = cfg["mpc"]["reference_rpm"]
ax.axhline(reference, color="0.6", lw=1.0, label="reference")
ax.axhline(reference * (1 + paper["table2.tf.overshoot"]["value"] / 100), color="C3", ls=":",
           label=f"paper: TF's overshoot {paper['table2.tf.overshoot']['value']} %")
ax.axvline(paper["table2.tf.rise_time"]["value"], color="C3", ls="--",
           label=f"paper: TF's rise time {paper['table2.tf.rise_time']['value']} s")
ax.set(xlim=(0, 2), xlabel="time [s]", ylabel="measured speed [RPM]", title="Fig. 10 (TF), rerun here")
ax.legend(fontsize=7)
show_plot(fig)

# %% [markdown]
# ## Published vs reproduced

# %%
show_table(RES, "comparison")
show_table(RES, "claims")

# %% [markdown]
# ## The recordings
# Every run is in `results/p3_dc_motor/recordings/`
# (`rerun results/p3_dc_motor/recordings/mpc_matlab_default_TF.rrd`).
# Read back here, the recorded speed equals the run's saved trajectory:

# %%
scalars = read_scalars(RES / "recordings" / "mpc_matlab_default_TF.rrd")
print(sorted(scalars))
assert np.allclose(scalars["/mpc_matlab_default/TF/speed_rpm"], run.y[:, 0])
print("verdicts:", {v: sum(r["verdict"] == v for r in read_table(RES / "comparison.csv"))
                    for v in ("reproduced", "same order", "deviates")})  # fmt: skip


# %% [markdown]
# ## Every claim and check row under each declared reading
# What the text leaves open, or states two ways, is declared in `published.yaml` (`readings:`) and run
# through the seed row at the config's seed; the matrix sets the rows side by side (`discriminates`: does
# any reading or assumption variant change the row's verdict). The README cites these readings by id
# wherever it gives a cause.

# %%
show_table(RES, "readings")

"""p2's runs, tables and figures, named once: ``workflow.smk``, the rule scripts and the tests iterate
over these."""

from __future__ import annotations

TIP_SIGNALS = ("x_mm", "y_mm", "z_mm")  # the camera's tip position: the arm's (and the NARX model's) outputs
SERVO_SIGNALS = tuple(f"servo{i}_deg" for i in range(1, 7))  # the six servo goals: their inputs

PLANTS = ("narx", "arm")  # the closed loop on the identified model, or on the simulated arm
TARGETS = ("near", "far")
GAINS = ("fuzzy", "fixed")  # the configured fuzzy scheduler, or the fixed mid-range gains
#: other readings of the fuzzy PID (config ``control`` overrides), run on the NARX loop as ablations: the
#: scheduler's other inferences (fuzzy.py), the previous ultimate gain (one for all axes, undamped J^+)
#: and the previous integral (of Ki e dt, where eq. 7 multiplies the integral of e by Ki)
GAIN_ABLATIONS = {
    "fuzzy_zti": {"scheduler": "zti"},
    "fuzzy_singleton": {"scheduler": "singleton"},
    "fuzzy_common_ku": {"ultimate_cycle": "narx_linearised", "ultimate_gain": "common_undamped"},
    "fuzzy_integral_of_ki_e": {"integral": "of_ki_e"},
}

#: the closed loops of Figs. 13 and 14: control_<plant>_<target>_<gains> -> (plant, target, gains)
RUNS = {f"control_{p}_{t}_{g}": (p, t, g) for p in PLANTS for t in TARGETS for g in GAINS} | {
    f"control_narx_{t}_{g}": ("narx", t, g) for t in TARGETS for g in GAIN_ABLATIONS
}

#: the network's other readings (config ``narx`` overrides), trained beside the paper's as ablations
NARX_ABLATIONS = {"feedforward": {"network": "feedforward"}, "random_division": {"division": "random"}}

#: the seed sweep: the paper's NARX and fuzzy loops (near and far) at each of these seeds
SWEEP_SEEDS = tuple(range(1, 11))

#: every closed loop writes one Rerun recording, named like it
RECORDINGS = list(RUNS)

#: the paper's figures, file stem -> caption
FIGURES = {
    "fig04_excitation": "Fig. 4: the multi-sine excitation (eq. 1) of the six servos.",
    "fig05_workspace": "Fig. 5: the workspace the excitation covers, and the two targets of Sec. 5.",
    "fig10_narx_x": "Fig. 10: the NARX model's x estimate on the fresh validation record.",
    "fig11_narx_y": "Fig. 11: the NARX model's y estimate on the fresh validation record.",
    "fig12_narx_z": "Fig. 12: the NARX model's z estimate on the fresh validation record.",
    "fig13_control_near": "Fig. 13: fuzzy and fixed-gain PID for the target near the trained workspace.",
    "fig14_control_far": "Fig. 14: fuzzy and fixed-gain PID for the target far from the trained workspace.",
}

#: result tables, file stem -> title
TABLES = {
    "table2_narx_structure": "Table II: the NARX network",
    "narx_fit": "NARX fit: RMSE and regression R per axis",
    "control_response": "Figs. 13, 14: closed-loop responses",
    "ultimate_gain": "Ultimate gain and period per axis of the loop at home, and ZTI's gain ranges",
    "targets": "Sec. 5's targets: where the loops run to, how far from the training record and the reach",
    "far_approach": "Fig. 14's loop to targets part of the way from home to the far one: goals on the servo "
    "limits under the fuzzy and the fixed gains",
    "ablation_narx": "Ablation: the network's form and data division, free-run RMSE on the test record",
    "seed_sweep": "Seed sweep: NARX free-run RMSE, Ku, iterations to converge and the claims, per seed",
    "seed_summary": "Seed sweep summary: mean and 95 % interval over the seeds, claims held",
}

"""p3's predictors, controllers, runs, tables and figures, named once: ``workflow.smk``, the rule scripts and
the tests iterate over these."""

from __future__ import annotations

#: the four models of Sec. III (Table I's three Koopman lifts and the transfer function)
PREDICTORS = ("Koopman_1", "Koopman_2", "Koopman_3", "TF")

#: readings of Sec. III-D's MPC block (config ``mpc.controllers``): MATLAB's defaults, and eq. (4) as written
CONTROLLERS = ("matlab_default", "eq4_lifted")

#: the motor's two full-duty step runs: identification data (Sec. III-A) and the validation run (Sec. IV)
STEP_RUNS = ("step_response", "validation_step")

#: every MPC run, controller x predictor
MPC_RUNS = tuple(f"mpc_{c}_{p}" for c in CONTROLLERS for p in PREDICTORS)

#: the Rerun recordings: the two step runs, the open-loop comparison, and each MPC run
RECORDINGS = [*STEP_RUNS, "open_loop", *MPC_RUNS]

#: the paper's figures, file stem -> caption
FIGURES = {
    "fig07_step_response_data": "Fig. 7: input-output data of the full-duty step response.",
    "fig08_open_loop_prediction": "Fig. 8: open-loop responses of the four models beside the motor's.",
    "fig09_open_loop_error": "Fig. 9: open-loop prediction error of the four models.",
    "fig10_mpc_tracking": "Fig. 10: MPC tracking of the angular velocity with each model.",
    "fig11_mpc_input": "Fig. 11: the closed loop's input voltage with each model.",
}

#: the seed sweep: both step runs, the four predictors, their open loop and MPC runs at each of these seeds
SWEEP_SEEDS = tuple(range(1, 31))

#: result tables, file stem -> title
TABLES = {
    "table1_observables": "Table I: observable functions",
    "tf_model": "TF = b0 / (s^2 + a1 s + a0), tfest(data, 2, 0)",
    "open_loop_rmse": "Open-loop RMSE (Sec. IV) against the motor's validation run, RPM",
    "open_loop_identification_rmse": "Open-loop RMSE on the identification record itself (no run-to-run "
    "difference), RPM",
    "table2_closed_loop": "Table II: closed-loop response (measured speed; true_*: the true shaft speed)",
    "ablation_open_loop": "Ablation: which record the open-loop comparison is read on, RMSE in RPM",
    "ablation_open_loop_spread": "Ablation: open-loop RMSE (validation run) against the bench's spread, RPM",
    "ablation_table2_metrics": "Ablation: Table II's metrics under the other readings of stepinfo and RMSE",
    "bench_conditions": "Bench conditions drawn for each run (seed in config)",
    "seed_sweep": "Seed sweep: open-loop RMSE, Table II per predictor (MATLAB-default MPC), claims per seed",
    "seed_summary": "Seed sweep summary: mean and 95 % interval over the seeds, claims held",
}

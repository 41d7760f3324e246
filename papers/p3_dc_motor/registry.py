"""p3's predictors, tables and figures, named once: ``workflow.smk``, the rule scripts and the tests
iterate over these."""

from __future__ import annotations

#: the four models of Sec. III (Table I's three Koopman lifts and the transfer function)
PREDICTORS = ("Koopman_1", "Koopman_2", "Koopman_3", "TF")

#: the Rerun recordings: the step-response data, the open-loop comparison, and each MPC run
RECORDINGS = ["step_response", "open_loop", *(f"mpc_{p}" for p in PREDICTORS)]

#: the paper's figures, file stem -> caption
FIGURES = {
    "fig07_step_response_data": "Fig. 7: input-output data of the full-duty step response.",
    "fig08_open_loop_prediction": "Fig. 8: open-loop responses of the four models beside the motor's.",
    "fig09_open_loop_error": "Fig. 9: open-loop prediction error of the four models.",
    "fig10_mpc_tracking": "Fig. 10: MPC tracking of the angular velocity with each model.",
    "fig11_mpc_input": "Fig. 11: the closed loop's input voltage with each model.",
}

#: result tables, file stem -> title
TABLES = {
    "table1_observables": "Table I: observable functions",
    "tf_model": "TF = b0 / (s^2 + a1 s + a0), tfest(data, 2, 0)",
    "open_loop_rmse": "Open-loop RMSE (Sec. IV), RPM",
    "table2_closed_loop": "Table II: analysis of closed-loop response",
}

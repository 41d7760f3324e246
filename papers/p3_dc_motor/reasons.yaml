# The main reasons behind p3's verdicts, for the summary that opens results/REPORT.md and the README. Each
# cites the readings (published.yaml, readings:) that isolate it; the report sets beside it what each cited
# reading measures at the config seed: check rows reproduced and claims holding against the default, and
# the claims whose verdict it changes. The full account: papers/p3_dc_motor/README.md.
reasons:
  - text: "Table II's overshoots (27 % and 30 % for Koopman_1 and _2) appear only when the MPC block takes the
      lifted measurement as its state; with the default reading of the block the four MPCs overshoot 6 % at
      most, and no reading makes all the closed-loop claims hold together."
    cites: [mpc_block_lifted_state, mpc_eq4_lifted]
  - text: "The open-loop claims (TF better in the transient, Koopman better in the steady state) fail on the
      identification record itself at every seed: they are not the bench's run-to-run difference; where
      the four closed loops run on one draw, Koopman_3 and the TF often give the identical run."
    cites: [own_draws, transient_band_5pct]

# The main reasons behind p1's verdicts, for the summary that opens results/REPORT.md and the README. Each
# cites the readings (published.yaml, readings:) that isolate it; the report sets beside it what each cited
# reading measures at the config seed: check rows reproduced and claims holding against the default, and
# the claims whose verdict it changes. The full account: papers/p1_kmpc/README.md.
reasons:
  - text: "K-MPC as Fig. 9 runs it re-lifts the predicted angle between steps, which makes it a static inverse
      of the reference like the NN: its command does not move with the measured angle, and with eq. (27)'s
      lift it tracks the cosine to 0.036 rad, the paper's figure, edging the NN by less than the camera
      resolves; propagating the lifted state instead lets the command follow the measurement."
    cites: [propagate_lifted_state]
  - text: "The ridge the identification data picks decides Fig. 11 and the NN's place beside K-MPC: over
      thirty seeds the NN beats K-MPC at 17, and with the ridge held at 0.1 at 9."
    cites: [ridge_fixed]

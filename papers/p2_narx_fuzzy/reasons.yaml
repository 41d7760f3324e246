# The main reasons behind p2's verdicts, for the summary that opens results/REPORT.md and the README. Each
# cites the readings (published.yaml, readings:) that isolate it; the report sets beside it what each cited
# reading measures at the config seed: check rows reproduced and claims holding against the default, and
# the claims whose verdict it changes. The full account: papers/p2_narx_fuzzy/README.md.
reasons:
  - text: "With the relay's ultimate gain and period the fuzzy PID settles on the NARX model without
      overshoot but slowly (about 100 iterations against the paper's 10), its pace set by eq. (9)'s integral
      rate: halving Ki doubles the count, doubling it overshoots; no declared reading reaches 10, and the
      paper's own gains are not given."
    cites: [integral_rate_half, integral_rate_double]
  - text: "The NARX model's free run errs 1.0-1.6 mm per axis on the test record against the paper's 'scale
      of 10e-3', read as 1 mm; the random division of the records errs less (1.50, 1.21, 0.76 mm) but changes
      the pairs, the stop and the initial weights at once, so which of them matters is not isolated. At some
      seeds the model runs away on its own output in closed loop (diverged runs, which fail every claim
      that reads them)."
    cites: [random_division]

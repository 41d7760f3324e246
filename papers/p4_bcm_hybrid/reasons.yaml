# The main reasons behind p4's verdicts, for the summary that opens results/REPORT.md and the README. Each
# cites the readings (published.yaml, readings:) that isolate it; the report sets beside it what each cited
# reading measures at the config seed: check rows reproduced and claims holding against the default, and
# the claims whose verdict it changes. The full account: papers/p4_bcm_hybrid/README.md.
reasons:
  - text: "Closed loop beats open loop on the circle, the second circle and the Lissajous, but not on the
      double circle's first circle, whose points lie near the sampled reach; the claim holds with the double
      circle at the circle's height or with the previous point's posture."
    cites: [double_circle_at_circle_height, posture_nearest_previous]
  - text: "Most of the double circle's error is its second circle's placement on the edge of the sampled
      reach: 15 mm inside it, P0 is in range at every step and the error falls six-fold."
    cites: [double_circle_second_inside]

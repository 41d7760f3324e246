# The method-by-plant study publishes nothing of its own: the numbers beside its cells are each plant's
# paper's own (registry.OWN_RIG points at their check rows). What it adds are its assumptions (how a
# recipe is scaled to a plant it was not written for, and the shared task) and its claims: the papers'
# comparisons asked on the other plant of the family.
assumptions:
  - id: sweep_hold
    key: recipes.sweep_hold_samples
    value: 5
    range: [1, 10]
    low_reason: "one command per sample of the task: the model then predicts at the loop's own period, as
      p1's quasi-static sweep does on its own plant"
    high_reason: "1 s a command, twice the motor's open-loop settling: every reading is of a settled speed, as
      p1 reads a settled tube; longer only lengthens the record"
  - id: p2_relay_amplitude
    key: p2.relay_amplitude
    value: 0.02
    range: [0.01, 0.05]
    low_reason: "p2's 5 mm is 1-2 % of its arm's workspace; 1 % is still ten times the motor's encoder step"
    high_reason: "5 % of the range: a relay test that large is no longer a small-signal test of the home
      point"
  - id: p2_relay_hysteresis
    key: p2.relay_hysteresis
    value: 0.004
    range: [0.002, 0.01]
    low_reason: "p2 sets it at twice its cameras' noise: p1's camera noise in angle and the motor's 1.25 RPM
      encoder step are both about 0.2-0.5 % of their ranges"
    high_reason: "half of the relay's amplitude: larger and the describing function's sqrt(a^2 - eps^2) is
      dominated by the hysteresis"
  - id: task_staircase_hold
    key: task_staircase.hold_samples
    value: 300
    range: [100, 600]
    low_reason: "5 s a target: one of p4's 0.2 Hz update steps, the slowest rate p4 runs its paths at; a step
      settles in about 2 s on either plant in open loop"
    high_reason: "30 s, twice p2's 300 iterations for one target: p2's PID takes some 230 of them to settle at
      its near target on the arm, so longer only weights the steady state"
  - id: task_staircase_spread
    key: task_staircase.inputs
    value: "0.35 / 0.65 of each input range (15 % about its middle)"
    range: ["0.45 / 0.55", "0.25 / 0.75"]
    low_reason: "targets a few tens of mm from home, where both methods' identification data are densest"
    high_reason: "half the range about the middle: the arm's targets some 150 mm off its axis, near the edge
      of its multi-sine workspace, where p2 places only its far target"
  - id: staircase_hold
    key: staircase.hold_samples
    value: 30
    range: [10, 60]
    low_reason: "1 s on the motor, twice its settling: the level is reached before the next"
    high_reason: "6 s on the motor; on p1, 60 commands at one angle: longer holds only weight the steady
      state more"
  - id: p4_on_arm_near_update
    key: p4_on_arm.near_update_hz
    value: 0.33
    range: [0.2, 0.5]
    low_reason: "p4's slowest update rate (Sec. VI-A: 0.2 Hz), 5 s a step: three steps in p2's 300 iterations"
    high_reason: "p4's fastest (0.5 Hz), 2 s a step: the arm's 2.5 Hz mode rings for about 1.6 s after a step
      of the goals (damping 0.08), so a faster rate adjusts the gains on an arm still swinging"

claims:
  - id: p2_fuzzy_pid_beats_tf_on_motor
    text: "Does p2's fuzzy-scheduled PID, tuned by its relay test, beat p3's transfer-function MPC on the motor? (RMSE of p3's 50 RPM step)"
    uses:
      fuzzy_pid: {table: method_by_plant, row: p2_fuzzy_pid@p3_dc_motor, column: rmse_rpm}
      tf: {table: method_by_plant, row: p3_tf@p3_dc_motor, column: rmse_rpm}
    holds_if: "fuzzy_pid < tf"
    margin: "tf - fuzzy_pid"
  - id: kmpc_beats_tf_on_motor
    text: "Does p1's Legendre-lifted K-MPC beat p3's transfer-function MPC on the motor? (RMSE of p3's 50 RPM step)"
    uses:
      kmpc: {table: method_by_plant, row: p1_kmpc@p3_dc_motor, column: rmse_rpm}
      tf: {table: method_by_plant, row: p3_tf@p3_dc_motor, column: rmse_rpm}
    holds_if: "kmpc < tf"
    margin: "tf - kmpc"
  - id: kmpc_beats_nn_on_motor
    text: "p1 Sec. IV-D's \"the K-MPC algorithm is superior to the neural network\", on the motor (RMSE of the step)"
    uses:
      kmpc: {table: method_by_plant, row: p1_kmpc@p3_dc_motor, column: rmse_rpm}
      nn: {table: method_by_plant, row: p1_nn@p3_dc_motor, column: rmse_rpm}
    holds_if: "kmpc < nn"
    margin: "nn - kmpc"
  - id: p3_koopman_beats_method1_on_slack_wire
    text: "Do p3's observables model a slack wire? Its best Koopman MPC against p1's Method 1 (mean |angle error| of the cosine)"
    uses:
      koopman_1: {table: method_by_plant, row: p3_koopman_1@p1_slack_wire, column: mean_abs_error_rad}
      koopman_2: {table: method_by_plant, row: p3_koopman_2@p1_slack_wire, column: mean_abs_error_rad}
      koopman_3: {table: method_by_plant, row: p3_koopman_3@p1_slack_wire, column: mean_abs_error_rad}
      method1: {table: method_by_plant, row: p1_method1@p1_slack_wire, column: mean_abs_error_rad}
    holds_if: "min(koopman_1, koopman_2, koopman_3) < method1"
    margin: "method1 - min(koopman_1, koopman_2, koopman_3)"
  - id: p3_koopman_beats_method1_offset_free_on_slack_wire
    text: "The same comparison with the structures matched: p3's best Koopman MPC, which corrects its output every step, against p1's Method 1 behind the study's offset-free correction (mean |angle error| of the cosine)"
    uses:
      koopman_1: {table: method_by_plant, row: p3_koopman_1@p1_slack_wire, column: mean_abs_error_rad}
      koopman_2: {table: method_by_plant, row: p3_koopman_2@p1_slack_wire, column: mean_abs_error_rad}
      koopman_3: {table: method_by_plant, row: p3_koopman_3@p1_slack_wire, column: mean_abs_error_rad}
      method1: {table: method_by_plant, row: p1_method1_offset_free@p1_slack_wire, column: mean_abs_error_rad}
    holds_if: "min(koopman_1, koopman_2, koopman_3) < method1"
    margin: "method1 - min(koopman_1, koopman_2, koopman_3)"
  - id: offset_free_helps_p1_methods_on_slack_wire
    text: "Feedback against none, the models kept: does each of p1's three static inverses (Method 1, NN, K-MPC) track the wire's cosine better behind the offset-free correction? (mean |angle error|; the margin is the least of the three gains)"
    uses:
      kmpc: {table: method_by_plant, row: p1_kmpc@p1_slack_wire, column: mean_abs_error_rad}
      kmpc_corrected: {table: method_by_plant, row: p1_kmpc_offset_free@p1_slack_wire, column: mean_abs_error_rad}
      nn: {table: method_by_plant, row: p1_nn@p1_slack_wire, column: mean_abs_error_rad}
      nn_corrected: {table: method_by_plant, row: p1_nn_offset_free@p1_slack_wire, column: mean_abs_error_rad}
      method1: {table: method_by_plant, row: p1_method1@p1_slack_wire, column: mean_abs_error_rad}
      method1_corrected: {table: method_by_plant, row: p1_method1_offset_free@p1_slack_wire, column: mean_abs_error_rad}
    holds_if: "min(kmpc - kmpc_corrected, nn - nn_corrected, method1 - method1_corrected) > 0"
    margin: "min(kmpc - kmpc_corrected, nn - nn_corrected, method1 - method1_corrected)"
  - id: offset_free_helps_kmpc_on_motor
    text: "Does the same correction help p1's K-MPC on the motor, a plant with dynamics? (RMSE of p3's 50 RPM step)"
    uses:
      kmpc: {table: method_by_plant, row: p1_kmpc@p3_dc_motor, column: rmse_rpm}
      kmpc_corrected: {table: method_by_plant, row: p1_kmpc_offset_free@p3_dc_motor, column: rmse_rpm}
    holds_if: "kmpc_corrected < kmpc"
    margin: "kmpc - kmpc_corrected"
  - id: p3_koopman_2_beats_do_nothing_on_slack_wire
    text: "Does p3's Koopman_2 MPC do more on the wire than holding the motor at rest? Its mean |angle error| of the cosine at least 5 % below the do-nothing baseline's"
    uses:
      koopman_2: {table: method_by_plant, row: p3_koopman_2@p1_slack_wire, column: mean_abs_error_rad}
      rest: {table: method_by_plant, row: do_nothing@p1_slack_wire, column: mean_abs_error_rad}
    holds_if: "koopman_2 < 0.95 * rest"
    margin: "0.95 * rest - koopman_2"
  - id: p1_kmpc_beats_p3_koopman_on_slack_wire
    text: "Does the Legendre lift beat p3's observables on the wire they were designed for? p1's K-MPC against p3's best Koopman MPC (mean |angle error| of the cosine)"
    uses:
      kmpc: {table: method_by_plant, row: p1_kmpc@p1_slack_wire, column: mean_abs_error_rad}
      koopman_1: {table: method_by_plant, row: p3_koopman_1@p1_slack_wire, column: mean_abs_error_rad}
      koopman_2: {table: method_by_plant, row: p3_koopman_2@p1_slack_wire, column: mean_abs_error_rad}
      koopman_3: {table: method_by_plant, row: p3_koopman_3@p1_slack_wire, column: mean_abs_error_rad}
    holds_if: "kmpc < min(koopman_1, koopman_2, koopman_3)"
    margin: "min(koopman_1, koopman_2, koopman_3) - kmpc"
  - id: p3_tf_within_koopman_on_slack_wire
    text: "p3's \"Koopman_3 and TF models have ... approximately similar closed-loop characteristics\", on the wire: |TF - Koopman_3| within 25 % of Koopman_3 (mean |angle error|)"
    uses:
      koopman_3: {table: method_by_plant, row: p3_koopman_3@p1_slack_wire, column: mean_abs_error_rad}
      tf: {table: method_by_plant, row: p3_tf@p1_slack_wire, column: mean_abs_error_rad}
    holds_if: "abs(tf - koopman_3) <= 0.25 * koopman_3"
    margin: "0.25 * koopman_3 - abs(tf - koopman_3)"
  - id: p3_koopman_beats_simc_pi_on_both_plants
    text: "Lift against the textbook, same data: does p3's best Koopman MPC track the staircase better than a PI tuned by Skogestad's SIMC rule from the same step record, on the wire and on the motor? (mean |error| of the staircase, % of the output range; the margin is the smaller of the two gains)"
    uses:
      k1_wire: {table: method_by_plant, row: p3_koopman_1@p1_slack_wire, column: stairs_mean_abs_error_pct}
      k2_wire: {table: method_by_plant, row: p3_koopman_2@p1_slack_wire, column: stairs_mean_abs_error_pct}
      k3_wire: {table: method_by_plant, row: p3_koopman_3@p1_slack_wire, column: stairs_mean_abs_error_pct}
      pi_wire: {table: method_by_plant, row: simc_pi@p1_slack_wire, column: stairs_mean_abs_error_pct}
      k1_motor: {table: method_by_plant, row: p3_koopman_1@p3_dc_motor, column: stairs_mean_abs_error_pct}
      k2_motor: {table: method_by_plant, row: p3_koopman_2@p3_dc_motor, column: stairs_mean_abs_error_pct}
      k3_motor: {table: method_by_plant, row: p3_koopman_3@p3_dc_motor, column: stairs_mean_abs_error_pct}
      pi_motor: {table: method_by_plant, row: simc_pi@p3_dc_motor, column: stairs_mean_abs_error_pct}
    holds_if: "min(pi_wire - min(k1_wire, k2_wire, k3_wire), pi_motor - min(k1_motor, k2_motor, k3_motor)) > 0"
    margin: "min(pi_wire - min(k1_wire, k2_wire, k3_wire), pi_motor - min(k1_motor, k2_motor, k3_motor))"
  - id: p2_fuzzy_pid_settles_the_trunk
    text: "Does a fuzzy-scheduled PID settle a pneumatic trunk? p2's NARX model and fuzzy PID, tuned by its relay test on the trunk, against p4's hybrid IK and cascaded PI on p4's 0.33 Hz circle (mean tip error)"
    uses:
      fuzzy_pid: {table: method_by_plant, row: p2_fuzzy_pid@p4_trunk, column: tip_error_mean_mm}
      hybrid: {table: method_by_plant, row: p4_hybrid_pi@p4_trunk, column: tip_error_mean_mm}
    holds_if: "fuzzy_pid < hybrid"
    margin: "hybrid - fuzzy_pid"
  - id: p2_fuzzy_pid_beats_do_nothing_on_trunk
    text: "Does p2's fuzzy PID do more on the trunk than leaving it at rest? Its mean tip error on p4's 0.33 Hz circle at least 5 % below the do-nothing baseline's (a cell whose relay test gives no tuning has no run: it fails)"
    uses:
      fuzzy_pid: {table: method_by_plant, row: p2_fuzzy_pid@p4_trunk, column: tip_error_mean_mm}
      rest: {table: method_by_plant, row: do_nothing@p4_trunk, column: tip_error_mean_mm}
    holds_if: "fuzzy_pid < 0.95 * rest"
    margin: "0.95 * rest - fuzzy_pid"
  - id: p2_fuzzy_pid_reaches_the_staircase_on_its_arm
    text: "Does p2's fuzzy PID, tuned at its arm's home, reach other targets of its arm? The staircase's tips within p2's settle band (2 mm) at the end of each hold, on average"
    uses:
      stairs: {table: method_by_plant, row: p2_fuzzy_pid@p2_tendon_arm, column: stairs_tip_error_mean_mm}
    holds_if: "stairs <= 2.0"
    margin: "2.0 - stairs"
  - id: p4_hybrid_pi_reaches_the_staircase_on_its_trunk
    text: "Does p4's method reach tip targets other than its paths' on its trunk? The staircase's tips within p4's Table 2 IK accuracy (3.2 mm, 'IK - 3.2 mm' for the present work) at the end of each hold, on average"
    uses:
      stairs: {table: method_by_plant, row: p4_hybrid_pi@p4_trunk, column: stairs_tip_error_mean_mm}
    holds_if: "stairs <= 3.2"
    margin: "3.2 - stairs"
  - id: p4_hybrid_pi_beats_p2_on_its_arm
    text: "Does p4's method, with p4's sensors fitted, reach the arm's targets better than the arm's own method? p4's hybrid IK and cascaded PI against p2's NARX and fuzzy PID on the arm's staircase (mean tip error at the end of each hold)"
    uses:
      hybrid: {table: method_by_plant, row: p4_hybrid_pi@p2_tendon_arm, column: stairs_tip_error_mean_mm}
      fuzzy_pid: {table: method_by_plant, row: p2_fuzzy_pid@p2_tendon_arm, column: stairs_tip_error_mean_mm}
    holds_if: "hybrid < fuzzy_pid"
    margin: "fuzzy_pid - hybrid"

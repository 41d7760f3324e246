# Every number p1 reports, with its source; check rows are read from our result tables.
numbers:
- id: tube.outer_diameter
  what: Outer diameter of the Nitinol tube
  source: Sec. II
  value: 10
  unit: "mm"
  role: setting
- id: tube.inner_diameter
  what: Inner diameter of the Nitinol tube
  source: Sec. II
  value: 8.8
  unit: "mm"
  role: setting
- id: table1.d
  what: Notch design parameter d
  source: Table I
  value: 10
  unit: "mm"
  role: setting
- id: table1.alpha
  what: Notch design parameter alpha
  source: Table I
  value: 20
  unit: "deg"
  role: setting
- id: table1.H
  what: Notch design parameter H
  source: Table I
  value: 2.73
  unit: "mm"
  role: setting
- id: table1.w
  what: Notch design parameter w
  source: Table I
  value: 4
  unit: "mm"
  role: setting
- id: table1.h
  what: Notch design parameter h
  source: Table I
  value: 1.64
  unit: "mm"
  role: setting
- id: tube.notches_per_side
  what: Triangular notches on one side (16 in all)
  source: Sec. IV-A
  value: 8
  unit: "1"
  role: setting
- id: fig6.motor_range
  what: Motor-angle range of the tight validation (+-pi/9)
  source: Sec. IV-B
  value: 0.3491
  unit: "rad"
  role: setting
- id: fig6.motor_step
  what: Motor-angle increment of the tight validation (pi/180)
  source: Sec. IV-B
  value: 0.01745
  unit: "rad"
  role: setting
- id: limit.bending
  what: Limit deformation angle (about +-pi/6)
  source: Sec. IV-C
  value: 0.5236
  unit: "rad"
  role: setting
- id: sweep.pulses
  what: Motor pulses of the identification sweep, +-
  source: Sec. IV-C, eq. 29
  value: 20000
  unit: "pulses"
  role: setting
- id: sweep.step
  what: Pulse step of the identification sweep
  source: Sec. IV-C, eq. 29
  value: 1000
  unit: "pulses"
  role: setting
- id: sweep.repetitions
  what: Repetitions of the sweep, averaged
  source: Sec. IV-C
  value: 9
  unit: "1"
  role: setting
- id: lift.legendre_order
  what: Maximum Legendre order of the lift
  source: Sec. IV-C
  value: 28
  unit: "1"
  role: setting
- id: mpc.Q
  what: MPC state weight
  source: Sec. IV-C
  value: 5
  unit: "1"
  role: setting
- id: mpc.R
  what: MPC input weight
  source: Sec. IV-C
  value: 0.1
  unit: "1"
  role: setting
- id: mpc.horizon
  what: MPC prediction horizon
  source: Sec. IV-C
  value: 20
  unit: "steps"
  role: setting
- id: mpc.receding
  what: Receding steps of the verification
  source: Sec. IV-C
  value: 20
  unit: "steps"
  role: setting
- id: fig9.initial_state
  what: Initial state of the MPC verification
  source: Sec. IV-C, Fig. 9
  value: -0.0085
  unit: "rad"
  role: setting
- id: nn.samples
  what: Training samples of the NN
  source: Sec. IV-D
  value: 80
  unit: "1"
  role: setting
- id: nn.hidden
  what: Hidden neurons of the NN
  source: Sec. IV-D
  value: 10
  unit: "1"
  role: setting
- id: cosine.amplitude
  what: Amplitude of the cosine reference (210/11 deg)
  source: eq. 30
  value: 0.3332
  unit: "rad"
  role: setting
- id: targets.count
  what: Random distal targets
  source: Sec. IV-E
  value: 21
  unit: "1"
  role: setting
- id: fig9.reference_state
  what: Reference (theoretical) state of the MPC verification
  source: Sec. IV-C, Fig. 9
  value: -0.3975
  unit: "rad"
  role: calibration
  note: "with fig9.reference_input, the data pair that sets the slack length"
- id: fig9.reference_input
  what: Reference (theoretical) input of the MPC verification
  source: Sec. IV-C, Fig. 9
  value: 0.3142
  unit: "rad"
  role: calibration
  note: "with fig9.reference_state, the data pair that sets the slack length"
- id: fig6.max_displacement_error
  what: Max displacement error, tight wires, Method 1
  source: Sec. IV-B, Fig. 6(d)
  value: 1.0775
  unit: "mm"
  role: calibration
  note: "its ratio to fig6.max_angle_error set the tube length"
- id: fig6.max_angle_error
  what: Max absolute angle error, tight wires, Method 1
  source: Sec. IV-B, Fig. 6(b)
  value: 0.0526
  unit: "rad"
  role: calibration
  note: "with fig6.max_displacement_error, its ratio set the tube length; the table's value is still shown"
  reproduced: {table: tables/fig6_tight_validation.csv, row: method1, column: max_abs_angle_error_rad}
- id: fig8.error_min
  what: One-step prediction error, lower end
  source: Sec. IV-C, Fig. 8(b)
  value: -0.0221
  unit: "rad"
  role: check
  reproduced: {table: tables/fig8_fig9_kmpc.csv, row: one_step_error_min_rad, column: value}
  note: "tests the one-step fit, not the predictor eq. (28) runs: the same range at every ridge up to 0.1, unstable A included (tables/ablation_ridge.md)"
- id: fig8.error_max
  what: One-step prediction error, upper end
  source: Sec. IV-C, Fig. 8(b)
  value: 0.0222
  unit: "rad"
  role: check
  reproduced: {table: tables/fig8_fig9_kmpc.csv, row: one_step_error_max_rad, column: value}
  note: "tests the one-step fit, not the predictor eq. (28) runs: the same range at every ridge up to 0.1, unstable A included (tables/ablation_ridge.md)"
- id: fig9.predictive_state
  what: Predictive state at the end of the verification
  source: Sec. IV-C, Fig. 9
  value: -0.3924
  unit: "rad"
  role: check
  reproduced: {table: tables/fig8_fig9_kmpc.csv, row: verification_final_state_rad, column: value}
  note: "tests the MPC's weights more than the model: with R = 0.1 it ends short of the target at every ridge, with R next to none it reaches the target at ridges 0.01 and 0.1 (tables/ablation_ridge.md)"
- id: fig9.predictive_input
  what: Predictive input at the end of the verification
  source: Sec. IV-C, Fig. 9
  value: 0.3153
  unit: "rad"
  role: check
  reproduced: {table: tables/fig8_fig9_kmpc.csv, row: verification_final_input_rad, column: value}
  note: "the same final input as fig9.input_error_rate, judged at 25 % of 0.3153 rad"
- id: fig9.input_error_rate
  what: Error rate of the predictive input
  source: Sec. IV-C
  value: 0.35
  unit: "%"
  role: check
  reproduced: {table: tables/fig8_fig9_kmpc.csv, row: verification_input_error_pct, column: value}
  note: "the same final input as fig9.predictive_input, as a share of the reference 0.3142 rad: 25 % of 0.35 % is a band of +-0.0003 rad"
- id: table2.slack_method1.mean
  what: Mean absolute angle error, Method 1, slack
  source: Table II
  value: 0.0594
  unit: "rad"
  role: calibration
  note: "not independent: Method 1's slack error is about the slack length over r (0.230 / 4 = 0.058 rad), and the slack length is calibrated on Fig. 9's pair"
  reproduced: {table: tables/table2_angle_error.csv, row: slack_method1, column: mean_abs_error_rad}
- id: table2.slack_method1.std
  what: Standard deviation of the absolute angle error, Method 1, slack
  source: Table II
  value: 0.0458
  unit: "rad"
  role: check
  reproduced: {table: tables/table2_angle_error.csv, row: slack_method1, column: std_abs_error_rad}
- id: table2.slack_nn.mean
  what: Mean absolute angle error, neural network, slack
  source: Table II
  value: 0.0523
  unit: "rad"
  role: check
  reproduced: {table: tables/table2_angle_error.csv, row: slack_nn, column: mean_abs_error_rad}
- id: table2.slack_nn.std
  what: Standard deviation of the absolute angle error, neural network, slack
  source: Table II
  value: 0.034
  unit: "rad"
  role: check
  reproduced: {table: tables/table2_angle_error.csv, row: slack_nn, column: std_abs_error_rad}
- id: table2.slack_kmpc.mean
  what: Mean absolute angle error, K-MPC, slack
  source: Table II
  value: 0.0345
  unit: "rad"
  role: check
  reproduced: {table: tables/table2_angle_error.csv, row: slack_kmpc, column: mean_abs_error_rad}
- id: table2.slack_kmpc.std
  what: Standard deviation of the absolute angle error, K-MPC, slack
  source: Table II
  value: 0.0286
  unit: "rad"
  role: check
  reproduced: {table: tables/table2_angle_error.csv, row: slack_kmpc, column: std_abs_error_rad}
- id: table2.tight_method1.mean
  what: Mean absolute angle error, Method 1, tight
  source: Table II
  value: 0.0211
  unit: "rad"
  role: check
  reproduced: {table: tables/table2_angle_error.csv, row: tight_method1, column: mean_abs_error_rad}
- id: table2.tight_method1.std
  what: Standard deviation of the absolute angle error, Method 1, tight
  source: Table II
  value: 0.0138
  unit: "rad"
  role: check
  reproduced: {table: tables/table2_angle_error.csv, row: tight_method1, column: std_abs_error_rad}
- id: fig11.method1.max_angle_error
  what: Max absolute angle error, method1, random targets
  source: Sec. IV-E, Fig. 11
  value: 0.1788
  unit: "rad"
  role: check
  reproduced: {table: tables/fig11_targets.csv, row: method1, column: max_angle_error}
- id: fig11.method1.max_x_error
  what: Max absolute x error, method1, random targets
  source: Sec. IV-E, Fig. 11
  value: 3.5717
  unit: "mm"
  role: check
  reproduced: {table: tables/fig11_targets.csv, row: method1, column: max_x_error}
- id: fig11.method1.max_y_error
  what: Max absolute y error, method1, random targets
  source: Sec. IV-E, Fig. 11
  value: 0.7654
  unit: "mm"
  role: check
  reproduced: {table: tables/fig11_targets.csv, row: method1, column: max_y_error}
- id: fig11.kmpc.max_angle_error
  what: Max absolute angle error, kmpc, random targets
  source: Sec. IV-E, Fig. 11
  value: 0.1089
  unit: "rad"
  role: check
  reproduced: {table: tables/fig11_targets.csv, row: kmpc, column: max_angle_error}
- id: fig11.kmpc.max_x_error
  what: Max absolute x error, kmpc, random targets
  source: Sec. IV-E, Fig. 11
  value: 2.2196
  unit: "mm"
  role: check
  reproduced: {table: tables/fig11_targets.csv, row: kmpc, column: max_x_error}
- id: fig11.kmpc.max_y_error
  what: Max absolute y error, kmpc, random targets
  source: Sec. IV-E, Fig. 11
  value: 0.337
  unit: "mm"
  role: check
  reproduced: {table: tables/fig11_targets.csv, row: kmpc, column: max_y_error}
- id: fig11.reduction_angle
  what: Reduction of the max angle error by K-MPC
  source: Sec. IV-E
  value: 39
  unit: "%"
  role: check
  reproduced: {table: tables/fig11_targets.csv, row: reduction_pct, column: max_angle_error}
- id: fig11.reduction_x
  what: Reduction of the max x error by K-MPC
  source: Sec. IV-E
  value: 37.9
  unit: "%"
  role: check
  reproduced: {table: tables/fig11_targets.csv, row: reduction_pct, column: max_x_error}
- id: fig11.reduction_y
  what: Reduction of the max y error by K-MPC
  source: Sec. IV-E
  value: 56
  unit: "%"
  role: check
  reproduced: {table: tables/fig11_targets.csv, row: reduction_pct, column: max_y_error}
claims:
  - id: slack_ordering
    text: '"the accuracy of the nonlinear model prediction algorithms is better than the linear model algorithm (Method 1). The K-MPC algorithm is superior to the neural network" (Sec. IV-D, Table II)'
    uses:
      kmpc: {table: tables/table2_angle_error.csv, row: slack_kmpc, column: mean_abs_error_rad}
      nn: {table: tables/table2_angle_error.csv, row: slack_nn, column: mean_abs_error_rad}
      method1: {table: tables/table2_angle_error.csv, row: slack_method1, column: mean_abs_error_rad}
    holds_if: "kmpc < nn < method1"
    margin: "min(nn - kmpc, method1 - nn)"
    resolution:
      value: 0.00037
      why: "A mean absolute error over the cosine's 72 samples carries the camera's angle noise, 0.0022 rad per sample (the D435 chain's 0.045 mm tip noise through eq. (3) on the 41 mm tube: 0.045 / (41 / 2)) divided by sqrt(72), 0.00026 rad; a difference of two such means sqrt(2) times that"
  - id: kmpc_slack_close_to_tight
    text: '"the accuracy of the K-MPC algorithm in the slack state of the driving wire is close to Method 1 in the tight state" (Sec. IV-D); close read as within a factor 2 (the paper has 0.0345 vs 0.0211)'
    uses:
      kmpc: {table: tables/table2_angle_error.csv, row: slack_kmpc, column: mean_abs_error_rad}
      tight: {table: tables/table2_angle_error.csv, row: tight_method1, column: mean_abs_error_rad}
    holds_if: "kmpc <= 2 * tight"
    margin: "2 * tight - kmpc"
    resolution:
      value: 0.0006
      why: "Each mean absolute error over 72 samples carries the camera's angle noise, 0.0022 rad per sample (the D435 chain's 0.045 mm tip noise through eq. (3) on the 41 mm tube: 0.045 / (41 / 2)) divided by sqrt(72), 0.00026 rad; 2 tight - kmpc sqrt(5) times that"
  - id: fig11_kmpc_lower_maxima
    text: '"Compared with Method 1, the error of the K-MPC algorithm is reduced" in angle, x and y (Sec. IV-E, Fig. 11)'
    uses:
      kmpc_angle: {table: tables/fig11_targets.csv, row: kmpc, column: max_angle_error}
      kmpc_x: {table: tables/fig11_targets.csv, row: kmpc, column: max_x_error}
      kmpc_y: {table: tables/fig11_targets.csv, row: kmpc, column: max_y_error}
      method1_angle: {table: tables/fig11_targets.csv, row: method1, column: max_angle_error}
      method1_x: {table: tables/fig11_targets.csv, row: method1, column: max_x_error}
      method1_y: {table: tables/fig11_targets.csv, row: method1, column: max_y_error}
    holds_if: "kmpc_angle < method1_angle and kmpc_x < method1_x and kmpc_y < method1_y"
    margin: "min((method1_angle - kmpc_angle) / method1_angle, (method1_x - kmpc_x) / method1_x, (method1_y - kmpc_y) / method1_y)"
    resolution:
      value: "max(0.0022 / method1_angle, 0.045 / method1_x, 0.0135 / method1_y)"
      why: "A largest error is one sample, not averaged: the camera's angle noise, 0.0022 rad per sample (the D435 chain's 0.045 mm tip noise through eq. (3) on the 41 mm tube: 0.045 / (41 / 2)), and what it makes of the tip's x and y by eq. (1): x = L (1 - cos phi) / phi moves about L / 2 = 20 mm per rad (0.045 mm), y = L sin(phi) / phi at most L |phi| / 3 = 6.2 mm per rad at |phi| <= 0.45 (0.0135 mm); each relative to Method 1's largest error, as the margin is"
  - id: slack_degrades_method1
    text: '"After the driving wire is slack, the effectiveness of the constant curvature assumption will deteriorate" (Sec. I, Table II)'
    uses:
      slack: {table: tables/table2_angle_error.csv, row: slack_method1, column: mean_abs_error_rad}
      tight: {table: tables/table2_angle_error.csv, row: tight_method1, column: mean_abs_error_rad}
    holds_if: "slack > 2 * tight"
    margin: "slack - 2 * tight"
    resolution:
      value: 0.0006
      why: "As kmpc_slack_close_to_tight: two means over 72 samples of the camera's angle noise, 0.0022 rad per sample (the D435 chain's 0.045 mm tip noise through eq. (3) on the 41 mm tube: 0.045 / (41 / 2))"
# Parameters neither the paper nor a datasheet of a named part gives (docs/ARCHITECTURE.md, "Assumptions");
# the robustness sweep moves each across its range. Calibrated ones (length, slack) are not here.
assumptions:
  - id: wire_offset
    key: plant.wire_offset_mm
    value: 4.0
    range: [3.0, 4.4]
    low_reason: "the wires could run in eyelets 1.4 mm inside the 8.8 mm bore (Sec. II) to leave the cavity's centre for 'other joints''s wires"
    high_reason: "a 0.4 mm wire against the wall of the 8.8 mm bore: its centre 4.2-4.4 mm from the axis"
  - id: reel_radius
    key: plant.reel_radius_mm
    value: 6.0
    range: [5.0, 7.0]
    low_reason: "r / R1 = 0.8: the +-pi/9 motor range of Sec. IV-B would then reach 0.44 rad, the +-pi/6 limit's 'about' stretched down"
    high_reason: "r / R1 = 0.57: the motor range reaches 0.6 rad, the most beyond the limit that the stops and the slack could take up"
  - id: wire_stiffness
    key: plant.wire_stiffness_n_per_mm
    value: 100.0
    range: [30.0, 300.0]
    low_reason: "a thinner (0.25 mm) rope over a longer (300 mm) path through the guide wheels of Fig. 5"
    high_reason: "a 0.45 mm rope over a short 50 mm path; beyond it the wire is rigid next to the tube"
  - id: bending_stiffness
    key: plant.bending_stiffness_nmm_per_rad
    value: 40.0
    range: [20.0, 80.0]
    low_reason: "deeper notches than Table I's h = 1.64 mm (half the tube's stiffness)"
    high_reason: "twice the estimate: a stiffer Nitinol grade; the wires' 100 N/mm then still bend it to the stops"
  - id: friction
    key: plant.friction_torque_nmm
    value: 10.0
    range: [5.0, 15.0]
    low_reason: "a plateau tau_f / K_b of 0.12 rad: the loop of Fig. 7 narrows to a dead band the text would not call 'large hysteresis'"
    high_reason: "a plateau of 0.38 rad: the tube would stick over most of the +-pi/6 range and the loop would no longer narrow at its ends"
  - id: camera_distance
    key: plant.camera.working_distance_mm
    value: 250.0
    range: [150.0, 500.0]
    low_reason: "the closest that keeps the swept tube (41 mm, +-20 mm) and its base in the D435's 69.4 x 42.5 deg colour view with margin"
    high_reason: "a tabletop setup that frames the whole rig of Fig. 5 (motor, guide wheels, light source)"
  - id: edge_accuracy
    key: plant.camera.edge_accuracy_px
    value: 0.25
    range: [0.05, 1.0]
    low_reason: "sub-pixel edge extraction on a backlit, high-contrast silhouette (the light source of Fig. 5), averaged along the tube's end"
    high_reason: "pixel-level edges, no sub-pixel fit"
  - id: design_wire_offset
    key: method1.wire_offset_mm
    value: 4.0
    range: [3.6, 4.4]
    low_reason: "the prototype 'built on basis of the designed' (Sec. IV) could place its wires 10 % off the design's r"
    high_reason: "the same 10 % the other way"
  - id: targets_extent
    key: targets.max_abs_angle_rad
    value: 0.45
    range: [0.35, 0.5]
    low_reason: "targets kept inside the cosine's amplitude (0.33 rad) plus a margin"
    high_reason: "targets up to the stops' +-pi/6 less a camera-noise margin"
# Readings (docs/ARCHITECTURE.md, "Readings"): where the text leaves a step open or states it two ways,
# each alternative as the config keys it changes from the default (the config as it is), run through the
# seed row; the readings matrix (results/p1_kmpc/readings.md) judges every claim and check row under each.
readings:
  - id: lift_min_max
    changes: {identification.lift_normalisation: min_max}
    quote: 'The obtained experimental data which is the continuum manipulator''s deformation angle is normalized by the maximum value (e).'
    section: 'Sec. III-B 1), eq. (27)'
    why: 'The default takes eq. (27) as printed (x / e with e = max |x|, the observables scaled back by e). Min-max onto [-1, 1] is the usual Legendre domain and the repository''s previous reading; the text does not say it.'
  - id: lift_min_max_ridge_fixed
    changes: {identification.lift_normalisation: min_max, identification.ridge_grid: [0.1], identification.ridge_rule: held_out_repetition}
    quote: 'The obtained experimental data which is the continuum manipulator''s deformation angle is normalized by the maximum value (e).'
    section: 'Sec. III-B 1), eq. (27)'
    why: 'The min-max lift (reading lift_min_max) together with the ridge held at the one the default picks (0.1; a grid of that one value, taken whatever A''s stability, which is unstable there): the two choices interact through the ridge rule, so their combination is declared beside each alone, to tell the lift''s effect from the ridge''s.'
  - id: ridge_held_out_repetition
    changes: {identification.ridge_rule: held_out_repetition}
    quote: 'Regularization may need to be carried out to obtain the unique solution [24].'
    section: 'Sec. III-B 1), before eq. (18)'
    why: 'The text names no rule for the ridge. This one, the repository''s own, takes the least held-out free-run error over the nine sweeps (leave one out). Not the default: eq. (18) is a plain pseudo-inverse, and the default departs from it only as far as "The stability of the Koopman theory can be judged by the eigenvalues of (18)" asks, the least ridge whose A is stable (none where the pseudo-inverse''s A is stable). At the config seed both pick 0.1.'
  - id: kmpc_command_first_input
    over_seeds: true
    changes: {mpc.command: first_input}
    quote: 'The control input is obtained by solving an open-loop optimal control problem in the finite time domain at each sampling.'
    section: 'Sec. III-B 2)'
    why: 'Sec. III-B 2) and eq. (28) describe a receding-horizon controller started from the lifted measurement, whose first input is sent. The default follows Secs. IV-C to IV-E ("The receding horizon is set as 20"; the motor angles computed "based on the reference trajectory"): 20 receding steps on the model, the last input sent, which is what Fig. 9 verifies.'
  - id: propagate_lifted_state
    changes: {verification.relift: false}
    quote: 'The outputs of the predictive horizon are the lifted states, obtained by the lifted function.'
    section: 'Sec. III-B 2)'
    why: 'Between Fig. 9''s receding steps the text does not say whether the model''s next angle is lifted again or the lifted state propagates as z+ = A z + B u. The default re-lifts each predicted angle (the repository''s earlier choice, reading "obtained by the lifted function" as a lift of every state); this reading propagates the lifted states themselves, the other way to read "the outputs of the predictive horizon are the lifted states".'
  - id: mpc_motor_unbounded
    changes: {mpc.u_max_rad: 100.0}
    quote: 'b \in \mathbb{R}^c$ is the bounding constraints'
    section: 'Sec. III-B 2), eq. (28)'
    why: 'Eq. (28) keeps a generic bound E z + F u <= b and gives no value; the default bounds the motor to the identification sweep''s +-pi/9 (Sec. IV-C: "from -20000 to 20000" pulses), where the model has data. 100 rad is never active: no bound.'
  - id: nn_no_division
    over_seeds: true
    changes: {nn.val_fraction: 0.0, nn.test_fraction: 0.0}
    quote: 'Based on the MATLAB Neural Network Fitting Toolbox, the model is trained through 80 sets of experimental data.'
    section: 'Sec. IV-D'
    why: 'All 80 samples train, with no validation stop (one factor, the data division, set by its two keys). The default is the Fitting Toolbox''s own division (70/15/15, validation stop), which "the MATLAB Neural Network Fitting Toolbox" implies.'
  - id: camera_noise_free
    over_seeds: true
    changes: {plant.camera.edge_accuracy_px: 0.0}
    quote: 'a camera (Intel RealSense Depth Camera D435)'
    section: 'Sec. IV-A'
    why: 'A diagnostic bound, not a reading of words: the paper gives no camera accuracy, the default derives the tip noise from the D435 and an assumed edge accuracy. With none, what the camera''s noise does to every row is isolated.'
  - id: camera_noise_free_ridge_held
    over_seeds: true
    changes: {plant.camera.edge_accuracy_px: 0.0, identification.ridge_grid: [0.1], identification.ridge_rule: held_out_repetition}
    quote: 'a camera (Intel RealSense Depth Camera D435)'
    section: 'Sec. IV-A'
    why: 'camera_noise_free moves two factors: the noise, and through the ridge rule the ridge (at the config seed from 0.1 to none). This reading removes the noise with the ridge held at 0.1 (a grid of that one value, taken whatever A''s stability), so the noise''s effect is told from the ridge''s.'
  - id: ridge_fixed
    over_seeds: true
    changes: {identification.ridge_grid: [0.1], identification.ridge_rule: held_out_repetition}
    quote: 'Regularization may need to be carried out to obtain the unique solution [24].'
    section: 'Sec. III-B 1), before eq. (18)'
    why: 'The ridge the default rule picks moves with the identification data from seed to seed (none or 0.1 mostly). This reading holds it at 0.1 at every seed (a grid of that one value, taken whatever A''s stability), so what the ridge decides in a claim is told from what the rest of the seed does.'
  - id: own_draws
    over_seeds: true
    changes: {cosine.draws: per_method, targets.draws: per_method}
    quote: 'the accuracy of the nonlinear model prediction algorithms is better than the linear model algorithm (Method 1)'
    section: 'Sec. IV-D, IV-E'
    why: 'The methods run on one manipulator. By default each seed draws the camera noise once per run family (the cosine, the targets) for every method, so a difference between Table II''s or Fig. 11''s rows is the methods'', not the noise draw''s (common random numbers); this reading gives each method''s run its own draw.'

# The plants p1's own numbers allow (common.consistency, docs/ARCHITECTURE.md "Consistency"), declared before
# any run: the nine assumptions above drawn jointly from their priors (uniform on each range, log-uniform on the
# wire's stiffness and the camera's edge accuracy, whose ranges span ten times and more), each sample at its own
# seed, the seed row run at each.
consistency:
  reason: "The paper's method calibrates, in every experiment: Fig. 8's upper one-step error, Fig. 9's predictive
    state, Table II's slack K-MPC row and Fig. 11's K-MPC maxima; with them Table II's tight Method 1 row (the
    rig's geometry with no slack). The baselines on the slack wire (Table II's NN and Method 1 rows, Fig. 11's
    Method 1 maxima), the reductions Fig. 11 derives from them, Fig. 8's lower error and Fig. 9's input are held
    out: a plant fitted to how K-MPC does is asked how the baselines do, which is what p1's claims compare."
  calibration: [fig8.error_max, fig9.predictive_state, table2.slack_kmpc.mean, table2.slack_kmpc.std,
                table2.tight_method1.mean, table2.tight_method1.std, fig11.kmpc.max_angle_error,
                fig11.kmpc.max_x_error, fig11.kmpc.max_y_error]
  held_out: [fig8.error_min, fig9.predictive_input, fig9.input_error_rate, table2.slack_method1.std,
             table2.slack_nn.mean, table2.slack_nn.std, fig11.method1.max_angle_error, fig11.method1.max_x_error,
             fig11.method1.max_y_error, fig11.reduction_angle, fig11.reduction_x, fig11.reduction_y]
  samples: 400            # at least 400 for a paper whose row takes about a second
  design_seed: 20261224   # the Latin hypercube's scramble and the samples' seeds
  closest_fraction: 0.1   # rule (b): the tenth of the samples nearest the calibration rows
  distance_cap: 2.302585  # ln 10: a calibration row ten times off (or without a value) counts no more than that
  # Sobol' indices (common.sensitivity): a Saltelli design of 64 base points over the assumptions and the seed,
  # 64 (k + 2) seed rows (k factors), scrambled from design_seed; the fewest that give the indices' intervals
  # a width of a few tenths, at the cost of about one consistency analysis
  sobol_base_samples: 64

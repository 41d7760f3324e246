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
  role: check
  reproduced: {table: tables/fig6_tight_validation.csv, row: method1, column: max_abs_angle_error_rad}
- id: fig8.error_min
  what: One-step prediction error, lower end
  source: Sec. IV-C, Fig. 8(b)
  value: -0.0221
  unit: "rad"
  role: check
  reproduced: {table: tables/fig8_fig9_kmpc.csv, row: one_step_error_min_rad, column: value}
- id: fig8.error_max
  what: One-step prediction error, upper end
  source: Sec. IV-C, Fig. 8(b)
  value: 0.0222
  unit: "rad"
  role: check
  reproduced: {table: tables/fig8_fig9_kmpc.csv, row: one_step_error_max_rad, column: value}
- id: fig9.predictive_state
  what: Predictive state at the end of the verification
  source: Sec. IV-C, Fig. 9
  value: -0.3924
  unit: "rad"
  role: check
  reproduced: {table: tables/fig8_fig9_kmpc.csv, row: verification_final_state_rad, column: value}
- id: fig9.predictive_input
  what: Predictive input at the end of the verification
  source: Sec. IV-C, Fig. 9
  value: 0.3153
  unit: "rad"
  role: check
  reproduced: {table: tables/fig8_fig9_kmpc.csv, row: verification_final_input_rad, column: value}
- id: fig9.input_error_rate
  what: Error rate of the predictive input
  source: Sec. IV-C
  value: 0.35
  unit: "%"
  role: check
  reproduced: {table: tables/fig8_fig9_kmpc.csv, row: verification_input_error_pct, column: value}
- id: table2.slack_method1.mean
  what: Mean absolute angle error, Method 1, slack
  source: Table II
  value: 0.0594
  unit: "rad"
  role: check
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
  - id: slack_ordering_over_seeds
    text: 'The slack ordering K-MPC < NN < Method 1 is robust: it holds for the default seed and for at least 9 of 10 other seeds (camera noise, NN initialisation and data division). Not a sentence of the paper: the robustness bar of this replication (issue 3) for the claim above'
    uses:
      default: {table: tables/seed_sweep_summary.csv, row: kmpc_lt_nn_lt_method1, column: default_seed_holding}
      others: {table: tables/seed_sweep_summary.csv, row: kmpc_lt_nn_lt_method1, column: other_seeds_holding}
    holds_if: "default >= 1 and others >= 9"
  - id: kmpc_slack_close_to_tight
    text: '"the accuracy of the K-MPC algorithm in the slack state of the driving wire is close to Method 1 in the tight state" (Sec. IV-D); close read as within a factor 2 (the paper has 0.0345 vs 0.0211)'
    uses:
      kmpc: {table: tables/table2_angle_error.csv, row: slack_kmpc, column: mean_abs_error_rad}
      tight: {table: tables/table2_angle_error.csv, row: tight_method1, column: mean_abs_error_rad}
    holds_if: "kmpc <= 2 * tight"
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
  - id: slack_degrades_method1
    text: '"After the driving wire is slack, the effectiveness of the constant curvature assumption will deteriorate" (Sec. I, Table II)'
    uses:
      slack: {table: tables/table2_angle_error.csv, row: slack_method1, column: mean_abs_error_rad}
      tight: {table: tables/table2_angle_error.csv, row: tight_method1, column: mean_abs_error_rad}
    holds_if: "slack > 2 * tight"

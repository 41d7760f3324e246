# Every number p3 reports, with its source; check rows are read from our result tables.
numbers:
- id: motor.rated_voltage
  what: Motor rated voltage
  source: Sec. II-E
  value: 12
  unit: V
  role: setting
- id: motor.rated_speed
  what: Motor rated speed (output shaft)
  source: Sec. II-E
  value: 260
  unit: RPM
  role: setting
- id: motor.gear_ratio
  what: Gear ratio
  source: Sec. II-E
  value: 160
  unit: "1"
  role: setting
- id: encoder.pulses_per_output_rev
  what: Rising edges per output-shaft revolution
  source: Sec. II-E
  value: 480
  unit: counts
  role: setting
- id: encoder.pulses_per_disc_rev
  what: Rising edges per encoder-disc revolution
  source: Sec. II-E
  value: 3
  unit: counts
  role: setting
- id: driver.full_duty_voltage
  what: Motor voltage at full PWM duty
  source: Sec. III-A
  value: 11.84
  unit: V
  role: setting
- id: driver.pwm_levels
  what: PWM range 0..255
  source: Sec. III-A
  value: 255
  unit: "1"
  role: setting
- id: collect.duration
  what: Step-response experiment length
  source: Sec. III-A
  value: 10
  unit: s
  role: setting
- id: collect.sample_time
  what: Sampling time
  source: Sec. III-A
  value: 0.1
  unit: s
  role: setting
- id: collect.samples
  what: Samples in X, Y, U
  source: Sec. III-A
  value: 100
  unit: "1"
  role: setting
- id: collect.step_voltage
  what: Step input voltage
  source: Sec. III-A
  value: 12
  unit: V
  role: setting
- id: mpc.u_min
  what: Input lower bound
  source: Sec. III-D
  value: 0
  unit: V
  role: setting
- id: mpc.u_max
  what: Input upper bound
  source: Sec. III-D
  value: 12
  unit: V
  role: setting
- id: mpc.x_min
  what: Output lower bound
  source: Sec. III-D
  value: 0
  unit: RPM
  role: setting
- id: mpc.x_max
  what: Output upper bound
  source: Sec. III-D
  value: 260
  unit: RPM
  role: setting
- id: mpc.reference
  what: Speed reference of the tracking runs
  source: Sec. IV, Fig. 10
  value: 50
  unit: RPM
  role: setting
- id: open_loop.koopman_1.rmse
  what: Open-loop RMSE, Koopman_1
  source: Sec. IV (text), Figs. 8-9
  value: 9.085
  unit: RPM
  role: check
  reproduced: {table: tables/open_loop_rmse.csv, row: Koopman_1, column: rmse_rpm}
- id: open_loop.koopman_2.rmse
  what: Open-loop RMSE, Koopman_2
  source: Sec. IV (text), Figs. 8-9
  value: 10.44
  unit: RPM
  role: check
  reproduced: {table: tables/open_loop_rmse.csv, row: Koopman_2, column: rmse_rpm}
- id: open_loop.koopman_3.rmse
  what: Open-loop RMSE, Koopman_3
  source: Sec. IV (text), Figs. 8-9
  value: 9.93
  unit: RPM
  role: check
  reproduced: {table: tables/open_loop_rmse.csv, row: Koopman_3, column: rmse_rpm}
- id: open_loop.tf.rmse
  what: Open-loop RMSE, TF
  source: Sec. IV (text), Figs. 8-9
  value: 9.42
  unit: RPM
  role: check
  reproduced: {table: tables/open_loop_rmse.csv, row: TF, column: rmse_rpm}
- id: table2.koopman_1.rise_time
  what: Closed-loop rise time, Koopman_1
  source: Table II
  value: 0.1303
  unit: s
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: Koopman_1, column: rise_time_s}
- id: table2.koopman_1.settling_time
  what: Closed-loop settling time (2 %), Koopman_1
  source: Table II
  value: 1.2062
  unit: s
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: Koopman_1, column: settling_time_s}
- id: table2.koopman_1.overshoot
  what: Closed-loop overshoot, Koopman_1
  source: Table II
  value: 27.29
  unit: "%"
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: Koopman_1, column: overshoot_pct}
- id: table2.koopman_1.rmse
  what: Closed-loop RMSE, Koopman_1
  source: Table II
  value: 3.88
  unit: RPM
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: Koopman_1, column: rmse_rpm}
- id: table2.koopman_2.rise_time
  what: Closed-loop rise time, Koopman_2
  source: Table II
  value: 0.1309
  unit: s
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: Koopman_2, column: rise_time_s}
- id: table2.koopman_2.settling_time
  what: Closed-loop settling time (2 %), Koopman_2
  source: Table II
  value: 1.2323
  unit: s
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: Koopman_2, column: settling_time_s}
- id: table2.koopman_2.overshoot
  what: Closed-loop overshoot, Koopman_2
  source: Table II
  value: 30.26
  unit: "%"
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: Koopman_2, column: overshoot_pct}
- id: table2.koopman_2.rmse
  what: Closed-loop RMSE, Koopman_2
  source: Table II
  value: 4.52
  unit: RPM
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: Koopman_2, column: rmse_rpm}
- id: table2.koopman_3.rise_time
  what: Closed-loop rise time, Koopman_3
  source: Table II
  value: 0.1464
  unit: s
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: Koopman_3, column: rise_time_s}
- id: table2.koopman_3.settling_time
  what: Closed-loop settling time (2 %), Koopman_3
  source: Table II
  value: 0.8068
  unit: s
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: Koopman_3, column: settling_time_s}
- id: table2.koopman_3.overshoot
  what: Closed-loop overshoot, Koopman_3
  source: Table II
  value: 15.44
  unit: "%"
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: Koopman_3, column: overshoot_pct}
- id: table2.koopman_3.rmse
  what: Closed-loop RMSE, Koopman_3
  source: Table II
  value: 4.2
  unit: RPM
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: Koopman_3, column: rmse_rpm}
- id: table2.tf.rise_time
  what: Closed-loop rise time, TF
  source: Table II
  value: 0.1366
  unit: s
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: TF, column: rise_time_s}
- id: table2.tf.settling_time
  what: Closed-loop settling time (2 %), TF
  source: Table II
  value: 0.8238
  unit: s
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: TF, column: settling_time_s}
- id: table2.tf.overshoot
  what: Closed-loop overshoot, TF
  source: Table II
  value: 15.11
  unit: "%"
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: TF, column: overshoot_pct}
- id: table2.tf.rmse
  what: Closed-loop RMSE, TF
  source: Table II
  value: 4.14
  unit: RPM
  role: check
  reproduced: {table: tables/table2_closed_loop.csv, row: TF, column: rmse_rpm}
claims:
  - id: tf_transient_better
    text: '"the transient response characteristics are better captured by the TF model" (Sec. IV)'
    uses:
      koopman_1: {table: tables/open_loop_rmse.csv, row: Koopman_1, column: transient_rmse_rpm}
      koopman_2: {table: tables/open_loop_rmse.csv, row: Koopman_2, column: transient_rmse_rpm}
      koopman_3: {table: tables/open_loop_rmse.csv, row: Koopman_3, column: transient_rmse_rpm}
      tf: {table: tables/open_loop_rmse.csv, row: TF, column: transient_rmse_rpm}
    holds_if: "tf < min(koopman_1, koopman_2, koopman_3)"
    margin: "min(koopman_1, koopman_2, koopman_3) - tf"
    resolution:
      value: 0.16
      why: "One encoder edge in a 0.1 s window is 1.25 RPM of output speed (3 edges per motor revolution, 160:1); its quantisation error, uniform over an edge, has a standard deviation of 1.25 / sqrt(12) = 0.36 RPM per sample, and an RMSE over the transient's about five samples resolves 0.36 / sqrt(5) = 0.16 RPM"
  - id: koopman_steady_better
    text: '"the steady-state response is better captured by Koopman-based models" (Sec. IV)'
    uses:
      koopman_1: {table: tables/open_loop_rmse.csv, row: Koopman_1, column: steady_rmse_rpm}
      koopman_2: {table: tables/open_loop_rmse.csv, row: Koopman_2, column: steady_rmse_rpm}
      koopman_3: {table: tables/open_loop_rmse.csv, row: Koopman_3, column: steady_rmse_rpm}
      tf: {table: tables/open_loop_rmse.csv, row: TF, column: steady_rmse_rpm}
    holds_if: "max(koopman_1, koopman_2, koopman_3) < tf"
    margin: "tf - max(koopman_1, koopman_2, koopman_3)"
    resolution:
      value: 0.037
      why: "The quantisation error of one encoder edge (1.25 RPM; standard deviation 1.25 / sqrt(12) = 0.36 RPM per sample) over the steady state's about 95 samples: 0.36 / sqrt(95) = 0.037 RPM"
  - id: tf_transient_better_identification
    text: 'The same on the identification record itself, where no run-to-run difference enters (the models driven by its own input)'
    uses:
      koopman_1: {table: tables/open_loop_identification_rmse.csv, row: Koopman_1, column: transient_rmse_rpm}
      koopman_2: {table: tables/open_loop_identification_rmse.csv, row: Koopman_2, column: transient_rmse_rpm}
      koopman_3: {table: tables/open_loop_identification_rmse.csv, row: Koopman_3, column: transient_rmse_rpm}
      tf: {table: tables/open_loop_identification_rmse.csv, row: TF, column: transient_rmse_rpm}
    holds_if: "tf < min(koopman_1, koopman_2, koopman_3)"
    margin: "min(koopman_1, koopman_2, koopman_3) - tf"
    resolution:
      value: 0.16
      why: "One encoder edge in a 0.1 s window is 1.25 RPM of output speed (3 edges per motor revolution, 160:1); its quantisation error, uniform over an edge, has a standard deviation of 1.25 / sqrt(12) = 0.36 RPM per sample, and an RMSE over the transient's about five samples resolves 0.36 / sqrt(5) = 0.16 RPM"
  - id: koopman_steady_better_identification
    text: 'The same on the identification record itself'
    uses:
      koopman_1: {table: tables/open_loop_identification_rmse.csv, row: Koopman_1, column: steady_rmse_rpm}
      koopman_2: {table: tables/open_loop_identification_rmse.csv, row: Koopman_2, column: steady_rmse_rpm}
      koopman_3: {table: tables/open_loop_identification_rmse.csv, row: Koopman_3, column: steady_rmse_rpm}
      tf: {table: tables/open_loop_identification_rmse.csv, row: TF, column: steady_rmse_rpm}
    holds_if: "max(koopman_1, koopman_2, koopman_3) < tf"
    margin: "tf - max(koopman_1, koopman_2, koopman_3)"
    resolution:
      value: 0.037
      why: "The quantisation error of one encoder edge (1.25 RPM; standard deviation 1.25 / sqrt(12) = 0.36 RPM per sample) over the steady state's about 95 samples: 0.36 / sqrt(95) = 0.037 RPM"
  - id: k12_higher_overshoot
    text: '"the Koopman_1, Koopman_2 models are having a higher overshoot" (Sec. IV, Table II)'
    uses:
      koopman_1: {table: tables/table2_closed_loop.csv, row: Koopman_1, column: overshoot_pct}
      koopman_2: {table: tables/table2_closed_loop.csv, row: Koopman_2, column: overshoot_pct}
      koopman_3: {table: tables/table2_closed_loop.csv, row: Koopman_3, column: overshoot_pct}
      tf: {table: tables/table2_closed_loop.csv, row: TF, column: overshoot_pct}
    holds_if: "min(koopman_1, koopman_2) > max(koopman_3, tf)"
    margin: "min(koopman_1, koopman_2) - max(koopman_3, tf)"
    resolution:
      value: 2.5
      why: "The overshoot is read off the highest measured sample: one encoder edge (1.25 RPM) above the 50 RPM reference is 2.5 % of overshoot, so two overshoots closer than that differ by less than one count"
  - id: k12_faster_rise
    text: '"... with a faster rise time" (Sec. IV, Table II)'
    uses:
      koopman_1: {table: tables/table2_closed_loop.csv, row: Koopman_1, column: rise_time_s}
      koopman_2: {table: tables/table2_closed_loop.csv, row: Koopman_2, column: rise_time_s}
      koopman_3: {table: tables/table2_closed_loop.csv, row: Koopman_3, column: rise_time_s}
      tf: {table: tables/table2_closed_loop.csv, row: TF, column: rise_time_s}
    holds_if: "max(koopman_1, koopman_2) < min(koopman_3, tf)"
    margin: "min(koopman_3, tf) - max(koopman_1, koopman_2)"
    resolution:
      value: 0.01
      why: "stepinfo interpolates the 10 % and 90 % crossings between samples; one encoder edge (1.25 RPM) on a rise of about 40 RPM in 0.2 s (200 RPM/s) moves a crossing by about 0.006 s, the two crossings of a rise time together by about 0.01 s"
  - id: k3_tf_similar
    text: '"the Koopman_3 and TF models have lower overshoot and approximately similar closed-loop characteristics" (Sec. IV), on the characteristics Table II compares beside the overshoot the same sentence judges: rise time, settling time and RMSE each within 25 % of each other; the margin is the least of 0.25 minus their relative differences'
    uses:
      k3_rise: {table: tables/table2_closed_loop.csv, row: Koopman_3, column: rise_time_s}
      tf_rise: {table: tables/table2_closed_loop.csv, row: TF, column: rise_time_s}
      k3_settle: {table: tables/table2_closed_loop.csv, row: Koopman_3, column: settling_time_s}
      tf_settle: {table: tables/table2_closed_loop.csv, row: TF, column: settling_time_s}
      k3_rmse: {table: tables/table2_closed_loop.csv, row: Koopman_3, column: rmse_rpm}
      tf_rmse: {table: tables/table2_closed_loop.csv, row: TF, column: rmse_rpm}
    holds_if: "abs(k3_rise - tf_rise) <= 0.25 * max(k3_rise, tf_rise) and abs(k3_settle - tf_settle) <= 0.25 * max(k3_settle, tf_settle) and abs(k3_rmse - tf_rmse) <= 0.25 * max(k3_rmse, tf_rmse)"
    tie_if: "k3_rise == tf_rise and k3_settle == tf_settle and k3_rmse == tf_rmse"
    margin: "min(0.25 - abs(k3_rise - tf_rise) / max(k3_rise, tf_rise), 0.25 - abs(k3_settle - tf_settle) / max(k3_settle, tf_settle), 0.25 - abs(k3_rmse - tf_rmse) / max(k3_rmse, tf_rmse))"
  - id: k3_tf_similar_overshoot
    text: 'The same on the overshoot alone, within 25 % of each other (a second row: a relative test that two overshoots near 0 % fail by any difference)'
    uses:
      k3: {table: tables/table2_closed_loop.csv, row: Koopman_3, column: overshoot_pct}
      tf: {table: tables/table2_closed_loop.csv, row: TF, column: overshoot_pct}
    holds_if: "abs(k3 - tf) <= 0.25 * max(k3, tf)"
    margin: "0.25 * max(k3, tf) - abs(k3 - tf)"
    resolution:
      value: 2.5
      why: "One encoder edge above the reference is 2.5 % of overshoot (k12_higher_overshoot): a margin of overshoot points below that is below one count"
  - id: koopman1_best_steady_rmse
    text: '"the steady-state results using Koopman models are better than those of the transfer function model" (Sec. V); read as Koopman_1''s closed-loop RMSE below the TF''s (Table II, where Koopman_1 has the lowest of the four)'
    uses:
      koopman_1: {table: tables/table2_closed_loop.csv, row: Koopman_1, column: rmse_rpm}
      koopman_2: {table: tables/table2_closed_loop.csv, row: Koopman_2, column: rmse_rpm}
      koopman_3: {table: tables/table2_closed_loop.csv, row: Koopman_3, column: rmse_rpm}
      tf: {table: tables/table2_closed_loop.csv, row: TF, column: rmse_rpm}
    holds_if: "koopman_1 < tf"
    margin: "tf - koopman_1"
    resolution:
      value: 0.036
      why: "The quantisation error of one encoder edge (standard deviation 1.25 / sqrt(12) = 0.36 RPM per sample) over the RMSE's 100 samples: 0.036 RPM"
# Parameters neither the paper nor a datasheet of a named part gives: the value used (it must equal the
# config's), a plausible range, and the reasoning for both ends. Not results: the robustness sweep moves them.
assumptions:
  - id: count_window
    key: plant.count_window_samples
    value: 1
    range: [1, 5]
    low_reason: "Sec. II-E delays counts(t) 'an instant of k': one delay step of the 0.1 s model, the shortest window the diagram allows"
    high_reason: "0.5 s windows are what Arduino speed-measurement examples use against quantisation at low speed; longer ones would lag the speed by more than the motor's whole step response"
  - id: lowpass_tau
    key: plant.lowpass_time_constant_s
    value: 0.1
    range: [0.0, 0.5]
    low_reason: "no filtering at all bounds a filter the text adds 'to decrease the high-frequency noise'"
    high_reason: "five samples: beyond it the filter, not the motor (tens of ms), would set every transient the paper shows"
  - id: resistance
    key: plant.resistance_ohm
    value: 16.0
    range: [10.0, 25.0]
    low_reason: "12 V micro gear motors of this class (N20, 260 RPM) stall at up to 1.2 A"
    high_reason: "and at down to 0.5 A"
  - id: inductance
    key: plant.inductance_h
    value: 0.002
    range: [0.001, 0.003]
    low_reason: "same class' datasheets: 1 mH"
    high_reason: "3 mH; either way L/R is under 0.3 ms, far below the 0.1 s sampling"
  - id: no_load_current
    key: plant.no_load_current_a
    value: 0.07
    range: [0.05, 0.1]
    low_reason: "same class' datasheets give 0.05 A no-load at 12 V"
    high_reason: "up to 0.1 A for the higher gear ratios (160:1 sits among them)"
  - id: coulomb_share
    key: plant.coulomb_share
    value: 0.5
    range: [0.2, 0.8]
    low_reason: "mostly viscous: a well run-in gearbox"
    high_reason: "mostly Coulomb: a dead zone of about 0.9 V, as small brushed gear motors show before they start"
  - id: mechanical_time_constant
    key: plant.mechanical_time_constant_s
    value: 0.03
    range: [0.01, 0.04]
    low_reason: "micro-motor datasheets: 10 ms for the bare motor"
    high_reason: "40 ms with the gearbox's reflected inertia"
  - id: supply_spread
    key: plant.supply_voltage_sd_v
    value: 0.05
    range: [0.0, 0.15]
    low_reason: "a regulated bench supply: the 11.84 V measured once (Sec. III-A) holds for every run"
    high_reason: "an unregulated 12 V adapter drifts by about 1 % between runs with mains and temperature"
  - id: friction_spread
    key: plant.friction_sd
    value: 0.1
    range: [0.0, 0.25]
    low_reason: "identical friction in every run"
    high_reason: "small gearboxes' friction changes by about a quarter between a cold and a warm run"
  - id: mpc_duration
    key: mpc.duration_s
    value: 10.0
    range: [10.0, 30.0]
    low_reason: "the length of the identification record, the only run length the paper states"
    high_reason: "a run three times as long, still a single scope screen at 0.1 s"
# Readings (docs/ARCHITECTURE.md, "Readings"): where the text leaves a step open or states it two ways,
# each alternative as the config keys it changes from the default (the config as it is), run through the
# seed row; the readings matrix (results/p3_dc_motor/readings.md) judges every claim and check row under each.
readings:
  - id: own_draws
    over_seeds: true
    changes: {mpc.draws: per_predictor}
    quote: 'Fig. 10 shows the MPC-based angular velocity tracking of 50 RPM for all the data-driven predictors.'
    section: 'Sec. IV, Fig. 10, Table II'
    why: 'The four predictors run on one motor. By default each seed draws the bench (supply, friction, encoder phase, noise) once for all four runs, so a difference between Table II''s rows is the predictors'', not the draw''s (common random numbers); this reading gives each run its own draw, as four runs on a drifting bench would have.'
  - id: stepinfo_yfinal_reference
    over_seeds: true
    changes: {stepinfo.yfinal: reference}
    quote: 'is performed considering the rise time (t_r), settling time (t_s), percentage overshoot (ϕ), and RMSE as shown in Table II.'
    section: 'Sec. IV, Table II'
    why: 'The paper names no final value for its step metrics. The default is MATLAB stepinfo(y, t)''s own, the last sample; the reference (50 RPM) is the other natural reading for a tracking run.'
  - id: rmse_with_t0
    changes: {stepinfo.rmse_from_s: 0.0}
    quote: 'is performed considering the rise time (t_r), settling time (t_s), percentage overshoot (ϕ), and RMSE as shown in Table II.'
    section: 'Sec. IV, Table II'
    why: 'The RMSE''s window is not stated. The default starts at the first controlled sample (t = Ts), since the t = 0 sample is the same 50 RPM error for every predictor; this reading includes it.'
  - id: stepinfo_settling_5pct
    changes: {stepinfo.settling_threshold: 0.05}
    quote: 'settling time (t_s)'
    section: 'Sec. IV, Table II'
    why: 'The settling band is not stated; the default is stepinfo''s SettlingTimeThreshold default, 2 %, this reading the other textbook band, 5 %.'
  - id: mpc_eq4_lifted
    over_seeds: true
    changes: {mpc.paper_controller: eq4_lifted}
    quote: 'which contains the information of the prediction model, the quadratic cost function as discussed in (4) and the constraints specified by the user.'
    section: 'Sec. III-D'
    why: 'The text ran MATLAB''s MPC block (the default: its defaults, horizon 10, two moves, rate weight, Kalman output-disturbance estimator) and says its cost is eq. (4); this reading is eq. (4) as written (N = Nc = 10, no rate term, the lifted measurement). It moves several block settings at once; the next two readings move one each.'
  - id: mpc_full_control_horizon
    over_seeds: true
    changes: {mpc.controllers.matlab_default.control_horizon: 10}
    quote: '\min_{u(k:k+N-1)} \sum_{j=k}^{k+N-1} \|x(j) - x_{ref}\|_Q^2 + \|u(j)\|_R^2'
    section: 'Sec. II-C, eq. (4)'
    why: 'Eq. (4) optimises N free inputs; the default keeps the MPC block''s ControlHorizon default of 2 moves. One block setting moved alone.'
  - id: mpc_no_rate_weight
    changes: {mpc.controllers.matlab_default.R_du: 0.0}
    quote: '\min_{u(k:k+N-1)} \sum_{j=k}^{k+N-1} \|x(j) - x_{ref}\|_Q^2 + \|u(j)\|_R^2'
    section: 'Sec. II-C, eq. (4)'
    why: 'Eq. (4) has no input-rate term; the default keeps the block''s ManipulatedVariablesRate weight (0.1). One block setting moved alone.'
  - id: mpc_block_lifted_state
    over_seeds: true
    changes: {mpc.controllers.matlab_default.estimator: lifted_measurement}
    quote: 'The obtained Koopman predictor is used as the prediction model within the MPC architecture [15].'
    section: 'Sec. II-C'
    why: 'Koopman MPC (ref. [15]) starts each solve from the lifted measurement, with the last prediction error as the output offset; the default keeps the MPC block''s own state estimator (an output-disturbance Kalman filter), which a Simulink MPC block given the predictor as its plant model uses unless told otherwise. One block setting moved alone.'
  - id: trig_lift_rad_per_s
    changes: {predictors.Koopman_2: [{kind: trigonometric, frequency: 0.10471976}]}
    quote: '$[x, \sin x, \cos x]^T$'
    section: 'Table I'
    why: 'sin x and cos x of a speed could take x in rad/s (2 pi / 60 per RPM); the default takes x in RPM, the unit Sec. III-A records ("angular velocity (RPM) is collected as output") and Table I writes.'
  - id: transient_band_5pct
    over_seeds: true
    changes: {validation.settling_threshold: 0.05}
    quote: 'It can be inferred that the transient response characteristics are better captured by the TF model, while the steady-state response is better captured by Koopman-based models.'
    section: 'Sec. IV'
    why: 'Where the transient ends is not stated. The default ends it at the validation response''s 2 % settling time, this reading at its 5 % settling time; both are the repository''s.'
  - id: pwm_16_bit
    over_seeds: true
    changes: {plant.pwm_levels: 65535, collect.pwm_duty: 65535}
    quote: 'It receives values from 0-255, being an 8-bit converter, by which the duty cycle can be varied from 0-100%.'
    section: 'Sec. III-A'
    why: 'A diagnostic, not a reading of words: the text gives the 8-bit PWM. With a 16-bit one (the full-duty step still at full duty) the driver''s 0.046 V step shrinks 257-fold, so whether the PWM''s step is what makes the closed loop dither around the reference is isolated.'

# The plants p3's own numbers allow (common.consistency, docs/ARCHITECTURE.md "Consistency"), declared before
# any run: the ten assumptions above drawn jointly from their priors (uniform on each range; the count window's
# integers equally likely), each sample at its own seed, the seed row run at each; half of Table II's and the
# open-loop rows calibrate, the other half and every claim are judged on the samples that meet them.
consistency:
  reason: "One model of each group p3 compares calibrates, with every kind of metric it reports: Koopman_1 (the
    plain lift, the Koopman group) and TF (the transfer function), each with its open-loop RMSE and Table II's
    rise, settling, overshoot and RMSE. Koopman_2 and Koopman_3 are held out with the same five metrics each: a
    plant fitted to the first lift and the TF is asked whether it also gives the two lifts it has not seen."
  calibration: [open_loop.koopman_1.rmse, table2.koopman_1.rise_time, table2.koopman_1.settling_time,
                table2.koopman_1.overshoot, table2.koopman_1.rmse, open_loop.tf.rmse, table2.tf.rise_time,
                table2.tf.settling_time, table2.tf.overshoot, table2.tf.rmse]
  held_out: [open_loop.koopman_2.rmse, table2.koopman_2.rise_time, table2.koopman_2.settling_time,
             table2.koopman_2.overshoot, table2.koopman_2.rmse, open_loop.koopman_3.rmse, table2.koopman_3.rise_time,
             table2.koopman_3.settling_time, table2.koopman_3.overshoot, table2.koopman_3.rmse]
  samples: 400            # at least 400 for a paper whose row takes under a second
  design_seed: 20261224   # the Latin hypercube's scramble and the samples' seeds
  closest_fraction: 0.1   # rule (b): the tenth of the samples nearest the calibration rows
  distance_cap: 2.302585  # ln 10: a calibration row ten times off (or without a value) counts no more than that
  # Sobol' indices (common.sensitivity): a Saltelli design of 64 base points over the assumptions and the seed,
  # 64 (k + 2) seed rows (k factors), scrambled from design_seed; the fewest that give the indices' intervals
  # a width of a few tenths, at the cost of about one consistency analysis
  sobol_base_samples: 64
  # The plain design has no plant of the band rule (0 of 400): a sequential search (common.consistency_search)
  # perturbs the 40 nearest points found so far, 200 new points a generation, at most three generations,
  # stopping at the first generation with a band plant; it says whether one exists, not how often claims hold
  search: {generations: 3, per_generation: 200, elites: 40}

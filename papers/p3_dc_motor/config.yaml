# Paper 3: Koopman models and MPC for an encoder DC motor. Units are in the key names.
# Change one value and `snakemake p3_all` reruns only what depends on it.
seed: 3  # every random draw comes from this: per run, the encoder's phase, the supply voltage, the friction

plant:
  sample_time_s: 0.1           # p3 Sec. III-A
  count_window_samples: 1      # k of Sec. II-E in samples: "delaying counts(t) an instant of 'k'" reads as one
                               # delay step (assumption, range 1..5 in published.yaml)
  lowpass_time_constant_s: 0.1 # Sec. II-E names a low-pass filter, no constant: first order, one sample
                               # (assumption, range 0..0.5 s)
  rated_voltage_v: 12.0        # p3 Sec. II-E: "rated at 12 V, 260 RPM"
  rated_speed_rpm: 260.0       # Sec. II-E rating (output shaft, no load)
  gear_ratio: 160.0            # p3 Sec. II-E
  pulses_per_motor_rev: 3      # p3 Sec. II-E: 3 rising edges per encoder-disc revolution
  full_duty_voltage_v: 11.84   # p3 Sec. III-A: multimeter at full duty
  pwm_levels: 255              # p3 Sec. III-A: 8-bit PWM, 0..255
  resistance_ohm: 16.0         # 12 V micro gear motors (N20 class) stall near 0.75 A: R = 12 / 0.75
  inductance_h: 0.002          # same class, 1..3 mH; L/R = 0.13 ms, far below the 0.1 s sampling
  no_load_current_a: 0.07      # same class' datasheets: 0.05..0.1 A no-load at 12 V
  coulomb_share: 0.5           # no-load friction split evenly into Coulomb and viscous (no source: assumed)
  mechanical_time_constant_s: 0.03  # micro-motor datasheets: 10..40 ms; sets J
  substep_s: 0.001             # integration sub-step (exact for the linear part)
  supply_voltage_sd_v: 0.05    # run-to-run spread of the voltage at full duty around 11.84 V (assumption)
  friction_sd: 0.1             # run-to-run relative spread of the friction torques (assumption)

collect:                       # Sec. III-A: 10 s step at full duty, 100 samples
  duration_s: 10.0
  pwm_duty: 255

predictors:                    # Table I: the lifted function is [x, *terms]; x in RPM as in the paper
  Koopman_1: []
  Koopman_2: [{kind: trigonometric, frequency: 1.0}]
  Koopman_3: [{kind: monomial, powers: [2, 3]}]

validation:                    # Sec. III-C / IV, Figs. 8-9: "the same input voltage is applied to all the models
                               # along with the DC motor": a second full-duty step run of the motor (its own
                               # draw of phase, supply and friction); the models run open loop on its input
  settling_threshold: 0.02     # the transient ends where the motor's response settles (stepinfo's 2 %)
  spread_study:                # ablation: the open-loop RMSE at other spreads [supply sd V, friction sd]
    settings:
      no spread: [0.0, 0.0]
      configured spread: [0.05, 0.1]
      top of both ranges: [0.15, 0.25]
    seeds: [7, 11]             # besides the config's seed

mpc:                           # Sec. III-D: the same MPC for all four predictors
  reference_rpm: 50.0
  duration_s: 10.0             # not stated: as long as the identification record (assumption)
  u_min_v: 0.0                 # Sec. III-D
  u_max_v: 12.0                # Sec. III-D
  x_min_rpm: 0.0               # Sec. III-D
  x_max_rpm: 260.0             # Sec. III-D
  solver_eps: 1.0e-6           # OSQP abs. and rel. tolerance; polishing then gives the exact active-set solution
  paper_controller: matlab_default  # the reading Table II and the comparison use; the others are ablations
  draws: shared                # one bench draw (supply, friction, encoder phase) per seed for every MPC run (the
                               # four predictors, both controllers), the paper's one motor; per_predictor: each
                               # run its own (a reading)
  controllers:
    matlab_default:            # the "MPC controller block" with mpc()'s documented defaults where the text is
                               # silent. MATLAB squares its weights: cost Q e^2 + R_u u^2 + R_du du^2
      moves: increments        # MATLAB's decision variables are the input moves du
      horizon: 10              # PredictionHorizon default
      control_horizon: 2       # ControlHorizon default: two moves, then the input is held
      Q: 1.0                   # Weights.OutputVariables default 1
      R_u: 0.0                 # Weights.ManipulatedVariables default 0 (eq. 4's R with MATLAB's value)
      R_du: 0.01               # Weights.ManipulatedVariablesRate default 0.1, squared
      soft_quadratic: 1.0e+5   # Weights.ECR default: the output bounds are soft, slack cost 1e5 eps^2
      soft_linear: 0.0
      estimator: kalman        # default estimator: output-disturbance integrator, unit-variance noises
    eq4_lifted:                # eq. (4) as written (||u||_R, no rate term), the lift of the measured speed as
                               # the state (Korda-Mezic KMPC) and the last one-step error as the offset
      moves: inputs            # the inputs themselves, as eq. (4) writes them
      horizon: 10              # 1 s, past the motor's open-loop settling (about 0.5 s)
      control_horizon: 10
      Q: 1.0                   # per RPM^2
      R_u: 0.1                 # per V^2: biases the steady state by R / (Q K^2) ~ 2e-4 (0.01 RPM at 50 RPM)
      R_du: 0.0
      soft_quadratic: 1.0e+4   # weight of the output-bound slack (quadratic and linear)
      soft_linear: 1.0e+4
      estimator: lifted_measurement

stepinfo:                      # Table II as MATLAB stepinfo(y, t) computes it by default
  settling_threshold: 0.02     # SettlingTimeThreshold default
  yfinal: last                 # 'last' (the last sample, stepinfo's default: the paper names no final value)
                               # or 'reference' (50 RPM, the ablation)
  rmse_from_s: 0.1             # Table II's RMSE over the closed-loop response from the first sample the
                               # controller acted on (t = Ts); the ablation includes t = 0

# Paper 3: Koopman models and MPC for an encoder DC motor. Units are in the key names.
# Change one value and `snakemake p3_all` reruns only what depends on it.
seed: 3  # every random draw (the encoder's angular phase at the start of each run) comes from this

plant:
  sample_time_s: 0.1           # p3 Sec. III-A
  count_window_samples: 1      # k of Sec. II-E, in samples: counts(t) - counts(t - k); not stated, one sample
  lowpass_time_constant_s: 0.1 # Sec. II-E names a low-pass filter, no constant: first order, one sample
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

collect:                       # Sec. III-A: 10 s step at full duty, 100 samples
  duration_s: 10.0
  pwm_duty: 255

predictors:                    # Table I: the lifted function is [x, *terms]; x in RPM as in the paper
  Koopman_1: []
  Koopman_2: [{kind: trigonometric, frequency: 1.0}]
  Koopman_3: [{kind: monomial, powers: [2, 3]}]

validation:                    # Sec. IV, Figs. 8-9: the same step input applied to every model
  transient_end_s: 1.0         # "transient response" window for the claim on the TF model
  steady_start_s: 5.0          # "steady-state response" window for the claim on the Koopman models

mpc:                           # Sec. III-D: the same MPC for all four predictors
  reference_rpm: 50.0
  duration_s: 10.0             # not stated: as long as the identification record
  horizon: 10                  # not stated: 1 s, past the open-loop settling of the motor (about 0.5 s)
  Q: 1.0                       # eq. 4, per RPM^2 of tracking error
  R: 0.1                       # eq. 4, per V^2 of input; small enough that the offset it causes is < 0.01 RPM
  u_min_v: 0.0                 # Sec. III-D
  u_max_v: 12.0                # Sec. III-D
  x_min_rpm: 0.0               # Sec. III-D (soft: one slack, see common/mpc.py)
  x_max_rpm: 260.0             # Sec. III-D
  soft_penalty: 10000.0        # weight of the output-bound slack (linear and quadratic)
  offset_free: true            # output-disturbance estimate, as MATLAB's MPC block adds by default
  solver_eps: 1.0e-6           # OSQP abs. and rel. tolerance; polishing then gives the exact active-set solution

stepinfo:                      # Table II as MATLAB stepinfo defines it
  settling_threshold: 0.02
  yfinal: reference            # 'reference' (50 RPM) or 'last' (the last sample, MATLAB's default)

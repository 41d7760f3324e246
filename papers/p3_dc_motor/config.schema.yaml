$schema: "https://json-schema.org/draft/2020-12/schema"
title: p3_dc_motor config
type: object
additionalProperties: false
required: [seed, plant, collect, predictors, validation, mpc, stepinfo]
$defs:
  pos: {type: number, exclusiveMinimum: 0}
  nonneg: {type: number, minimum: 0}
  lift_term:
    type: object
    required: [kind]
    properties:
      kind: {enum: [monomial, trigonometric, legendre]}
      powers: {type: array, items: {type: integer, minimum: 2}, minItems: 1}
      frequency: {type: number}
      order: {type: integer, minimum: 1}
    additionalProperties: false
  controller:
    type: object
    additionalProperties: false
    required: [moves, horizon, control_horizon, Q, R_u, R_du, soft_quadratic, soft_linear, estimator]
    properties:
      moves: {enum: [inputs, increments]}
      horizon: {type: integer, minimum: 1, maximum: 200}
      control_horizon: {type: integer, minimum: 1, maximum: 200}
      Q: {$ref: "#/$defs/pos"}
      R_u: {$ref: "#/$defs/nonneg"}
      R_du: {$ref: "#/$defs/nonneg"}
      soft_quadratic: {$ref: "#/$defs/pos"}
      soft_linear: {$ref: "#/$defs/nonneg"}
      estimator: {enum: [kalman, lifted_measurement]}
properties:
  seed: {type: integer, minimum: 0, maximum: 4294967295}  # numpy seeds: [0, 2^32)
  plant:
    type: object
    additionalProperties: false
    required: [sample_time_s, count_window_samples, lowpass_time_constant_s, supply_voltage_sd_v, friction_sd]
    properties:
      sample_time_s: {type: number, minimum: 0.001}  # a 100th of the paper's 0.1 s: more samples per run
      count_window_samples: {type: integer, minimum: 1, maximum: 100}  # a window of 10 s at 0.1 s
      lowpass_time_constant_s: {$ref: "#/$defs/nonneg"}
      rated_voltage_v: {$ref: "#/$defs/pos"}
      rated_speed_rpm: {$ref: "#/$defs/pos"}
      gear_ratio: {$ref: "#/$defs/pos"}
      pulses_per_motor_rev: {type: integer, minimum: 1, maximum: 100000}  # an encoder's pulses; bounds no work
      full_duty_voltage_v: {$ref: "#/$defs/pos"}
      pwm_levels: {type: integer, minimum: 1, maximum: 65535}  # a PWM's resolution; bounds no work
      resistance_ohm: {$ref: "#/$defs/pos"}
      inductance_h: {$ref: "#/$defs/pos"}
      no_load_current_a: {$ref: "#/$defs/nonneg"}
      coulomb_share: {type: number, minimum: 0, maximum: 1}
      mechanical_time_constant_s: {$ref: "#/$defs/pos"}
      substep_s: {type: number, minimum: 1.0e-5}  # a 100th of the default 1 ms: more sub-steps per sample
      supply_voltage_sd_v: {$ref: "#/$defs/nonneg"}
      friction_sd: {type: number, minimum: 0, maximum: 0.5}
  collect:
    type: object
    additionalProperties: false
    required: [duration_s, pwm_duty]
    properties:
      duration_s: {type: number, exclusiveMinimum: 0, maximum: 100}  # 10 x the paper's 10 s record
      pwm_duty: {type: integer, minimum: 1, maximum: 65535}  # up to plant.pwm_levels
  predictors:
    type: object
    additionalProperties: false
    required: [Koopman_1, Koopman_2, Koopman_3]
    properties:
      Koopman_1: {type: array, items: {$ref: "#/$defs/lift_term"}}
      Koopman_2: {type: array, items: {$ref: "#/$defs/lift_term"}}
      Koopman_3: {type: array, items: {$ref: "#/$defs/lift_term"}}
  validation:
    type: object
    additionalProperties: false
    required: [settling_threshold, spread_study]
    properties:
      settling_threshold: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      spread_study:
        type: object
        additionalProperties: false
        required: [settings, seeds]
        properties:
          settings:
            type: object
            additionalProperties: {type: array, items: {$ref: "#/$defs/nonneg"}, minItems: 2, maxItems: 2}
          seeds: {type: array, items: {type: integer, minimum: 0, maximum: 4294967295}}
  mpc:
    type: object
    additionalProperties: false
    required: [reference_rpm, duration_s, u_min_v, u_max_v, x_min_rpm, x_max_rpm, solver_eps,
               paper_controller, draws, controllers]
    properties:
      reference_rpm: {type: number, exclusiveMinimum: 0, maximum: 260}
      duration_s: {type: number, exclusiveMinimum: 0, maximum: 100}  # 10 x the paper's 10 s record
      u_min_v: {type: number, minimum: 0}
      u_max_v: {type: number, exclusiveMinimum: 0}
      x_min_rpm: {type: number}
      x_max_rpm: {type: number}
      solver_eps: {type: number, exclusiveMinimum: 0, maximum: 0.01}
      paper_controller: {enum: [matlab_default, eq4_lifted]}
      draws: {enum: [shared, per_predictor]}
      controllers:
        type: object
        additionalProperties: false
        required: [matlab_default, eq4_lifted]
        properties:
          matlab_default: {$ref: "#/$defs/controller"}
          eq4_lifted: {$ref: "#/$defs/controller"}
  stepinfo:
    type: object
    additionalProperties: false
    required: [settling_threshold, yfinal, rmse_from_s]
    properties:
      settling_threshold: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      yfinal: {enum: [reference, last]}
      rmse_from_s: {$ref: "#/$defs/nonneg"}

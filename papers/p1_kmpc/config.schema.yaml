$schema: "https://json-schema.org/draft/2020-12/schema"
title: p1_kmpc config
type: object
additionalProperties: false
required: [seed, plant, method1, identification, validation_tight, nn, mpc, verification, cosine, targets, selective,
  excitation_ablation]
$defs:
  pos: {type: number, exclusiveMinimum: 0}
  nonneg: {type: number, minimum: 0}
  wire_state:
    type: object
    additionalProperties: false
    oneOf: [{required: [slack_mm]}, {required: [slack_from_pair]}]
    properties:
      slack_mm: {type: number, minimum: 0}
      slack_from_pair:
        type: object
        additionalProperties: false
        required: [motor_angle_rad, deformation_rad]
        properties:
          motor_angle_rad: {type: number}
          deformation_rad: {type: number}
properties:
  seed: {type: integer, minimum: 0, maximum: 4294967295}  # numpy seeds: [0, 2^32)
  plant:
    type: object
    additionalProperties: false
    required: [length_mm, wire_offset_mm, reel_radius_mm, wire_stiffness_n_per_mm, bending_stiffness_nmm_per_rad,
               friction_torque_nmm, bend_limit_rad, camera, wire_states]
    properties:
      length_mm: {$ref: "#/$defs/pos"}
      wire_offset_mm: {$ref: "#/$defs/pos"}
      reel_radius_mm: {$ref: "#/$defs/pos"}
      wire_stiffness_n_per_mm: {$ref: "#/$defs/pos"}
      bending_stiffness_nmm_per_rad: {$ref: "#/$defs/pos"}
      friction_torque_nmm: {$ref: "#/$defs/nonneg"}
      bend_limit_rad: {type: number, exclusiveMinimum: 0, maximum: 1.6}
      camera:
        type: object
        additionalProperties: false
        required: [image_width_px, horizontal_fov_deg, working_distance_mm, edge_accuracy_px]
        properties:
          image_width_px: {type: integer, minimum: 1, maximum: 20000}  # a camera's pixels; bounds no work
          horizontal_fov_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 180}
          working_distance_mm: {$ref: "#/$defs/pos"}
          edge_accuracy_px: {$ref: "#/$defs/nonneg"}
      wire_states:
        type: object
        additionalProperties: false
        required: [tight, slack]
        properties:
          tight: {$ref: "#/$defs/wire_state"}
          slack: {$ref: "#/$defs/wire_state"}
  method1:
    type: object
    additionalProperties: false
    required: [wire_offset_mm, reel_radius_mm]
    properties:
      wire_offset_mm: {$ref: "#/$defs/pos"}
      reel_radius_mm: {$ref: "#/$defs/pos"}
  identification:
    type: object
    additionalProperties: false
    required: [pulses_per_rad, repetitions, legendre_order, lift_normalisation, ridge_rule, ridge_grid]
    properties:
      pulses_per_rad: {$ref: "#/$defs/pos"}
      repetitions: {type: integer, minimum: 1, maximum: 100}  # about 10 x the paper's 9 sweeps
      legendre_order: {type: integer, minimum: 1, maximum: 60}
      lift_normalisation: {enum: [max_abs, min_max]}
      ridge_rule: {enum: [held_out_repetition, smallest_stable]}
      ridge_grid: {type: array, items: {$ref: "#/$defs/nonneg"}, minItems: 1}
  validation_tight:
    type: object
    additionalProperties: false
    required: [motor_min_rad, motor_max_rad, motor_step_rad]
    properties:
      motor_min_rad: {type: number}
      motor_max_rad: {type: number}
      motor_step_rad: {$ref: "#/$defs/pos"}
  nn:
    type: object
    additionalProperties: false
    required: [hidden, max_epochs, val_fraction, test_fraction]
    properties:
      hidden: {type: integer, minimum: 1, maximum: 200}  # 20 x the paper's 10 neurons
      max_epochs: {type: integer, minimum: 1, maximum: 100000}  # 100 x trainlm's 1000
      val_fraction: {type: number, minimum: 0, maximum: 0.5}
      test_fraction: {type: number, minimum: 0, maximum: 0.5}
  mpc:
    type: object
    additionalProperties: false
    required: [Q, R, horizon, u_max_rad, solver_eps, command]
    properties:
      Q: {$ref: "#/$defs/pos"}
      R: {$ref: "#/$defs/nonneg"}
      horizon: {type: integer, minimum: 1, maximum: 200}
      u_max_rad: {$ref: "#/$defs/pos"}
      solver_eps: {type: number, exclusiveMinimum: 0, maximum: 0.01}
      command: {enum: [receding_inverse, first_input]}
  verification:
    type: object
    additionalProperties: false
    required: [initial_rad, target_rad, receding_steps, relift]
    properties:
      initial_rad: {type: number, minimum: -0.5236, maximum: 0.5236}
      target_rad: {type: number, minimum: -0.5236, maximum: 0.5236}
      receding_steps: {type: integer, minimum: 1, maximum: 200}  # 10 x the paper's horizon of 20
      relift: {type: boolean}
  cosine:
    type: object
    additionalProperties: false
    required: [amplitude_deg, steps, draws]
    properties:
      amplitude_deg: {type: number, exclusiveMinimum: 0, maximum: 30}
      steps: {type: integer, minimum: 2, maximum: 720}  # 10 x the cosine's 72 commands
      draws: {enum: [shared, per_method]}
  targets:
    type: object
    additionalProperties: false
    required: [count, max_abs_angle_rad, draws]
    properties:
      count: {type: integer, minimum: 1, maximum: 210}  # 10 x Fig. 11's 21 targets
      max_abs_angle_rad: {type: number, exclusiveMinimum: 0, maximum: 0.5236}
      draws: {enum: [shared, per_method]}
  selective:
    type: object
    additionalProperties: false
    required: [slack_tolerance]
    properties:
      slack_tolerance: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  excitation_ablation:
    type: object
    additionalProperties: false
    required: [random_steps]
    properties:
      random_steps: {type: integer, minimum: 30, maximum: 4000}  # 10 x the ablation's 400

$schema: "https://json-schema.org/draft/2020-12/schema"
title: p4_bcm_hybrid config
type: object
additionalProperties: false
required: [seed, plant, data, networks, controller, paths, table2_cited]
$defs:
  pos: {type: number, exclusiveMinimum: 0}
  nonneg: {type: number, minimum: 0}
properties:
  table2_cited:
    type: array
    items:
      type: object
      additionalProperties: false
      required: [work, robot, model, fk_mm, ik_mm]
      properties:
        work: {type: string}
        robot: {type: string}
        model: {type: string}
        fk_mm: {type: any_number}  # .nan: the cited work reports no FK error
        ik_mm: {type: any_number}  # .nan: the cited work reports no IK error
  seed: {type: integer, minimum: 0, maximum: 4294967295}  # numpy seeds: [0, 2^32)
  plant:
    type: object
    additionalProperties: false
    required: [sample_time_s, total_length_mm, bellow_offset_mm, free_length_mm, extension_mm_per_bar,
               play_thresholds_bar, play_weights, pressure_tau_s, max_pressure_bar, sag_rad_per_m,
               length_noise_mm, marker_radius_mm, marker_error_mm, base_bandwidth_hz, sway_frequency_hz,
               sway_damping]
    properties:
      sample_time_s: {$ref: "#/$defs/pos"}
      total_length_mm: {$ref: "#/$defs/pos"}
      bellow_offset_mm: {$ref: "#/$defs/pos"}
      free_length_mm: {$ref: "#/$defs/pos"}
      extension_mm_per_bar: {$ref: "#/$defs/pos"}
      play_thresholds_bar: {type: array, items: {$ref: "#/$defs/pos"}, minItems: 1}
      play_weights: {type: array, items: {$ref: "#/$defs/nonneg"}, minItems: 1}
      pressure_tau_s: {$ref: "#/$defs/pos"}
      max_pressure_bar: {$ref: "#/$defs/pos"}
      sag_rad_per_m: {$ref: "#/$defs/nonneg"}
      length_noise_mm: {$ref: "#/$defs/nonneg"}
      marker_radius_mm: {$ref: "#/$defs/pos"}
      marker_error_mm: {$ref: "#/$defs/nonneg"}
      base_bandwidth_hz: {$ref: "#/$defs/pos"}
      sway_frequency_hz: {$ref: "#/$defs/pos"}
      sway_damping: {$ref: "#/$defs/pos"}
  data:
    type: object
    additionalProperties: false
    required: [levels_bar, settle_samples, validation_fraction, validation_samples, ik_check_samples,
               cluster_sets_bar, cluster_repeats]
    properties:
      levels_bar: {type: array, items: {type: number, minimum: 0, maximum: 2}, minItems: 2}
      settle_samples: {type: integer, minimum: 1, maximum: 600}  # 10 x the default's 60 (3 s)
      validation_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.5}
      validation_samples: {type: integer, minimum: 10, maximum: 6000}  # 10 x the default's 600
      ik_check_samples: {type: integer, minimum: 10, maximum: 2000}  # 10 x the default's 200
      cluster_sets_bar:
        type: array
        items: {type: array, items: {type: number, minimum: 0, maximum: 2}, minItems: 6, maxItems: 6}
      cluster_repeats: {type: integer, minimum: 1, maximum: 100}  # 10 x Fig. 4's 10
  networks:
    type: object
    additionalProperties: false
    required: [training_poses, posture_selection, hidden_min, hidden_max, hidden_step, sl_lambda, sl_output_change, sl_iterations,
               sl_keep, mlp_learning_rate, mlp_momentum, mlp_epochs, mlp_budget_epochs, init_draws, lm_hidden,
               lm_epochs]
    properties:
      training_poses: {enum: [rigid_bodies, pcc_of_lengths]}
      posture_selection: {enum: [network, nearest_network, nearest_previous]}
      hidden_min: {type: integer, minimum: 1, maximum: 128}  # within hidden_max's bound
      hidden_max: {type: integer, minimum: 1, maximum: 128}  # 4 x Table 1's grid up to 32
      hidden_step: {type: integer, minimum: 1, maximum: 128}  # the grid's count is bounded by hidden_max
      sl_lambda: {$ref: "#/$defs/nonneg"}
      sl_output_change: {type: boolean}
      sl_iterations: {type: integer, minimum: 1, maximum: 400}  # 10 x the default's 40 rounds
      mlp_learning_rate: {$ref: "#/$defs/pos"}
      mlp_momentum: {type: number, minimum: 0, exclusiveMaximum: 1}
      sl_keep: {enum: [best_validation, last]}
      mlp_epochs: {type: integer, minimum: 1, maximum: 10000}  # 10 x the default's 1000
      init_draws: {enum: [shared, own]}
      mlp_budget_epochs: {type: integer, minimum: 1, maximum: 300000}  # 10 x the ablation's 30000
      lm_hidden: {type: integer, minimum: 1, maximum: 200}  # 10 x the default's 20
      lm_epochs: {type: integer, minimum: 1, maximum: 2000}  # 10 x the default's 200
  controller:
    type: object
    additionalProperties: false
    required: [eta, w_p, w_i, block_diagonal_jacobian, gain_rule, integral, anti_windup, saturation, p0_selection, pressure_estimate, k0]
    properties:
      gain_rule: {enum: [accumulating, reset]}
      integral: {enum: [run_long, per_update_step]}
      anti_windup: {type: boolean}
      saturation: {enum: [eq11, per_channel]}
      p0_selection: {enum: [least_variation, least_norm, network]}
      pressure_estimate: {enum: [running, restart]}
      eta: {$ref: "#/$defs/pos"}
      w_p: {$ref: "#/$defs/nonneg"}
      w_i: {$ref: "#/$defs/nonneg"}
      block_diagonal_jacobian: {type: boolean}
      k0: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  paths:
    type: object
    additionalProperties: false
    required: [preposition_steps, workspace, circle, double_circle, lissajous]
    properties:
      preposition_steps: {type: integer, minimum: 0, maximum: 20}  # 10 x the default's 2 update steps
      circle:
        type: object
        additionalProperties: false
        required: [radius_mm, z_mm, step_deg]
        properties: {radius_mm: {$ref: "#/$defs/pos"}, z_mm: {type: number}, step_deg: {$ref: "#/$defs/pos"}}
      workspace:
        type: object
        additionalProperties: false
        required: [band_mm, sector_deg]
        properties: {band_mm: {$ref: "#/$defs/pos"}, sector_deg: {$ref: "#/$defs/pos"}}
      double_circle:
        type: object
        additionalProperties: false
        required: [diameter1_mm, diameter2_mm, step_deg, height, fixed_z_mm, second_inset_mm]
        properties:
          diameter1_mm: {$ref: "#/$defs/pos"}
          diameter2_mm: {$ref: "#/$defs/pos"}
          height: {enum: [first_circle_inside, fixed]}
          fixed_z_mm: {type: number}
          second_inset_mm: {type: number, minimum: 0, maximum: 100}  # inside the reach; the circles are 46 + 25.5 mm
          step_deg: {$ref: "#/$defs/pos"}
      lissajous:
        type: object
        additionalProperties: false
        required: [points, A1, B1, A2, B2, a, b, delta, height, fixed_z_mm]
        properties:
          points: {type: integer, minimum: 2, maximum: 1930}  # 10 x the Lissajous' 193
          A1: {type: number}
          B1: {type: number}
          A2: {type: number}
          B2: {type: number}
          a: {type: number}
          b: {type: number}
          delta: {type: number}
          height: {enum: [most_clearance, fixed]}
          fixed_z_mm: {type: number}

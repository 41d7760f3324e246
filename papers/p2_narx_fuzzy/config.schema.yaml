$schema: "https://json-schema.org/draft/2020-12/schema"
title: p2_narx_fuzzy config
type: object
additionalProperties: false
required: [seed, plant, excitation, narx, control]
$defs:
  pos: {type: number, exclusiveMinimum: 0}
  nonneg: {type: number, minimum: 0}
  point: {type: array, items: {type: number}, minItems: 3, maxItems: 3}
properties:
  seed: {type: integer, minimum: 0, maximum: 4294967295}  # numpy seeds: [0, 2^32)
  plant:
    type: object
    additionalProperties: false
    required: [sample_time_s, section_length_mm, backbone_diameter_mm, youngs_modulus_gpa, tendon_radius_mm,
               tendon_stiffness_n_per_mm, pretension_mm, spool_radius_mm, linear_mass_g_per_mm, mode_frequency_hz,
               mode_damping, servo_speed_deg_s, servo_resolution_deg, servo_margin_units, camera_noise_mm,
               base_x_mm, base_y_mm, base_z_mm]
    properties:
      sample_time_s: {$ref: "#/$defs/pos"}
      section_length_mm: {$ref: "#/$defs/pos"}
      backbone_diameter_mm: {$ref: "#/$defs/pos"}
      youngs_modulus_gpa: {$ref: "#/$defs/pos"}
      tendon_radius_mm: {$ref: "#/$defs/pos"}
      tendon_stiffness_n_per_mm: {$ref: "#/$defs/pos"}
      pretension_mm: {$ref: "#/$defs/nonneg"}
      spool_radius_mm: {$ref: "#/$defs/pos"}
      linear_mass_g_per_mm: {$ref: "#/$defs/nonneg"}
      mode_frequency_hz: {$ref: "#/$defs/pos"}
      mode_damping: {type: number, exclusiveMinimum: 0, maximum: 1}
      servo_speed_deg_s: {$ref: "#/$defs/pos"}
      servo_resolution_deg: {$ref: "#/$defs/pos"}
      servo_margin_units: {type: integer, minimum: 0, maximum: 1023}  # the AX-12's range; bounds no work
      camera_noise_mm: {$ref: "#/$defs/nonneg"}
      base_x_mm: {type: number}
      base_y_mm: {type: number}
      base_z_mm: {type: number}
  excitation:
    type: object
    additionalProperties: false
    required: [samples, sines_per_servo, min_frequency_hz, max_frequency_hz, centre_deg, amplitude_deg]
    properties:
      samples: {type: integer, minimum: 10, maximum: 28000}  # 10 x the paper's 2800
      sines_per_servo: {type: integer, minimum: 1, maximum: 64}  # 16 x the default's 4
      min_frequency_hz: {$ref: "#/$defs/pos"}
      max_frequency_hz: {$ref: "#/$defs/pos"}
      centre_deg: {type: number, minimum: 0, maximum: 300}
      amplitude_deg: {type: number, minimum: 0, maximum: 150}
  narx:
    type: object
    additionalProperties: false
    required: [delays, current_input, hidden, network, division, max_epochs, val_fraction, test_fraction]
    properties:
      delays: {const: 2}
      current_input: {type: boolean}
      hidden: {type: integer, minimum: 1, maximum: 100}  # 10 x Table II's 10
      network: {enum: [cascade, feedforward]}
      division: {enum: [separate_record, random]}
      max_epochs: {type: integer, minimum: 1, maximum: 10000}  # 10 x trainlm's 1000
      val_fraction: {type: number, minimum: 0, maximum: 0.5}
      test_fraction: {type: number, minimum: 0, maximum: 0.5}
  control:
    type: object
    additionalProperties: false
    required: [iterations, near_target_mm, far_target_mm, far_placement, far_margin_deg, far_approach_fractions, servo_min_deg, servo_max_deg,
               fixed_alpha, settle_band_mm, scheduler, jacobian_damping, integral, terms, anti_windup, integral_scale, ultimate_cycle,
               ultimate_gain, relay_amplitude_mm, relay_hysteresis_mm, relay_samples, sine_samples]
    properties:
      iterations: {type: integer, minimum: 1, maximum: 3000}  # 15 x Fig. 14's 200
      near_target_mm: {$ref: "#/$defs/point"}
      far_target_mm: {$ref: "#/$defs/point"}
      far_placement: {enum: [reachable, as_published]}
      far_margin_deg: {type: number, minimum: 0, maximum: 50}
      far_approach_fractions: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 1.5}}
      servo_min_deg: {type: number, minimum: 0, maximum: 300}
      servo_max_deg: {type: number, minimum: 0, maximum: 300}
      fixed_alpha: {type: number, minimum: 2, maximum: 5}
      settle_band_mm: {$ref: "#/$defs/pos"}
      scheduler: {enum: [mamdani, zti, singleton]}
      jacobian_damping: {$ref: "#/$defs/nonneg"}
      integral: {enum: [eq7, of_ki_e]}
      terms: {enum: [pid, pi, pd]}
      anti_windup: {type: boolean}
      integral_scale: {type: number, exclusiveMinimum: 0, maximum: 10}  # 10 x eq. (9)'s Ki
      ultimate_cycle: {enum: [relay_arm, relay_narx, narx_linearised, sine_arm]}
      ultimate_gain: {enum: [common, per_axis, common_undamped]}
      relay_amplitude_mm: {$ref: "#/$defs/pos"}
      relay_hysteresis_mm: {$ref: "#/$defs/nonneg"}
      relay_samples: {type: integer, minimum: 20, maximum: 6000}  # 10 x the default's 600
      sine_samples: {type: integer, minimum: 20, maximum: 4000}  # 10 x the default's 400

$schema: https://json-schema.org/draft/2020-12/schema
title: cross (method-by-plant) config
type: object
additionalProperties: false
required: [seeds, recipes, p2, staircase, task_staircase, relay_acceptance, task_space_draws, p4_on_arm, statistics,
           budgets, budget_seeds, tuning, variants]
properties:
  seeds:
    type: array
    minItems: 2
    uniqueItems: true
    items: {type: integer, minimum: 0, maximum: 4294967295}  # numpy seeds: [0, 2^32)
  relay_acceptance: {enum: [hysteresis, noise_floor]}
  tuning: {enum: [paper_weights, range_scaled]}
  budgets:
    type: object
    additionalProperties: false
    required: [siso, task_space]
    properties:
      siso:
        type: array
        minItems: 5
        uniqueItems: true
        items: {type: integer, minimum: 1}
      task_space:
        type: array
        minItems: 5
        uniqueItems: true
        items: {type: integer, minimum: 120}  # p4's campaign at a budget keeps two sets of 60 samples at least
  budget_seeds:
    type: object
    additionalProperties: false
    required: [siso, task_space]
    properties:
      siso: {type: array, minItems: 1, uniqueItems: true, items: {type: integer, minimum: 0}}
      task_space: {type: array, minItems: 1, uniqueItems: true, items: {type: integer, minimum: 0}}
  task_space_draws: {enum: [shared, own]}
  statistics:
    type: object
    additionalProperties: false
    required: [bootstrap_resamples, bootstrap_seed, failed_runs, commands_nothing]
    properties:
      bootstrap_resamples: {type: integer, minimum: 100}
      bootstrap_seed: {type: integer, minimum: 0, maximum: 4294967295}
      failed_runs: {enum: [do_nothing, worst]}
      commands_nothing: {type: number, minimum: 0, maximum: 1}
  recipes:
    type: object
    additionalProperties: false
    required: [step_excitation, sweep_hold_samples, factorial_sets]
    properties:
      step_excitation: {enum: [step, multisine]}
      sweep_hold_samples: {type: integer, minimum: 1}
      factorial_sets: {type: [integer, "null"], minimum: 2}
  p2:
    type: object
    additionalProperties: false
    required: [band_scaled, relay_amplitude, relay_hysteresis]
    properties:
      band_scaled: {type: boolean}
      relay_amplitude: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      relay_hysteresis: {type: number, minimum: 0, maximum: 0.5}
  staircase:
    type: object
    additionalProperties: false
    required: [levels, hold_samples, draws]
    properties:
      levels:
        type: array
        minItems: 1
        items: {type: number, minimum: 0, maximum: 1}
      hold_samples: {type: integer, minimum: 1}
      draws: {enum: [shared, own]}
  task_staircase:
    type: object
    additionalProperties: false
    required: [inputs, hold_samples, preposition_holds]
    properties:
      inputs:
        type: array
        minItems: 1
        items:
          type: array
          minItems: 6
          maxItems: 6
          items: {type: number, minimum: 0, maximum: 1}
      hold_samples: {type: integer, minimum: 11}
      preposition_holds: {type: integer, minimum: 0}
  p4_on_arm:
    type: object
    additionalProperties: false
    required: [near_update_hz]
    properties:
      near_update_hz: {type: number, exclusiveMinimum: 0}
  variants:
    type: object
    additionalProperties:
      type: object
      additionalProperties: false
      required: [changes, cells]
      properties:
        changes:
          type: object
          additionalProperties: false
          minProperties: 1
          properties:
            cross: {type: object}
            p1_kmpc: {type: object}
            p2_narx_fuzzy: {type: object}
            p3_dc_motor: {type: object}
            p4_bcm_hybrid: {type: object}
        cells:
          type: array
          minItems: 1
          items: {type: string, pattern: "^[a-z0-9_]+@[a-z0-9_]+$"}

# The method-by-plant study, SISO and task-space families: each method identified on each plant of its family
# by its own paper's recipe, scaled to that plant's input range, then run on the plant's own task and on the
# family's staircase. The plants and the methods keep their own papers' configs (papers/<paper>: weights,
# horizons, lifts, networks, bounds, noise); a change there reruns the cells that read it.
# Units are in the key names. Each cell's table value is at its plant's own paper's config seed.
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]  # the sweep runs every cell at each (its plant's paper's seed among them)

recipes:
  step_excitation: step   # what p3's models identify on: p3's full-input step (one input level); multisine: p2's
                          # eq. (1) over the plant's input range, as many samples (the variant step_recipe_multisine)
  sweep_hold_samples: 5   # p1's eq. (29) sweep on a plant with dynamics: samples each command is held before
                          # the output is read ("when the manipulator's deformation is stable, the data is
                          # collected", p1 Sec. IV-D); the motor settles in about 0.5 s (assumption, 1..10)
  factorial_sets: null    # p4's factorial campaign: null, its 4^6 sets; a number, that many of them (a seeded draw
                          # in the design's order: how the budget grid shortens it, papers/cross/factorial.py)

p2:                       # p2's SISO form: what p2 states in its rig's units, scaled to a plant (assumptions)
  band_scaled: true       # eq. (1)'s band at p2's fractions of the sample rate (0.02-0.5 Hz at 20 Hz: 0.001-0.025
                          # of it); false: p2's hertz as they are
  relay_amplitude: 0.02   # the relay's +-d, of the output range (p2: 5 mm of a workspace some 250 mm across)
  relay_hysteresis: 0.004 # its hysteresis, of the output range (p2: 1 mm, a fifth of d)

staircase:                # the task both SISO plants run, in each plant's own units (assumption)
  levels: [0.25, 0.75, 0.5]  # fractions of the plant's output range (p1 +-pi/6 rad, p3 0..260 RPM)
  hold_samples: 30        # samples each level is held (p1: 30 commands; p3: 3 s, six times its settling)
  draws: shared           # one noise stream per plant and seed for every method's staircase (common random
                          # numbers: a difference between two methods is theirs, not the draws'); own: one per method

task_staircase:           # the task both task-space plants run (assumption): tip targets each plant reaches
  inputs:                 # per target, the six actuators' inputs as fractions of their range (p2: 0-100 deg,
    - [0.65, 0.35, 0.35, 0.65, 0.35, 0.35]  # p4: 0-2 bar), held from rest: the target is the tip [mm]
    - [0.35, 0.65, 0.35, 0.35, 0.65, 0.35]  # the plant settles at under them; 15 % of the range about its
    - [0.35, 0.35, 0.65, 0.5, 0.5, 0.5]     # middle puts the arm's targets some 80 mm off its axis, about
                                            # where p2's near target is (0 .. 0.5: the middle .. the ends)
  hold_samples: 300       # samples each target is held, 15 s at 0.05 s: p2's control.iterations, the run p2 gives
                          # one target (its PID takes some 230 of them on the arm); for p4 one update step of
                          # 15 s, slower than its own 0.2-0.5 Hz (its PI runs on within a step); also how long
                          # the targets are held to be measured (100: p4's 0.2 Hz step, which p2's loop cannot settle in)
  preposition_holds: 2    # untimed holds of the first target before the timed ones (p4's paths.preposition_steps)

relay_acceptance: hysteresis  # when p2's relay test on another plant than p2's arm has found a cycle: hysteresis,
                          # p2's rule (three cycles, an amplitude at least twice the hysteresis); noise_floor: three
                          # cycles and an amplitude above the output's on a quiet record at home (the variant
                          # relay_acceptance_noise_floor). On p2's arm its own run keeps p2's rule
tuning: paper_weights     # a transferred MPC's weights (papers.cross.tuning): as its paper set them on its rig; range_scaled:
                          # Bryson's rule relative to the paper's rig (each weight over the square of the plant's range
                          # over the paper's), the variant tuning_range_scaled
task_space_draws: shared  # every task-space method's runs of a task on a plant and seed meet one noise stream, the
                          # one the plant's own paper names its run of the task (common random numbers); own: one
                          # per method (the study's design before; the variant task_space_own_draws)

p4_on_arm:                # p4's method on p2's arm, fitted with p4's sensors (p4's noise and marker triangles)
  near_update_hz: 0.33    # update rate on p2's near target: p4's own circle's (Sec. VI-A), a new IK and P0 and
                          # the gains adjusted every 3 s (60 samples) of p2's 300 iterations (assumption, 0.2-0.5)

statistics:               # the sweep's family aggregates (papers.cross.family_scores, after rliable)
  bootstrap_resamples: 2000  # stratified bootstrap resamples per interval (rliable's examples: 2000 and more)
  bootstrap_seed: 20211206   # the resamples' stream: one per family, every method's interval on the same resamples
  failed_runs: do_nothing # a run without a staircase error scores as the plant left at rest (1); worst: as
                          # plus infinity (both interquartile means are tabled; this one sets the order and
                          # the probabilities of improvement)
  commands_nothing: 0.05  # a run whose staircase error is within 5 % of the plant left at rest (or worse) did
                          # nothing the task asks for: an outcome counted per method, as the claims' do-nothing
                          # margins ("at least 5 % below the do-nothing baseline's") count it

budgets:                  # the identification budget grid (papers.cross.budgets): samples a method's recipe collects
  siso: [100, 274, 748, 2046, 5600]  # on the plant; five, log spaced, from the family's smallest paper's budget (p3's
                          # step, 100 samples) to its largest (p2's two multi-sine records of 2800); every method
                          # that identifies runs at each on both plants at the study's seeds (budget_curve.md)
  task_space: [5600, 14413, 37098, 95484, 245760]  # likewise from p2's two records of 2800 to p4's 4^6 sets of 60
                          # (p4's campaign at 93, 240, 618, 1591 and 4096 sets; p2's records half each)
budget_seeds:             # the seeds each family's grid runs at (of the study's seeds, every plant's config seed
  siso: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]  # among them); the task-space grid at three for its cost: p2's NARX fit
  task_space: [2, 3, 4]   # and relay at 245 760 samples take 290-540 s a seed (the grid at ten: 3.8 CPU hours)

variants:                 # one factor each, run through the cells it names at their config seeds (variants.md):
                          # every cell a claim compares under it, so each row sets like beside like
  staircase_own_draws:    # each method's staircase on a noise draw of its own (the study's design before common
    changes: {cross: {staircase: {draws: own}}}  # random numbers): how much of a staircase difference is the draw
    cells: [p1_kmpc@p1_slack_wire, p1_nn@p1_slack_wire, p1_method1@p1_slack_wire, p3_koopman_1@p1_slack_wire,
            p3_koopman_2@p1_slack_wire, p3_koopman_3@p1_slack_wire, p3_tf@p1_slack_wire, p2_fuzzy_pid@p1_slack_wire,
            do_nothing@p1_slack_wire, p1_kmpc_offset_free@p1_slack_wire, p1_nn_offset_free@p1_slack_wire,
            p1_method1_offset_free@p1_slack_wire,
            p1_kmpc@p3_dc_motor, p1_nn@p3_dc_motor, p1_method1@p3_dc_motor, p3_koopman_1@p3_dc_motor,
            p3_koopman_2@p3_dc_motor, p3_koopman_3@p3_dc_motor, p3_tf@p3_dc_motor, p2_fuzzy_pid@p3_dc_motor,
            do_nothing@p3_dc_motor, p1_kmpc_offset_free@p3_dc_motor, p1_nn_offset_free@p3_dc_motor,
            p1_method1_offset_free@p3_dc_motor]
  task_space_own_draws:   # each task-space method's runs on noise draws of their own: how much of a difference
    changes: {cross: {task_space_draws: own}}  # between two methods on a plant is the draws'
    cells: [p2_fuzzy_pid@p2_tendon_arm, p4_hybrid_pi@p2_tendon_arm, do_nothing@p2_tendon_arm, p2_fuzzy_pid@p4_trunk,
            p4_hybrid_pi@p4_trunk, do_nothing@p4_trunk]
  relay_acceptance_noise_floor:  # a relay cycle accepted where it stands above the quiet output's noise, not
    changes: {cross: {relay_acceptance: noise_floor}}  # twice the hysteresis: p2's method on the three other plants
    cells: [p2_fuzzy_pid@p1_slack_wire, p2_fuzzy_pid@p3_dc_motor, p2_fuzzy_pid@p4_trunk]
  tuning_range_scaled:    # every transferred MPC's weights scaled by the plant's ranges over its paper's (Bryson's rule
    changes: {cross: {tuning: range_scaled}}  # relative to the paper's rig), not the paper's weights as they are
    cells: [p1_kmpc@p3_dc_motor, p1_kmpc_offset_free@p3_dc_motor, p3_koopman_1@p1_slack_wire, p3_koopman_2@p1_slack_wire,
            p3_koopman_3@p1_slack_wire, p3_tf@p1_slack_wire, p1_kmpc@p1_slack_wire, p3_koopman_1@p3_dc_motor,
            p3_tf@p3_dc_motor]
  step_recipe_multisine:  # p3's models identified on the plant's scaled excitation (p2's eq. 1 over the input range,
    changes: {cross: {recipes: {step_excitation: multisine}}}  # 100 samples) in place of the one-level step
    cells: [p3_koopman_1@p1_slack_wire, p3_koopman_2@p1_slack_wire, p3_koopman_3@p1_slack_wire, p3_tf@p1_slack_wire,
            p3_koopman_1@p3_dc_motor, p3_koopman_2@p3_dc_motor, p3_koopman_3@p3_dc_motor, p3_tf@p3_dc_motor]
  sweep_hold_1:           # the low end of recipes.sweep_hold_samples: p1's sweep one command per motor sample
    changes: {cross: {recipes: {sweep_hold_samples: 1}}}
    cells: [p1_kmpc@p3_dc_motor, p1_nn@p3_dc_motor, p1_kmpc_offset_free@p3_dc_motor, p1_nn_offset_free@p3_dc_motor]
  kmpc_first_input:       # p1's K-MPC sending the first input of one solve from the lifted measurement (p1's
    changes: {p1_kmpc: {mpc: {command: first_input}}}  # reading of Sec. III-B 2), not Fig. 9's receding steps
    cells: [p1_kmpc@p1_slack_wire, p1_kmpc@p3_dc_motor, p1_kmpc_offset_free@p1_slack_wire, p1_kmpc_offset_free@p3_dc_motor]
  p2_band_in_hertz:       # eq. (1)'s band in p2's hertz as they are, not at p2's fractions of the sample rate
    changes: {cross: {p2: {band_scaled: false}}}
    cells: [p2_fuzzy_pid@p1_slack_wire, p2_fuzzy_pid@p3_dc_motor]
  p2_relay_amplitude_high:  # the high end of p2.relay_amplitude: a relay five times p2's share of the range
    changes: {cross: {p2: {relay_amplitude: 0.05}}}
    cells: [p2_fuzzy_pid@p1_slack_wire, p2_fuzzy_pid@p3_dc_motor]
  p3_eq4_lifted:          # p3's MPC as eq. (4) writes it (inputs, no rate term, the lifted measurement and the
    changes: {p3_dc_motor: {mpc: {paper_controller: eq4_lifted}}}  # last one-step error), not MATLAB's defaults
    cells: [p3_koopman_1@p1_slack_wire, p3_koopman_2@p1_slack_wire, p3_koopman_3@p1_slack_wire, p3_tf@p1_slack_wire,
            p3_koopman_1@p3_dc_motor, p3_koopman_2@p3_dc_motor, p3_koopman_3@p3_dc_motor, p3_tf@p3_dc_motor]
  p2_relay_20mm:          # p2's relay at four times its +-5 mm (its 1 mm hysteresis kept) on the trunk, where the
    changes: {p2_narx_fuzzy: {control: {relay_amplitude_mm: 20.0}}}  # mm of p2's arm are used as they are
    cells: [p2_fuzzy_pid@p4_trunk, p2_fuzzy_pid@p2_tendon_arm]
  task_staircase_hold_100:  # the shared task at p4's 0.2 Hz update step, 5 s a target, not p2's 300 iterations
    changes: {cross: {task_staircase: {hold_samples: 100}}}
    cells: [p2_fuzzy_pid@p2_tendon_arm, p4_hybrid_pi@p2_tendon_arm, do_nothing@p2_tendon_arm, p2_fuzzy_pid@p4_trunk,
            p4_hybrid_pi@p4_trunk, do_nothing@p4_trunk]
  task_staircase_near_home:  # the low end of task_staircase_spread: 0.45 / 0.55 of each range, targets a few
    changes:                 # tens of mm from home (a list is replaced whole)
      cross:
        task_staircase:
          inputs: [[0.55, 0.45, 0.45, 0.55, 0.45, 0.45], [0.45, 0.55, 0.45, 0.45, 0.55, 0.45],
                   [0.45, 0.45, 0.55, 0.5, 0.5, 0.5]]
    cells: [p2_fuzzy_pid@p2_tendon_arm, p4_hybrid_pi@p2_tendon_arm, do_nothing@p2_tendon_arm, p2_fuzzy_pid@p4_trunk,
            p4_hybrid_pi@p4_trunk, do_nothing@p4_trunk]
  p2_arm_mode_damped:     # p2's arm with its first bending mode damped four times as much (0.08 -> 0.32): does the
    changes: {p2_narx_fuzzy: {plant: {mode_damping: 0.32}}}  # arm's ringing make p4's method overshoot the near target?
    cells: [p2_fuzzy_pid@p2_tendon_arm, p4_hybrid_pi@p2_tendon_arm, do_nothing@p2_tendon_arm]

# Paper 4: hybrid NN + PCC IK and a Jacobian-tuned cascaded PI on a pneumatic trunk. Units in the keys.
seed: 4

plant:                               # see plant.py; sources in README.md
  sample_time_s: 0.05                # Sec. VI-A: the controller's sampling time
  total_length_mm: 215.0             # s1 + s2: sized so that the circle of Sec. VI-A (r 115 at z 165) is inside
  bellow_offset_mm: 25.0             # r_s = d: bellows of a ~80 mm trunk (Fig. 2(b)), assumed
  free_length_mm: 110.5              # unpressurised bellow length: 3 mm above L/2, the wire's pretension
  extension_mm_per_bar: 20.0         # a PBHA bellow extends tens of mm over 0..2 bar (assumed)
  play_thresholds_bar: [0.05, 0.1, 0.2, 0.3]  # Prandtl-Ishlinskii play widths (assumed)
  play_weights: [0.15, 0.1, 0.08, 0.07]  # fraction of the extension that is hysteretic
  pressure_tau_s: 0.5                # first order: ~2 s (4 tau) to settle, Sec. V
  max_pressure_bar: 2.0              # Sec. IV-A
  sag_rad_per_m: 0.4                 # self-weight: extra bend per metre of horizontal head offset (assumed)
  length_noise_mm: 0.05              # wire potentiometers (assumed)
  marker_radius_mm: 40.0             # rigid-body triangles around the backbone (Fig. 10(b); assumed)
  marker_error_mm: 0.137             # OptiTrack: the paper's mean 3-D reconstruction error per marker (Sec. V)
  base_bandwidth_hz: 0.5             # the Robotino's position control, critically damped (assumed)
  sway_frequency_hz: 1.5             # the trunk's first bending mode, driven by the base's acceleration (assumed)
  sway_damping: 0.1                  # its damping ratio (assumed)

data:
  levels_bar: [0.0, 0.6, 1.2, 1.8]   # Sec. V: 4^6 full factorial
  settle_samples: 60                 # 3 s per pressure set (inputs at least 2 s apart, Sec. V; assumption factorial_hold)
  validation_fraction: 0.15         # the held-out part of the factorial campaign (Table 1's validation)
  validation_samples: 600            # fresh random pressures: the IK-accuracy ablation's targets
  ik_check_samples: 200              # targets per IK check in the ablations (the first of a set)
  cluster_sets_bar:                  # Fig. 4
    - [0.35, 1.35, 1.25, 0.27, 1.29, 1.38]
    - [0.35, 1.35, 0.40, 1.26, 1.29, 0.32]
    - [1.30, 1.35, 1.25, 0.27, 0.38, 0.32]
    - [0.35, 0.25, 1.25, 1.26, 1.29, 0.32]
  cluster_repeats: 10

networks:                            # Sec. III-B, V-A, Table 1
  training_poses: rigid_bodies       # Sec. V: the OptiTrack's rigid bodies; pcc_of_lengths is the ablation
  hidden_min: 2
  hidden_max: 32
  hidden_step: 2
  sl_lambda: 0.001                   # Sec. III-B: eq. (9)'s penalty lambda
  sl_output_change: true             # eq. (9)'s Delta Omega: the output's change between consecutive scenarios
  posture_selection: network         # NN_1's output, trained with eq. (9); nearest_network: run-time IK (reading)
  sl_iterations: 40
  sl_keep: best_validation            # the round of least validation MSE (eliminating over- and under-fitting,
                                     # Sec. III-B); last: the last round (a reading)
  mlp_learning_rate: 0.01            # Sec. V-A grid search
  mlp_momentum: 0.5
  mlp_epochs: 1000                   # Table 1's MLP budget (the paper gives times, 85-137 s, not epochs)
  init_draws: shared                 # Table 1's SL and MLP at one size start from the same initial W1 (common
                                     # random numbers); own: each algorithm from its own draw (a reading)
  mlp_budget_epochs: 30000           # ablation mlp_budget: the MLPs at Table 1's sizes with 30 times that
  lm_hidden: 20
  lm_epochs: 200

controller:                          # Sec. IV-B, V-B
  eta: 0.01                          # Sec. V-B
  w_p: 4.0e-5                        # W_P = w_p I [1/mm^2]: the paper gives no values ("trial and error")
  w_i: 1.0e-8                        # W_I = w_i I
  block_diagonal_jacobian: true      # Sec. IV-B: dl_mn / dP_op = 0 across segments; the full J is the variant
  gain_rule: accumulating            # eq. (19): K <- K + dK each update step, e(t+n) n samples on; reset: ablation
  integral: per_update_step          # eq. (15) summed from each update step's start (Sec. IV-B's step-through
                                     # position control); run_long: from the run's start (a reading)
  anti_windup: true                  # e_I held while the pressures are saturated (not in the text; a reading)
  saturation: eq11                   # Sec. IV-A: P_hat scaled by eq. (11) in the valves; per_channel (a reading)
  p0_selection: least_variation      # Sec. IV-B: P0 of least pressure variation from the held pressures, in range
  pressure_estimate: running         # eq. (12): P_hat one recursion over the run, each step's P0 plus the PI's
                                     # correction so far; restart: P_hat = each step's P0 (a reading)
  k0: 0.02                           # base gains K_P0 = k0 J^+ and K_I0 = 0 (not in the text): critical damping with the lag

paths:                               # Sec. VI; the runs and their update rates are named in registry.py
  circle: {radius_mm: 115.0, z_mm: 165.0, step_deg: 10}
  preposition_steps: 2               # untimed update steps at a path's first point before the run (Sec. VI-B)
  workspace: {band_mm: 10.0, sector_deg: 10.0}  # the sampled workspace's ring at a height and azimuth: the
                                     # factorial tips within +-band_mm of the height and +-sector_deg of the azimuth
  double_circle: {diameter1_mm: 46.0, diameter2_mm: 25.5, step_deg: 15,
                  height: first_circle_inside,  # Sec. VI-B: the first circle inside the workspace; the height
                                                # nearest the circle's (165 mm) where it is. fixed: fixed_z_mm
                  fixed_z_mm: 165.0,
                  second_inset_mm: 0.0}  # the base brings the second circle's targets this far inside the reach
                                         # (0: on it, the text's "minimum base movement"; more: a reading)
  lissajous: {points: 193, A1: 0.0, B1: 100.0, A2: 100.0, B2: -200.0, a: 2.0, b: 1.0, delta: 1.5707963,
              height: most_clearance,  # Sec. VI-C: the circle of radius A2 "within the workspace"; the height
                                       # where it lies furthest inside the ring. fixed: fixed_z_mm (a reading)
              fixed_z_mm: 165.0}

table2_cited:                        # Table 2 of p4, transcribed: printed beside this project's row
  - {work: "Escande et al. [17]", robot: PBHA, model: "model-based: constant curvature", fk_mm: 8.0, ik_mm: .nan}
  - {work: "Mahl et al. [22]", robot: BHA, model: "model-based: variable curvature", fk_mm: 20.0, ik_mm: 50.0}
  - {work: "Rolf et al. [35]", robot: BHA, model: "model-free: goal babbling", fk_mm: 5.0, ik_mm: 6.0}
  - {work: "Braganza et al. [28]", robot: OctArm VI, model: "model-free: feed-forward NN", fk_mm: .nan, ik_mm: 30.0}
  - {work: "Melingui et al. [34]", robot: PBHA, model: "model-free: adaptive NN", fk_mm: 4.0, ik_mm: 5.0}
  - {work: "the paper (present work)", robot: PBHA, model: "hybrid: PCC + SL-NN", fk_mm: 2.7, ik_mm: 3.2}

# Paper 2: NARX identification and fuzzy-scheduled PID of a two-section tendon arm. Units in the keys.
seed: 2  # excitation phases and frequencies, camera noise, NN initialisation and data division

plant:                               # see plant.py; every value's source is in README.md
  sample_time_s: 0.05                # Sec. 3.3
  section_length_mm: 296.5           # Table 1: 593 mm in two sections (equal split assumed)
  backbone_diameter_mm: 1.0          # Table 1
  youngs_modulus_gpa: 203.0          # Table 1
  tendon_radius_mm: 15.0             # spacer radius: not given; a 30 mm spacer disc (assumed)
  tendon_stiffness_n_per_mm: 1.0     # 0.5 mm nylon line (E ~ 3 GPa) over ~600 mm: EA / l
  pretension_mm: 0.5                 # reel-in at the servos' zero, so that every tendon starts taut
  spool_radius_mm: 10.0              # AX-12 horn spool (assumed)
  linear_mass_g_per_mm: 0.08         # backbone 6 g/m + a ~2 g spacer every 30 mm (Table 1's spacing)
  mode_frequency_hz: 2.5             # first bending mode of a 0.6 m tendon arm: order of Hz (assumed)
  mode_damping: 0.08                 # lightly damped (steel backbone, little friction)
  servo_speed_deg_s: 354.0           # AX-12A: 59 RPM no-load at 12 V
  servo_resolution_deg: 0.29296875   # AX-12: 0..1023 over 300 deg
  servo_margin_units: 1              # AX-12 compliance margin default
  camera_noise_mm: 0.5               # A4tech PK7 at ~1 m: ~1.5 mm per pixel, 1/3 pixel triangulation
  base_x_mm: 40.0                    # the frame: see README ("Where the arm stands")
  base_y_mm: 150.0
  base_z_mm: -30.0

excitation:                          # eq. 1, one multi-sine per servo
  samples: 2800                      # 2798 training pairs after the two delays (Sec. 3.3)
  sines_per_servo: 4
  min_frequency_hz: 0.02
  max_frequency_hz: 0.5
  centre_deg: 50.0
  amplitude_deg: 50.0                # the sum of the sines spans centre +- amplitude

narx:                                # Table II, Sec. 3.3
  delays: 2
  current_input: true                # q(k), q(k-1): Sec. 3.3's "previous and current process input";
                                     # false: q(k-1), q(k-2) (a reading)
  hidden: 10
  network: cascade                   # "CFFNN (cascade feed forward neural network)"; feedforward: ablation
  division: separate_record          # train on all 2798 pairs, validation stop on the separate record
                                     # ("the validation data sets in the same operating range and number");
                                     # random: 70/15/15 of the training record alone (ablation)
  max_epochs: 1000                   # trainlm's default
  val_fraction: 0.15                 # division: random only (dividerand's defaults)
  test_fraction: 0.15

control:                             # Sec. 4
  iterations: 300
  near_target_mm: [100.0, 200.0, 550.0]   # Fig. 13
  far_target_mm: [200.0, 400.0, 100.0]    # Fig. 14 (beyond the arm's reach in our frame: see far_placement)
  far_placement: reachable           # the reachable tip nearest far_target_mm, servo goals inside the excited
                                     # range; as_published: far_target_mm itself (a reading)
  far_margin_deg: 5.0                # the far target's goals stay this far inside the excited range
  far_approach_fractions: [0.25, 0.5, 0.75, 1.0]   # tables/far_approach: targets this far from home to the far one
  servo_min_deg: 0.0                 # the excitation's range: the identified region
  servo_max_deg: 100.0
  fixed_alpha: 3.0                   # the fixed-gain PID: mid-range Kp, Kd and this alpha
  settle_band_mm: 2.0                # "converged": x within this of the target (and, second measure, every axis)
  scheduler: mamdani                 # Sec. 4's triangular sets in MATLAB's Mamdani defaults (min, min, max,
                                     # centroid); zti and singleton are ablations (fuzzy.py)
  jacobian_damping: 0.01             # J^T (J J^T + lambda I)^-1 [mm^2/deg^2], in the loop and in its Ku
  integral: eq7                      # eq. 7: Ki times the integral of e; of_ki_e: the integral of Ki e (a reading)
  terms: pid                         # eq. 7 whole; pi / pd drop the derivative / the integral term (readings)
  anti_windup: true                  # hold the integral while a goal would leave the servo range (not in the text)
  integral_scale: 1.0                # eq. (9)'s Ki times this (1: as written; the readings integral_rate_* scale it)
  ultimate_cycle: relay_arm          # Ku, Tu from a relay experiment on the arm; relay_narx: on the model;
                                     # narx_linearised: the model linearised at home; sine_arm: sine tests on
                                     # the arm at the phase crossover (readings)
  ultimate_gain: common              # eq. 6's one range: the smallest Ku over the axes, its Tu; per_axis: each
                                     # axis its own; common_undamped: linearised, all axes, undamped J^+
  relay_amplitude_mm: 5.0            # the relay's +-d on one axis' task-space output (about 1.6 deg on a servo)
  relay_hysteresis_mm: 1.0           # twice the cameras' noise
  relay_samples: 600                 # 30 s at 0.05 s: a transient and about 60 cycles of the arm's mode
  sine_samples: 400                  # the sine test's samples per frequency (sine_arm; ultimate_gain.md's cross-check)

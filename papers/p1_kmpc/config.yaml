# Paper 1: Koopman MPC with Legendre lifting and a selective scheme, slack-wire continuum manipulator.
# Units are in the key names. `snakemake p1_all --config p1_kmpc='{seed: 4}'` reruns with another seed.
seed: 1  # camera noise, NN initialisation and data division, the 21 random targets

plant:                             # see plant.py for the equations and README.md for every source
  length_mm: 41.0                  # inferred: Fig. 6 max displacement / max angle error = 1.0775 / 0.0526 = L |dP/dphi|
  wire_offset_mm: 4.0              # r: wires inside the 8.8 mm bore (Sec. II), 0.4 mm from the wall
  reel_radius_mm: 6.0              # R1: +-pi/9 of motor (Sec. IV-B) for the +-pi/6 bending limit: r/R1 = 2/3
  wire_stiffness_n_per_mm: 100.0   # 0.45 mm steel rope, EA ~ 15 kN over a ~150 mm path
  bending_stiffness_nmm_per_rad: 40.0  # notched Nitinol joint: ~20 N mm to bend 0.5 rad
  friction_torque_nmm: 10.0        # 0.25 rad of springback: Fig. 7's loop wide near zero, narrow at the ends
  bend_limit_rad: 0.5236           # Sec. IV-C: "the limit deformation angle is about +-pi/6"
  camera:                          # Sec. IV-A: Intel RealSense D435, images processed by Halcon (README)
    image_width_px: 1920           # D435 colour sensor (OV2740), datasheet: 1920 x 1080
    horizontal_fov_deg: 69.4       # D435 colour sensor, datasheet
    working_distance_mm: 250.0     # assumption: the tube (41 mm, +-20 mm of sweep) fills a tabletop view
    edge_accuracy_px: 0.25         # assumption: subpixel edges on a backlit silhouette (Fig. 5's light source)
  wire_states:                     # one plant, two settings of its slack length
    tight: {slack_mm: 0.0}
    slack:                         # calibrated: the loading branch passes Fig. 9's data pair (role: calibration)
      slack_from_pair: {motor_angle_rad: 0.3142, deformation_rad: -0.3975}

method1:                           # eq. 6's design geometry; the plant above is as built, equal to it (README)
  wire_offset_mm: 4.0              # r, as plant.wire_offset_mm
  reel_radius_mm: 6.0              # R1, as plant.reel_radius_mm

identification:                    # Sec. IV-C, eq. 29
  pulses_per_rad: 57295.78         # 1000 pulses per degree: the +-20000-pulse sweep is the +-pi/9 of Sec. IV-B
  repetitions: 9                   # "carried out nine times, and the average values are used"
  legendre_order: 28
  lift_normalisation: max_abs      # eq. 27: x / e with e = max|x|, observables times e; min_max: ablation
  ridge_rule: smallest_stable      # eq. (18)'s pseudo-inverse, ridged only as far as A's stability needs (README)
  ridge_grid: [0.0, 1.0e-8, 1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2, 1.0e-1, 1.0, 10.0]

validation_tight:                  # Sec. IV-B, Fig. 6
  motor_min_rad: -0.3490659        # -pi/9
  motor_max_rad: 0.3490659         # pi/9
  motor_step_rad: 0.01745329       # pi/180

nn:                                # Sec. IV-D: MATLAB fitting net, 10 hidden neurons, trainlm
  hidden: 10
  max_epochs: 1000
  val_fraction: 0.15
  test_fraction: 0.15

mpc:                               # eq. 28, Sec. IV-C
  Q: 5.0
  R: 0.1
  horizon: 20
  u_max_rad: 0.3490659             # motor-angle bound: the identified range, +-pi/9
  solver_eps: 1.0e-8            # OSQP tolerance: with no active bound there is no polishing, so it sets the accuracy
  command: receding_inverse        # Secs. IV-C-E: Fig. 9's receding steps from the reference, the last input sent;
                                   # first_input (Sec. III-B 2: one solve from the lifted measurement) is a reading

verification:                      # Fig. 9: receding steps on the identified model itself
  initial_rad: -0.0085
  target_rad: -0.3975
  receding_steps: 20
  relift: true                     # the model's next angle lifted again between steps (not in the text; a reading)

cosine:                            # eq. 30: Def_angle = -(210/11) deg cos(pi i / 18)
  amplitude_deg: 19.0909           # 210 / 11
  steps: 72                        # two periods; the paper's Fig. 10 runs past step 50
  draws: shared                    # one camera-noise sequence per seed for every method's run (the paper's one rig);
                                   # per_method: each method its own (a reading)

targets:                           # Sec. IV-E, Fig. 11
  count: 21
  max_abs_angle_rad: 0.45          # tips drawn uniformly along the workspace's arc, 0.07 rad clear of the stops
  draws: shared                    # as cosine.draws

selective:                         # Fig. 4
  slack_tolerance: 0.1             # slack when |phi(u_max)| < 0.9 |Method 1's phi(u_max)|

excitation_ablation:               # not in the paper: is it the data? K-MPC and the NN identified from
  random_steps: 400                # motor angles drawn uniformly in +-u_max instead of the eq. (29) sweep

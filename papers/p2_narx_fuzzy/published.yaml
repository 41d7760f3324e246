# Every number p2 reports, with its source; check rows are read from our result tables.
numbers:
- id: arm.length
  what: Total length
  source: Table 1
  value: 593
  unit: "mm"
  role: setting
- id: arm.sections
  what: Number of sections
  source: Table 1
  value: 2
  unit: "1"
  role: setting
- id: arm.tendons_per_section
  what: Tendons per section
  source: Table 1
  value: 3
  unit: "1"
  role: setting
- id: arm.tendon_spacing
  what: Radial spacing of the tendons
  source: Table 1
  value: 120
  unit: "deg"
  role: setting
- id: arm.dof
  what: Actuated degrees of freedom
  source: Table 1
  value: 6
  unit: "1"
  role: setting
- id: arm.backbone_diameter
  what: Backbone diameter
  source: Table 1
  value: 1
  unit: "mm"
  role: setting
- id: arm.spacer_distance
  what: Distance between spacers
  source: Table 1
  value: 30
  unit: "mm"
  role: setting
- id: arm.youngs_modulus
  what: Backbone elasticity modulus
  source: Table 1
  value: 203
  unit: "GPa"
  role: setting
- id: narx.sample_time
  what: Sample time of the identification data
  source: Sec. 3.3
  value: 0.05
  unit: "s"
  role: setting
- id: narx.training_samples
  what: Training samples
  source: Sec. 3.3
  value: 2798
  unit: "1"
  role: setting
- id: narx.inputs
  what: NARX inputs
  source: Sec. 3.3, Table II
  value: 18
  unit: "1"
  role: setting
- id: narx.hidden
  what: Hidden neurons (tanh)
  source: Sec. 3.3, Table II
  value: 10
  unit: "1"
  role: setting
- id: narx.outputs
  what: NARX outputs
  source: Sec. 3.3, Table II
  value: 3
  unit: "1"
  role: setting
- id: narx.error_scale_x
  what: Scale of the estimation error in x (free run, on the test record, which neither the training nor its stop used)
  source: Sec. 5 ('in the scale of 10e-3', read as 1e-3 m)
  value: 1.0
  unit: "mm"
  role: check
  reproduced: {table: tables/narx_fit.csv, row: test_free_run_x, column: rmse_mm}
- id: narx.error_scale_y
  what: Scale of the estimation error in y (free run, on the test record, which neither the training nor its stop used)
  source: Sec. 5 ('in the scale of 10e-3', read as 1e-3 m)
  value: 1.0
  unit: "mm"
  role: check
  reproduced: {table: tables/narx_fit.csv, row: test_free_run_y, column: rmse_mm}
- id: narx.error_scale_z
  what: Scale of the estimation error in z (free run, on the test record, which neither the training nor its stop used)
  source: Sec. 5 ('in the scale of 10e-3', read as 1e-3 m)
  value: 1.0
  unit: "mm"
  role: check
  reproduced: {table: tables/narx_fit.csv, row: test_free_run_z, column: rmse_mm}
- id: control.near_iterations
  what: Iterations until x converges to the near target (NARX loop, fuzzy PID)
  source: Sec. 5, Fig. 13 ('converges to the desired position (x=100mm) ... after about 10 iterations')
  value: 10
  unit: "iterations"
  role: check
  reproduced: {table: tables/control_response.csv, row: narx_near_fuzzy, column: settling_iterations}
- id: control.near_iterations_xyz
  what: Iterations until all three axes converge to the near target (NARX loop, fuzzy PID; the text judges x only)
  source: Sec. 5, Fig. 13 ('about 10 iterations')
  value: 10
  unit: "iterations"
  role: check
  reproduced: {table: tables/control_response.csv, row: narx_near_fuzzy, column: settling_iterations_xyz}
claims:
  - id: near_no_overshoot
    text: '"the controller ... converges to the desired position (x=100mm) without any overshoot" (Sec. 5, Fig. 13); read as x overshoot below 1 %'
    uses:
      overshoot: {table: tables/control_response.csv, row: narx_near_fuzzy, column: x_overshoot_pct}
    holds_if: "overshoot < 1"
    margin: "1 - overshoot"
  - id: near_fast
    text: '"converges to the desired position (x=100mm) ... after about 10 iterations" (Sec. 5); read as x within the band from iteration 20 on'
    uses:
      iterations: {table: tables/control_response.csv, row: narx_near_fuzzy, column: settling_iterations}
    holds_if: "iterations <= 20"
    margin: "20 - iterations"
  - id: near_fast_xyz
    text: 'The same on all three axes (a second measure: Sec. 5 and Fig. 13 judge x)'
    uses:
      iterations: {table: tables/control_response.csv, row: narx_near_fuzzy, column: settling_iterations_xyz}
    holds_if: "iterations <= 20"
    margin: "20 - iterations"
  - id: far_not_settled
    text: '"in the second case, the steady state is not reached completely even after 200 iteration" (Sec. 5, Fig. 14, "controller response in X direction"); x not within the band from iteration 200 on'
    uses:
      iterations: {table: tables/control_response.csv, row: narx_far_fuzzy, column: settling_iterations}
    holds_if: "not iterations <= 200"
    margin: "iterations - 200"
    if_diverged:
      counts: fails
      quote: '"it takes much iteration to reach the steady state response" (Sec. 5, Fig. 14)'
      why: "The paper's far loop approaches its target slowly and is still short of it at iteration 200; a loop whose model runs away (to 1e20 mm and more) approaches nothing, so it is not the response the claim describes: a diverged far run fails the claim on that seed."
  - id: far_not_settled_xyz
    text: 'The same on all three axes (a second measure)'
    uses:
      iterations: {table: tables/control_response.csv, row: narx_far_fuzzy, column: settling_iterations_xyz}
    holds_if: "not iterations <= 200"
    margin: "iterations - 200"
    if_diverged:
      counts: fails
      quote: '"it takes much iteration to reach the steady state response" (Sec. 5, Fig. 14)'
      why: "The paper's far loop approaches its target slowly and is still short of it at iteration 200; a loop whose model runs away (to 1e20 mm and more) approaches nothing, so it is not the response the claim describes: a diverged far run fails the claim on that seed."
  - id: far_no_overshoot
    text: '"In this case, the response also has no overshoot" (Sec. 5, Fig. 14); read as x overshoot below 1 %'
    uses:
      overshoot: {table: tables/control_response.csv, row: narx_far_fuzzy, column: x_overshoot_pct}
    holds_if: "overshoot < 1"
    margin: "1 - overshoot"
  - id: near_better_than_far
    text: '"the performance of the controller for the points near to the trained positions is much better" (Sec. 5); read as a smaller final x error near than far'
    uses:
      near: {table: tables/control_response.csv, row: narx_near_fuzzy, column: final_error_x_mm}
      far: {table: tables/control_response.csv, row: narx_far_fuzzy, column: final_error_x_mm}
    holds_if: "near < far"
    margin: "far - near"
    if_diverged:
      counts: fails
      quote: '"the performance of the controller for the points near to the trained positions is much better" (Sec. 5)'
      why: "The comparison is between two responses that reach or approach their targets (Figs. 13, 14); a loop whose model runs away has no performance to compare, so a diverged run, near or far, fails the claim on that seed rather than making the near loop better by default."
  - id: near_better_than_far_xyz
    text: 'The same on the final error''s norm over the three axes (a second measure)'
    uses:
      near: {table: tables/control_response.csv, row: narx_near_fuzzy, column: final_error_mm}
      far: {table: tables/control_response.csv, row: narx_far_fuzzy, column: final_error_mm}
    holds_if: "near < far"
    margin: "far - near"
    if_diverged:
      counts: fails
      quote: '"the performance of the controller for the points near to the trained positions is much better" (Sec. 5)'
      why: "The comparison is between two responses that reach or approach their targets (Figs. 13, 14); a loop whose model runs away has no performance to compare, so a diverged run, near or far, fails the claim on that seed rather than making the near loop better by default."
# Parameters neither the paper nor a datasheet of a named part gives: the value used (it must equal the
# config's), a plausible range, and the reasoning for both ends. Not results: a robustness sweep moves them.
assumptions:
  - id: section_split
    key: plant.section_length_mm
    value: 296.5
    range: [251.5, 341.5]
    low_reason: "Table 1 gives the total, 593 mm, not the split: the proximal section three 3 cm spacer pitches shorter than the distal one"
    high_reason: "the proximal section three spacer pitches longer"
  - id: tendon_radius
    key: plant.tendon_radius_mm
    value: 15.0
    range: [10.0, 20.0]
    low_reason: "a 20 mm spacer disc, the smallest that clears six tendon holes around a 1 mm backbone with AX-12 horn spacing"
    high_reason: "a 40 mm disc, about the width of the arm in Fig. 1"
  - id: tendon_stiffness
    key: plant.tendon_stiffness_n_per_mm
    value: 1.0
    range: [0.5, 5.0]
    low_reason: "0.5 mm nylon over the 1.2 m of a distal tendon's path and spool"
    high_reason: "braided fishing line or thin steel rope, far stiffer than nylon, over the same length"
  - id: pretension
    key: plant.pretension_mm
    value: 0.5
    range: [0.2, 1.0]
    low_reason: "just enough reel-in for every tendon to be taut at the servos' zero under the arm's weight"
    high_reason: "a pretension that bends the straight arm by no more than a spacer pitch"
  - id: spool_radius
    key: plant.spool_radius_mm
    value: 10.0
    range: [8.0, 12.0]
    low_reason: "the AX-12's round horn, about 16 mm across"
    high_reason: "a 24 mm spool screwed onto the horn"
  - id: linear_mass
    key: plant.linear_mass_g_per_mm
    value: 0.08
    range: [0.06, 0.1]
    low_reason: "1.5 g spacers on the 6 g/m backbone"
    high_reason: "2.8 g spacers (3D-printed discs of the larger radius)"
  - id: mode_frequency
    key: plant.mode_frequency_hz
    value: 2.5
    range: [1.5, 4.0]
    low_reason: "a 0.6 m cantilever of this mass and EI with slack tendons"
    high_reason: "the same arm stiffened by taut tendons"
  - id: mode_damping
    key: plant.mode_damping
    value: 0.08
    range: [0.03, 0.2]
    low_reason: "a steel backbone with tendons gliding freely in the spacers"
    high_reason: "tendon friction in 20 spacer holes per section"
  - id: camera_noise
    key: plant.camera_noise_mm
    value: 0.5
    range: [0.2, 1.5]
    low_reason: "A4tech PK7 (640 x 480) at about 1 m: 1.5 mm pixels, an LED centroid to 1/8 pixel"
    high_reason: "a whole pixel of triangulation error"
  - id: sines_per_servo
    key: excitation.sines_per_servo
    value: 4
    range: [2, 8]
    low_reason: "eq. (1) is a sum of sines: two is the fewest that makes it one"
    high_reason: "eight sines, past which the record's band is covered densely anyway"
  - id: excitation_band
    key: excitation.max_frequency_hz
    value: 0.5
    range: [0.25, 3.0]
    low_reason: "half the default: a slower record, nearer Sec. 3.2's semi-static sampling ('severe vibrations are prevented')"
    high_reason: "past the arm's first mode (2.5 Hz), so that the record holds the frequencies the relay finds the arm's ultimate cycle at (about 2.9 Hz)"
  - id: relay_amplitude
    key: control.relay_amplitude_mm
    value: 5.0
    range: [3.0, 10.0]
    low_reason: "the smallest relay whose swing (about 2 deg on a servo) clears the AX-12's 0.29 deg steps and compliance margin"
    high_reason: "a relay whose cycle (about 35 mm peak to peak) is still small against the workspace"
  - id: relay_hysteresis
    key: control.relay_hysteresis_mm
    value: 1.0
    range: [0.5, 2.0]
    low_reason: "the cameras' noise (0.5 mm): the least hysteresis that keeps noise from switching the relay"
    high_reason: "four times the noise, still well below the cycle's amplitude"
  - id: relay_samples
    key: control.relay_samples
    value: 600
    range: [300, 1200]
    low_reason: "15 s: a transient and about 30 cycles of the arm's mode"
    high_reason: "a minute of relay cycling, as long as a rig test would reasonably run"
  - id: far_margin
    key: control.far_margin_deg
    value: 5.0
    range: [0.0, 15.0]
    low_reason: "the far target on the edge of what the excited servo range reaches"
    high_reason: "its goals well inside the range, the target still far outside the training record"
  - id: jacobian_damping
    key: control.jacobian_damping
    value: 0.01
    range: [0.001, 0.1]
    low_reason: "barely damped: the pseudo-inverse of the straight arm's near-singular z direction"
    high_reason: "damped to a tenth of the smallest useful squared singular value (mm/deg)"
  - id: settle_band
    key: control.settle_band_mm
    value: 2.0
    range: [1.0, 5.0]
    low_reason: "twice the cameras' noise: the tightest band a measured tip can stay in"
    high_reason: "a band a figure at Fig. 13's scale shows as on the target"
# Readings (docs/ARCHITECTURE.md, "Readings"): where the text leaves a step open or states it two ways,
# each alternative as the config keys it changes from the default (the config as it is), run through the
# seed row; the readings matrix (results/p2_narx_fuzzy/readings.md) judges every claim and check row under each.
readings:
  - id: fuzzy_zti
    changes:
      control.scheduler: zti
    quote: K_i = K_p^2 / \alpha K_d
    section: Sec. 4, eq. (9) and Tables 3-5
    why: Eq. (9) and Tables 3-5 are Zhao, Tomizuka and Isaka's (1993), so their own inference (product firing, a rule's
      value where its S/B triangle reaches the firing degree, weighted average) is a natural reading. The default
      is MATLAB's Mamdani defaults because the scheduler is a Simulink fuzzy block (Figs. 8, 9) with sets "defined
      as triangular membership function in the defined" range.
  - id: fuzzy_singleton
    changes:
      control.scheduler: singleton
    quote: the output of the fuzzy logic controller generates the tuning parameters for the PID coefficients
    section: Sec. 4, Tables 3-5
    why: 'Read with the tables'' cells as crisp values (S = 0, B = 1, alpha 2..5, weighted average), the previous
      reading. Not the default: the text says the Kp, Kd and alpha sets "are defined as triangular membership function
      in the defined" range, not as singletons.'
  - id: fuzzy_integral_of_ki_e
    changes:
      control.integral: of_ki_e
    quote: The gains of PID in these hybrid controllers are tuned by incremental fuzzy logic controller.
    section: Sec. 1 (against eq. (7) in Sec. 4)
    why: 'With a scheduled Ki, the usual (incremental) gain-scheduled PID integrates Ki e dt, so a jump of Ki does
      not kick the output. The default is eq. (7) as printed, "g(e) = K_p e(t) + K_i \int_0^t e(t) dt + K_d \frac{d}{dt}
      e(t)": the current Ki times the integral of e.'
  - id: fuzzy_common_ku
    changes:
      control.ultimate_cycle: narx_linearised
      control.ultimate_gain: common_undamped
    quote: 'These coefficients are considered to be bounded and normalized as follows:'
    section: Sec. 4, eq. (6)
    why: 'An earlier reading of this repository: one Ku, Tu for the three axes closed together through the undamped
      pseudo-inverse of the model linearised at home. Not the default: it is not an experiment on the plant, and its
      Ku is set by the near-singular z direction of the straight home pose.'
  - id: ultimate_narx_linearised
    changes:
      control.ultimate_cycle: narx_linearised
    quote: the rule base is generated based on the previous knowledge of the system from the experiments conducted in the laboratory
    section: Sec. 4
    why: 'The paper gives no Kmin, Kmax and names no ultimate gain; Ku and Tu of the identified model linearised at home
      (each axis through the damped J^+, spectral radius 1 by bisection) are what a controller linked to the SI model
      could be set from without an experiment. Not the default: Zhao, Tomizuka and Isaka take Ku and Tu from an
      ultimate-gain test on the plant under control, and the model answers a step within one sample where the arm does
      not.'
  - id: ultimate_sine_arm
    changes:
      control.ultimate_cycle: sine_arm
    quote: In excitation with sine signals, the information is collected in a particular frequency and the model
      quality would be excellent in the selected frequency.
    section: Sec. 3.1
    why: 'Ku and Tu from sine tests on the arm at its phase crossover (common.sine_test), the relay''s cross-check:
      no describing function, so neither the relay''s amplitude nor its hysteresis enters. Not the default: the text
      names no test; the relay on the arm is the automatic form of the ultimate-gain test that ZTI''s ranges are fed
      from on a rig.'
  - id: ultimate_relay_model
    changes:
      control.ultimate_cycle: relay_narx
    quote: Then the control signals from PID controller are sent to the plant, which is the NARX model of the system.
    section: Sec. 4, Fig. 8
    why: 'The Simulink loop of Figs. 13, 14 runs on the NARX model, so the relay test could be run on the model the
      loop closes. Not the default: the ranges are the controller''s, meant for the robot (Sec. 5: "capable to be
      implemented in real-time"), and ZTI take them from the physical plant.'
  - id: ultimate_per_axis
    changes:
      control.ultimate_gain: per_axis
    quote: the output of the fuzzy logic controller generates the tuning parameters for the PID coefficients, which are labeled as  $K_p, K_d$  and  $KI$  in the figure
    section: Sec. 4, Fig. 9
    why: 'Three loops (x, y, z), so each could have its own ranges from its own relay test. Not the default: eq. (6) gives
      one range "K in [K_min, K_max]", and at the straight home pose the z loop has no cycle the relay can find (dz/dq
      = 0 there), so its Ku, Tu are not an ultimate cycle.'
  - id: ultimate_narx_linearised_pi
    changes:
      control.ultimate_cycle: narx_linearised
      control.terms: pi
    quote: G_c = K_p + \frac{K_i}{S} + K_d S
    section: Sec. 4, eq. (5)
    why: 'A combination: the linearised model''s Ku, Tu (reading ultimate_narx_linearised) with the derivative term
      dropped, to isolate the derivative''s part in that loop. Not a reading of the text, which keeps all three terms.'
  - id: ultimate_narx_linearised_pd
    changes:
      control.ultimate_cycle: narx_linearised
      control.terms: pd
    quote: G_c = K_p + \frac{K_i}{S} + K_d S
    section: Sec. 4, eq. (5)
    why: 'A combination: the linearised model''s Ku, Tu with the integral term dropped, to isolate the integral''s part
      in that loop. Not a reading of the text.'
  - id: terms_pi
    changes:
      control.terms: pi
    quote: G_c = K_p + \frac{K_i}{S} + K_d S
    section: Sec. 4, eq. (5)
    why: 'The derivative term dropped (gains scheduled as before), to isolate its part. Not a reading of the text,
      which keeps all three terms: a measurement.'
  - id: terms_pd
    changes:
      control.terms: pd
    quote: G_c = K_p + \frac{K_i}{S} + K_d S
    section: Sec. 4, eq. (5)
    why: 'The integral term dropped, to isolate its part. Not a reading of the text: a measurement.'
  - id: no_anti_windup
    changes:
      control.anti_windup: false
    quote: g(e) = K_p e(t) + K_i \int_0^t e(t) dt + K_d \frac{d}{dt} e(t)
    section: Sec. 4, eq. (7)
    why: 'Eq. (7) integrates the error without exception. Not the default: the goals are clipped to the servo range, and
      an integral that keeps growing while a goal is clipped winds up; holding it there is the usual practice, not
      the text''s.'
  - id: integral_rate_half
    changes:
      control.integral_scale: 0.5
    quote: K_i = K_p^2 / \alpha K_d
    section: Sec. 4, eq. (9)
    why: 'Not a reading of the text: eq. (9) fixes Ki, and this row halves it, nothing else changed, to measure what
      sets the near loop''s settling iteration (the first-order estimate: the error decays by (1 - Ki dt / (1 + Kp))
      per sample, so halving Ki about doubles the count).'
  - id: integral_rate_double
    changes:
      control.integral_scale: 2.0
    quote: K_i = K_p^2 / \alpha K_d
    section: Sec. 4, eq. (9)
    why: 'Not a reading of the text: this row doubles eq. (9)''s Ki, nothing else changed, the other end of the same
      measurement: whether a faster integral would bring the near loop''s settling towards the paper''s Fig. 13.'
  - id: narx_previous_inputs
    changes:
      narx.current_input: false
    quote: 'Where,  $\varphi(k)$  is the regression vector, which contains previous and current process input, previous model outputs, and previous prediction errors.'
    section: Sec. 3.3
    why: 'Table II''s 18 inputs are also two delays q(k-1), q(k-2) (the earlier regressor of this repository), a NARX
      with no direct term. Not the default: the text''s regressor "contains previous and current process input".'
  - id: far_as_published
    changes:
      control.far_placement: as_published
    quote: The second reference point is considered to be (200,400,100) mm, which is not trained and far from the trained workspace
    section: Sec. 5, Fig. 14
    why: 'The paper''s coordinates as they stand in our frame. Not the default: there the point is 130 mm above the
      base and 300 mm out, beyond any stroke the servos give, so "not settled" would hold for any controller; Sec. 5
      calls it "far from the trained workspace", not unreachable.'
  - id: feedforward
    changes:
      narx.network: feedforward
    quote: Nonlinear autoregressive network with exogenous inputs (NARX) is a recurrent dynamic network, with feedback
      connections enclosing several layers of the network.
    section: Sec. 3.3, Table II
    why: 'MATLAB''s narxnet, which this sentence and Table II''s 18-10-3 structure describe, is a plain two-layer
      feed-forward net with tapped delays. Not the default: the same paragraph names the trained net "CFFNN (cascade
      feed forward neural network)".'
  - id: random_division
    changes:
      narx.division: random
    quote: So the gathered data should be divided into separate training and testing data sets.
    section: Sec. 3.4
    why: 'MATLAB''s default dividerand (70/15/15 of one record, about 1959 training pairs) is what an unspecified
      division means in the paper''s tool. Not the default: Sec. 3.3 trains on "2798 data" and tests on "the validation
      data sets in the same operating range and number with train data", i.e. a second record.'
  - id: sample_time_6s
    changes:
      plant.sample_time_s: 6.0
      excitation.min_frequency_hz: 0.00016666666666666666
      excitation.max_frequency_hz: 0.004166666666666667
    quote: The sampling time is 6s, meaning that in 6 seconds, a complete series of input-output signals are sampled.
    section: Sec. 3.2
    why: 'Sec. 3.2 gives 6 s, chosen so that "the robot''s motion can be considered as semi-static": every sample
      (and every control iteration of Figs. 13, 14) is then a settled pose. Not the default: Sec. 3.3 states the training
      data''s "0.05 second sample time" outright, and at 6 s the 2.5 Hz mode and the servo speed limit play no part.'
  - id: excitation_to_mode
    changes:
      excitation.max_frequency_hz: 2.5
    quote: Sampling frequency should be selected considering that even the small variations in the system output can
      be captured.
    section: Sec. 3.1, eq. (1)
    why: 'Eq. (1) calls the sines'' omega_i "the sampling frequency", and this sentence asks for frequencies that
      capture small output variations: a band up to the arm''s first mode (2.5 Hz) lets the NARX see the fast dynamics
      the 0.05 s closed loop exercises (four 12.5 deg sines near 2.5 Hz also meet the 354 deg/s servo limit). Not
      the default: the record is meant to be semi-static, "severe vibrations are prevented" (Sec. 3.2).'
  - id: run_200_iterations
    changes:
      control.iterations: 200
    quote: the steady state is not reached completely even after 200 iteration
    section: Sec. 5, Fig. 14
    why: 'Fig. 14 is most plausibly a 200-iteration run, so convergence is judged up to iteration 200. Not the default:
      with 200 iterations "not settled after 200" can only hold by never settling (settling_iterations NaN), whereas
      300 leaves 100 iterations to tell the cases apart.'
  - id: servo_limit_full_range
    changes:
      control.servo_max_deg: 300.0
    quote: In the actuation system, six Dynamixel servo motors (AX-12) are used for applying the force to the tendons
    section: Sec. 2, Table 1
    why: 'The paper never says the controller''s goals are limited to the excited range; an AX-12 takes goals over
      0-300 deg, so only its own range clips them (and the integral hold fires far less often). Not the default: "the
      amplitudes should be chosen to cover all the feasible workspace of the system" (Sec. 3.1) makes the excited
      0-100 deg the feasible, identified range, and past it the NARX extrapolates.'
  - id: base_below_near_target
    changes:
      plant.base_x_mm: 100.0
      plant.base_y_mm: 200.0
    quote: The first reference point is considered to be (100,200,550) mm, which is near the trained workspace
    section: Sec. 5, Fig. 13
    why: 'The targets are in the cameras'' frame, which the paper does not relate to the arm; standing the arm straight
      below the near target is the simplest frame in which that target is "near the trained workspace". Not the default:
      the target pose is then almost straight, where dz/dq vanishes (the README''s reason for the (40, 150, -30) mm
      base).'

# The plants p2's own numbers allow (common.consistency, docs/ARCHITECTURE.md "Consistency"), declared before
# any run: the seventeen assumptions above drawn jointly from their priors (uniform on each range, the
# counts' integers equally likely, log-uniform on the tendon stiffness, the excitation band and the Jacobian's
# damping, whose ranges span ten times and more), each sample at its own seed, the seed row run at each.
consistency:
  reason: "p2 reports two kinds of number, the NARX model's error (Sec. 4, per axis) and how fast the fuzzy PID
    settles near the trained workspace (Fig. 13, on x and on all axes). One of each kind is calibrated on both
    sides where it has two: the model's error on x and y and the settling count on x. The model's error on z
    and the count on all three axes are held out: a plant that gives the paper's x and y fit and its x
    settling is asked whether it also gives the z fit and the all-axes settling, which the same model and
    controller produce."
  calibration: [narx.error_scale_x, narx.error_scale_y, control.near_iterations]
  held_out: [narx.error_scale_z, control.near_iterations_xyz]
  samples: 400            # at least 400; a row takes about 5 s, so the analysis is about 35 CPU minutes
  design_seed: 20261224   # the Latin hypercube's scramble and the samples' seeds
  closest_fraction: 0.1   # rule (b): the tenth of the samples nearest the calibration rows
  distance_cap: 2.302585  # ln 10: a calibration row ten times off (or without a value) counts no more than that

# Every number p4 reports, with its source; check rows are read from our result tables.
numbers:
- id: pressure.max
  what: "Maximum bellow pressure"
  source: Sec. II, IV-A
  value: 2
  unit: "bar"
  role: setting
- id: factorial.levels
  what: "Levels of the full-factorial design (0, 0.6, 1.2, 1.8)"
  source: Sec. V
  value: 4
  unit: "1"
  role: setting
- id: sl.lambda
  what: "Penalty of the SL algorithm"
  source: Sec. III-B
  value: 0.001
  unit: "1"
  role: setting
- id: mlp.learning_rate
  what: "MLP learning rate"
  source: Sec. V-A
  value: 0.01
  unit: "1"
  role: setting
- id: mlp.momentum
  what: "MLP momentum"
  source: Sec. V-A
  value: 0.5
  unit: "1"
  role: setting
- id: controller.eta
  what: "Learning rate of the gain update"
  source: Sec. V-B
  value: 0.01
  unit: "1"
  role: setting
- id: controller.sample_time
  what: "Controller sampling time"
  source: Sec. VI-A
  value: 0.05
  unit: "s"
  role: setting
- id: circle.radius
  what: "Circle radius"
  source: Sec. VI-A
  value: 115
  unit: "mm"
  role: setting
- id: circle.z
  what: "Circle height above the base plane"
  source: Sec. VI-A
  value: 165
  unit: "mm"
  role: setting
- id: circle.points
  what: "Circle points"
  source: Sec. VI-A
  value: 37
  unit: "1"
  role: setting
- id: double.d1
  what: "Diameter of the first circle"
  source: Sec. VI-B
  value: 46
  unit: "mm"
  role: setting
- id: double.d2
  what: "Diameter of the second circle"
  source: Sec. VI-B
  value: 25.5
  unit: "mm"
  role: setting
- id: lissajous.points
  what: "Lissajous points"
  source: Sec. VI-C
  value: 193
  unit: "1"
  role: setting
- id: table1.NN1.sl.train_mse
  what: "NN1 training MSE, SL (x1e-5)"
  source: Table 1
  value: 0.21
  unit: "1e-5"
  role: check
  reproduced: {table: tables/table1_networks.csv, row: NN1_SL, column: train_mse_1e5}
- id: table1.NN1.sl.val_mse
  what: "NN1 validation MSE, SL (x1e-5)"
  source: Table 1
  value: 0.37
  unit: "1e-5"
  role: check
  reproduced: {table: tables/table1_networks.csv, row: NN1_SL, column: val_mse_1e5}
- id: table1.NN1.sl.time
  what: "NN1 training time, SL"
  source: Table 1
  value: 81.29
  unit: "s"
  role: measured
  measured_in: "results/p4_bcm_hybrid/benchmarks/table1_times.csv"
- id: table1.NN1.mlp.train_mse
  what: "NN1 training MSE, MLP (x1e-5)"
  source: Table 1
  value: 4.98
  unit: "1e-5"
  role: check
  reproduced: {table: tables/table1_networks.csv, row: NN1_MLP, column: train_mse_1e5}
- id: table1.NN1.mlp.time
  what: "NN1 training time, MLP"
  source: Table 1
  value: 84.9
  unit: "s"
  role: measured
  measured_in: "results/p4_bcm_hybrid/benchmarks/table1_times.csv"
- id: table1.NN2.sl.train_mse
  what: "NN2 training MSE, SL (x1e-5)"
  source: Table 1
  value: 0.57
  unit: "1e-5"
  role: check
  reproduced: {table: tables/table1_networks.csv, row: NN2_SL, column: train_mse_1e5}
- id: table1.NN2.sl.val_mse
  what: "NN2 validation MSE, SL (x1e-5)"
  source: Table 1
  value: 0.71
  unit: "1e-5"
  role: check
  reproduced: {table: tables/table1_networks.csv, row: NN2_SL, column: val_mse_1e5}
- id: table1.NN2.sl.time
  what: "NN2 training time, SL"
  source: Table 1
  value: 74.25
  unit: "s"
  role: measured
  measured_in: "results/p4_bcm_hybrid/benchmarks/table1_times.csv"
- id: table1.NN2.mlp.train_mse
  what: "NN2 training MSE, MLP (x1e-5)"
  source: Table 1
  value: 13.67
  unit: "1e-5"
  role: check
  reproduced: {table: tables/table1_networks.csv, row: NN2_MLP, column: train_mse_1e5}
- id: table1.NN2.mlp.time
  what: "NN2 training time, MLP"
  source: Table 1
  value: 137
  unit: "s"
  role: measured
  measured_in: "results/p4_bcm_hybrid/benchmarks/table1_times.csv"
- id: table1.NN3.sl.train_mse
  what: "NN3 training MSE, SL (x1e-5)"
  source: Table 1
  value: 0.76
  unit: "1e-5"
  role: check
  reproduced: {table: tables/table1_networks.csv, row: NN3_SL, column: train_mse_1e5}
- id: table1.NN3.sl.val_mse
  what: "NN3 validation MSE, SL (x1e-5)"
  source: Table 1
  value: 1.03
  unit: "1e-5"
  role: check
  reproduced: {table: tables/table1_networks.csv, row: NN3_SL, column: val_mse_1e5}
- id: table1.NN3.sl.time
  what: "NN3 training time, SL"
  source: Table 1
  value: 78.61
  unit: "s"
  role: measured
  measured_in: "results/p4_bcm_hybrid/benchmarks/table1_times.csv"
- id: table1.NN3.mlp.train_mse
  what: "NN3 training MSE, MLP (x1e-5)"
  source: Table 1
  value: 7.16
  unit: "1e-5"
  role: check
  reproduced: {table: tables/table1_networks.csv, row: NN3_MLP, column: train_mse_1e5}
- id: table1.NN3.mlp.time
  what: "NN3 training time, MLP"
  source: Table 1
  value: 127
  unit: "s"
  role: measured
  measured_in: "results/p4_bcm_hybrid/benchmarks/table1_times.csv"
- id: table1.NN1.sl.hidden
  what: "NN1 best hidden size, SL"
  source: Table 1
  value: 24
  unit: "neurons"
  role: check
  reproduced: {table: tables/table1_networks.csv, row: NN1_SL, column: hidden}
- id: table1.NN2.sl.hidden
  what: "NN2 best hidden size, SL"
  source: Table 1
  value: 20
  unit: "neurons"
  role: check
  reproduced: {table: tables/table1_networks.csv, row: NN2_SL, column: hidden}
- id: table1.NN3.sl.hidden
  what: "NN3 best hidden size, SL"
  source: Table 1
  value: 20
  unit: "neurons"
  role: check
  reproduced: {table: tables/table1_networks.csv, row: NN3_SL, column: hidden}
- id: table2.fk
  what: "FK accuracy of the present work"
  source: Table 2
  value: 2.7
  unit: "mm"
  role: check
  reproduced: {table: tables/table2_accuracy.csv, row: present_project, column: fk_mm}
- id: table2.ik
  what: "IK accuracy of the present work"
  source: Table 2
  value: 3.2
  unit: "mm"
  role: check
  reproduced: {table: tables/table2_accuracy.csv, row: present_project, column: ik_mm}
- id: circle.0.5.e_min
  what: "Circle, closed loop 0.5 Hz: lowest e_n"
  source: Sec. VI-A, Fig. 13(c)
  value: -0.08
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: circle_circle_closed_0.5, column: e_min}
- id: circle.0.5.e_max
  what: "Circle, closed loop 0.5 Hz: highest e_n"
  source: Sec. VI-A, Fig. 13(c)
  value: 0.07
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: circle_circle_closed_0.5, column: e_max}
- id: circle.0.5.e_mean
  what: "Circle, closed loop 0.5 Hz: mean e_n (judged on the e_n range it sits in)"
  source: Sec. VI-A
  value: -0.0041
  unit: "1"
  role: check
  scale: 0.075
  reproduced: {table: tables/path_errors.csv, row: circle_circle_closed_0.5, column: e_mean}
- id: circle.0.33.e_min
  what: "Circle, closed loop 0.33 Hz: lowest e_n"
  source: Sec. VI-A, Fig. 13(c)
  value: -0.035
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: circle_circle_closed_0.33, column: e_min}
- id: circle.0.33.e_max
  what: "Circle, closed loop 0.33 Hz: highest e_n"
  source: Sec. VI-A, Fig. 13(c)
  value: 0.035
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: circle_circle_closed_0.33, column: e_max}
- id: circle.0.33.e_mean
  what: "Circle, closed loop 0.33 Hz: mean e_n (judged on the e_n range it sits in)"
  source: Sec. VI-A
  value: -0.0027
  unit: "1"
  role: check
  scale: 0.035
  reproduced: {table: tables/path_errors.csv, row: circle_circle_closed_0.33, column: e_mean}
- id: circle.0.2.e_min
  what: "Circle, closed loop 0.2 Hz: lowest e_n"
  source: Sec. VI-A, Fig. 13(c)
  value: -0.032
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: circle_circle_closed_0.2, column: e_min}
- id: circle.0.2.e_max
  what: "Circle, closed loop 0.2 Hz: highest e_n"
  source: Sec. VI-A, Fig. 13(c)
  value: 0.032
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: circle_circle_closed_0.2, column: e_max}
- id: circle.0.2.e_mean
  what: "Circle, closed loop 0.2 Hz: mean e_n (judged on the e_n range it sits in)"
  source: Sec. VI-A
  value: 0.0022
  unit: "1"
  role: check
  scale: 0.032
  reproduced: {table: tables/path_errors.csv, row: circle_circle_closed_0.2, column: e_mean}
- id: circle.reduction_0.5_0.33
  what: "Reduction of e_n from 0.5 to 0.33 Hz"
  source: Sec. VI-A
  value: 53
  unit: "%"
  role: check
  reproduced: {table: tables/update_rate_reductions.csv, row: circle_0.5_to_0.33, column: reduction_of_range_pct}
- id: circle.reduction_0.33_0.2
  what: "Reduction of e_n from 0.33 to 0.2 Hz"
  source: Sec. VI-A
  value: 8
  unit: "%"
  role: check
  reproduced: {table: tables/update_rate_reductions.csv, row: circle_0.33_to_0.2, column: reduction_of_range_pct}
- id: circle.time_0.5
  what: "Time to complete the circle at 0.5 Hz"
  source: Sec. VI-A
  value: 72
  unit: "s"
  role: check
  reproduced: {table: tables/path_errors.csv, row: circle_circle_closed_0.5, column: travel_time_s}
- id: circle.time_0.33
  what: "Time to complete the circle at 0.33 Hz"
  source: Sec. VI-A
  value: 108
  unit: "s"
  role: check
  reproduced: {table: tables/path_errors.csv, row: circle_circle_closed_0.33, column: travel_time_s}
  note: "36 intervals of 3 s (the paper's 60 control periods per update at 0.33 Hz)"
- id: double.0.5.first.e_min
  what: "Double circle, first circle, 0.5 Hz: lowest e_n"
  source: Sec. VI-B, Fig. 17(c)
  value: -0.09
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: double_first_closed_0.5, column: e_min}
- id: double.0.5.first.e_max
  what: "Double circle, first circle, 0.5 Hz: highest e_n"
  source: Sec. VI-B, Fig. 17(c)
  value: 0.07
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: double_first_closed_0.5, column: e_max}
- id: double.0.5.second.e_min
  what: "Double circle, second circle, 0.5 Hz: lowest e_n"
  source: Sec. VI-B, Fig. 17(c)
  value: -0.16
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: double_second_closed_0.5, column: e_min}
- id: double.0.5.second.e_max
  what: "Double circle, second circle, 0.5 Hz: highest e_n"
  source: Sec. VI-B, Fig. 17(c)
  value: 0.16
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: double_second_closed_0.5, column: e_max}
- id: double.0.33.first.e_min
  what: "Double circle, first circle, 0.33 Hz: lowest e_n"
  source: Sec. VI-B, Fig. 17(c)
  value: -0.06
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: double_first_closed_0.33, column: e_min}
- id: double.0.33.first.e_max
  what: "Double circle, first circle, 0.33 Hz: highest e_n"
  source: Sec. VI-B, Fig. 17(c)
  value: 0.04
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: double_first_closed_0.33, column: e_max}
- id: double.0.33.second.e_min
  what: "Double circle, second circle, 0.33 Hz: lowest e_n"
  source: Sec. VI-B, Fig. 17(c)
  value: -0.07
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: double_second_closed_0.33, column: e_min}
- id: double.0.33.second.e_max
  what: "Double circle, second circle, 0.33 Hz: highest e_n"
  source: Sec. VI-B, Fig. 17(c)
  value: 0.07
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: double_second_closed_0.33, column: e_max}
- id: double.reduction
  what: "Reduction of the mean error from 0.5 to 0.33 Hz"
  source: Sec. VI-B
  value: 70
  unit: "%"
  role: check
  reproduced: {table: tables/update_rate_reductions.csv, row: double_0.5_to_0.33, column: reduction_of_mean_abs_pct}
- id: lissajous.0.5.max
  what: "Lissajous, 0.5 Hz: bound of |e_n|"
  source: Sec. VI-C, Fig. 20(b)
  value: 0.1
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: lissajous_lissajous_closed_0.5, column: abs_e_max}
- id: lissajous.0.5.mean
  what: "Lissajous, 0.5 Hz: mean |e_n|"
  source: Sec. VI-C, Fig. 20(b)
  value: 0.055
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: lissajous_lissajous_closed_0.5, column: abs_e_mean}
- id: lissajous.0.33.max
  what: "Lissajous, 0.33 Hz: bound of |e_n|"
  source: Sec. VI-C, Fig. 20(b)
  value: 0.05
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: lissajous_lissajous_closed_0.33, column: abs_e_max}
- id: lissajous.0.33.mean
  what: "Lissajous, 0.33 Hz: mean |e_n|"
  source: Sec. VI-C, Fig. 20(b)
  value: 0.025
  unit: "1"
  role: check
  reproduced: {table: tables/path_errors.csv, row: lissajous_lissajous_closed_0.33, column: abs_e_mean}
- id: open_loop.error
  what: "Open-loop tip error (at the workspace boundary, 'nearly 7 mm in some instances')"
  source: Sec. V-A
  value: 7
  unit: "mm"
  role: check
  reproduced: {table: tables/path_errors.csv, row: circle_circle_open_0.33, column: tip_error_max_mm}
claims:
  - id: closed_beats_open
    text: '"The closed-loop control model gives a much better result than the open-loop controller" (Sec. VII), on every path, judged on the paper''s e_n (mean |e_n| per circle, eq. 49 for the Lissajous; the 3-D tip error is in path_errors beside it)'
    uses:
      c_open: {table: tables/path_errors.csv, row: circle_circle_open_0.33, column: abs_e_mean}
      c_closed: {table: tables/path_errors.csv, row: circle_circle_closed_0.33, column: abs_e_mean}
      d1_open: {table: tables/path_errors.csv, row: double_first_open_0.33, column: abs_e_mean}
      d1_closed: {table: tables/path_errors.csv, row: double_first_closed_0.33, column: abs_e_mean}
      d2_open: {table: tables/path_errors.csv, row: double_second_open_0.33, column: abs_e_mean}
      d2_closed: {table: tables/path_errors.csv, row: double_second_closed_0.33, column: abs_e_mean}
      l_open: {table: tables/path_errors.csv, row: lissajous_lissajous_open_0.33, column: abs_e_mean}
      l_closed: {table: tables/path_errors.csv, row: lissajous_lissajous_closed_0.33, column: abs_e_mean}
    holds_if: "c_closed < c_open and d1_closed < d1_open and d2_closed < d2_open and l_closed < l_open"
    margin: "min(c_open - c_closed, d1_open - d1_closed, d2_open - d2_closed, l_open - l_closed)"
  - id: slower_is_better
    text: '"the accuracy is much better for a lower update frequency" (Sec. VII): 0.33 Hz below 0.5 Hz on every path'
    uses:
      c5: {table: tables/path_errors.csv, row: circle_circle_closed_0.5, column: abs_e_mean}
      c3: {table: tables/path_errors.csv, row: circle_circle_closed_0.33, column: abs_e_mean}
      d5: {table: tables/path_errors.csv, row: double_second_closed_0.5, column: abs_e_mean}
      d3: {table: tables/path_errors.csv, row: double_second_closed_0.33, column: abs_e_mean}
      l5: {table: tables/path_errors.csv, row: lissajous_lissajous_closed_0.5, column: abs_e_mean}
      l3: {table: tables/path_errors.csv, row: lissajous_lissajous_closed_0.33, column: abs_e_mean}
    holds_if: "c3 < c5 and d3 < d5 and l3 < l5"
    margin: "min(c5 - c3, d5 - d3, l5 - l3)"
  - id: diminishing_returns
    text: '"by reducing the update frequency from 0.33 Hz to 0.20 Hz ... the normalized error reduced by only 8%" against 53% from 0.5 to 0.33 Hz (Sec. VI-A)'
    uses:
      first: {table: tables/update_rate_reductions.csv, row: circle_0.5_to_0.33, column: reduction_of_range_pct}
      second: {table: tables/update_rate_reductions.csv, row: circle_0.33_to_0.2, column: reduction_of_range_pct}
    holds_if: "second < first"
    margin: "first - second"
  - id: sl_beats_mlp
    text: '"the inverse solutions with SL algorithm-based NN model gives better result" (Sec. V-A), for all three networks'
    uses:
      nn1_sl: {table: tables/table1_networks.csv, row: NN1_SL, column: train_mse_1e5}
      nn1_mlp: {table: tables/table1_networks.csv, row: NN1_MLP, column: train_mse_1e5}
      nn2_sl: {table: tables/table1_networks.csv, row: NN2_SL, column: train_mse_1e5}
      nn2_mlp: {table: tables/table1_networks.csv, row: NN2_MLP, column: train_mse_1e5}
      nn3_sl: {table: tables/table1_networks.csv, row: NN3_SL, column: train_mse_1e5}
      nn3_mlp: {table: tables/table1_networks.csv, row: NN3_MLP, column: train_mse_1e5}
    holds_if: "nn1_sl < nn1_mlp and nn2_sl < nn2_mlp and nn3_sl < nn3_mlp"
    margin: "min(nn1_mlp - nn1_sl, nn2_mlp - nn2_sl, nn3_mlp - nn3_sl)"
  - id: within_1_5_percent
    text: '"for all the cases taken into account, the maximum normalized error that occurs is within +-1.5% of the manipulator length" (Sec. VII), at the lower update frequency: the largest radial error (e_n r_d per circle; for the Lissajous the planar distance eq. 49 normalises), in mm, against 1.5 % of the simulated trunk''s length L = 215 mm (plant.total_length_mm; the paper gives no L). The paper''s own circle range (+-0.035 of 115 mm: 4.0 mm) passes this only for L >= 269 mm (README)'
    uses:
      circle: {table: tables/path_errors.csv, row: circle_circle_closed_0.33, column: radial_error_max_mm}
      first: {table: tables/path_errors.csv, row: double_first_closed_0.33, column: radial_error_max_mm}
      second: {table: tables/path_errors.csv, row: double_second_closed_0.33, column: radial_error_max_mm}
      lissajous: {table: tables/path_errors.csv, row: lissajous_lissajous_closed_0.33, column: radial_error_max_mm}
    holds_if: "circle <= 0.015 * 215 and first <= 0.015 * 215 and second <= 0.015 * 215 and lissajous <= 0.015 * 215"
    margin: "0.015 * 215 - max(circle, first, second, lissajous)"
# Parameters neither the paper nor a datasheet of a named part gives (docs/ARCHITECTURE.md, "Assumptions");
# the robustness sweep moves each across its range.
assumptions:
  - id: trunk_length
    key: plant.total_length_mm
    value: 215.0
    range: [200.0, 300.0]
    low_reason: "the circle of Sec. VI-A (r 115 mm at z 165 mm, 201 mm from the base) must be reachable by a bent trunk of this length"
    high_reason: "a two-segment PBHA of ~150 mm segments; the paper's own circle errors pass the 1.5 % claim only from 269 mm"
  - id: bellow_offset
    key: plant.bellow_offset_mm
    value: 25.0
    range: [20.0, 35.0]
    low_reason: "bellows packed close around the central wire of a ~70 mm trunk (Fig. 2(b))"
    high_reason: "the bellows of a ~100 mm trunk base, the PBHA's widest section"
  - id: extension_gain
    key: plant.extension_mm_per_bar
    value: 20.0
    range: [10.0, 30.0]
    low_reason: "stiff bellows: 0..2 bar lengthens each by 20 mm, about 20 % of a segment"
    high_reason: "soft bellows: 60 mm over the 2 bar range, past which the central wire would slacken"
  - id: hysteresis_share
    key: plant.play_weights
    value: [0.15, 0.1, 0.08, 0.07]
    range: [[0.075, 0.05, 0.04, 0.035], [0.225, 0.15, 0.12, 0.105]]
    low_reason: "half the hysteretic share (20 % of the extension): Fig. 4's clusters would shrink to a few mm"
    high_reason: "1.5 times (60 %): the open-loop error would exceed the 'nearly 7 mm ... at the workspace boundary' of Sec. V-A everywhere"
  - id: pressure_lag
    key: plant.pressure_tau_s
    value: 0.5
    range: [0.3, 0.8]
    low_reason: "settling (4 tau) in 1.2 s, inside the 2 s the paper gives the base system (Sec. V-B)"
    high_reason: "settling in 3.2 s, past the 2 s of Sec. V-B and the 3 s update step"
  - id: sag
    key: plant.sag_rad_per_m
    value: 0.4
    range: [0.0, 0.8]
    low_reason: "no self-weight bending: the PBHA's polyamide stiffened by pressure carries its weight"
    high_reason: "twice the estimate: the 'residual bending due to self-weight' (Sec. V) makes the workspace visibly asymmetric"
  - id: length_noise
    key: plant.length_noise_mm
    value: 0.05
    range: [0.01, 0.2]
    low_reason: "a wire potentiometer's resolution on a 10-bit converter over ~100 mm"
    high_reason: "cable guides rubbing on the bellows' outside (Sec. II)"
  - id: marker_radius
    key: plant.marker_radius_mm
    value: 40.0
    range: [25.0, 60.0]
    low_reason: "markers on the bellows' circle (r_s = 25 mm)"
    high_reason: "markers on outriggers well clear of the trunk, as on Fig. 10(b)'s triangles"
  - id: base_bandwidth
    key: plant.base_bandwidth_hz
    value: 0.5
    range: [0.25, 1.0]
    low_reason: "the Robotino covers a step in about 4 s, past the 3 s update step"
    high_reason: "it covers a step in about 1 s, the omni-drive's quick response"
  - id: sway_frequency
    key: plant.sway_frequency_hz
    value: 1.5
    range: [0.8, 3.0]
    low_reason: "a soft ~0.2 m trunk with a gripper at its head"
    high_reason: "pressurised bellows stiffen the trunk (Sec. II)"
  - id: sway_damping
    key: plant.sway_damping
    value: 0.1
    range: [0.05, 0.3]
    low_reason: "a lightly damped polyamide beam"
    high_reason: "the 'high damping resulting from the material properties' the paper cites for its length responses (Sec. VI-A)"
  - id: weight_p
    key: controller.w_p
    value: 4.0e-5
    range: [1.0e-5, 1.0e-3]
    low_reason: "a quarter: the gain tuning of eq. (19) barely moves the gains"
    high_reason: "25 times: the paper's W_P is 'trial and error', and at the default the tuning's step eps eta_1 w_p lambda(H) is about 1e-3, so condition (43) sits near 0.998 and the gains hardly move; here the step is a few hundredths, where eq. (19) moves the gains visibly"
  - id: weight_i
    key: controller.w_i
    value: 1.0e-8
    range: [1.0e-9, 1.0e-7]
    low_reason: "a tenth: the integral's tuning (eq. 23) inert beside the proportional's"
    high_reason: "ten times: with e_I about n e over an update step of n = 40 to 100 samples, dK_I then outgrows dK_P (they match at w_i = w_p / n^2, 4e-9 to 2.5e-8)"
  - id: base_gain
    key: controller.k0
    value: 0.02
    range: [0.01, 0.04]
    low_reason: "half the critically damped fraction of the one-sample correction: a slower, over-damped loop"
    high_reason: "twice: an under-damped loop with the pressure lag"
  - id: preposition
    key: paths.preposition_steps
    value: 2
    range: [1, 4]
    low_reason: "one update step at the first point, as long as any other point gets"
    high_reason: "four: the trunk settled at the start before the timed run"
  - id: factorial_hold
    key: data.settle_samples
    value: 60
    range: [40, 100]
    low_reason: "2 s per pressure set: Sec. V's 'inputs ... at intervals of at least two seconds', the least the text allows"
    high_reason: "5 s: six time constants of the pressure lag at its high end (0.8 s), a steady state whatever the lag (Sec. V measures 'at a steady state')"
# Readings (docs/ARCHITECTURE.md, "Readings"): where the text leaves a step open or states it two ways,
# each alternative as the config keys it changes from the default (the config as it is), run through the
# seed row; the readings matrix (results/p4_bcm_hybrid/readings.md) judges every claim and check row under each.
readings:
  - id: training_poses_pcc
    changes:
      networks.training_poses: pcc_of_lengths
    quote: Here, the piecewise constant curvature model is used to find the pose of each PBHA segment from the length
      of the actuators.
    section: Sec. III-A
    why: Sec. V trains on the poses of the OptiTrack rigid bodies ("three rigid bodies ... were used to track the
      motion of the PBHA backbone"), which carry the self-weight sag, so they are the default; Sec. III-A also lets
      the segment poses come from PCC of the measured lengths, which never sees the sag.
  - id: posture_runtime_solver
    changes:
      networks.posture_selection: nearest_network
    quote: The penalty term and the squared network output are added to the empirical risk function to select a particular
      solution from multiple possible solutions.
    section: Sec. III-B
    why: 'A numerical IK at run time: the posture that reaches the tip through the PCC kinematics (eqs. 4-7) with the
      central wire''s length, nearest NN_1''s output in eq. (9)''s penalty. Not the default: the text puts eq. (9)''s
      penalty into the SL algorithm''s training risk of NN_1 and uses the network''s output, and finds numerical
      inverse solutions "too slow for real-time implementation" (Sec. I); the default uses NN_1''s output as it is.'
  - id: posture_nearest_previous
    changes:
      networks.posture_selection: nearest_previous
    quote: The hybrid method uses penalty parameters in the model-free step so that for a given initial tip pose and
      segment backbone shapes, the neighborhood pose on the robot tip trajectory is optimally selected from many possible
      solutions.
    section: Sec. III-B
    why: '"the neighborhood pose on the robot tip trajectory" can mean the posture nearest the previous path point''s,
      solved at run time as in posture_runtime_solver but anchored at the previous point''s posture (it drifts along
      the family of postures reaching the same tip).'
  - id: sl_without_output_change
    changes:
      networks.sl_output_change: false
    quote: \Delta\Omega = \|\Delta\mathbf{x}_1\|_2^2 + \|\Delta\mathbf{x}'_2\|_2^2, for NN_1
    section: Sec. III-B, eq. (9)
    why: 'The text does not say what the Delta in Delta Omega is taken between; the default reads it as the change of
      the network''s output from one training scenario to the next, in the order the factorial campaign applied them
      (the "neighborhood pose on the robot tip trajectory"). This reading drops the term, leaving lambda ||W2||^2 alone.'
  - id: table1_own_init_draws
    changes:
      networks.init_draws: own
    quote: The best performance (training and validation) with training duration for all three networks are given in
      Table 1.
    section: Sec. V-A, Table 1
    why: 'The text does not say whether Table 1''s SL and MLP trainings of one size start from the same weights. The
      default gives both the same initial W1 (common random numbers: the difference between an SL and an MLP row of one
      size is the algorithms'', not their draws''); this reading draws each algorithm''s own, as the workflow did
      before.'
  - id: p0_network
    changes:
      controller.p0_selection: network
    quote: Moreover, the NN model is also used to find an initial nominal actuation pressure set P_0 from the desired
      length of the actuators.
    section: Sec. IV-B
    why: 'P0 as the pressure network gives it for the IK''s lengths, no selection. Not the default: the next sentences
      select, among the solutions for the tip, the pressure set of "minimum pressure variation"; the network''s own
      set can lie outside [0, 2] bar (then eq. 11 clips it).'
  - id: p0_least_norm
    changes:
      controller.p0_selection: least_norm
    quote: Since the volumetric change in each bellow is negligible due to bending of the bellow, the actuation work
      under isothermal conditions is primarily due to pressure change, and the energy consumption is indirectly minimized.
    section: Sec. IV-B
    why: '"minimum pressure variation" read as the least pressure from zero gauge, the energy argument of the same
      paragraph taken from the atmosphere, rather than the least change from the pressures the valves hold as the
      update step starts (the default, "the minimum pressure variation required to reach a target position").'
  - id: double_circle_second_inside
    changes:
      paths.double_circle.second_inset_mm: 15.0
    quote: The base motion of the Robotino-XT, as shown in Fig. 16(b), is planned such that the desired target point
      on the smaller circular path comes within the workspace of the trunk with minimum base movement.
    section: Sec. VI-B
    why: 'The default reads "minimum base movement" as the base moving just far enough that each target of the
      second circle, relative to the base, lies on the workspace''s reach as the factorial tips sample it. The
      sampled reach is an estimate of the boundary (the campaign''s top level is 1.8 bar, not 2); this reading
      has the base bring the targets 15 mm inside it, which measures how much of the second circle''s rows is
      its placement on the boundary.'
  - id: double_circle_at_circle_height
    changes:
      paths.double_circle.height: fixed
    quote: The coordinates of the first circle are chosen from the workspace of the PBHA, and the coordinates of the
      smaller circle are chosen outside the workspace of the PHBA.
    section: Sec. VI-B
    why: 'The text gives the double circle no height; the default puts it at the height nearest the circle''s
      (Sec. VI-A, 165 mm) at which the whole first circle lies inside the sampled workspace''s ring. This reading
      runs it at 165 mm itself (fixed_z_mm), where the ring is narrower than the 46 mm circle and part of the
      first circle falls into the hole the ring leaves around the axis: the first circle is then not "chosen
      from the workspace".'
  - id: lissajous_at_circle_height
    changes:
      paths.lissajous.height: fixed
    quote: These circles lie within the workspace when the base frame origin is positioned at the center of the
      circle.
    section: Sec. VI-C
    why: 'The text gives the Lissajous no height; the default puts it where the circle of radius A2 that the base
      plan keeps the relative targets on lies furthest inside the sampled workspace''s ring. This reading runs it
      at the circle''s 165 mm (fixed_z_mm), where that circle is not inside the ring: it measures what the
      placement does to the Lissajous rows.'
  - id: pressure_estimate_restart
    changes:
      controller.pressure_estimate: restart
    quote: The required actuation pressures to attain the desired lengths are initially estimated by a NN model
      and are updated in each time step by model-free Jacobian regularization.
    section: Sec. I, Sec. IV-B eq. (12)
    why: 'Eq. (12), P_hat(t) = P_hat(t-1) + Delta P_hat(t), is one recursion, so the default carries the
      correction the PI has built (P_hat - P0) from one update step to the next, on the new step''s P0. "Initially
      estimated by a NN model" can also be read per target: P_hat restarted at each step''s P0, the correction
      dropped (the code before this reading was declared).'
  - id: sl_last_round
    changes:
      networks.sl_keep: last
    quote: Since both over-training and under-training affect the accuracy and stability of the network, the SL
      algorithm attempts to eliminate over-fitting and under-fitting of the network.
    section: Sec. III-B
    why: 'The default keeps the SL round of least validation MSE, which is how it reads "eliminate over-fitting";
      its reported validation MSE is then that of the record the round was chosen on, so it can fall below the
      training MSE (the paper''s lies above). This reading keeps the last of the 40 rounds.'
  - id: gains_reset_each_step
    changes:
      controller.gain_rule: reset
    quote: The K_P and K_I gain values of the controller are adjusted at the start of each update step using (22)
      and (23), and those are kept constant within an update step, i.e., motion from one point to the other.
    section: Sec. VI-A
    why: The gains "adjusted" at each step from the base gains K_P0 = k0 J^+ (K_I0 = 0), nothing carried over, with
      the error the step starts with for both e(t) and e(t+n). The default reads eq. (19) and "the proposed tuning
      process is repeated until ... dK_P and dK_I nearly approach zero" as accumulating. Which integral runs is a
      reading of its own.
  - id: full_jacobian
    changes:
      controller.block_diagonal_jacobian: false
    quote: Thus, the length of each segment (s_1, s_2) may vary at different instances; however, the total length
      ($L = s_1 + s_2$) of PBHA remains constant (see Fig. 2(c)).
    section: Sec. III-A
    why: Eq. (21) defines all 36 entries dl_mn/dP_op, and the central wire of Sec. III-A couples the segments, because
      pressurising one segment shortens the other. So the full network Jacobian is a faithful reading. The default
      follows Sec. IV-B's explicit statement that the off-diagonal 3x3 blocks are null.
  - id: integral_run_long
    changes:
      controller.integral: run_long
    quote: '$$\mathbf{e}_I(t) = \sum \mathbf{e}(t) = \left[\sum_{\zeta=1}^t \mathbf{e}_{11}(\zeta),'
    section: Sec. IV-B, eq. (15)
    why: 'Eq. (15) sums e from zeta = 1 to t, read here as from the run''s first sample, so that the integral
      carries every earlier point''s error into the current one. Not the default (the integral restarted at
      each update step): Sec. IV-B treats the path "as a piece-wise (or step-through) position control problem",
      each point a position problem of its own, "the integral control is only used to reduce steady-state
      error" in it, and eq. (24) lets the integral start at an adjustable t1.'
  - id: saturation_per_channel
    changes:
      controller.saturation: per_channel
    quote: If any $P_{mn} < 0$ bar then the particular input command is converted to 0 bar
    section: Sec. IV-A, eqs. (10)-(11)
    why: 'Each channel clipped to [0, 2] bar on its own, as a valve would clip it: then no pressure ever exceeds 2
      bar, eq. (11)''s uniform scaling never acts and epsilon is 1 throughout (the earlier code here). Not the
      default: eq. (11) scales the whole set by P_allowable / P_max when "one or more P_mn > 2 bar".'
  - id: no_anti_windup
    changes:
      controller.anti_windup: false
    quote: discrete-time integral $\mathbf{e}_I(t)$ are defined as (14) and (15), shown at the bottom of the page.
    section: Sec. IV-B
    why: The text defines e_I as the plain sum of eq. (15), with no anti-windup; the default holds the whole integral
      while any pressure is clipped, which the repository adds so that the integral does not wind up while a pressure
      sits at 0 or 2 bar.
  - id: no_base_inertia
    changes:
      plant.sway_frequency_hz: 50.0
    quote: Wherever the base movement will be utilized in this article, it would be assumed to be accurate, and any
      errors in tip position/trajectory would be assumed to be only due to the pneumatic actuated parts.
    section: Sec. II
    why: 'Under Sec. II''s assumption the base''s motion puts no inertia into the tip: a 50 Hz mode deflects by a
      / w^2, next to nothing. The default keeps the sway because Sec. VI-C blames the Lissajous errors on "inertia
      forces on the trunk, which is an un-modeled dynamics".'

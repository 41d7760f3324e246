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
  what: Scale of the estimation error in x (free run, validation record)
  source: Sec. 5 ('in the scale of 10e-3', read as 1e-3 m)
  value: 1.0
  unit: "mm"
  role: check
  reproduced: {table: tables/narx_fit.csv, row: validation_free_run_x, column: rmse_mm}
- id: narx.error_scale_y
  what: Scale of the estimation error in y (free run, validation record)
  source: Sec. 5 ('in the scale of 10e-3', read as 1e-3 m)
  value: 1.0
  unit: "mm"
  role: check
  reproduced: {table: tables/narx_fit.csv, row: validation_free_run_y, column: rmse_mm}
- id: narx.error_scale_z
  what: Scale of the estimation error in z (free run, validation record)
  source: Sec. 5 ('in the scale of 10e-3', read as 1e-3 m)
  value: 1.0
  unit: "mm"
  role: check
  reproduced: {table: tables/narx_fit.csv, row: validation_free_run_z, column: rmse_mm}
- id: control.near_iterations
  what: Iterations to converge to the near target (NARX loop, fuzzy PID)
  source: Sec. 5, Fig. 13 ('about 10 iterations')
  value: 10
  unit: "iterations"
  role: check
  reproduced: {table: tables/control_response.csv, row: narx_near_fuzzy, column: settling_iterations}
claims:
  - id: near_no_overshoot
    text: '"the controller ... converges to the desired position (x=100mm) without any overshoot" (Sec. 5, Fig. 13); read as x overshoot below 1 %'
    uses:
      overshoot: {table: tables/control_response.csv, row: narx_near_fuzzy, column: x_overshoot_pct}
    holds_if: "overshoot < 1"
  - id: near_fast
    text: '"converges ... after about 10 iterations" (Sec. 5); read as within 20 iterations'
    uses:
      iterations: {table: tables/control_response.csv, row: narx_near_fuzzy, column: settling_iterations}
    holds_if: "iterations <= 20"
  - id: far_not_settled
    text: '"in the second case, the steady state is not reached completely even after 200 iteration" (Sec. 5, Fig. 14)'
    uses:
      iterations: {table: tables/control_response.csv, row: narx_far_fuzzy, column: settling_iterations}
    holds_if: "not iterations <= 200"
  - id: far_no_overshoot
    text: '"In this case, the response also has no overshoot" (Sec. 5, Fig. 14); read as x overshoot below 1 %'
    uses:
      overshoot: {table: tables/control_response.csv, row: narx_far_fuzzy, column: x_overshoot_pct}
    holds_if: "overshoot < 1"
  - id: near_better_than_far
    text: '"the performance of the controller for the points near to the trained positions is much better" (Sec. 5)'
    uses:
      near: {table: tables/control_response.csv, row: narx_near_fuzzy, column: final_error_mm}
      far: {table: tables/control_response.csv, row: narx_far_fuzzy, column: final_error_mm}
    holds_if: "near < far"

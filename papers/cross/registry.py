"""The method-by-plant study's plants, methods, cells, tables and figures, named once: ``workflow.smk``,
the rule scripts and the tests iterate over these."""

from __future__ import annotations

from papers.cross.cells import METHODS, not_applicable
from papers.cross.siso import PLANT_BUILDERS

#: the SISO family's plants: name -> its paper
PLANTS = {name: paper for name, (paper, _) in PLANT_BUILDERS.items()}

#: every (method, plant) pair that runs, "method@plant"; the others are in NOT_APPLICABLE with the reason
CELLS = tuple(f"{m}@{p}" for p in PLANTS for m in METHODS if not not_applicable(m, p))
NOT_APPLICABLE = {f"{m}@{p}": not_applicable(m, p) for p in PLANTS for m in METHODS if not_applicable(m, p)}

#: each plant's own paper's published number of a method on its own rig: (method, plant, metric) ->
#: the ``reproduced`` cell of that paper's check row whose published value it is
OWN_RIG = {
    **{(f"p1_{m}", "p1_slack_wire", col): ("p1_kmpc", "tables/table2_angle_error.csv", f"slack_{m}", col)
       for m in ("kmpc", "nn", "method1") for col in ("mean_abs_error_rad", "std_abs_error_rad")},
    **{(f"p3_{m.lower()}", "p3_dc_motor", col): ("p3_dc_motor", "tables/table2_closed_loop.csv", m, col)
       for m in ("Koopman_1", "Koopman_2", "Koopman_3", "TF")
       for col in ("rise_time_s", "settling_time_s", "overshoot_pct", "rmse_rpm")},
}  # fmt: skip

TABLES = {
    "method_by_plant": "Each method on each SISO plant: its plant's task and the staircase, at the plant's "
    "config seed and over the seeds (mean, 95 % t interval), beside its own paper's number on its own rig",
    "claims": "What generalises: each claim at the config seeds and over the seeds (margin, 95 % interval)",
    "variants": "Each declared variant: the cells it reruns and every claim, at the config seeds and over "
    "the seeds, beside the default",
}

FIGURES = {
    "siso_responses": "Every SISO method on each SISO plant: the plant's own task (p1 Fig. 10's cosine, "
    "p3 Fig. 10's 50 RPM step) and the staircase, at the plant's config seed.",
}

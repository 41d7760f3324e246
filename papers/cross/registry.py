"""The method-by-plant study's plants, methods, cells, tables and figures, named once: ``workflow.smk``,
the rule scripts and the tests iterate over these."""

from __future__ import annotations

from dataclasses import dataclass

#: the SISO family's plants: name -> its paper (``siso.PLANT_BUILDERS`` builds each)
PLANTS = {"p1_slack_wire": "p1_kmpc", "p3_dc_motor": "p3_dc_motor"}


@dataclass(frozen=True)
class Method:
    """A method of the SISO family: its paper, its name there (the name its runs carry) and its recipe."""

    paper: str
    own_name: str
    recipe: str  # "sweep" (p1 eq. 29), "step" (p3 Sec. III-A) or "multisine" (p2 eq. 1)
    needs_kinematics: bool = False  # Method 1 is eq. (6), the geometry of a constant-curvature tube


METHODS = {
    "p1_kmpc": Method("p1_kmpc", "kmpc", "sweep"),
    "p1_nn": Method("p1_kmpc", "nn", "sweep"),
    "p1_method1": Method("p1_kmpc", "method1", "sweep", needs_kinematics=True),
    "p3_koopman_1": Method("p3_dc_motor", "Koopman_1", "step"),
    "p3_koopman_2": Method("p3_dc_motor", "Koopman_2", "step"),
    "p3_koopman_3": Method("p3_dc_motor", "Koopman_3", "step"),
    "p3_tf": Method("p3_dc_motor", "TF", "step"),
    "p2_fuzzy_pid": Method("p2_narx_fuzzy", "fuzzy_pid", "multisine"),
}

#: plants with the model a method needs, where not every plant has it
KINEMATIC_PLANTS = ("p1_slack_wire",)


def not_applicable(method: str, plant: str) -> str:
    """Why ``method`` cannot run on ``plant`` ('' where it can)."""
    if METHODS[method].needs_kinematics and plant not in KINEMATIC_PLANTS:
        return ("Method 1 is eq. (6), the motor angle from the wire geometry r / R1 of a constant-curvature "
                "tube; a DC motor has no kinematic model of that kind")  # fmt: skip
    return ""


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
    "method_by_plant": "Each method on each SISO plant: its plant's task and the staircase at the plant's "
    "config seed, beside its own paper's number on its own rig",
    "variants": "Each declared variant at the config seeds: the cells it reruns and every claim's margin, "
    "beside the default",
    "seed_sweep": "The seed sweep: each cell's metrics at each of the study's seeds",
    "seed_summary": "Each cell's metrics over the study's seeds: mean, 95 % t interval, failures",
    "claims": "What generalises: each claim at the config seeds and over the seeds (margin, 95 % interval)",
}

FIGURES = {
    "siso_responses": "Every SISO method on each SISO plant: the plant's own task (p1 Fig. 10's cosine, "
    "p3 Fig. 10's 50 RPM step) and the staircase, at the plant's config seed.",
}

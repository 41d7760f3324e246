"""The method-by-plant study's plants, methods, cells, tables and figures, named once: ``workflow.smk``,
the rule scripts and the tests iterate over these."""

from __future__ import annotations

from dataclasses import dataclass

#: every plant: name -> its paper (``siso.PLANT_BUILDERS``, ``task_space.PLANT_BUILDERS`` build them)
PLANTS = {"p1_slack_wire": "p1_kmpc", "p3_dc_motor": "p3_dc_motor",
          "p2_tendon_arm": "p2_narx_fuzzy", "p4_trunk": "p4_bcm_hybrid"}  # fmt: skip


@dataclass(frozen=True)
class Method:
    """A method of the study: its paper, its name there (the name its runs carry) and its recipe; the
    study's own baselines belong to no paper (``paper`` empty): the do-nothing baseline identifies nothing
    (recipe ``none``), the SIMC PI identifies on p3's step record (``RECIPE_PAPER``)."""

    paper: str
    own_name: str
    recipe: str  # "sweep" (p1 eq. 29), "step" (p3 III-A), "multisine" (p2 eq. 1), "factorial" (p4 Sec. V)
    offset_free: bool = False  # behind the study's offset-free correction (cells.OffsetFree)


METHODS = {
    "p1_kmpc": Method("p1_kmpc", "kmpc", "sweep"),
    "p1_nn": Method("p1_kmpc", "nn", "sweep"),
    "p1_method1": Method("p1_kmpc", "method1", "sweep"),  # no identification: the rig's design data
    "p1_kmpc_offset_free": Method("p1_kmpc", "kmpc", "sweep", offset_free=True),
    "p1_nn_offset_free": Method("p1_kmpc", "nn", "sweep", offset_free=True),
    "p1_method1_offset_free": Method("p1_kmpc", "method1", "sweep", offset_free=True),
    "p3_koopman_1": Method("p3_dc_motor", "Koopman_1", "step"),
    "p3_koopman_2": Method("p3_dc_motor", "Koopman_2", "step"),
    "p3_koopman_3": Method("p3_dc_motor", "Koopman_3", "step"),
    "p3_tf": Method("p3_dc_motor", "TF", "step"),
    "p2_fuzzy_pid": Method("p2_narx_fuzzy", "fuzzy_pid", "multisine"),
    "p4_hybrid_pi": Method("p4_bcm_hybrid", "hybrid_pi", "factorial"),
    "simc_pi": Method("", "simc_pi", "step"),  # the study's textbook PI, tuned on p3's step record (simc.py)
    "do_nothing": Method("", "do_nothing", "none"),  # the baseline: the input held at rest, no paper's
}

#: the two families: their plants and the methods that run on them (a method may be in both)
FAMILIES = {
    "siso": {"plants": ("p1_slack_wire", "p3_dc_motor"),
             "methods": ("p1_kmpc", "p1_nn", "p1_method1", "p3_koopman_1", "p3_koopman_2", "p3_koopman_3",
                         "p3_tf", "p2_fuzzy_pid", "do_nothing", "p1_kmpc_offset_free", "p1_nn_offset_free",
                         "p1_method1_offset_free", "simc_pi")},
    "task_space": {"plants": ("p2_tendon_arm", "p4_trunk"), "methods": ("p2_fuzzy_pid", "p4_hybrid_pi",
                                                                       "do_nothing")},
}  # fmt: skip


#: the paper whose recipe each recipe name is (its config says how long the record is and how it is sampled)
RECIPE_PAPER = {"sweep": "p1_kmpc", "step": "p3_dc_motor", "multisine": "p2_narx_fuzzy",
                "factorial": "p4_bcm_hybrid"}  # fmt: skip


def family_of(plant: str) -> str:
    """The family ``plant`` belongs to."""
    return next(f for f, spec in FAMILIES.items() if plant in spec["plants"])


#: each family's (method, plant) pairs, "method@plant": every method runs on every plant of its family
CELLS = tuple(f"{m}@{p}" for spec in FAMILIES.values() for p in spec["plants"] for m in spec["methods"])
#: each family's cells
FAMILY_CELLS = {f: tuple(c for c in CELLS if c.split("@")[1] in spec["plants"])
                for f, spec in FAMILIES.items()}  # fmt: skip

#: p4's own task's row of its path-error table (the circle, closed loop, 0.33 Hz)
P4_CIRCLE = "circle_circle_closed_0.33"

#: each plant's own paper's published number of a method on its own rig: (method, plant, metric) ->
#: the ``reproduced`` cell of that paper's check row whose published value it is
OWN_RIG = {
    **{(f"p1_{m}", "p1_slack_wire", col): ("p1_kmpc", "tables/table2_angle_error.csv", f"slack_{m}", col)
       for m in ("kmpc", "nn", "method1") for col in ("mean_abs_error_rad", "std_abs_error_rad")},
    **{(f"p3_{m.lower()}", "p3_dc_motor", col): ("p3_dc_motor", "tables/table2_closed_loop.csv", m, col)
       for m in ("Koopman_1", "Koopman_2", "Koopman_3", "TF")
       for col in ("rise_time_s", "settling_time_s", "overshoot_pct", "rmse_rpm")},
    **{("p4_hybrid_pi", "p4_trunk", col): ("p4_bcm_hybrid", "tables/path_errors.csv", P4_CIRCLE, col)
       for col in ("e_min", "e_max", "e_mean")},
}  # fmt: skip

#: each cell on its own paper's plant whose metric is a cell of that paper's own result table, where the
#: paper publishes no number of it (p2's are of the loop on the identified model, not on the arm):
#: (method, plant, metric) -> (paper, table, row, column); the tests check the two are equal
OWN_RUN = {
    **{("p2_fuzzy_pid", "p2_tendon_arm", col): ("p2_narx_fuzzy", "tables/control_response.csv",
                                                "arm_near_fuzzy", col)
       for col in ("settling_iterations", "x_overshoot_pct", "final_error_x_mm", "final_error_mm")},
    **{("p4_hybrid_pi", "p4_trunk", col): ("p4_bcm_hybrid", "tables/path_errors.csv", P4_CIRCLE, col)
       for col in ("e_range", "abs_e_mean", "tip_error_mean_mm")},
}  # fmt: skip

TABLES = {
    "method_by_plant": "Each method on each plant of its family: the plant's task and the staircase at the "
    "plant's config seed, beside its own paper's number on its own rig",
    "variants": "Each declared variant at the config seeds: the cells it reruns and every claim's margin, "
    "beside the default",
    "seed_sweep": "The seed sweep: each cell's metrics at each of the study's seeds",
    "seed_summary": "Each cell's metrics over the study's seeds: mean, 95 % t interval, failures",
    "claims": "What generalises: each claim at the config seeds and over the seeds (margin, 95 % interval)",
}

FIGURES = {
    "siso_responses": "Every SISO method on each SISO plant: the plant's own task (p1 Fig. 10's cosine, "
    "p3 Fig. 10's 50 RPM step) and the staircase, at the plant's config seed.",
    "task_space_responses": "Every task-space method on each task-space plant: the plant's own task (p2 "
    "Fig. 13's near target, p4 Fig. 13's 0.33 Hz circle) and the staircase of tip targets, at the plant's "
    "config seed.",
}

#: the family each figure draws
FIGURE_FAMILY = {"siso_responses": "siso", "task_space_responses": "task_space"}


def figure_cells(figure: str) -> tuple[str, ...]:
    """The cells a figure of the study draws: those of its family."""
    return FAMILY_CELLS[FIGURE_FAMILY[figure]]

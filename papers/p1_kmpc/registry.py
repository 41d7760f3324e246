"""p1's runs, tables and figures, named once: ``workflow.smk``, the rule scripts and the tests iterate
over these. Each run names the config sections it reads (its rule receives only those, so changing
another key does not rerun it) and the models it needs."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Run:
    """One recorded experiment: ``kind`` picks the experiment function, ``method`` its controller."""

    kind: str  # fig6 | cosine | targets | selective
    method: str
    sections: tuple[str, ...]
    models: tuple[str, ...] = ()  # of "kmpc", "nn": the identified models it runs


_PLANT = ("seed", "plant")
_M1 = ("method1",)  # eq. 6's design geometry
_KMPC = ("mpc", "verification")  # the K-MPC command: eq. (28)'s weights, run as Fig. 9 runs it

RUNS = {
    "fig6_tight_method1": Run("fig6", "method1", (*_PLANT, "validation_tight")),
    "cosine_method1": Run("cosine", "method1", (*_PLANT, *_M1, "cosine")),
    "cosine_nn": Run("cosine", "nn", (*_PLANT, "cosine"), ("nn",)),
    "cosine_kmpc": Run("cosine", "kmpc", (*_PLANT, "cosine", *_KMPC), ("kmpc",)),
    # ablation (README): the plain receding-horizon KMPC
    "cosine_kmpc_first_input": Run("cosine", "kmpc_first_input", (*_PLANT, "cosine", "mpc"), ("kmpc",)),
    # bound (README): the inverse that knows the loop's branches
    "cosine_branch_oracle": Run("cosine", "branch_oracle", (*_PLANT, "cosine", "mpc")),
    "targets_method1": Run("targets", "method1", (*_PLANT, *_M1, "targets")),
    "targets_kmpc": Run("targets", "kmpc", (*_PLANT, "targets", *_KMPC), ("kmpc",)),
    "selective_tight": Run(
        "selective", "tight", (*_PLANT, *_M1, "identification", "selective", "cosine", *_KMPC)
    ),
    "selective_slack": Run(
        "selective", "slack", (*_PLANT, *_M1, "identification", "selective", "cosine", *_KMPC)
    ),
}

#: every run writes one Rerun recording, named like it
RECORDINGS = list(RUNS)

#: the seed sweep: Table II and Fig. 11 at each of these seeds (rule p1_seed_row, one per seed; the config
#: seed, 1, is the first)
SWEEP_SEEDS = tuple(range(1, 31))

#: the paper's figures (and the supplements that explain a result), file stem -> caption
FIGURES = {
    "fig04_selective_scheme": "Fig. 4: the selective scheme run end to end, tight and slack wires.",
    "fig06_tight_validation": "Fig. 6: Method 1 against the camera with tight wires: angle, tip and errors.",
    "fig07_identification_data": "Fig. 7: the eq. (29) sweep, nine times, slack and tight wires.",
    "fig08_one_step_prediction": "Fig. 8: one-step prediction of the Koopman predictor on its data.",
    "fig09_mpc_verification": "Fig. 9: K-MPC run on the identified model, initial to target angle.",
    "fig10_cosine_comparison": "Fig. 10: the cosine reference of eq. (30), slack wires: Method 1, NN, K-MPC.",
    "fig11_random_targets": "Fig. 11: 21 random distal targets, slack wires, Method 1 against K-MPC.",
    "fig10s_inverse_maps": "Fig. 10 (supplement): each method's command against the slack loop's branches.",
}


@dataclass(frozen=True)
class Table:
    rule: str  # the rule that writes it (p1_<rule>)
    title: str


#: every result table, file stem -> the rule writing it and its title; rule p1_tables builds each of its
#: own with the function of the same name in ``result_tables.py``
TABLES = {
    "identification": Table("identify", "Identification summary (Sec. IV-C, IV-D)"),
    "table2_angle_error": Table("tables", "Table II: angle error of the control algorithms"),
    "fig6_tight_validation": Table("tables", "Fig. 6: Method 1 with tight wires"),
    "fig8_fig9_kmpc": Table("tables", "Figs. 8 and 9: one-step prediction and MPC verification on the model"),
    "fig11_targets": Table("tables", "Fig. 11: 21 random targets, slack wires (rad, mm, mm)"),
    "selective_scheme": Table("tables", "Selective scheme (Fig. 4) on the cosine reference"),
    "inverse_maps": Table(
        "tables", "Each method's command for a reference angle, against the slack loop (motor rad; README)"
    ),
    "method1_error_profile": Table("tables", "Where Method 1 errs on the slack cosine (Sec. V, Fig. 10)"),
    "seed_sweep": Table("seeds", "Table II and Fig. 11 over seeds, each claim judged at each seed"),
    "seed_summary": Table(
        "seeds", "Seed sweep summary: mean, 95 % interval, median; claims: fraction of seeds"
    ),
    "ablation_excitation": Table(
        "ablation", "Excitation ablation (not in the paper): slack cosine, sweep or random-step data"
    ),
    "ablation_identification": Table(
        "ablation", "Identification ablation: eq. (27)'s normalisation and the ridge rule (slack sweep)"
    ),
    "ablation_camera": Table("ablation", "Camera ablation: the tip noise of Sec. IV-A's camera chain"),
    "ablation_ridge": Table(
        "ablation", "What Figs. 8 and 9 test: fixed ridges, the config's R and R next to none (slack sweep)"
    ),
}


def tables_of(rule: str) -> list[str]:
    """The tables rule p1_``rule`` writes."""
    return [name for name, t in TABLES.items() if t.rule == rule]

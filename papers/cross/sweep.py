"""The study's sweep: every cell at each of the study's seeds (rule ``cross_seed_cell``) and each declared
variant's cells at their plants' config seeds (``cross_variant_cell``), tabled per seed, summarised per cell
and metric, its claims judged over the seeds and under each variant (rule ``cross_seed_tables``).
Built by its own target (``cross_sweep``; ``robustness`` builds it with the papers' sweeps), not by
``snakemake all``, and committed with the hash of its inputs, which ``scripts/sweep_hash.py check``
compares with today's, as the papers' sweeps are (docs/ARCHITECTURE.md, "Robustness")."""

from __future__ import annotations

from papers.cross.configs import cell_configs
from papers.cross.registry import CELLS

#: the committed tables of the sweep, in results/cross/
SEED_TABLES = ("seed_sweep", "seed_summary", "claims", "variants", "family_scores", "improvement",
               "structure")

#: the budget curve's table and its figure per family (``papers.cross.budgets``, rule ``cross_budget_tables``)
BUDGET_TABLE = "budget_curve"
BUDGET_FIGURES = {"siso": "figures/budget_curve_siso", "task_space": "figures/budget_curve_task_space"}

#: the titles of the sweep's tables that only the sweep writes (the others': ``papers.cross.registry.TABLES``)
SEED_TABLE_TITLES = {
    "family_scores": "Each family's methods over its plants and seeds: interquartile mean of the staircase "
    "error normalised by doing nothing (0 perfect, 1 no better than rest), stratified bootstrap 95 % "
    "interval",
    "improvement": "Each family's pairs of methods: the probability that X's normalised staircase error is "
    "below Y's over the family's plants and seeds, stratified bootstrap 95 % interval",
    "budget_curve": "Each method that identifies, on each plant of its family, at each identification budget "
    "of the grid: the samples its recipe collected and the staircase error normalised by doing nothing (0 "
    "perfect, 1 no better than rest), median over the seeds with a distribution-free 95 % interval",
    "structure": "Model x structure on the SISO plants: each of p1's models static and behind the "
    "offset-free correction, and their paired difference (positive where the correction helps), medians "
    "over the seeds with distribution-free 95 % intervals",
}

#: the rule scripts the sweep runs
SCRIPTS = ("papers/cross/scripts/cell.py", "papers/cross/scripts/seed_tables.py",
           "papers/cross/scripts/budget_tables.py")

#: the command that rebuilds the sweep and the report that shows it
REFRESH_COMMAND = "bash run.sh sweep cross"

#: the test command checks the sweep by its hash (15 cells at ten seeds and 16 variant cells, about four
#: CPU minutes), and regenerates every cell at its plant's config seed in `all`, which a test compares with
#: the sweep's rows at those seeds
REBUILT_BY_TEST = False


def sweep_outputs() -> list[str]:
    """Every file the sweep writes under results/ that is committed (the seed cells' JSON is not)."""
    tables = [f"results/cross/{t}.{e}" for t in (*SEED_TABLES, BUDGET_TABLE) for e in ("csv", "md")]
    return tables + [f"results/cross/{f}.{e}" for f in BUDGET_FIGURES.values() for e in ("png", "pdf")]


def sweep_hash(paper_cfgs: dict, cross_cfg: dict) -> str:
    """The hash of everything the sweep is computed from: the code its rules run (scripts and the project
    modules they import: every method's and plant's), the study's published.yaml (its claims), the locked
    library versions, the config sections every cell reads (the papers' seeds among them) and the study's
    own config (its seeds, recipes and variants)."""
    from common.robustness import inputs_hash
    from common.rule_inputs import code_inputs

    files = [*code_inputs(*SCRIPTS), "papers/cross/published.yaml", "requirements.lock"]
    settings = {
        "cells": {cell: cell_configs(*cell.split("@"), paper_cfgs) for cell in CELLS},
        "cross": cross_cfg,
    }
    return inputs_hash(files, settings)

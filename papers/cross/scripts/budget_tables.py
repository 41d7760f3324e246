"""Rule cross_budget_tables: the identification budget curve (``papers.cross.budgets``): per family, plant,
method and budget of the grid, the samples its recipe collected and the median normalised staircase error
over the study's seeds with its distribution-free 95 % interval (``budget_curve.csv|md``, stamped with the
sweep's inputs hash as the sweep's other tables), and a figure per family: the score against the samples,
one panel per plant."""

import json
import math
from pathlib import Path

import numpy as np

from common.plotting import new_figure, save_figure
from common.robustness import HASH_LINE
from common.seeds import median_ranks
from common.tables import write_table
from common.workflow import rule_logger
from papers.cross import budgets, study
from papers.cross.palette import COLORS
from papers.cross.registry import FAMILIES
from papers.cross.sweep import SEED_TABLE_TITLES


def _number(value) -> float:
    """A table cell as a number for the plot: a word (no value, unbounded) as NaN, not drawn."""
    return float(value) if isinstance(value, float | int) else math.nan


def curve_figure(rows: list[dict], family: str, seeds: int, failed_runs: str, out: Path) -> None:
    plants = FAMILIES[family]["plants"]
    fig, axes = new_figure(1, len(plants), figsize=(5.2 * len(plants), 4.2), squeeze=False)
    for ax, plant in zip(axes[0], plants, strict=True):
        for method in budgets.budget_methods(family):
            mine = [r for r in rows if r["plant"] == plant and r["method"] == method]
            x = np.array([r["samples"] for r in mine], float)
            y, lo, hi = (np.array([_number(r[k]) for r in mine]) for k in
                         ("score_median", "score_ci_low", "score_ci_high"))  # fmt: skip
            ax.plot(x, y, "o-", color=COLORS[method], lw=1.2, ms=3.5, label=method)
            ax.fill_between(x, lo, hi, color=COLORS[method], alpha=0.12, lw=0)
        ax.axhline(1.0, color="black", lw=0.8, ls="--", label="do nothing (1)")
        ax.set(xscale="log", yscale="log", xlabel="identification samples on the plant",
               ylabel="staircase error / do-nothing's (median, 95 % interval)", title=plant)  # fmt: skip
    axes[0][0].legend(loc="best", fontsize=7, ncol=2)
    interval = "" if median_ranks(seeds) is not None else "; too few for a distribution-free 95 % interval"
    fig.suptitle(f"Method-by-plant study, {family} family: error against identification budget "
                 f"({seeds} seeds{interval}; a failed run scores as {failed_runs})")
    save_figure(fig, out)


def main(smk):
    log = rule_logger(smk)
    seeds, failed_runs = smk.params.seeds, smk.params.statistics["failed_runs"]
    cells = {name: study.read_cell(json.loads(Path(path).read_text()))
             for name, path in zip(smk.params.budget_cells, smk.input.cells, strict=True)}  # fmt: skip
    rest = study.read_cells(smk.input.rest)
    rows = budgets.curve_rows(cells, rest, seeds, failed_runs)  # seeds: each family's (``budget_seeds``)
    stem = Path(smk.output.table).with_suffix("")
    write_table(rows, stem, title=SEED_TABLE_TITLES["budget_curve"])
    md = stem.with_suffix(".md")
    md.write_text(md.read_text() + "\n" + HASH_LINE.format(digest=smk.params.inputs_hash,
                                                          command=smk.params.refresh) + "\n")  # fmt: skip
    for family in smk.params.budgets:
        curve_figure([r for r in rows if r["family"] == family], family, len(seeds[family]), failed_runs,
                     Path(smk.output[f"figure_{family}"]))  # fmt: skip
    log.info("budget curve: %d rows", len(rows))


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

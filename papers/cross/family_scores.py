"""Each family's methods over all its plants and seeds (``common.aggregates``, after rliable): the staircase
error every plant of the family runs, normalised by the do-nothing baseline's on the same plant draw and
noise, its interquartile mean per method and the probability that one method's error is below another's,
each with a stratified bootstrap interval.

A normalised score is the method's staircase error over the do-nothing baseline's at the same plant and
seed: 0 is a perfect staircase, 1 is no better than leaving the input at rest. A run without a staircase
error (its identification or its staircase failed) is an outcome, scored by the config's
``statistics.failed_runs``: ``do_nothing`` (the plant is left at rest: score 1) or ``worst`` (score plus
infinity, below every run that gave a number); both interquartile means are tabled, the probability of
improvement uses the configured one.
"""

from __future__ import annotations

import math

import numpy as np

from common.aggregates import interquartile_mean, probability_of_improvement, stratified_bootstrap
from common.seeds import cell
from common.workflow import rng_for
from papers.cross.registry import FAMILIES

#: each family's shared task and the metric scored on it (the SISO staircase in % of the output range, the
#: task-space one in mm at the tip)
FAMILY_SCORE = {"siso": "stairs_mean_abs_error_pct", "task_space": "stairs_tip_error_mean_mm"}

#: how a run without a staircase error is scored: as the plant left at rest, or as the worst of all
FAILED_SCORE = {"do_nothing": 1.0, "worst": math.inf}


def resample_stream(statistics: dict, family: str):
    """The bootstrap's generator for one of a family's intervals: one stream per family, never per method or
    pair, so every interval of the family resamples the same seeds in the same order (the methods ran on the
    same plant draws and noise at a seed; their intervals keep that pairing)."""
    return rng_for(statistics["bootstrap_seed"], f"bootstrap_{family}")


def normalised_scores(cells: dict, family: str, seeds: list[int], failed_runs: str) -> tuple:
    """The family's scores: per plant an array (seeds x methods) of normalised staircase errors, the
    methods in their column order, and per method the runs without a score (``FAILED_SCORE`` in their
    place)."""
    metric, methods = FAMILY_SCORE[family], list(FAMILIES[family]["methods"])
    tasks, failed = [], dict.fromkeys(methods, 0)
    for plant in FAMILIES[family]["plants"]:
        table = np.empty((len(seeds), len(methods)))
        for i, seed in enumerate(seeds):
            rest = cells[f"do_nothing@{plant}"]["seeds"][str(seed)]["metrics"][metric]
            if not (math.isfinite(rest) and rest > 0):
                raise ValueError(f"do_nothing@{plant} seed {seed}: {metric} {rest} cannot normalise a score")
            for j, method in enumerate(methods):
                value = cells[f"{method}@{plant}"]["seeds"][str(seed)]["metrics"].get(metric, math.nan)
                if math.isfinite(value):
                    table[i, j] = value / rest
                else:
                    table[i, j], failed[method] = FAILED_SCORE[failed_runs], failed[method] + 1
        tasks.append(table)
    return tasks, methods, failed


def score_rows(cells: dict, seeds: list[int], statistics: dict) -> list[dict]:
    """Per family and method: the interquartile mean of its normalised staircase errors over every plant
    and seed of the family, with its stratified bootstrap 95 % interval, under each scoring of a failed
    run; its failed runs; sorted by the configured scoring's mean."""
    rows, resamples = [], statistics["bootstrap_resamples"]
    for family in FAMILIES:
        scored = {how: normalised_scores(cells, family, seeds, how) for how in FAILED_SCORE}
        _, methods, failed = scored["do_nothing"]
        runs = len(seeds) * len(FAMILIES[family]["plants"])
        family_rows = []
        for j, method in enumerate(methods):
            row = {"family": family, "method": method, "score": FAMILY_SCORE[family]}
            for how, (tasks, _, _) in scored.items():
                column = [t[:, j] for t in tasks]
                rng = resample_stream(statistics, family)
                low, high = stratified_bootstrap(interquartile_mean, column, resamples, rng)
                name = f"iqm_failed_as_{how}"
                row |= {name: interquartile_mean(np.concatenate(column)), f"{name}_ci95_low": low,
                        f"{name}_ci95_high": high}  # fmt: skip
            row |= {"failed_runs": failed[method], "runs": runs}
            family_rows.append(row)
        key = f"iqm_failed_as_{statistics['failed_runs']}"
        rows += sorted(family_rows, key=lambda r: r[key])
    return [{k: cell(v) if isinstance(v, float) else v for k, v in r.items()} for r in rows]


def improvement_rows(cells: dict, seeds: list[int], statistics: dict) -> list[dict]:
    """Per family, each pair of its methods (X, Y in the family's order): the probability that X's
    normalised staircase error is below Y's (``common.aggregates.probability_of_improvement``, failed runs
    scored as the config says) with its stratified bootstrap 95 % interval; above 0.5 favours X."""
    rows = []
    for family in FAMILIES:
        tasks, methods, failed = normalised_scores(cells, family, seeds, statistics["failed_runs"])
        for i, x in enumerate(methods):
            for j, y in enumerate(methods[i + 1 :], start=i + 1):

                def poi(resampled, i=i, j=j):
                    x_runs, y_runs = [t[:, i] for t in resampled], [t[:, j] for t in resampled]
                    return probability_of_improvement(x_runs, y_runs)

                rng = resample_stream(statistics, family)
                low, high = stratified_bootstrap(poi, tasks, statistics["bootstrap_resamples"], rng)
                rows.append({"family": family, "x": x, "y": y, "p_x_below_y": poi(tasks), "ci95_low": low,
                             "ci95_high": high, "x_failed_runs": failed[x], "y_failed_runs": failed[y],
                             "failed_runs_scored_as": statistics["failed_runs"]})  # fmt: skip
    return rows

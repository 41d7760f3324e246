"""The study's identification budgets: how many plant samples each method's recipe collects, each recipe's
record set to a budget of the family's grid (config.yaml ``budgets``), and the curve of the family's score
against the budget.

A recipe's budget is the number of samples its records hold on the plant, counted as its paper counts
them:

- p1's eq. (29) sweep (``sweep``): its 81 commands, each held one sample on p1's wire (p1's own
  collection) or ``recipes.sweep_hold_samples`` on another plant, played ``identification.repetitions``
  times. At a budget the repetitions are the nearest whole number, at least one: one sweep on the motor
  is already 405 samples, so the motor's two smallest budgets collect that (the table states it).
- p3's full-input step (``step``, also the SIMC PI's): ``collect.duration_s`` over p3's sample time, 100
  samples in p3 (the intervals of its 10 s record after the start); at a budget exactly that many.
- p2's eq. (1) multi-sine (``multisine``): its training and validation records, ``excitation.samples``
  each (2 x 2800 in p2, the first sample of each at rest); at a budget half of it each, the nearest
  whole number.
- p4's factorial campaign (``factorial``): its 4^6 pressure sets (goals on p2's arm), each held
  ``data.settle_samples`` (245 760 samples in p4; the networks learn one steady sample per set). At a
  budget the campaign keeps the nearest whole number of sets, at least two (``recipes.factorial_sets``:
  a seeded draw of them in the design's order, ``papers.cross.factorial``): 93 sets of 60 samples at p2's
  5600.

A method that identifies nothing (the do-nothing baseline, p1's Method 1 from the rig's design data or the
nameplate) has budget 0 and no curve. The curve's score is the family's (``family_scores``): the staircase
error over the do-nothing baseline's on the same plant draw and noise; a run without one scores as the
configured ``statistics.failed_runs``, and is counted.
"""

from __future__ import annotations

import math

from common.config import deep_merge
from common.seeds import cell, median_interval
from papers.cross import factorial
from papers.cross.family_scores import FAILED_SCORE, FAMILY_SCORE
from papers.cross.registry import FAMILIES, METHODS, PLANTS, family_of
from papers.p1_kmpc.methods import sweep_signal
from papers.p3_dc_motor.experiments import n_samples

#: the commands of one eq. (29) sweep
SWEEP_COMMANDS = len(sweep_signal())


def identifies(method: str) -> bool:
    """Whether the method's controller comes from a record of the plant (else its budget is 0)."""
    m = METHODS[method]
    return m.recipe != "none" and m.own_name != "method1"


def budget_methods(family: str) -> tuple[str, ...]:
    """The family's methods that identify on the plant: the ones a budget changes."""
    return tuple(m for m in FAMILIES[family]["methods"] if identifies(m))


def _sweep_hold(plant: str, cross: dict) -> int:
    return 1 if PLANTS[plant] == "p1_kmpc" else int(cross["recipes"]["sweep_hold_samples"])


def identification_samples(method: str, plant: str, paper_cfgs: dict, cross: dict) -> int:
    """The samples the method's recipe collects on ``plant`` under these configs (``paper_cfgs``: paper ->
    its config, the recipe's paper's among them); 0 where it identifies nothing."""
    if not identifies(method):
        return 0
    recipe = METHODS[method].recipe
    if recipe == "sweep":
        reps = int(paper_cfgs["p1_kmpc"]["identification"]["repetitions"])
        return SWEEP_COMMANDS * _sweep_hold(plant, cross) * reps
    if recipe == "step":
        p3 = paper_cfgs["p3_dc_motor"]
        return n_samples(p3["collect"]["duration_s"], p3["plant"]["sample_time_s"])
    if recipe == "multisine":
        return 2 * int(paper_cfgs["p2_narx_fuzzy"]["excitation"]["samples"])
    if recipe == "factorial":  # p4's 4^6 pressure sets (or goals), or the budget's, each held settle_samples
        data, sets = paper_cfgs["p4_bcm_hybrid"]["data"], cross["recipes"]["factorial_sets"]
        full = len(data["levels_bar"]) ** 6
        return (full if sets is None else min(int(sets), full)) * int(data["settle_samples"])
    raise ValueError(f"{method}: no budget rule for recipe {recipe!r}")


def budget_metric(method: str, plant: str, paper_cfgs: dict, cross: dict) -> dict[str, float]:
    """The cell's ``identification_samples`` metric (``identification_samples``), which every cell reports
    whether its identification succeeds or not."""
    return {"identification_samples": float(identification_samples(method, plant, paper_cfgs, cross))}


def at_budget(method: str, plant: str, paper_cfgs: dict, cross: dict, samples: int) -> tuple[dict, dict]:
    """(``paper_cfgs``, ``cross``) with the method's recipe collecting the realisable count nearest
    ``samples`` on ``plant`` (the module docstring's rules): the recipe's paper's config sets the length of
    p1's, p3's and p2's records, the study's own (``recipes.factorial_sets``) the sets p4's campaign keeps;
    a method that identifies nothing gets both unchanged."""
    if not identifies(method):
        return paper_cfgs, cross
    recipe, samples = METHODS[method].recipe, int(samples)
    if samples < 1:
        raise ValueError(f"a budget is at least one sample, got {samples}")
    if recipe == "factorial":
        settle = paper_cfgs["p4_bcm_hybrid"]["data"]["settle_samples"]
        sets = factorial.sets_at_budget(samples, settle)
        return paper_cfgs, deep_merge(cross, {"recipes": {"factorial_sets": sets}})
    if recipe == "sweep":
        per_sweep = SWEEP_COMMANDS * _sweep_hold(plant, cross)
        change = {"p1_kmpc": {"identification": {"repetitions": max(1, round(samples / per_sweep))}}}
    elif recipe == "step":
        dt = paper_cfgs["p3_dc_motor"]["plant"]["sample_time_s"]
        change = {"p3_dc_motor": {"collect": {"duration_s": samples * dt}}}
    elif recipe == "multisine":
        change = {"p2_narx_fuzzy": {"excitation": {"samples": max(1, round(samples / 2))}}}
    else:
        raise ValueError(f"{method}: no budget rule for recipe {recipe!r}")
    return {p: deep_merge(cfg, change.get(p, {})) for p, cfg in paper_cfgs.items()}, cross


def budget_cells(budgets: dict) -> list[str]:
    """Every budget cell's name, "budget/method@plant", over each family's grid (``budgets``: family ->
    its list of samples)."""
    return [f"{b}/{m}@{p}" for family, grid in budgets.items() for b in grid
            for p in FAMILIES[family]["plants"] for m in budget_methods(family)]  # fmt: skip


def curve_rows(budget_cells: dict, rest_cells: dict, seeds: dict[str, list[int]],
               failed_runs: str) -> list[dict]:  # fmt: skip
    """One row per family, plant, method and budget: the samples the recipe collected, the runs with a
    staircase error, and the median [distribution-free 95 % interval] over the family's seeds (``seeds``:
    family -> its grid's seeds) of the normalised staircase error and of the error itself.
    ``budget_cells``: "budget/method@plant" -> its cell (``study.read_cell``, its
    ``identification_samples`` among the metrics); ``rest_cells``: "do_nothing@plant" -> its seed cell (the
    normaliser, on the same plant draws and noise)."""
    rows = []
    for name, c in budget_cells.items():
        budget, cell_name = name.split("/")
        method, plant = cell_name.split("@")
        family = family_of(plant)
        metric, family_seeds = FAMILY_SCORE[family], seeds[family]
        scores, errors, failed = [], [], []
        for seed in family_seeds:
            rest = rest_cells[f"do_nothing@{plant}"]["seeds"][str(seed)]["metrics"][metric]
            value = c["seeds"][str(seed)]["metrics"].get(metric, math.nan)
            if math.isfinite(value):
                scores.append(value / rest)
                errors.append(value)
            else:
                scores.append(FAILED_SCORE[failed_runs])
                errors.append(math.inf)
                failed.append(str(seed))
        score, s_lo, s_hi, _ = median_interval(scores)
        error, e_lo, e_hi, _ = median_interval(errors)
        samples = int(c["seeds"][str(family_seeds[0])]["metrics"]["identification_samples"])
        runs = len(family_seeds)
        rows.append({"family": family, "plant": plant, "method": method, "budget": int(budget),
                     "samples": samples, "runs_with_error": f"{runs - len(failed)} of {runs}",
                     "score_median": cell(score), "score_ci_low": cell(s_lo, "no 95 % interval"),
                     "score_ci_high": cell(s_hi, "no 95 % interval"),
                     "error_metric": metric, "error_median": cell(error),
                     "error_ci_low": cell(e_lo, "no 95 % interval"),
                     "error_ci_high": cell(e_hi, "no 95 % interval"),
                     "seeds_without_error": ", ".join(failed) or "none"})  # fmt: skip
    return sorted(rows, key=lambda r: (r["family"], r["plant"], r["method"], r["budget"]))

"""The SISO family's model x structure table: each of p1's three models (its K-MPC, NN and Method 1) as the
static inverse p1 runs and behind the study's offset-free correction, on each SISO plant, so that "which
model" and "feedback or none" are read apart. Per plant, model and metric: the median [distribution-free
95 % interval] over the seeds of each structure, and of their paired difference (static minus
offset-free, at each seed on the same plant draw and noise: positive where the correction helps), with
the seeds where it helps (``common.seeds``' order-statistic intervals)."""

from __future__ import annotations

import math

from common.seeds import cell, median_interval
from papers.cross.registry import FAMILIES

#: p1's three models, each run static and behind the offset-free correction
MODELS = ("p1_kmpc", "p1_nn", "p1_method1")

#: per SISO plant, the metrics the table reads: its own task's headline and the staircase's
METRICS = {"p1_slack_wire": ("mean_abs_error_rad", "stairs_mean_abs_error_pct"),
           "p3_dc_motor": ("rmse_rpm", "stairs_mean_abs_error_pct")}  # fmt: skip


def _errors(cells: dict, name: str, metric: str, seeds: list[int]) -> list[float]:
    """The metric at each seed; a seed without a value (a failed identification or task) is the worst
    error, plus infinity (ranks only: the medians below take it as the largest)."""
    values = [cells[name]["seeds"][str(s)]["metrics"].get(metric, math.nan) for s in seeds]
    return [v if math.isfinite(v) else math.inf for v in values]


def _median_cells(values: list[float], prefix: str) -> dict:
    median, low, high, _ = median_interval(values)
    return {prefix: cell(median), f"{prefix}_ci_low": cell(low, "no 95 % interval"),
            f"{prefix}_ci_high": cell(high, "no 95 % interval")}  # fmt: skip


def _missing(seeds: list[int], static: list[float], corrected: list[float]) -> str:
    """'2 (offset-free), 5 (static and offset-free)': the seeds where a structure has no value, or 'none'."""
    out = []
    for seed, a, b in zip(seeds, static, corrected, strict=True):
        which = [name for name, v in (("static", a), ("offset-free", b)) if not math.isfinite(v)]
        if which:
            out.append(f"{seed} ({' and '.join(which)})")
    return ", ".join(out) or "none"


def structure_rows(cells: dict, seeds: list[int]) -> list[dict]:
    """One row per SISO plant, p1 model and metric (``METRICS``): static, offset-free and their paired
    difference over the seeds, and the seeds where the correction lowers the error."""
    rows = []
    for plant in FAMILIES["siso"]["plants"]:
        for model in MODELS:
            for metric in METRICS[plant]:
                static = _errors(cells, f"{model}@{plant}", metric, seeds)
                corrected = _errors(cells, f"{model}_offset_free@{plant}", metric, seeds)
                gains = [a - b if math.isfinite(a) or math.isfinite(b) else 0.0
                         for a, b in zip(static, corrected, strict=True)]  # fmt: skip
                rows.append({"plant": plant, "model": model, "metric": metric,
                             **_median_cells(static, "static_median"),
                             **_median_cells(corrected, "offset_free_median"),
                             **_median_cells(gains, "gain_median"),
                             "correction_helps_at": f"{sum(g > 0 for g in gains)} of {len(gains)} seeds",
                             "seeds_without_value": _missing(seeds, static, corrected)})  # fmt: skip
    return rows

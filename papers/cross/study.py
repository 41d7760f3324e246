"""The method-by-plant tables from the cells' results: per cell and metric, the value at the plant's config
seed beside the plant's paper's own number where the cell is that paper's method on its own rig; the seed
sweep's values per seed and their mean and 95 % t interval; and the study's claims judged at the config
seeds and over the seeds (``common.seeds``: margin, interval, verdict)."""

from __future__ import annotations

import json
import math
from pathlib import Path

from common.multiple_testing import holm, holm_verdict, sign_test_p
from common.outcomes import FAILED, outcome
from common.seeds import (
    cell,
    hold_text,
    judge_claim,
    margin_cell,
    margin_text,
    mean_interval,
    median_interval,
    over_seeds,
)
from papers.cross.registry import OWN_RIG, PLANTS


def cell_name(method: str, plant: str) -> str:
    return f"{method}@{plant}"


def published_value(published: dict, paper: str, table: str, row: str, column: str) -> float:
    """The published value of the check row of ``paper`` whose reproduced cell is (table, row, column)."""
    for p in published[paper]["numbers"]:
        if p.get("reproduced") == {"table": table, "row": row, "column": column}:
            return float(p["value"])
    raise KeyError(f"{paper}/published.yaml has no check row read from {table} {row} {column}")


def read_cell(data: dict, like: dict | None = None) -> dict:
    """A cell's JSON (``scripts/cell.py``: null for a NaN) with every seed carrying every metric the cell
    reports at any seed, or that the cell ``like`` reports (a variant's cell: the default's metrics), NaN
    where it has none there (it failed)."""
    names = {k for s in data["seeds"].values() for k in s["metrics"]}
    if like is not None:
        names |= {k for s in like["seeds"].values() for k in s["metrics"]}

    def value(metrics: dict, name: str) -> float:
        return math.nan if metrics.get(name) is None else float(metrics[name])

    seeds = {seed: {"failure": s["failure"], "metrics": {k: value(s["metrics"], k) for k in names}}
             for seed, s in data["seeds"].items()}  # fmt: skip
    return {**data, "seeds": seeds}


def read_cells(paths) -> dict[str, dict]:
    """The cells' JSON files (``scripts/cell.py``) by cell name, each read by ``read_cell``."""
    cells = {}
    for path in paths:
        data = read_cell(json.loads(Path(path).read_text()))
        cells[cell_name(data["method"], data["plant"])] = data
    return cells


class UnidentifiedMetrics(dict):
    """A cell's metrics at a seed where its method could not be identified on the plant: a task metric it
    has none of is NaN (the claims reading it then fail there), not an error."""

    def __missing__(self, metric: str) -> float:
        return math.nan


def _claimable(at_seed: dict) -> dict:
    """What a claim reads of a cell at one seed: its metrics, NaN for any task metric where it has no run
    because its identification failed (any other missing name is an error of the claim)."""
    if at_seed["failure"].startswith("identification"):
        return UnidentifiedMetrics(at_seed["metrics"])
    return at_seed["metrics"]


def _judged_row(cells: dict[str, dict], seed_of: dict[str, str]) -> dict:
    """A seed row as ``common.seeds.judge_claim`` reads it, each cell at its seed in ``seed_of``: the
    values, and as outcomes the cells whose method could not be identified there (failed, with why; a
    task that failed leaves only its own metrics without a value)."""
    at = {name: c["seeds"][seed_of[name]] for name, c in cells.items()}
    failed = {name: outcome(FAILED, s["failure"]) for name, s in at.items()
              if s["failure"].startswith("identification")}  # fmt: skip
    return {"tables": {"method_by_plant": {name: _claimable(s) for name, s in at.items()}},
            "outcomes": {"method_by_plant": failed}}  # fmt: skip


def seed_row(cells: dict[str, dict], seed: int) -> dict:
    """Every cell at ``seed``, as a seed row (``_judged_row``) with its seed."""
    return {"seed": seed, **_judged_row(cells, dict.fromkeys(cells, str(seed)))}


def config_row(cells: dict[str, dict], config_seeds: dict[str, int]) -> dict:
    """Every cell at its plant's config seed, as a seed row (``_judged_row``)."""
    return _judged_row(cells, {name: str(config_seeds[name.split("@")[1]]) for name in cells})


def _metrics(c: dict) -> list[str]:
    """The metrics a cell reports at any of its seeds, in table order."""
    return sorted({k for s in c["seeds"].values() for k in s["metrics"]}, key=_metric_order)


def metric_rows(cells: dict[str, dict], published: dict, config_seeds: dict[str, int]) -> list[dict]:
    """One row per cell and metric at the plant's config seed, beside the own-rig number where it exists
    and the do-nothing baseline's value of the same metric on the same plant (``do_nothing``, the input held
    at rest; empty for a metric it has none of, a model's diagnostics)."""
    rows, nan = [], math.nan
    for name, c in cells.items():
        method, plant = name.split("@")
        seed = str(config_seeds[plant])
        at_config = c["seeds"][seed]
        baseline = cells.get(cell_name("do_nothing", plant), {"seeds": {seed: {"metrics": {}}}})
        for metric in _metrics(c) or ["(none)"]:
            own = OWN_RIG.get((method, plant, metric))
            rest = baseline["seeds"][seed]["metrics"].get(metric)
            rows.append({
                "plant": plant, "method": method, "metric": metric, "config_seed": config_seeds[plant],
                "value": cell(at_config["metrics"].get(metric, nan)),
                "own_paper_on_own_rig": published_value(published, *own) if own else "",
                "do_nothing": "" if rest is None else cell(rest, "no value (no response)"),
                "note": at_config["failure"],
            })  # fmt: skip
    return _by_plant(rows)


def seed_rows(cells: dict[str, dict]) -> list[dict]:
    """The seed sweep: one row per cell, seed and metric (no value where the cell failed at that seed:
    ``common.seeds.cell``)."""
    rows = []
    for name, c in cells.items():
        method, plant = name.split("@")
        for seed, s in sorted(c["seeds"].items(), key=lambda kv: int(kv[0])):
            for metric in _metrics(c) or ["(none)"]:
                value = cell(s["metrics"].get(metric, math.nan))
                rows.append({"plant": plant, "method": method, "seed": int(seed), "metric": metric,
                             "value": value, "failure": s["failure"]})  # fmt: skip
    return _by_plant(rows)


def summary_rows(cells: dict[str, dict]) -> list[dict]:
    """One row per cell and metric over the seeds: mean and 95 % t interval of the finite values, how many
    seeds gave one, and each failure with the seeds it happened at."""
    rows = []
    for name, c in cells.items():
        method, plant = name.split("@")
        failed = {int(s): v["failure"] for s, v in c["seeds"].items() if v["failure"]}
        for metric in _metrics(c) or ["(none)"]:
            values = [s["metrics"].get(metric, math.nan) for s in c["seeds"].values()]
            mean, lo, hi = mean_interval(values)
            finite = [v for v in values if math.isfinite(v)]
            median, m_lo, m_hi, _ = median_interval(finite) if finite else (math.nan,) * 4
            few, none = "fewer than 2 finite values", "no 95 % interval at these seeds"
            rows.append({"plant": plant, "method": method, "metric": metric,
                         "seed_mean": cell(mean, "no finite value"), "ci95_low": cell(lo, few),
                         "ci95_high": cell(hi, few), "seed_median": cell(median, "no finite value"),
                         "median_ci_low": cell(m_lo, none), "median_ci_high": cell(m_hi, none),
                         "seeds_finite": len(finite), "seeds": len(values),
                         "note": _note(failed)})  # fmt: skip
    return _by_plant(rows)


def _by_plant(rows: list[dict]) -> list[dict]:
    """``rows`` in the registry's order of plants (stable within a plant)."""
    order = list(PLANTS)
    return sorted(rows, key=lambda r: order.index(r["plant"]))


#: metrics that describe the identified model or controller rather than a task, tabled after the tasks'
DIAGNOSTICS = (
    "fopdt_gain",
    "fopdt_tau_s",
    "fopdt_theta_s",
    "pi_kc",
    "pi_tau_i_s",
    "model_spectral_radius",
    "model_spectral_gap",
    "command_per_measured_output",
    "ultimate_gain",
    "ultimate_period_s",
    "relay_cycles",
    "relay_output_amplitude_pct",
    "relay_axes_with_cycle",
    "relay_amplitude_x_mm",
    "relay_amplitude_y_mm",
    "relay_amplitude_z_mm",
    "relay_cycles_x",
    "relay_cycles_y",
    "relay_cycles_z",
    "relay_noise_floor_pct",
    "relay_noise_floor_x_mm",
    "relay_noise_floor_y_mm",
    "relay_noise_floor_z_mm",
)


def _metric_order(metric: str) -> tuple[int, str]:
    """The plant's own task's metrics first, then the staircase's, then the diagnostics."""
    return (metric.startswith("stairs_") + 2 * (metric in DIAGNOSTICS), metric)


def _note(failed: dict[int, str]) -> str:
    """Each distinct failure of the cell and the seeds it happened at."""
    seeds_of: dict[str, list[int]] = {}
    for seed, failure in sorted(failed.items()):
        seeds_of.setdefault(failure, []).append(seed)
    return "; ".join(f"{failure} (seed {', '.join(map(str, s))})" for failure, s in seeds_of.items())


def claim_rows(
    cells: dict[str, dict], claims: list[dict], config_seeds: dict[str, int], seeds: list[int]
) -> list[dict]:
    """Each claim at the config seeds (each cell at its plant's) and over the seeds: k of n with the exact
    interval and the seeds without numbers, the margin's median with its order-statistic interval and the
    verdict from it (``common.seeds.over_seeds``); beside it the margins' sign test and its p-value after
    Holm's adjustment over every claim of the study, with the verdict from that
    (``common.multiple_testing``)."""
    at_config = config_row(cells, config_seeds)
    rows_at = [seed_row(cells, s) for s in seeds]
    p_values = {c["id"]: sign_test_p([judge_claim(c, r)["margin"] for r in rows_at]) for c in claims}
    adjusted = holm(p_values)
    rows = []
    for claim in claims:
        judged, s = judge_claim(claim, at_config), over_seeds(claim, rows_at)
        holm_p = adjusted[claim["id"]]
        rows.append({"id": claim["id"], "holds": judged["holds"], "margin": margin_cell(judged),
                     "held_at_seeds": hold_text(s), "seed_margin": margin_text(s), "over_seeds": s["verdict"],
                     "sign_test_p": p_values[claim["id"]], "holm_p": holm_p,
                     "over_seeds_holm": holm_verdict(holm_p, s["median"], len(claims)),
                     "text": claim["text"]})  # fmt: skip
    return rows


#: the metrics the variants table shows per cell: the plant's own headline number and the staircase's, and
#: what a variant isolates (the relay's swing, the near target's overshoot, the IK's share of the error)
VARIANT_METRICS = (
    "relay_output_amplitude_pct",
    "relay_axes_with_cycle",
    "mean_abs_error_rad",
    "rmse_rpm",
    "settling_iterations",
    "x_overshoot_pct",
    "ik_tip_error_mm",
    "tip_error_mean_mm",
    "stairs_mean_abs_error_pct",
    "stairs_tip_error_mean_mm",
    "command_per_measured_output",
)


def variant_rows(
    cells: dict, variants: dict[str, dict], claims: list[dict], config_seeds: dict
) -> list[dict]:
    """Per variant, at the config seeds (as the papers' assumption variants run at their config seed): each
    cell it reruns, its headline metrics beside the default's; then each claim's margin with the variant's
    cells in place of the default's."""
    nan, rows = math.nan, []
    at_default = config_row(cells, config_seeds)
    for variant, changed in variants.items():
        for name, c in changed.items():
            seed = str(config_seeds[name.split("@")[1]])
            under, default = c["seeds"][seed], cells[name]["seeds"][seed]
            metrics = [m for m in VARIANT_METRICS if m in under["metrics"] or m in default["metrics"]]
            for metric in metrics or ["(none)"]:  # "(none)": neither has a number here; the note says why
                rows.append({"variant": variant, "row": name, "quantity": metric,
                             "default": cell(default["metrics"].get(metric, nan)),
                             "value": cell(under["metrics"].get(metric, nan)),
                             "note": under["failure"]})  # fmt: skip
        at_variant = config_row({**cells, **changed}, config_seeds)
        for claim in claims:
            judged, by_default = judge_claim(claim, at_variant), judge_claim(claim, at_default)
            rows.append({"variant": variant, "row": f"claim {claim['id']}", "quantity": "margin",
                         "default": margin_cell(by_default), "value": margin_cell(judged),
                         "note": f"holds: {judged['holds']} (default: {by_default['holds']})"})  # fmt: skip
    return rows

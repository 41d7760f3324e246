"""Claims judged on the plants a paper's own numbers allow (docs/ARCHITECTURE.md, "Consistency").

A paper's declared assumptions (``published.yaml``) are drawn jointly from their priors by a Latin
hypercube (``scipy.stats.qmc``), each sample at a seed of its own drawn with the design, and the paper's
seed row runs at each: a *consistency sample*. The ``consistency:`` block of ``published.yaml`` splits the
check rows, before any run, into *calibration* rows and *held-out* rows. A sample is a consistent plant
under two rules, both reported: (a) ``band``, every calibration row within the same-order band
(``common.compare.verdict``: reproduced or same order); (b) ``closest``, the samples whose distance to the
calibration rows (the mean over them of |ln(reproduced / published)|, each capped) is among the smallest
``closest_fraction`` of all. Rejection on the design's samples: approximate Bayesian computation in its
plainest form. Held-out rows and claims are then judged on the consistent plants, on all samples, and at
the default plant (the assumptions at their declared values, the config seed), which stays the a-priori
plant: the closest sample is never promoted to the default.
"""

from __future__ import annotations

import math

import numpy as np

from common.compare import REPRODUCED, SAME_ORDER, verdict
from common.outcomes import NO_NUMBERS
from common.robustness import value_at
from common.sampling import joint_samples, prior_kind
from common.seeds import hold_interval, judge_claim

RULES = ("band", "closest")
IN_BAND = (REPRODUCED, SAME_ORDER)


def design(assumptions: list[dict], samples: int, design_seed: int) -> list[dict]:
    """``samples`` joint draws of the assumptions from their priors (``common.sampling.joint_samples``: a
    Latin hypercube scrambled from ``design_seed``), each with a seed of its own, distinct, drawn from the
    same ``design_seed``: per sample its overlay of config keys (``changes``) and its ``seed``."""
    seeds = np.random.default_rng(design_seed).choice(2**31 - 1, size=samples, replace=False) + 1
    draws = joint_samples(assumptions, samples, design_seed)
    return [{"changes": changes, "seed": int(seed)} for changes, seed in zip(draws, seeds, strict=True)]


def split_rows(numbers: list[dict], spec: dict) -> tuple[list[dict], list[dict]]:
    """The calibration and held-out check rows the block ``spec`` names (``calibration``, ``held_out``: ids),
    each a check row of ``numbers``; every check row is on exactly one side."""
    checks = {n["id"]: n for n in numbers if n.get("role") == "check"}
    calibration, held_out = list(spec["calibration"]), list(spec["held_out"])
    named = calibration + held_out
    unknown = sorted(set(named) - set(checks))
    if unknown:
        raise ValueError(f"consistency: {unknown} are not check rows")
    if len(set(named)) != len(named) or set(named) != set(checks):
        missing, twice = sorted(set(checks) - set(named)), sorted({i for i in named if named.count(i) > 1})
        raise ValueError(f"consistency: every check row on one side exactly once (missing {missing}, "
                         f"twice {twice})")
    return [checks[i] for i in calibration], [checks[i] for i in held_out]


def row_verdict(number: dict, row: dict) -> str:
    """The check row's verdict in a seed row (``common.compare.verdict``; no value deviates)."""
    return verdict(float(number["value"]), value_at(row, number["reproduced"]), number.get("scale"))[1]


def distance(numbers: list[dict], row: dict, cap: float) -> float:
    """The mean over ``numbers`` of |ln(reproduced / published)|, each at most ``cap`` (a row without a
    value, or of the other sign, counts as ``cap``)."""
    parts = []
    for n in numbers:
        value = value_at(row, n["reproduced"])
        ratio = value / float(n["value"]) if float(n["value"]) != 0 else math.nan
        parts.append(min(abs(math.log(ratio)), cap) if math.isfinite(ratio) and ratio > 0 else cap)
    return float(np.mean(parts))


def lost_runs(row: dict) -> bool:
    """Whether a seed row has a run that diverged or failed (its rows then have no value)."""
    runs = [r for table in row.get("outcomes", {}).values() for r in table.values()]
    return any(r["outcome"] in NO_NUMBERS for r in runs)


def consistent_sets(calibration: list[dict], rows: list[dict], spec: dict) -> dict[str, list[int]]:
    """The indices of the consistent samples under each rule (``RULES``): ``band``, every calibration row
    reproduced or of the same order; ``closest``, the ``closest_fraction`` of the samples nearest by
    ``distance`` (at least one; ties broken by the design's order)."""
    band = [i for i, r in enumerate(rows) if all(row_verdict(n, r) in IN_BAND for n in calibration)]
    d = [distance(calibration, r, spec["distance_cap"]) for r in rows]
    k = max(1, math.ceil(spec["closest_fraction"] * len(rows)))
    closest = sorted(sorted(range(len(rows)), key=lambda i: (d[i], i))[:k])
    return {"band": band, "closest": closest}


def fraction_text(k: int, n: int) -> str:
    """'k of n [lo, hi]' with the exact 95 % interval of the proportion; 'none' where n is 0."""
    if n == 0:
        return "no consistent sample"
    lo, hi = hold_interval(k, n)
    return f"{k} of {n} [{lo:.2f}, {hi:.2f}]"


def calibration_rows(calibration: list[dict], rows: list[dict], default: dict, sets: dict) -> list[dict]:
    """Per calibration row: its verdict at the default plant, and how many samples (all, and each rule's
    consistent ones) meet it alone within the same-order band: which rows the band rule's joint demand
    fails on."""
    out = []
    for n in calibration:
        met = [row_verdict(n, r) in IN_BAND for r in rows]
        out.append({"part": "calibration row", "item": n["id"], "published": float(n["value"]),
                    "default": row_verdict(n, default),
                    "all_samples": fraction_text(sum(met), len(rows)),
                    **{f"consistent_{rule}": fraction_text(sum(met[i] for i in sets[rule]), len(sets[rule]))
                       for rule in RULES}, "any_consistent_reproduces": ""})  # fmt: skip
    return out


def held_out_rows(held_out: list[dict], rows: list[dict], default: dict, sets: dict) -> list[dict]:
    """Per held-out row: reproduced (within 25 %) at the default plant, on all samples and on each rule's
    consistent plants, and whether any consistent plant reproduces it (where none does, the miss is the
    method's or the reading's, not the plant's)."""
    out = []
    everyone = list(range(len(rows)))
    for n in held_out:
        reproduced = [row_verdict(n, r) == REPRODUCED for r in rows]

        def on(indices, flags=reproduced):
            return fraction_text(sum(flags[i] for i in indices), len(indices))

        out.append({"part": "held-out row", "item": n["id"], "published": float(n["value"]),
                    "default": row_verdict(n, default), "all_samples": on(everyone),
                    **{f"consistent_{rule}": on(sets[rule]) for rule in RULES},
                    "any_consistent_reproduces": "yes" if any(reproduced[i] for rule in RULES
                                                              for i in sets[rule]) else "no"})  # fmt: skip
    return out


def claim_rows(claims: list[dict], rows: list[dict], default: dict, sets: dict) -> list[dict]:
    """Per claim: whether it holds at the default plant, and how often on all samples and on each rule's
    consistent plants (each sample at its own seed), k of n with the exact 95 % interval."""
    out = []
    for c in claims:
        holds = [judge_claim(c, r)["holds"] for r in rows]
        out.append({"part": "claim", "item": c["id"], "published": "",
                    "default": "holds" if judge_claim(c, default)["holds"] else "does not hold",
                    "all_samples": fraction_text(sum(holds), len(rows)),
                    **{f"consistent_{rule}": fraction_text(sum(holds[i] for i in sets[rule]), len(sets[rule]))
                       for rule in RULES}, "any_consistent_reproduces": ""})  # fmt: skip
    return out


def _range_text(values: list[float]) -> str:
    if not values:
        return "no consistent sample"
    lo, hi = np.quantile(np.asarray(values, float), [0.1, 0.9])
    return f"{lo:.4g} .. {hi:.4g}"


def assumption_rows(assumptions: list[dict], samples: list[dict], sets: dict) -> list[dict]:
    """Per assumption: its prior (kind and range) beside the consistent plants' 10-90 % range under each
    rule: which unknowns the paper's numbers pin down and which they leave free."""
    out = []
    for a in assumptions:
        values = [s["changes"][a["key"]] for s in samples]
        lo, hi = a["range"]
        out.append({"part": "assumption", "item": a["id"], "published": "", "default": a["value"],
                    "all_samples": f"{prior_kind(a)} on {lo:.4g} .. {hi:.4g}",
                    **{f"consistent_{rule}": _range_text([values[i] for i in sets[rule]]) for rule in RULES},
                    "any_consistent_reproduces": ""})  # fmt: skip
    return out


def lost_run_rows(assumptions: list[dict], samples: list[dict], rows: list[dict]) -> list[dict]:
    """Where some samples lost a run (diverged or failed) and some did not: per assumption, its 10-90 %
    range on each group and the two-sided Mann-Whitney p-value of their difference (a vector assumption by
    the mean of its elements, which move together along its range): which unknowns the runaways come with.
    No rows where no sample, or every sample, lost a run."""
    from scipy.stats import mannwhitneyu  # here: the other rows need no scipy.stats

    lost = [lost_runs(r) for r in rows]
    if all(lost) or not any(lost):
        return []
    out = []
    for a in assumptions:
        values = [float(np.mean(s["changes"][a["key"]])) for s in samples]
        on_lost = [v for v, gone in zip(values, lost, strict=True) if gone]
        on_kept = [v for v, gone in zip(values, lost, strict=True) if not gone]
        p = mannwhitneyu(on_lost, on_kept).pvalue
        text = (f"lost a run ({len(on_lost)}): {_range_text(on_lost)}; kept every run ({len(on_kept)}): "
                f"{_range_text(on_kept)}; Mann-Whitney p {p:.2g}")
        out.append({"part": "lost runs", "item": a["id"], "published": "", "default": a["value"],
                    "all_samples": text, **dict.fromkeys((f"consistent_{rule}" for rule in RULES), ""),
                    "any_consistent_reproduces": ""})  # fmt: skip
    return out


def count_rows(rows: list[dict], sets: dict) -> list[dict]:
    """How many samples ran, how many lost a run (diverged or failed), how many are consistent by each
    rule."""
    lost = sum(lost_runs(r) for r in rows)
    return [{"part": "samples", "item": "run, with a run diverged or failed, consistent", "published": "",
             "default": "", "all_samples": f"{len(rows)} run, {lost} with a run diverged or failed",
             **{f"consistent_{rule}": f"{len(sets[rule])} of {len(rows)}" for rule in RULES},
             "any_consistent_reproduces": ""}]  # fmt: skip

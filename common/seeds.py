"""A seed sweep's two tables (docs/ARCHITECTURE.md, "Seeds"): one row per seed, every claim of the paper's
``published.yaml`` judged at that seed, and a summary: mean, two-sided 95 % t interval and median of each
number, the fraction of seeds at which each claim holds, and each claim's *margin* over the seeds.

A claim's ``margin:`` is an expression over its ``uses``, in the claim's unit, positive exactly when the
claim holds (for ``a < b < c``: ``min(b - a, c - b)``). Over the seeds it has a mean and a two-sided 95 % t
interval, and a verdict: *holds* where the interval lies above zero, *fails* where it lies below, and
*not resolved at N seeds* where it straddles zero.

A seed row is a dict of numbers plus ``tables``: the values the claims read, keyed like their ``uses``
({table path: {row: {column: value}}}), so a claim is judged on a seed exactly as on the result tables.
"""

from __future__ import annotations

import math

import numpy as np

from common.compare import evaluate


def _names(claim: dict, tables: dict) -> dict[str, float]:
    return {name: tables[u["table"]][u["row"]][u["column"]] for name, u in claim["uses"].items()}


def claim_holds(claim: dict, tables: dict) -> bool:
    """A claim evaluated on one seed's values (its ``uses`` name a table, a row and a column)."""
    return bool(evaluate(claim["holds_if"], _names(claim, tables)))


def claim_margin(claim: dict, tables: dict) -> float:
    """A claim's ``margin`` on one seed's values: positive exactly when it holds, NaN where a value it
    uses is NaN (a loop that never settled)."""
    return float(evaluate(claim["margin"], _names(claim, tables)))


def mean_interval(values) -> tuple[float, float, float]:
    """Mean and two-sided 95 % t interval of the finite values (NaN ones, e.g. never converged, are left
    out and counted apart by the caller); NaN where fewer than two are finite."""
    v = np.asarray([x for x in values if math.isfinite(x)], float)
    if len(v) < 2:
        return (float(v.mean()) if len(v) else math.nan), math.nan, math.nan
    from scipy import stats  # here: 0.9 s to import, and only the sweep's summaries need it

    half = stats.t.ppf(0.975, len(v) - 1) * v.std(ddof=1) / math.sqrt(len(v))
    return float(v.mean()), float(v.mean() - half), float(v.mean() + half)


def margin_verdict(margins) -> dict:
    """Mean and 95 % t interval of a claim's margins over the seeds (NaN ones left out) and the verdict:
    holds (interval above 0), fails (below 0), or not resolved at this number of seeds (it straddles 0).
    An infinite margin (a loop that never settles, for a claim on its settling) has a sign but no size:
    where one occurs the interval is not formed and the verdict holds or fails only if every seed's
    margin has that sign."""
    values = [float(m) for m in margins]
    known = [m for m in values if not math.isnan(m)]
    finite = [m for m in known if math.isfinite(m)]
    mean, lo, hi = mean_interval(finite)
    if len(finite) < len(known):
        mean, lo, hi = float(np.mean(known)), math.nan, math.nan
        above, below = all(m > 0 for m in known), all(m < 0 for m in known)
    else:
        above, below = lo > 0, hi < 0
    if len(known) < 2:
        verdict = f"not resolved at {len(known)} seeds"
    elif above:
        verdict = "holds"
    elif below:
        verdict = "fails"
    else:
        verdict = f"not resolved at {len(known)} seeds"
    return {"mean": mean, "ci95_low": lo, "ci95_high": hi, "seeds_finite": len(known),
            "seeds": len(values), "verdict": verdict}  # fmt: skip


def judged_rows(rows: list[dict], claims: list[dict]) -> list[dict]:
    """The sweep table: each seed's numbers and, for each claim, whether it holds there and its margin;
    by seed."""
    out = []
    for row in rows:
        numbers = {k: v for k, v in row.items() if k != "tables"}
        out.append(numbers | {f"holds_{c['id']}": claim_holds(c, row["tables"]) for c in claims}
                   | {f"margin_{c['id']}": claim_margin(c, row["tables"]) for c in claims})  # fmt: skip
    return sorted(out, key=lambda r: r["seed"])


def summary(rows: list[dict], claims: list[dict]) -> list[dict]:
    """Mean, 95 % interval, median and count of finite values per number; per claim, the fraction of
    seeds at which it holds (in ``mean``) and their count (in ``seeds_finite``), then its margin's mean,
    interval and verdict (``margin_verdict``)."""
    out = []
    judged = ("seed", "holds_", "margin_")
    for key in (k for k in rows[0] if not k.startswith(judged)):
        values = [float(r[key]) for r in rows]
        mean, lo, hi = mean_interval(values)
        finite = sum(math.isfinite(v) for v in values)
        out.append({"quantity": key, "mean": mean, "ci95_low": lo, "ci95_high": hi,
                    "median": float(np.nanmedian(values)) if finite else math.nan,
                    "seeds_finite": finite, "seeds": len(values), "verdict": ""})  # fmt: skip
    for c in claims:
        held = sum(bool(r[f"holds_{c['id']}"]) for r in rows)
        out.append({"quantity": f"claim {c['id']}", "mean": held / len(rows), "ci95_low": math.nan,
                    "ci95_high": math.nan, "median": math.nan, "seeds_finite": held,
                    "seeds": len(rows), "verdict": f"holds at {held} of {len(rows)} seeds"})  # fmt: skip
        margins = [r[f"margin_{c['id']}"] for r in rows]
        m = margin_verdict(margins)
        median = float(np.nanmedian(margins)) if m["seeds_finite"] else math.nan
        out.append({"quantity": f"margin {c['id']}", "mean": m["mean"], "ci95_low": m["ci95_low"],
                    "ci95_high": m["ci95_high"], "median": median, "seeds_finite": m["seeds_finite"],
                    "seeds": m["seeds"], "verdict": m["verdict"]})  # fmt: skip
    return out


def write_seed_row(smk, seed_row, what: str) -> None:
    """The body of a pN_seed_row rule: ``seed_row(cfg, seed)`` for the rule's seed, logged and saved as
    JSON (``what`` names the steps for the log)."""
    import json

    from common.workflow import rule_logger, stage

    log = rule_logger(smk)
    seed = int(smk.wildcards.seed)
    with stage(log, f"seed {seed}: {what}"):
        row = seed_row(smk.params.cfg, seed)
    log.info("%s", {k: v for k, v in row.items() if k != "tables"})
    with open(smk.output.row, "w") as f:
        json.dump(row, f, indent=1)

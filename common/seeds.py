"""A seed sweep's two tables (docs/ARCHITECTURE.md, "Seeds" and "Statistics over seeds"): one row per
seed, every claim of the paper's ``published.yaml`` judged at that seed, and a summary of every number and
every claim over the seeds.

A claim at one seed (``judge_claim``) reads its ``uses`` from the seed row's ``tables`` and the outcomes of
the runs behind them from its ``outcomes`` (``common.outcomes``, keyed the same). Where a run it reads
diverged or failed, the claim's ``if_diverged`` says how that counts (by default it fails there, with a
margin of minus infinity); where a value it reads is not a number, it fails there too (no value shows
it). Otherwise its ``holds_if`` decides, and its ``margin`` (an expression over its ``uses``, positive
exactly when it holds) measures by how much.

Over the seeds, a claim has:

- a hold count, k of n seeds, with its exact (Clopper-Pearson) 95 % interval, and the seeds where a run
  it reads diverged, failed or gave no value, by number;
- its margin's median with a distribution-free interval from the order statistics (``median_interval``):
  exact for any distribution, ranks only, so a diverged seed's minus infinity is simply the lowest rank
  and one runaway cannot drag the summary (a t interval around a mean can be moved anywhere by one
  value); the verdict comes from it: *holds* where it lies above zero, *fails* where it lies below, *not
  resolved at n seeds* where it straddles zero or where n seeds give no 95 % interval (fewer than six);
- beside it, the mean and two-sided 95 % t interval of its finite margins, for the reader who wants a
  size, never for the verdict.

No cell of these tables prints NaN or infinity: ``cell`` writes what happened instead.
"""

from __future__ import annotations

import math

import numpy as np

from common.compare import TIE, UNRESOLVED, evaluate, resolution_status
from common.outcomes import DIVERGED, FAILED, NO_NUMBERS
from common.tables import non_finite_word

#: the statuses of a claim at one seed: judged on its numbers, or not (a run diverged, failed, or a value
#: it reads is not a number); judged, its margin may say nothing: inside the claim's resolution
#: (``UNRESOLVED``, not a hold) or between identical runs (``TIE``, held or not as its ``holds_if`` says)
JUDGED, NO_VALUE = "judged", "no value"

#: the statuses under which a claim has a finite margin from its numbers
WITH_MARGIN = (JUDGED, UNRESOLVED, TIE)

#: the level of every interval over seeds
LEVEL = 0.95


def _names(claim: dict, tables: dict) -> dict[str, float]:
    return {name: tables[u["table"]][u["row"]][u["column"]] for name, u in claim["uses"].items()}


def claim_holds(claim: dict, tables: dict) -> bool:
    """A claim's ``holds_if`` on one set of values (its ``uses`` name a table, a row and a column)."""
    return bool(evaluate(claim["holds_if"], _names(claim, tables)))


def claim_margin(claim: dict, tables: dict) -> float:
    """A claim's ``margin`` on one set of values: positive exactly when it holds, NaN where a value it
    uses is NaN."""
    return float(evaluate(claim["margin"], _names(claim, tables)))


def diverged_counts(claim: dict) -> str:
    """How a diverged run counts for ``claim``: 'fails' (the default) or 'holds', as its ``if_diverged``
    says, with the paper's words it rests on."""
    return claim.get("if_diverged", {}).get("counts", "fails")


def judge_claim(claim: dict, row: dict) -> dict:
    """A claim at one seed row: ``holds``, ``margin`` (minus infinity where it fails for want of numbers,
    plus infinity where a diverged run satisfies it), ``status`` (``JUDGED``, diverged, failed or
    ``NO_VALUE``; judged with a margin the measurement does not resolve, ``UNRESOLVED``, which is no
    hold, or between identical runs, ``TIE``: ``common.compare.resolution_status``) and ``reason`` (the
    runs and what became of them)."""
    outcomes = row.get("outcomes", {})
    lost = {}
    for u in claim["uses"].values():
        result = outcomes.get(u["table"], {}).get(str(u["row"]))
        if result is not None and result["outcome"] in NO_NUMBERS:
            lost[str(u["row"])] = result
    if lost:
        status = FAILED if any(r["outcome"] == FAILED for r in lost.values()) else DIVERGED
        holds = status == DIVERGED and diverged_counts(claim) == "holds"
        reason = "; ".join(f"{name} {r['outcome']}: {r['reason']}" for name, r in lost.items())
        margin = math.inf if holds else -math.inf
        return {"holds": holds, "margin": margin, "status": status, "reason": reason}
    margin = claim_margin(claim, row["tables"])
    if math.isnan(margin):
        missing = [n for n, v in _names(claim, row["tables"]).items() if math.isnan(v)]
        return {"holds": False, "margin": -math.inf, "status": NO_VALUE,
                "reason": "no value for " + ", ".join(missing)}  # fmt: skip
    status, reason = resolution_status(claim, _names(claim, row["tables"]), margin)
    holds = claim_holds(claim, row["tables"]) and status != UNRESOLVED
    return {"holds": holds, "margin": margin, "status": status or JUDGED, "reason": reason}


def mean_interval(values) -> tuple[float, float, float]:
    """Mean and two-sided 95 % t interval of the finite values (the others are left out and counted apart
    by the caller); NaN where fewer than two are finite."""
    v = np.asarray([x for x in values if math.isfinite(x)], float)
    if len(v) < 2:
        return (float(v.mean()) if len(v) else math.nan), math.nan, math.nan
    from scipy import stats  # here: 0.9 s to import, and only the sweep's summaries need it

    half = stats.t.ppf(0.5 + LEVEL / 2, len(v) - 1) * v.std(ddof=1) / math.sqrt(len(v))
    return float(v.mean()), float(v.mean() - half), float(v.mean() + half)


def median_ranks(n: int, level: float = LEVEL) -> tuple[int, int, float] | None:
    """The order statistics (1-based ranks j, n + 1 - j) that bound the median of n draws with coverage at
    least ``level``, and that coverage, 1 - 2 P(B <= j - 1) for B ~ Binomial(n, 1/2) (the interval holds
    the population median unless j or more draws fall on one side of it); the narrowest such, None where
    even the extremes do not reach ``level`` (n < 6 at 95 %)."""
    from scipy.stats import binom

    best = None
    for j in range(1, n // 2 + 1):
        coverage = 1.0 - 2.0 * float(binom.cdf(j - 1, n, 0.5))
        if coverage < level:
            break
        best = (j, n + 1 - j, coverage)
    return best


def median_interval(values, level: float = LEVEL) -> tuple[float, float, float, float]:
    """Median of ``values`` (infinities allowed: ranks only; NaN is not allowed) and its distribution-free
    interval from the order statistics (``median_ranks``): (median, low, high, coverage), low and high NaN
    where n draws give no interval at ``level``."""
    v = np.sort(np.asarray(values, float))
    if np.isnan(v).any():
        raise ValueError("median_interval: a NaN has no rank; count the seed as failed (minus infinity)")
    n = len(v)
    median = float(v[(n - 1) // 2] if n % 2 else (v[n // 2 - 1] + v[n // 2]) / 2 if n else math.nan)
    if n % 2 == 0 and n and math.isinf(v[n // 2 - 1]) and v[n // 2 - 1] == -v[n // 2]:
        median = float(v[n // 2 - 1])  # -inf and +inf in the middle: the lower one, as no midpoint exists
    ranks = median_ranks(n, level)
    if ranks is None:
        return median, math.nan, math.nan, math.nan
    j, k, coverage = ranks
    return median, float(v[j - 1]), float(v[k - 1]), coverage


def hold_interval(k: int, n: int, level: float = LEVEL) -> tuple[float, float]:
    """The exact (Clopper-Pearson) interval of a proportion, k successes in n trials (scipy's
    ``binomtest(k, n).proportion_ci(method="exact")``)."""
    from scipy.stats import binomtest

    ci = binomtest(k, n).proportion_ci(confidence_level=level, method="exact")
    return float(ci.low), float(ci.high)


def margin_verdict(low: float, high: float, n: int) -> str:
    """holds (the median's interval above 0), fails (below 0), or not resolved at n seeds."""
    if low > 0:
        return "holds"
    if high < 0:
        return "fails"
    return f"not resolved at {n} seeds"


def seeds_list(seeds) -> str:
    """'5, 9' (or 'none')."""
    return ", ".join(str(s) for s in seeds) or "none"


def cell(value: float, what_nan: str = "no value") -> float | str:
    """A number as a summary shows it: finite as it is; NaN as ``what_nan`` (which says what is missing);
    plus and minus infinity by ``common.tables``' words ('unbounded': a loop that never settles has no
    settling iteration)."""
    if math.isnan(value):
        return what_nan
    if math.isinf(value):
        return non_finite_word(value)
    return float(value)


def margin_cell(judged: dict) -> float | str:
    """A claim's margin at one seed as the sweep table shows it: the number, or what happened."""
    if judged["status"] not in WITH_MARGIN:
        return f"{judged['status']} run" if judged["status"] in (DIVERGED, FAILED) else "no value"
    return cell(judged["margin"])


def over_seeds(claim: dict, rows: list[dict]) -> dict:
    """A claim over the seed rows ``rows`` (each with its ``seed``): hold count and exact interval, the
    seeds without numbers by what happened, the margin's median with its order-statistic interval and
    the verdict from it, and the mean and t interval of its finite margins."""
    judged = {int(r["seed"]): judge_claim(claim, r) for r in rows}
    n, k = len(judged), sum(j["holds"] for j in judged.values())
    p_lo, p_hi = hold_interval(k, n)
    margins = [j["margin"] for j in judged.values()]
    median, lo, hi, coverage = median_interval(margins)
    verdict = margin_verdict(lo, hi, n) if math.isfinite(coverage) else f"not resolved at {n} seeds"
    by_status = {s: [seed for seed, j in sorted(judged.items()) if j["status"] == s]
                 for s in (DIVERGED, FAILED, NO_VALUE, UNRESOLVED, TIE)}  # fmt: skip
    mean, t_lo, t_hi = mean_interval([j["margin"] for j in judged.values() if j["status"] in WITH_MARGIN])
    return {"held": k, "seeds": n, "hold_ci95_low": p_lo, "hold_ci95_high": p_hi,
            "diverged_at": by_status[DIVERGED], "failed_at": by_status[FAILED],
            "no_value_at": by_status[NO_VALUE], "unresolved_at": by_status[UNRESOLVED],
            "tied_at": by_status[TIE],
            "median": median, "median_ci_low": lo, "median_ci_high": hi, "median_ci_coverage": coverage,
            "mean": mean, "t_ci95_low": t_lo, "t_ci95_high": t_hi, "verdict": verdict}  # fmt: skip


def hold_text(s: dict) -> str:
    """'7 of 10 seeds [0.35, 0.93]; diverged at 3, 5, 9' (what over_seeds found; with the seeds where the
    margin lies inside the claim's resolution and where the runs compared are identical)."""
    text = f"{s['held']} of {s['seeds']} seeds [{s['hold_ci95_low']:.2f}, {s['hold_ci95_high']:.2f}]"
    for what, key in (("diverged", "diverged_at"), ("failed", "failed_at"), ("no value", "no_value_at"),
                      ("unresolved", "unresolved_at"), ("identical runs", "tied_at")):  # fmt: skip
        if s[key]:
            text += f"; {what} at {seeds_list(s[key])}"
    return text


def margin_text(s: dict) -> str:
    """'median 0.012 [-0.003, 0.03]' with the interval's cells (``cell``), or without one."""
    if not math.isfinite(s["median_ci_coverage"]):
        return f"median {_short(s['median'])} (no 95 % interval at {s['seeds']} seeds)"
    return f"median {_short(s['median'])} [{_short(s['median_ci_low'])}, {_short(s['median_ci_high'])}]"


def _short(value: float) -> str:
    shown = cell(value)
    return f"{shown:.3g}" if isinstance(shown, float) else shown


def judged_rows(rows: list[dict], claims: list[dict]) -> list[dict]:
    """The sweep table: each seed's numbers (``cell``), the runs that gave no numbers and what became of
    them, and for each claim whether it holds there and its margin (``margin_cell``); by seed."""
    out = []
    for row in sorted(rows, key=lambda r: r["seed"]):
        numbers = {k: v if k == "seed" else cell(float(v))
                   for k, v in row.items() if k not in ("tables", "outcomes")}  # fmt: skip
        lost = [f"{name} ({r['outcome']})" for runs in row.get("outcomes", {}).values()
                for name, r in sorted(runs.items()) if r["outcome"] in NO_NUMBERS]  # fmt: skip
        numbers["runs_without_numbers"] = ", ".join(dict.fromkeys(lost)) or "none"
        judged = {c["id"]: judge_claim(c, row) for c in claims}
        out.append(numbers | {f"holds_{i}": j["holds"] for i, j in judged.items()}
                   | {f"margin_{i}": margin_cell(j) for i, j in judged.items()})  # fmt: skip
    return out


#: the summary's columns: the mean and its t interval (for a claim: the fraction of seeds it holds at and
#: its exact interval), the median and its order-statistic interval, the counts, the verdict or note
SUMMARY_COLUMNS = ("quantity", "mean", "ci95_low", "ci95_high", "median", "median_ci_low", "median_ci_high",
                   "seeds_finite", "seeds", "verdict")  # fmt: skip
FEW = "fewer than 2 finite values"
NO_INTERVAL = "no 95 % interval at these seeds"


def number_summary(key: str, values: list[float], seeds: list[int]) -> dict:
    """One number over the seeds: mean and 95 % t interval of its finite values, their median and its
    order-statistic interval, how many are finite, and the seeds where it has no value or is unbounded
    (``cell``s, never NaN)."""
    mean, lo, hi = mean_interval(values)
    finite = [v for v in values if math.isfinite(v)]
    median, m_lo, m_hi, _ = median_interval(finite) if finite else (math.nan,) * 4
    none_at = [s for s, v in zip(seeds, values, strict=True) if math.isnan(v)]
    unbounded_at = [s for s, v in zip(seeds, values, strict=True) if math.isinf(v)]
    note = []
    if none_at:
        note.append(f"no value at seeds {seeds_list(none_at)}")
    if unbounded_at:
        note.append(f"unbounded at seeds {seeds_list(unbounded_at)}")
    return {"quantity": key, "mean": cell(mean, "no finite value"), "ci95_low": cell(lo, FEW),
            "ci95_high": cell(hi, FEW), "median": cell(median, "no finite value"),
            "median_ci_low": cell(m_lo, NO_INTERVAL), "median_ci_high": cell(m_hi, NO_INTERVAL),
            "seeds_finite": len(finite), "seeds": len(values), "verdict": "; ".join(note)}  # fmt: skip


def claim_summary(claim: dict, rows: list[dict]) -> list[dict]:
    """A claim's two summary rows: ``claim <id>`` (the fraction of seeds it holds at, its exact interval,
    k of n and the seeds without numbers) and ``margin <id>`` (the mean and t interval of its finite
    margins, the median of all with the order-statistic interval, and the verdict from that)."""
    s = over_seeds(claim, rows)
    without = len(s["diverged_at"]) + len(s["failed_at"]) + len(s["no_value_at"])
    holds = {"quantity": f"claim {claim['id']}", "mean": s["held"] / s["seeds"],
             "ci95_low": s["hold_ci95_low"], "ci95_high": s["hold_ci95_high"], "median": "",
             "median_ci_low": "", "median_ci_high": "", "seeds_finite": s["held"], "seeds": s["seeds"],
             "verdict": "holds at " + hold_text(s)}  # fmt: skip
    margin = {"quantity": f"margin {claim['id']}", "mean": cell(s["mean"], "no finite margin"),
              "ci95_low": cell(s["t_ci95_low"], FEW), "ci95_high": cell(s["t_ci95_high"], FEW),
              "median": cell(s["median"]), "median_ci_low": cell(s["median_ci_low"], NO_INTERVAL),
              "median_ci_high": cell(s["median_ci_high"], NO_INTERVAL), "seeds_finite": s["seeds"] - without,
              "seeds": s["seeds"], "verdict": s["verdict"]}  # fmt: skip
    return [holds, margin]


def summary(rows: list[dict], claims: list[dict]) -> list[dict]:
    """Every number of the seed rows over the seeds (``number_summary``), then each claim's two rows
    (``claim_summary``)."""
    seeds = [int(r["seed"]) for r in rows]
    keys = [k for k in rows[0] if k not in ("seed", "tables", "outcomes")]
    out = [number_summary(k, [float(r[k]) for r in rows], seeds) for k in keys]
    return out + [r for c in claims for r in claim_summary(c, rows)]

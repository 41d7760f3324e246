"""Variance-based sensitivity of a paper's seed row to its declared assumptions and its seed: first-order and
total Sobol' indices (docs/ARCHITECTURE.md, "Consistency").

Saltelli's design: two matrices A and B of ``n`` points of the unit cube (the first and second halves of a
scrambled Sobol' sequence of dimension 2k drawn from the block's design seed), k factors: each declared
assumption, mapped through its prior (``common.sampling.overlay_at``), and the seed, last (``seed_at``:
one of 2^31 - 2 seeds, each as likely; the seed's index is the share of an output's variance that the
plant's and the sensors' noise carry). For each factor i the matrix AB_i is A with column i taken from B.
The seed row runs at each of the n (k + 2) points. The indices are Saltelli (2010)'s first-order and Jansen
(1999)'s total estimators, ``scipy.stats.sobol_indices``' default, from the three matrices' outputs, with
bootstrap 95 % intervals (``scipy.stats.bootstrap`` through the result's own ``bootstrap``).

Which outputs: the two check rows the design's A and B points reproduce least often (within 25 %, the
``reproduced`` verdict), each at its reproduced value, and each claim's margin (``common.seeds.judge_claim``).
An output with a point lost (a run diverged or failed: no value, or an infinite margin) or of zero variance
gets no index: it is reported as such, never filled in.
"""

from __future__ import annotations

import numpy as np

from common.compare import REPRODUCED
from common.consistency import row_verdict
from common.robustness import value_at
from common.sampling import overlay_at
from common.seeds import judge_claim

SEED_FACTOR = "seed"
#: the seeds a design point can take: 1 .. 2^31 - 2, each as likely
SEED_SPAN = 2**31 - 2
#: the bootstrap's resamples and confidence level for each index's interval
RESAMPLES, LEVEL = 999, 0.95
#: how many of the check rows the design misses most get indices
MOST_MISSED = 2


def seed_at(u: float) -> int:
    """The seed at coordinate ``u`` in [0, 1) of the seed factor: 1 + floor(u (2^31 - 2))."""
    return 1 + min(int(u * SEED_SPAN), SEED_SPAN - 1)


def factors(assumptions: list[dict]) -> list[str]:
    """The design's factors in its columns' order: the assumptions' ids, then the seed."""
    return [a["id"] for a in assumptions] + [SEED_FACTOR]


def matrices(k: int) -> list[str]:
    """The design's matrices in the order its points run: A, B, then AB_0 .. AB_(k-1)."""
    return ["A", "B", *(f"AB_{i}" for i in range(k))]


def design(assumptions: list[dict], n: int, design_seed: int) -> list[dict]:
    """Saltelli's design (module docstring) of ``n`` base points (a power of two): per point, in the order of
    ``matrices``, its ``matrix``, its ``index`` within it, its overlay of config keys (``changes``) and its
    ``seed``."""
    if n < 2 or n & (n - 1):
        raise ValueError(f"sensitivity: the base samples must be a power of two (at least 2), not {n}")
    from scipy.stats import qmc

    k = len(assumptions) + 1
    unit = qmc.Sobol(d=2 * k, scramble=True, rng=design_seed).random(n)
    A, B = unit[:, :k], unit[:, k:]
    points = {"A": A, "B": B}
    for i in range(k):
        AB = A.copy()
        AB[:, i] = B[:, i]
        points[f"AB_{i}"] = AB
    return [{"matrix": m, "index": j, "changes": overlay_at(assumptions, p[:-1]), "seed": seed_at(p[-1])}
            for m in matrices(k) for j, p in enumerate(points[m])]  # fmt: skip


def most_missed(numbers: list[dict], rows: list[dict], count: int = MOST_MISSED) -> list[dict]:
    """The ``count`` check rows of ``numbers`` reproduced (within 25 %) at the fewest of ``rows`` (ties in
    published.yaml's order), each with that count as ``reproduced_at``."""
    checks = [n for n in numbers if n.get("role") == "check"]
    met = [sum(row_verdict(n, r) == REPRODUCED for r in rows) for n in checks]
    order = sorted(range(len(checks)), key=lambda i: (met[i], i))[:count]
    return [{**checks[i], "reproduced_at": met[i]} for i in order]


def estimators(f_A, f_B, f_AB) -> tuple[np.ndarray, np.ndarray]:
    """Saltelli et al. (2010), Table 2 (b) and (f): the first-order indices mean(f_B (f_AB_i - f_A)) / V and
    the total ones (Jansen) mean((f_A - f_AB_i)^2) / (2 V), V the variance of f_A and f_B together (the
    estimators ``scipy.stats.sobol_indices`` applies by default), for f_A, f_B (n,) and f_AB (k, n), which
    the caller has centred on the mean of f_A and f_B (Sobol' and Levitan 1999, as scipy does)."""
    variance = np.var(np.concatenate([f_A, f_B]))
    first = np.mean(f_B * (f_AB - f_A), axis=-1) / variance
    return first, 0.5 * np.mean((f_A - f_AB) ** 2, axis=-1) / variance


def sobol(f_A, f_B, f_AB, seed: int) -> dict:
    """First-order and total indices of one output (``f_A``, ``f_B`` (n,), ``f_AB`` (k, n): its values at the
    design's points; ``estimators``) with their 95 % intervals, the BCa bootstrap over the design's n rows
    (``scipy.stats.bootstrap``, as ``scipy.stats.sobol_indices``' own, whose generator is not seeded, draws
    it), resampled from ``seed``: arrays (k,) under ``first``, ``first_low``, ``first_high``, ``total``,
    ``total_low``, ``total_high``; ``None`` where a value is not finite or the output does not vary (no index
    defined)."""
    f_A, f_B, f_AB = (np.asarray(v, float) for v in (f_A, f_B, f_AB))
    if not np.isfinite(np.concatenate([f_A, f_B, f_AB.ravel()])).all() or np.ptp(np.r_[f_A, f_B]) == 0.0:
        return None
    import warnings

    from scipy.stats import bootstrap

    mean = np.mean(np.r_[f_A, f_B])  # centred once on the whole design, then resampled (scipy's order)
    f_A, f_B, f_AB = f_A - mean, f_B - mean, f_AB - mean

    def indices(rows):  # (2, k): the first-order and the total indices on the design's rows ``rows``
        return np.array(estimators(f_A[rows], f_B[rows], f_AB[:, rows]))

    with warnings.catch_warnings():  # a factor that moves nothing: its bootstrap is degenerate (below)
        warnings.simplefilter("ignore")
        boot = bootstrap([np.arange(len(f_A))], indices, method="BCa", n_resamples=RESAMPLES,
                         confidence_level=LEVEL, vectorized=False,
                         rng=np.random.default_rng(seed))  # fmt: skip
    point, (low, high) = indices(np.arange(len(f_A))), boot.confidence_interval
    found = {"first": point[0], "first_low": low[0], "first_high": high[0],
             "total": point[1], "total_low": low[1], "total_high": high[1]}
    inert = np.array([np.array_equal(row, f_A) for row in f_AB])  # AB_i's outputs are A's: index 0 exactly,
    for kind in ("first", "total"):  # every resample gives it, and the interval is that point
        for end in ("low", "high"):
            found[f"{kind}_{end}"] = np.where(inert, found[kind], found[f"{kind}_{end}"])
    return found


def by_matrix(points: list[dict], values: list[float], k: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """An output's values at the design's ``points`` (``design``'s order) as f_A (n,), f_B (n,) and f_AB
    (k, n)."""
    table = {m: {} for m in matrices(k)}
    for p, v in zip(points, values, strict=True):
        table[p["matrix"]][p["index"]] = v
    n = len(table["A"])

    def column(m):
        return np.array([table[m][j] for j in range(n)], float)

    return column("A"), column("B"), np.array([column(f"AB_{i}") for i in range(k)])


def outputs(published: dict, points: list[dict], rows: list[dict]) -> list[dict]:
    """The outputs that get indices (module docstring), each with its ``part``, ``item``, a ``label`` and its
    values at every design point (``values``, ``design``'s order)."""
    base = [r for p, r in zip(points, rows, strict=True) if p["matrix"] in ("A", "B")]
    out = []
    for n in most_missed(published["numbers"], base):
        out.append({"part": "check row", "item": n["id"],
                    "label": f"reproduced at {n['reproduced_at']} of {len(base)} A and B points",
                    "values": [value_at(r, n["reproduced"]) for r in rows]})  # fmt: skip
    for c in published["claims"]:
        out.append({"part": "claim margin", "item": c["id"], "label": "",
                    "values": [judge_claim(c, r)["margin"] for r in rows]})  # fmt: skip
    return out


def index_rows(published: dict, points: list[dict], rows: list[dict], seed: int) -> list[dict]:
    """The table: per output and factor its first-order and total index with their 95 % intervals; an
    output without indices (a lost point, or no variance) in one row saying which."""
    names = factors(published["assumptions"])
    k = len(names)
    table = []
    for o in outputs(published, points, rows):
        values = np.asarray(o["values"], float)
        result = sobol(*by_matrix(points, values, k), seed)
        head = {"part": o["part"], "item": o["item"], "note": o["label"]}
        if result is None:
            lost = int((~np.isfinite(values)).sum())
            why = f"no index: {lost} of {len(values)} points without a finite value" if lost else \
                "no index: the output does not vary over the design"  # fmt: skip
            table.append({**head, "note": "; ".join(filter(None, [o["label"], why])), "factor": "",
                          **{key: "" for key in ("first", "first_low", "first_high", "total",
                                                       "total_low", "total_high")}})  # fmt: skip
            continue
        for i, name in enumerate(names):
            table.append({**head, "factor": name, **{key: float(v[i]) for key, v in result.items()}})
    return table

"""A sequential search for plants of the band rule where the plain design has none (docs/ARCHITECTURE.md,
"Consistency"): does any plant within the declared ranges meet every calibration row at once?

Generation 0 is the consistency analysis' Latin hypercube (its rows are read, not rerun). Each further
generation perturbs the ``elites`` nearest points found so far (by ``common.consistency.distance``) in the
unit cube of the priors: each new point is an elite, taken in turn, plus a normal step of sqrt(2) times the
elites' spread per coordinate (the population Monte Carlo kernel of Beaumont et al. 2009, unweighted),
reflected into the cube, each at a seed of its own; the seed row runs at each. The search stops after the
generation in which a point meets the band rule, or after ``generations``. Its points are not a sample of
the posterior (no importance weights): the search answers whether a band plant exists and where, not how
often the held-out rows or claims hold on the consistent plants.
"""

from __future__ import annotations

import copy
import math
import time

import numpy as np

from common.consistency import IN_BAND, distance, lost_runs, row_verdict
from common.overlays import apply_changes
from common.sampling import overlay_at


def design_units(assumptions: list[dict], samples: int, design_seed: int) -> np.ndarray:
    """The unit-cube points of the consistency analysis' design (``common.sampling.joint_samples``'s)."""
    from scipy.stats import qmc

    return qmc.LatinHypercube(d=len(assumptions), seed=design_seed).random(samples)


def reflected(u: np.ndarray) -> np.ndarray:
    """A point folded back into [0, 1) across the cube's faces."""
    u = np.abs(np.mod(u + 1.0, 2.0) - 1.0)  # reflection at 0 and 1
    return np.minimum(u, np.nextafter(1.0, 0.0))


def in_band(calibration: list[dict], row: dict) -> bool:
    return all(row_verdict(n, row) in IN_BAND for n in calibration)


def search(seed_row, cfg: dict, assumptions: list[dict], calibration: list[dict], first: list[dict],
           spec: dict, log=None) -> dict:  # fmt: skip
    """The search (module docstring) from the consistency analysis' rows ``first`` (its design's order) under
    the block ``spec`` (``design_seed``, ``samples``, ``distance_cap`` and ``search``: ``generations``,
    ``per_generation``, ``elites``). Returns per generation its counts and distances, and every band plant
    found (its generation, distance, seed and overlay)."""
    plan, cap = spec["search"], spec["distance_cap"]
    units = list(design_units(assumptions, spec["samples"], spec["design_seed"]))
    distances = [distance(calibration, r, cap) for r in first]
    generations = [summary(0, first, distances, calibration)]
    found = [{"generation": 0, "distance": d, "seed": None, "changes": overlay_at(assumptions, u)}
             for u, r, d in zip(units, first, distances, strict=True) if in_band(calibration, r)]  # fmt: skip
    rng = np.random.default_rng(spec["design_seed"] + 1)  # a stream of its own, apart from the design's
    for g in range(1, plan["generations"] + 1):
        if found:
            break
        elites = np.array([units[i] for i in np.argsort(distances, kind="stable")[: plan["elites"]]])
        step = math.sqrt(2.0) * elites.std(axis=0)
        rows, dists, start = [], [], time.perf_counter()
        for j in range(plan["per_generation"]):
            u = reflected(elites[j % len(elites)] + step * rng.standard_normal(len(assumptions)))
            seed = int(rng.integers(1, 2**31 - 1))
            changes = overlay_at(assumptions, u)
            row = seed_row(apply_changes(copy.deepcopy(cfg), changes), seed)
            d = distance(calibration, row, cap)
            units.append(u)
            rows.append(row)
            dists.append(d)
            if in_band(calibration, row):
                found.append({"generation": g, "distance": d, "seed": seed, "changes": changes})
        distances += dists
        generations.append(summary(g, rows, dists, calibration))
        if log is not None:
            log.info("generation %d: %d points in %.0f s, best distance %.3f, %d in the band", g, len(rows),
                     time.perf_counter() - start, min(dists), generations[-1]["in_band"])  # fmt: skip
    return {"generations": generations, "found": found, "best_distance": float(min(distances))}


def summary(generation: int, rows: list[dict], distances: list[float], calibration: list[dict]) -> dict:
    """One generation's points: how many ran and lost a run, its least and median distance, how many meet
    the band rule, and how many meet each calibration row alone."""
    met = {n["id"]: sum(row_verdict(n, r) in IN_BAND for r in rows) for n in calibration}
    return {"generation": generation, "points": len(rows), "lost": sum(lost_runs(r) for r in rows),
            "best_distance": float(min(distances)), "median_distance": float(np.median(distances)),
            "in_band": sum(in_band(calibration, r) for r in rows),
            "fewest_met": min(met, key=met.get), "fewest_met_count": min(met.values())}  # fmt: skip

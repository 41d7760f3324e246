"""How many points p4's P0 searches (Sec. IV-B, ``control.least_variation_pressures``) visit before they
end, per path run, split by how they end: where a seed row's path time goes.

    python benchmarks/p4_p0_searches.py

Runs the ten path runs of the seed row (``registry.RUNS``) on the networks and factorial data the workflow
saved under ``results/p4_bcm_hybrid`` (run ``snakemake p4_all`` first) and prints per run its time, its
searches, and per exit of SLSQP (0 found, 8 a positive directional derivative in the line search, 9 the
iteration limit) their count and the least and most points (objective evaluations) one visited.

    python benchmarks/p4_p0_searches.py --point-cost

instead times what one point of a search costs: the pressure sets (``pressure_of``) and the reach
residuals (``reach_of``) of the first search of the circle's closed-loop run, on batches of 1, 2, 8 (a
point with its forward differences: 7 parameters) and 64 parameter rows (best of 5 x 300 calls): whether
a point's cost is its rows' arithmetic or the calls' overhead, which decides whether analytic Jacobians
(one row and the chain rule's products, in place of eight rows) could make a point cheaper.
"""

from __future__ import annotations

import argparse
import collections
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")


def counted_searches() -> list[tuple[int, int]]:
    """Count every ``scipy.optimize.minimize`` call from now on (the P0 searches import it when they run):
    the list, filled as they end, of each search's exit (``status``) and points (``nfev``: one per
    distinct x here)."""
    import scipy.optimize

    searches = []
    solve = scipy.optimize.minimize

    def counted(*a, **k):
        result = solve(*a, **k)
        searches.append((int(result.status), int(result.nfev)))
        return result

    scipy.optimize.minimize = counted
    return searches


def by_exit(searches: list[tuple[int, int]]) -> dict[int, list[int]]:
    """The searches' points grouped by their exit, in exit order."""
    grouped = collections.defaultdict(list)
    for status, points in searches:
        grouped[status].append(points)
    return dict(sorted(grouped.items()))


class _FirstSearch(Exception):
    """Raised by the stand-in for P0's search to stop the run at its first search."""


def point_cost(cfg: dict, nets: dict, tips) -> None:
    """Print the time of ``pressure_of`` and ``reach_of`` of the circle's first P0 search per batch size."""
    import timeit

    import numpy as np

    from papers.p4_bcm_hybrid import control, path_plans, tracking
    from papers.p4_bcm_hybrid.registry import RUNS

    first = {}

    def stand_in(pressure_of, reach_of, x0, *_):
        first.update(pressure_of=pressure_of, reach_of=reach_of, x0=np.asarray(x0, float))
        raise _FirstSearch

    search, control.least_variation_pressures = control.least_variation_pressures, stand_in
    path_name, loop, hz = RUNS["circle_closed_0.33"]
    try:
        path = path_plans.PATHS[path_name](cfg, tips)
        tracking.run_path(cfg, nets, path, hz, loop == "closed", "point_cost")
    except _FirstSearch:
        pass
    finally:
        control.least_variation_pressures = search
    for rows in (1, 2, 8, 64):
        X = first["x0"] + 1e-3 * np.arange(rows)[:, None]
        times = {name: min(timeit.repeat(lambda f=first[name], X=X: f(X), number=300, repeat=5)) / 300
                 for name in ("pressure_of", "reach_of")}  # fmt: skip
        print(f"{rows:3d} rows: pressure_of {times['pressure_of'] * 1e6:6.1f} us, "
              f"reach_of {times['reach_of'] * 1e6:6.1f} us")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--point-cost", action="store_true", help="time one point's evaluations per batch size")
    args = ap.parse_args()

    from common.config import load_paper_config
    from papers.p4_bcm_hybrid import campaign, path_plans, tracking, training
    from papers.p4_bcm_hybrid.registry import RUNS

    cfg = load_paper_config("papers/p4_bcm_hybrid")
    nets = training.load_networks("results/p4_bcm_hybrid/models")
    tips = campaign.factorial_data(cfg)["tip"]
    if args.point_cost:
        point_cost(cfg, nets, tips)
        return
    searches = counted_searches()
    for name, (path_name, loop, hz) in RUNS.items():
        path = path_plans.PATHS[path_name](cfg, tips)
        searches.clear()
        start = time.perf_counter()
        tracking.run_path(cfg, nets, path, hz, loop == "closed", f"{path_name}_{loop}_{hz}")
        exits = "; ".join(f"exit {status}: {len(points)} ({min(points)}-{max(points)} points)"
                          for status, points in by_exit(searches).items())  # fmt: skip
        print(f"{name:22s} {time.perf_counter() - start:5.1f} s  {len(searches):3d} searches  {exits}")


if __name__ == "__main__":
    main()

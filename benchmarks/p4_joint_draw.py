"""p4's seed row at one joint draw of its declared assumptions: how long it takes and how its P0 searches
(Sec. IV-B, ``control.least_variation_pressures``) end, the measurement behind p4's missing consistency
analysis (papers/p4_bcm_hybrid/README.md, "The plants p4's numbers allow").

    python benchmarks/p4_joint_draw.py 31 [--samples 64] [--design-seed 20261224]

The draw is point ``index`` of the Latin hypercube ``common.consistency.design`` builds over p4's 16
assumptions (``published.yaml``), with its own seed, as a consistency analysis of ``--samples`` points would
run it. Prints the row's time on one core and, per exit of SLSQP (0 found, 8 a positive directional
derivative in the line search: no feasible step, 9 the iteration limit), the searches and the points
(objective evaluations) they visited in all and at most; then the draw's overlay.
"""

from __future__ import annotations

import argparse
import json
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("index", type=int, help="the draw's index in the design")
    parser.add_argument("--samples", type=int, default=64, help="the design's size")
    parser.add_argument("--design-seed", type=int, default=20261224, help="the design's seed")
    args = parser.parse_args()

    from importlib import import_module

    import yaml
    from p4_p0_searches import by_exit, counted_searches  # the benchmark beside this one (benchmarks/)

    from common.config import load_paper_config
    from common.consistency import design
    from common.overlays import apply_changes
    from common.workflow import sections
    from papers.robustness_registry import SWEPT

    paper = "p4_bcm_hybrid"
    spec = SWEPT[paper]
    with open(f"papers/{paper}/published.yaml") as f:
        assumptions = yaml.safe_load(f)["assumptions"]
    draw = design(assumptions, args.samples, args.design_seed)[args.index]
    cfg = load_paper_config(f"papers/{paper}", None)
    searches = counted_searches()
    start = time.perf_counter()
    import_module(spec["module"]).seed_row(apply_changes(sections(cfg, *spec["sections"]), draw["changes"]),
                                           draw["seed"])  # fmt: skip
    elapsed = time.perf_counter() - start
    print(f"draw {args.index} of {args.samples} (seed {draw['seed']}): row {elapsed:.1f} s")
    for status, points in by_exit(searches).items():
        print(f"  exit {status}: {len(points)} searches, {sum(points)} points, at most {max(points)}")
    print(json.dumps(draw["changes"]))


if __name__ == "__main__":
    main()

"""The robustness and readings sweeps' cost from their per-job benchmark files (run `bash run.sh robustness`
first): jobs (each paper's variant rows, reading rows and seed rows), total CPU time, and the wall time
projected at -j 2 and on a cluster of N nodes from the per-job times (each job one core; the rows of a
sweep are independent, its summary runs after them, in a second).

    python benchmarks/robustness_cost.py [--nodes 50] [--cores-per-node 2]
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path


def seconds(tsv: Path) -> float:
    """The wall seconds a Snakemake benchmark file records."""
    return float(tsv.read_text().splitlines()[1].split("\t")[0])


def job_times(root: Path) -> dict[str, dict[str, list[float]]]:
    """Per swept paper, the wall seconds of each variant job, each reading job and each seed-row job."""
    out = {}
    for paper_dir in sorted((root / "results" / "variants").glob("*")):
        paper = paper_dir.name
        variants = [seconds(f) for f in sorted((paper_dir / "benchmarks").glob("*.tsv"))]
        readings = [
            seconds(f) for f in sorted((root / "results" / "readings" / paper / "benchmarks").glob("*.tsv"))
        ]
        seed_rows = [
            seconds(f) for f in sorted((root / "results" / paper / "benchmarks").rglob("seed_*.tsv"))
        ]
        out[paper] = {"variant": variants, "reading": readings, "seed": seed_rows}
    return out


def projected_wall(times: list[float], slots: int) -> float:
    """Longest-first greedy packing of independent jobs on ``slots`` cores: the makespan."""
    loads = [0.0] * slots
    for t in sorted(times, reverse=True):
        loads[loads.index(min(loads))] += t
    return max(loads) if loads else 0.0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nodes", type=int, default=50)
    ap.add_argument("--cores-per-node", type=int, default=2)
    args = ap.parse_args()
    times = job_times(Path(__file__).resolve().parents[1])
    if not times:
        raise SystemExit("no results/variants/*/benchmarks/*.tsv: run `snakemake robustness` first")
    every = [t for kinds in times.values() for ts in kinds.values() for t in ts]
    for paper, kinds in times.items():
        ts = kinds["variant"] + kinds["reading"] + kinds["seed"]
        if not ts:
            print(f"{paper}: no finished jobs")
            continue
        print(f"{paper}: {len(kinds['variant'])} variant, {len(kinds['reading'])} reading and "
              f"{len(kinds['seed'])} seed-row jobs, {sum(ts):.1f} s in all "
              f"({sum(kinds['reading']):.1f} s the readings), longest {max(ts):.1f} s")  # fmt: skip
    slots = args.nodes * args.cores_per_node
    print(
        f"all: {len(every)} jobs, {sum(every):.1f} CPU s; "
        f"projected wall at -j 2: {projected_wall(every, 2):.1f} s; "
        f"on {args.nodes} nodes x {args.cores_per_node} cores: {projected_wall(every, slots):.1f} s "
        f"(the longest job; {math.ceil(len(every) / slots)} wave(s))"
    )


if __name__ == "__main__":
    main()

"""Whole-workflow time from a clean results/.

    python benchmarks/whole_run.py [target ...]                  one run of this checkout
    python benchmarks/whole_run.py --repeat 3 --baseline REV     this checkout and git revision REV,
                                                                 alternately, median of 3 each

Each run deletes the generated results of the targets' papers (all papers by default), runs snakemake
and records the wall time and each rule's time from its benchmark files. With ``--baseline`` the other
revision is checked out into a temporary git worktree (its own code on PYTHONPATH, the same venv), so
both are measured in one run of this script, on the same machine and load.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAPERS = ("p1_kmpc", "p2_narx_fuzzy", "p3_dc_motor", "p4_bcm_hybrid")


def run_once(root: Path, targets: list[str]) -> tuple[float, dict[str, float]]:
    """Wall time of `snakemake targets` from a clean results/ in ``root``, and the time per rule group."""
    chosen = [p for p in PAPERS if not targets or any(t.startswith(p.split("_")[0]) for t in targets)]
    for paper in chosen:
        shutil.rmtree(root / "results" / paper, ignore_errors=True)
    env = {**os.environ, "PYTHONPATH": str(root)}
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "snakemake", *(targets or ["all"]), "--quiet"], cwd=root, env=env,
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    wall = time.perf_counter() - t0
    rules: dict[str, float] = {}
    for paper in chosen:
        for tsv in sorted((root / "results" / paper / "benchmarks").glob("*.tsv")):
            rules[f"{paper}/{tsv.stem}"] = float(tsv.read_text().splitlines()[1].split("\t")[0])
    return wall, rules


def report(label: str, runs: list[tuple[float, dict[str, float]]]) -> None:
    walls = [w for w, _ in runs]
    cpu = [sum(r.values()) for _, r in runs]
    each = ", ".join(f"{w:.1f}" for w in walls)
    print(f"{label}: wall {statistics.median(walls):.1f} s, median of {len(walls)} ({each}); "
          f"sum of rule times {statistics.median(cpu):.1f} s")  # fmt: skip
    last = runs[-1][1]
    for name in ("figures", "networks", "table1", "seeds", "lm_network_forward", "identify"):
        hits = {k: v for k, v in last.items() if k.split("/")[1] == name}
        for k, v in hits.items():
            print(f"  {k:40s} {v:6.2f} s")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("targets", nargs="*", help="snakemake targets (default: all)")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--baseline", help="a git revision to measure beside this checkout")
    args = ap.parse_args()
    checkouts = {"this checkout": ROOT}
    tmp = None
    if args.baseline:
        tmp = Path(tempfile.mkdtemp(prefix="baseline-"))
        subprocess.run(["git", "worktree", "add", "--detach", str(tmp), args.baseline], cwd=ROOT, check=True,
                       stdout=subprocess.DEVNULL)  # fmt: skip
        checkouts = {f"baseline {args.baseline}": tmp, **checkouts}
    try:
        runs: dict[str, list] = {label: [] for label in checkouts}
        for i in range(args.repeat):
            for label, root in checkouts.items():
                runs[label].append(run_once(root, args.targets))
                print(f"[{i + 1}/{args.repeat}] {label}: {runs[label][-1][0]:.1f} s", flush=True)
        for label, r in runs.items():
            report(label, r)
    finally:
        if tmp is not None:
            subprocess.run(["git", "worktree", "remove", "--force", str(tmp)], cwd=ROOT, check=False)


if __name__ == "__main__":
    main()

"""Whole-workflow time from a clean results/: `python benchmarks/whole_run.py [target ...]`.

Deletes the generated results of the targets' papers (all papers by default), runs snakemake and
prints the wall time and each rule's time from its benchmark file.
"""

import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main(targets: list[str]) -> None:
    results = ROOT / "results"
    papers = [p.name for p in (ROOT / "papers").iterdir() if (p / "workflow.smk").exists()]
    chosen = [p for p in papers if not targets or any(t.startswith(p.split("_")[0]) for t in targets)]
    for paper in chosen:
        shutil.rmtree(results / paper, ignore_errors=True)
    t0 = time.perf_counter()
    subprocess.run(
        [sys.executable, "-m", "snakemake", *(targets or ["all"]), "--quiet"], cwd=ROOT, check=True
    )
    wall = time.perf_counter() - t0
    print(f"snakemake {' '.join(targets or ['all'])} from a clean results/: {wall:.1f} s wall")
    for paper in chosen:
        for tsv in sorted((results / paper / "benchmarks").glob("*.tsv")):
            seconds = float(tsv.read_text().splitlines()[1].split("\t")[0])
            print(f"  {paper}/{tsv.stem:24s} {seconds:6.2f} s")


if __name__ == "__main__":
    main(sys.argv[1:])

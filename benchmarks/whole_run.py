"""Whole-workflow time from a clean results/, and each rule script's start-up.

    python benchmarks/whole_run.py [target ...]                  one run of this checkout
    python benchmarks/whole_run.py --repeat 3 --baseline REV     this checkout and git revision REV,
                                                                 alternately, median of 3 each
    python benchmarks/whole_run.py --startup-only                only the start-up table
    python benchmarks/whole_run.py --dag-only --repeat 5 --baseline REV
                                                                 only the DAG build, beside REV

Each run deletes what the workflow generates, as ``bash run.sh test`` does (the committed sweeps that
checkout's ``scripts/sweep_hash.py kept`` names stay), runs snakemake and records the wall time and each
job's time from its benchmark file. With ``--baseline`` the other revision is checked out into a temporary
git worktree (its own code on PYTHONPATH, the same venv), so both are measured in one run of this script,
on the same machine and load. Then, for this checkout, each rule script's start-up: a fresh interpreter
importing what the script imports at its top, which is what a job does before its first line of work
(median of three; the heavy libraries it pulls in are named).

``--dag-only`` times, per checkout and alternately, only ``snakemake -n --forceall --quiet`` of the targets
(every job in the DAG, whatever results/ holds): the parse of the Snakefiles and the DAG's build, which
every snakemake call (the workflow, each test that calls snakemake, each SLURM job) pays before its first
job.
"""

from __future__ import annotations

import argparse
import ast
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HEAVY = ("torch", "cvxpy", "rerun", "scipy.signal", "scipy.stats", "scipy.optimize", "matplotlib.pyplot",
         "osqp", "jsonschema")  # fmt: skip


def clean_results(root: Path, env: dict) -> None:
    """Delete the generated results under ``root``, keeping the committed sweeps that checkout keeps."""
    kept = subprocess.run([sys.executable, "scripts/sweep_hash.py", "kept"], cwd=root, env=env, check=True,
                          capture_output=True, text=True).stdout.split()  # fmt: skip
    with tempfile.TemporaryDirectory() as keep:
        for f in kept:
            if (root / f).exists():
                (Path(keep) / f).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(root / f, Path(keep) / f)
        for d in (root / "results").glob("*/"):
            shutil.rmtree(d)
        (root / "results" / "REPORT.md").unlink(missing_ok=True)
        if (Path(keep) / "results").exists():
            shutil.copytree(Path(keep) / "results", root / "results", dirs_exist_ok=True)


def job_times(root: Path) -> dict[str, float]:
    """Every job's wall seconds from the benchmark files under ``root``/results."""
    times = {}
    for tsv in sorted((root / "results").rglob("benchmarks/**/*.tsv")):
        name = str(tsv.relative_to(root / "results")).replace("/benchmarks", "").removesuffix(".tsv")
        times[name] = float(tsv.read_text().splitlines()[1].split("\t")[0])
    return times


def run_once(root: Path, targets: list[str]) -> tuple[float, dict[str, float]]:
    """Wall time of `snakemake targets` from a clean results/ in ``root``, and each job's time."""
    env = {**os.environ, "PYTHONPATH": str(root)}
    clean_results(root, env)
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "snakemake", *(targets or ["all"]), "--quiet"], cwd=root, env=env,
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    return time.perf_counter() - t0, job_times(root)


def dag_build(root: Path, targets: list[str]) -> float:
    """Wall seconds of ``snakemake -n --forceall --quiet targets`` in ``root`` (its code on PYTHONPATH): every
    job of the targets in the DAG, whatever results/ holds, so that two checkouts build the same DAG."""
    env = {**os.environ, "PYTHONPATH": str(root)}
    t0 = time.perf_counter()
    cmd = [sys.executable, "-m", "snakemake", "-n", "--forceall", *(targets or ["all"]), "--quiet"]
    subprocess.run(cmd, cwd=root, env=env, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def report(label: str, runs: list[tuple[float, dict[str, float]]]) -> None:
    walls = [w for w, _ in runs]
    cpu = [sum(r.values()) for _, r in runs]
    each = ", ".join(f"{w:.1f}" for w in walls)
    last = runs[-1][1]
    print(f"{label}: wall {statistics.median(walls):.1f} s, median of {len(walls)} ({each}); "
          f"{len(last)} jobs, sum of their times {statistics.median(cpu):.1f} s")  # fmt: skip
    for name, seconds in sorted(last.items(), key=lambda kv: -kv[1])[:5]:
        print(f"  {name:55s} {seconds:6.2f} s")


def rule_scripts(root: Path) -> list[Path]:
    """Every script a rule runs: papers/*/scripts/*.py and the shared scripts/*.py the Snakefiles name."""
    named = " ".join(p.read_text() for p in [root / "Snakefile", *root.glob("papers/*/workflow.smk")])
    shared = [p for p in sorted((root / "scripts").glob("*.py")) if f"scripts/{p.name}" in named]
    return sorted(root.glob("papers/*/scripts/*.py")) + shared


def startup(script: Path, repeat: int = 3) -> tuple[float, list[str]]:
    """Seconds a fresh interpreter takes to import what ``script`` imports at its top (median of
    ``repeat``), and the heavy libraries that pulls in."""
    tree = ast.parse(script.read_text())
    imports = "\n".join(ast.unparse(n) for n in tree.body if isinstance(n, ast.Import | ast.ImportFrom))
    probe = f"{imports}\nimport sys\nprint(' '.join(m for m in {HEAVY!r} if m in sys.modules))"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    seconds, loaded = [], ""
    for _ in range(repeat):
        t0 = time.perf_counter()
        loaded = subprocess.run([sys.executable, "-c", probe], cwd=ROOT, env=env, check=True,
                                capture_output=True, text=True).stdout.split()  # fmt: skip
        seconds.append(time.perf_counter() - t0)
    return statistics.median(seconds), loaded


def startup_table() -> None:
    print("\nstart-up per rule script (fresh interpreter, its top-level imports; median of 3):")
    for script in rule_scripts(ROOT):
        seconds, loaded = startup(script)
        print(f"  {str(script.relative_to(ROOT)):50s} {seconds:5.2f} s  {' '.join(loaded)}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("targets", nargs="*", help="snakemake targets (default: all)")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--baseline", help="a git revision to measure beside this checkout")
    ap.add_argument("--startup-only", action="store_true", help="only the start-up table")
    ap.add_argument("--dag-only", action="store_true", help="only the DAG build (snakemake -n)")
    args = ap.parse_args()
    if args.startup_only:
        startup_table()
        return
    checkouts = {"this checkout": ROOT}
    tmp = None
    if args.baseline:
        tmp = Path(tempfile.mkdtemp(prefix="baseline-"))
        subprocess.run(["git", "worktree", "add", "--detach", str(tmp), args.baseline], cwd=ROOT, check=True,
                       stdout=subprocess.DEVNULL)  # fmt: skip
        checkouts = {f"baseline {args.baseline}": tmp, **checkouts}
    try:
        if args.dag_only:
            builds: dict[str, list[float]] = {label: [] for label in checkouts}
            for _ in range(args.repeat):
                for label, root in checkouts.items():
                    builds[label].append(dag_build(root, args.targets))
            for label, seconds in builds.items():
                each = ", ".join(f"{t:.2f}" for t in seconds)
                print(f"{label}: DAG build {statistics.median(seconds):.2f} s, median of {len(seconds)} "
                      f"({each})")
            return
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
    startup_table()


if __name__ == "__main__":
    main()

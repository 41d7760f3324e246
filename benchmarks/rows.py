"""The time of one seed row per paper (the unit every seed, robustness, readings and consistency sweep
multiplies), on one core, beside a baseline revision, with the two rows' outputs compared.

    python benchmarks/rows.py [paper ...]                      this checkout, median of 3 per paper
    python benchmarks/rows.py --baseline REV [paper ...]       and git revision REV, alternately
    python benchmarks/rows.py --repeat 5 --markdown            five runs each, a Markdown table
    python benchmarks/rows.py --warm p1_kmpc                   and a second row in the same interpreter

A row runs in a fresh interpreter with one thread per numerical library (as a workflow job does), at the
paper's config seed, through the module and config sections its sweep uses
(``papers.robustness_registry.SWEPT``). Two times are taken: the seed row's call alone (``row_s``, which
includes the imports the row's functions make on their first call, torch among them) and the interpreter's
whole life, imports included (``job_s``); with ``--warm`` also a second call in the same interpreter
(``warm_row_s``: what each further row of a sweep's chunk costs, ``scripts/rows.py``), with whether its
numbers equal the first call's (``warm_row_same``). With ``--baseline`` the other revision is checked
out into a temporary git worktree and run with its own code on the same venv, so both are measured on the
same machine and load; the two rows' JSON are then compared: ``identical`` where every number is equal bit
for bit, else the largest relative difference over the numbers both carry.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

#: what one measurement runs in its fresh interpreter: the paper's seed row at its config seed
_ROW = """
import json, sys, time
from importlib import import_module
from common.config import load_paper_config
from common.workflow import sections
from papers.robustness_registry import SWEPT
paper, out, warm = sys.argv[1], sys.argv[2], sys.argv[3] == "warm"
spec = SWEPT[paper]
cfg = load_paper_config(f"papers/{paper}", None)
seed_row = import_module(spec["module"]).seed_row
start = time.perf_counter()
row = seed_row(sections(cfg, *spec["sections"]), cfg["seed"])
elapsed = time.perf_counter() - start
start = time.perf_counter()
again = seed_row(sections(cfg, *spec["sections"]), cfg["seed"]) if warm else row
warm_s = time.perf_counter() - start
with open(out, "w") as f:
    json.dump({"row_s": elapsed, "warm_s": warm_s, "row": row, "again": again}, f)
"""


def one_row(root: Path, paper: str, warm: bool) -> tuple[float, float, float | None, dict, str]:
    """(row_s, job_s, warm_s, the row, same) of one fresh run of ``paper``'s seed row in checkout ``root``;
    with ``warm`` the row is computed a second time in the same interpreter (``warm_s``, as the second row
    of a sweep's chunk runs), and ``same`` says whether the two agree (``difference``)."""
    env = {**os.environ, "PYTHONPATH": str(root), "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
           "MKL_NUM_THREADS": "1", "MPLBACKEND": "Agg"}  # fmt: skip
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", _ROW, paper, out.name, "warm" if warm else "cold"], cwd=root,
                       env=env, check=True)  # fmt: skip
        job = time.perf_counter() - start
        result = json.loads(Path(out.name).read_text())
    same = difference(result["row"], result["again"]) if warm else ""
    return result["row_s"], job, result["warm_s"] if warm else None, result["row"], same


def numbers(value, path=()):
    """Every number in a JSON value, keyed by its path (booleans and labels left out)."""
    if isinstance(value, dict):
        for k, v in value.items():
            yield from numbers(v, (*path, str(k)))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from numbers(v, (*path, str(i)))
    elif isinstance(value, int | float) and not isinstance(value, bool):
        yield path, float(value)


def difference(ours: dict, theirs: dict) -> str:
    """'identical' where every number both rows carry is equal bit for bit (NaN equal to NaN) and both
    carry the same ones, else the largest relative difference and where it is."""
    a, b = dict(numbers(ours)), dict(numbers(theirs))
    if a.keys() != b.keys():
        return f"different numbers: {len(a.keys() ^ b.keys())} only in one row"
    worst, where = 0.0, ""
    for key, x in a.items():
        y = b[key]
        if x == y or (math.isnan(x) and math.isnan(y)):
            continue
        rel = abs(x - y) / max(abs(x), abs(y)) if math.isfinite(x) and math.isfinite(y) else math.inf
        if rel > worst:
            worst, where = rel, "/".join(key)
    return "identical" if not where else f"max relative difference {worst:.3g} ({where})"


def worktree(rev: str) -> Path:
    """A temporary git worktree of ``rev`` (removed by the caller)."""
    path = Path(tempfile.mkdtemp(prefix="rows_baseline_"))
    subprocess.run(["git", "worktree", "add", "--detach", str(path), rev], cwd=ROOT, check=True,
                   capture_output=True)  # fmt: skip
    return path


def main() -> None:
    from papers.robustness_registry import SWEPT

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("papers", nargs="*", default=list(SWEPT))
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--baseline", help="a git revision to time beside this checkout")
    parser.add_argument("--markdown", action="store_true", help="print a Markdown table")
    parser.add_argument("--warm", action="store_true",
                        help="also time a second row in one interpreter, as a chunk runs")  # fmt: skip
    args = parser.parse_args()
    unknown = [p for p in args.papers if p not in SWEPT]
    if unknown:
        parser.error(f"unknown papers {unknown}; known: {list(SWEPT)}")
    roots = {"this": ROOT}
    if args.baseline:
        roots["baseline"] = worktree(args.baseline)
    rows = []
    try:
        for paper in args.papers:
            times = {name: ([], [], []) for name in roots}
            last, same = {}, {}
            for i in range(args.repeat):
                for name, root in roots.items():
                    warm = args.warm and name == "this"
                    row_s, job_s, warm_s, last[name], same[name] = one_row(root, paper, warm)
                    times[name][0].append(row_s)
                    times[name][1].append(job_s)
                    if warm:
                        times[name][2].append(warm_s)
                    print(f"{paper} {name} run {i + 1}: row {row_s:.2f} s, job {job_s:.2f} s"
                          + (f", warm row {warm_s:.2f} s ({same[name]})" if warm else ""),
                          file=sys.stderr)  # fmt: skip
            entry = {"paper": paper, "row_s": statistics.median(times["this"][0]),
                     "job_s": statistics.median(times["this"][1])}  # fmt: skip
            if args.warm:
                entry |= {"warm_row_s": statistics.median(times["this"][2]), "warm_row_same": same["this"]}
            if args.baseline:
                entry |= {"baseline_row_s": statistics.median(times["baseline"][0]),
                          "baseline_job_s": statistics.median(times["baseline"][1])}  # fmt: skip
                entry["row_ratio"] = entry["row_s"] / entry["baseline_row_s"]
                if args.warm:  # a sweep's cost per row: a warm row in a chunk now, a job per row before
                    entry["sweep_row_ratio"] = entry["warm_row_s"] / entry["baseline_job_s"]
                entry["outputs"] = difference(last["this"], last["baseline"])
            rows.append(entry)
    finally:
        if args.baseline:
            subprocess.run(["git", "worktree", "remove", "--force", str(roots["baseline"])], cwd=ROOT,
                           check=False)  # fmt: skip
    header = list(rows[0])
    if args.markdown:
        print("| " + " | ".join(header) + " |")
        print("| " + " | ".join("---" for _ in header) + " |")
    for r in rows:
        cells = [f"{v:.3g}" if isinstance(v, float) else str(v) for v in r.values()]
        print(("| " + " | ".join(cells) + " |") if args.markdown else "  ".join(cells))


if __name__ == "__main__":
    main()

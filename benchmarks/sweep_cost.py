"""What each paper's sweep costs, by kind of row, from the row chunks' logs (each row's time, written by
``scripts/rows.py``; run the paper's sweep first): rows, CPU seconds per row (median and largest), total CPU
seconds, and the wall time on 2 cores and projected on a cluster of N cores (each chunk one job on one
core, the chunks independent: the larger of the total over N and the longest chunk).

    python benchmarks/sweep_cost.py [--cores 50 500]
"""

from __future__ import annotations

import argparse
import re
import statistics
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: a finished row in a chunk's log: "row i/n, <label>: <overlay>, seed s done in X s"
DONE = re.compile(r"row \d+/\d+, (?P<label>[^:]+?)(?:: .*)?, seed \d+ done in (?P<s>[0-9.]+) s$")
KINDS = ("seed", "variant", "reading", "consistency sample", "sensitivity")


def kind_of(label: str) -> str:
    return next(k for k in KINDS if label.startswith(k))


def chunk_rows(log: Path) -> list[tuple[str, float]]:
    """(kind, seconds) of every finished row a chunk's log records."""
    rows = []
    for line in log.read_text().splitlines():
        m = DONE.search(line)
        if m:
            rows.append((kind_of(m["label"]), float(m["s"])))
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cores", type=int, nargs="+", default=[50, 500])
    args = parser.parse_args()
    header = ["paper", "kind", "rows", "s per row, median (largest)", "CPU s", "wall on 2 cores",
              *(f"wall on {n} cores" for n in args.cores)]  # fmt: skip
    print("| " + " | ".join(header) + " |\n|" + " --- |" * len(header))
    for paper_dir in sorted((ROOT / "results" / "rows").glob("*")):
        chunks = [chunk_rows(log) for log in sorted((paper_dir / "logs").glob("rows_*.log"))]
        by_kind = defaultdict(list)
        for rows in chunks:
            for kind, s in rows:
                by_kind[kind].append(s)
        longest = max(sum(s for _, s in rows) for rows in chunks)
        for kind in (*KINDS, "all"):
            times = [s for k in KINDS for s in by_kind[k]] if kind == "all" else by_kind[kind]
            if not times:
                continue
            total = sum(times)
            walls = [f"{max(total / n, longest if kind == 'all' else 0.0):.0f} s" for n in args.cores]
            print(f"| {paper_dir.name} | {kind} | {len(times)} | {statistics.median(times):.2f} "
                  f"({max(times):.2f}) | {total:.0f} | {total / 2:.0f} s | " + " | ".join(walls) + " |")


if __name__ == "__main__":
    main()

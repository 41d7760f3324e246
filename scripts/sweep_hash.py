"""The staleness check of the committed robustness sweeps (docs/ARCHITECTURE.md, "Robustness").

``python scripts/sweep_hash.py check``: for every committed sweep (``snakemake all`` builds none), recompute
the hash of the sweep's inputs (``papers.robustness_registry.sweep_hash``: code, published.yaml, locked
libraries, config, seeds) and compare it with the one its committed robustness and readings tables carry; on
a difference, name the papers and the commands that refresh them, and exit 1. (The test command also
rebuilds the cheap sweeps, ``rebuilt_by_test``, and diffs them against the committed ones.)
``python scripts/sweep_hash.py kept``: the committed files of every sweep (one per line), which ``bash
run.sh test`` keeps while it regenerates everything else.
``python scripts/sweep_hash.py rebuilt``: those of the sweeps the test command rebuilds.
"""

from __future__ import annotations

import sys
from pathlib import Path

from common.config import load_paper_config
from common.robustness import committed_hash
from papers.robustness_registry import (
    REFRESH_COMMAND,
    SWEPT,
    readings_outputs,
    robustness_outputs,
    sweep_hash,
    sweep_outputs,
)


def stale_papers() -> list[str]:
    """The swept papers whose committed robustness and readings tables were computed from other inputs
    than today's."""
    stale = []
    for paper in SWEPT:
        today = sweep_hash(paper, load_paper_config(f"papers/{paper}", None))
        for md in [f for f in robustness_outputs(paper) + readings_outputs(paper) if f.endswith(".md")]:
            path = Path(md)
            committed = committed_hash(path.read_text()) if path.exists() else None
            if committed != today:
                stale.append(paper)
                print(f"{md}: computed from inputs {committed or '(no hash)'}, today's are {today}")
                break
    return stale


def main(argv: list[str]) -> int:
    if argv in (["kept"], ["rebuilt"]):
        papers = [p for p, spec in SWEPT.items() if argv == ["kept"] or spec["rebuilt_by_test"]]
        print("\n".join(f for p in papers for f in sweep_outputs(p)))
        return 0
    if argv != ["check"]:
        print(__doc__)
        return 2
    stale = stale_papers()
    if stale:
        each = "; ".join(f"`bash run.sh sweep {p}`" for p in stale)
        print(f"the committed robustness sweeps of {', '.join(stale)} are stale: run {each} "
              f"(or `{REFRESH_COMMAND}` for every paper)")  # fmt: skip
        return 1
    print(f"committed robustness sweeps up to date: {', '.join(SWEPT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

"""The staleness check of the committed robustness sweeps (docs/ARCHITECTURE.md, "Robustness").

``python scripts/sweep_hash.py check``: for every committed sweep that ``snakemake all`` does not rebuild
(``in_all`` false), recompute the hash of the sweep's inputs (``papers.robustness_registry.sweep_hash``:
code, published.yaml, locked libraries, config, seeds) and compare it with the one its committed robustness
tables carry; on a difference, name the papers and the one command that refreshes them, and exit 1. (The
sweeps ``all`` rebuilds are compared with the committed ones after the workflow, by ``git diff``; a test
checks their hash too.)
``python scripts/sweep_hash.py kept``: the committed files of the sweeps ``snakemake all`` does not build
(one per line), which ``bash run.sh test`` keeps while it regenerates everything else.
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


def kept_papers() -> list[str]:
    """The swept papers whose sweep ``snakemake all`` does not rebuild: committed, checked by their hash."""
    return [p for p, spec in SWEPT.items() if not spec["in_all"]]


def stale_papers() -> list[str]:
    """The kept sweeps whose committed robustness tables were computed from other inputs than today's."""
    stale = []
    for paper in kept_papers():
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
    if argv == ["kept"]:
        print("\n".join(f for p in kept_papers() for f in sweep_outputs(p)))
        return 0
    if argv != ["check"]:
        print(__doc__)
        return 2
    stale = stale_papers()
    if stale:
        print(f"the committed robustness sweeps of {', '.join(stale)} are stale: run `{REFRESH_COMMAND}`")
        return 1
    print(f"committed robustness sweeps up to date: {', '.join(kept_papers())}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

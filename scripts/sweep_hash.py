"""The staleness check of the committed robustness sweeps (docs/ARCHITECTURE.md, "Robustness").

``python scripts/sweep_hash.py check``: for every committed sweep (``snakemake all`` builds none: each paper's
and the method-by-plant study's), recompute the hash of the sweep's inputs
(``papers.robustness_registry.sweep_hash``, ``papers.cross.sweep.sweep_hash``: code, published.yaml, locked
libraries, config, seeds) and compare it with the one its committed tables carry; on a difference, name the
sweeps and the commands that refresh them, and exit 1. (The test command also rebuilds the cheap sweeps,
``rebuilt_by_test``, and diffs them against the committed ones.)
``python scripts/sweep_hash.py kept``: the committed files of every sweep (one per line), which ``bash
run.sh test`` keeps while it regenerates everything else.
``python scripts/sweep_hash.py rebuilt``: those the test command rebuilds (``rebuilt_by_test`` sweeps' files
but their Sobol' indices, ``papers.robustness_registry.rebuilt_outputs``).
"""

from __future__ import annotations

import sys
from pathlib import Path

from common.config import load_paper_config
from common.robustness import committed_hash
from papers.cross import sweep as study
from papers.cross.configs import SECTIONS as STUDY_PAPERS
from papers.robustness_registry import (
    REFRESH_COMMAND,
    SWEPT,
    consistency_outputs,
    readings_outputs,
    rebuilt_outputs,
    robustness_outputs,
    search_outputs,
    sensitivity_outputs,
    sweep_hash,
    sweep_outputs,
)


def committed_sweeps() -> dict[str, dict]:
    """Every committed sweep by the name `bash run.sh sweep` takes: its committed files, those that carry
    the hash of its inputs (``stamped``), today's hash and whether the test command rebuilds it."""
    sweeps = {paper: {"outputs": sweep_outputs(paper), "rebuilt_by_test": spec["rebuilt_by_test"],
                      "rebuilt": rebuilt_outputs(paper),
                      "stamped": [f for f in robustness_outputs(paper) + readings_outputs(paper)
                                  + consistency_outputs(paper) + sensitivity_outputs(paper)
                                  + search_outputs(paper) if f.endswith(".md")],
                      "hash": lambda p=paper: sweep_hash(p, load_paper_config(f"papers/{p}", None))}
              for paper, spec in SWEPT.items()}  # fmt: skip
    sweeps["cross"] = {
        "outputs": study.sweep_outputs(),
        "stamped": [f for f in study.sweep_outputs() if f.endswith(".md")],
        "rebuilt_by_test": study.REBUILT_BY_TEST,
        "rebuilt": study.sweep_outputs(),
        "hash": lambda: study.sweep_hash(
            {p: load_paper_config(f"papers/{p}", None) for p in STUDY_PAPERS},
            load_paper_config("papers/cross", None),
        ),
    }
    return sweeps


def stale_sweeps() -> list[str]:
    """The committed sweeps whose Markdown tables were computed from other inputs than today's."""
    stale = []
    for name, sweep in committed_sweeps().items():
        today = sweep["hash"]()
        for md in sweep["stamped"]:
            path = Path(md)
            committed = committed_hash(path.read_text()) if path.exists() else None
            if committed != today:
                stale.append(name)
                print(f"{md}: computed from inputs {committed or '(no hash)'}, today's are {today}")
                break
    return stale


def main(argv: list[str]) -> int:
    sweeps = committed_sweeps()
    if argv in (["kept"], ["rebuilt"]):
        if argv == ["kept"]:
            files = [f for s in sweeps.values() for f in s["outputs"]]
        else:
            files = [f for s in sweeps.values() if s["rebuilt_by_test"] for f in s["rebuilt"]]
        print("\n".join(files))
        return 0
    if argv != ["check"]:
        print(__doc__)
        return 2
    stale = stale_sweeps()
    if stale:
        each = "; ".join(f"`bash run.sh sweep {p}`" for p in stale)
        print(f"the committed sweeps of {', '.join(stale)} are stale: run {each} "
              f"(or `{REFRESH_COMMAND}` for every sweep)")  # fmt: skip
        return 1
    print(f"committed sweeps up to date: {', '.join(sweeps)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

"""Helpers for the per-paper notebooks: find a paper's results and show its tables and figures."""

from __future__ import annotations

import contextlib
import io
import os
import sys
from pathlib import Path

from IPython.display import Image, Markdown, display


def results_dir(paper: str, needs: str = "data") -> Path:
    """results/<paper> of the checkout the notebook runs in (found from the working directory upwards),
    once the paper's workflow has written ``needs`` there (its saved data, models or runs, which are not
    committed): else a one-line error naming the command that writes them."""
    here = Path.cwd()
    root = next((p for p in [here, *here.parents] if (p / "Snakefile").exists()), None)
    if root is None:
        raise RuntimeError(f"no Snakefile in {here} or above it: run the notebook inside the repository "
                           "checkout (bash run.sh test writes it to results/<paper>/)")  # fmt: skip
    results = root / "results" / paper
    if not (results / needs).exists():
        target = f"{paper.split('_')[0]}_all"
        raise FileNotFoundError(f"results/{paper}/{needs} is missing: run `snakemake {target}` first "
                                f"(or `bash run.sh reproduce {target}`)")  # fmt: skip
    return results


def published(results: Path) -> dict[str, dict]:
    """The paper's published numbers by id (``common.paper_values``): what a notebook's plot marks as
    "paper", never typed into the notebook."""
    from common.paper_values import published_numbers

    return published_numbers(results.parents[1] / "papers" / results.name / "published.yaml")


@contextlib.contextmanager
def solver_output_silenced():
    """While the block runs, what the solvers print is discarded: osqp 1.x prints "Polishing not needed
    ..." on every solve whose solution has no active bound, whatever its ``verbose`` says
    (``common.mpc``'s docstring), which a notebook's loop of MPC steps would show by the hundred. Both the
    Python stream (where osqp writes in a notebook) and the process's file descriptor 1 (where C code
    writes in a terminal) are silenced."""
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        with open(os.devnull, "w") as null, contextlib.redirect_stdout(io.StringIO()):
            os.dup2(null.fileno(), 1)
            yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)


def show_plot(fig) -> None:
    """A figure drawn in the notebook as a PNG, whatever matplotlib's backend (the test command runs Agg)."""
    import matplotlib.pyplot as plt

    png = io.BytesIO()
    fig.savefig(png, format="png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    display(Image(data=png.getvalue()))


def show_table(results: Path, name: str) -> None:
    """A result table's Markdown (``tables/<name>.md``), or a top-level one such as ``comparison``."""
    path = results / "tables" / f"{name}.md"
    display(Markdown((path if path.exists() else results / f"{name}.md").read_text()))


def show_figure(results: Path, stem: str) -> None:
    display(Image(filename=str(results / "figures" / f"{stem}.png")))

"""Helpers for the per-paper notebooks: find a paper's results and show its tables and figures."""

from __future__ import annotations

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


def show_table(results: Path, name: str) -> None:
    """A result table's Markdown (``tables/<name>.md``), or a top-level one such as ``comparison``."""
    path = results / "tables" / f"{name}.md"
    display(Markdown((path if path.exists() else results / f"{name}.md").read_text()))


def show_figure(results: Path, stem: str) -> None:
    display(Image(filename=str(results / "figures" / f"{stem}.png")))

"""Helpers for the per-paper notebooks: find a paper's results and show its tables and figures."""

from __future__ import annotations

from pathlib import Path

from IPython.display import Image, Markdown, display


def results_dir(paper: str) -> Path:
    """results/<paper> of the checkout the notebook runs in (found from the working directory upwards)."""
    root = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "Snakefile").exists())
    return root / "results" / paper


def show_table(results: Path, name: str) -> None:
    """A result table's Markdown (``tables/<name>.md``), or a top-level one such as ``comparison``."""
    path = results / "tables" / f"{name}.md"
    display(Markdown((path if path.exists() else results / f"{name}.md").read_text()))


def show_figure(results: Path, stem: str) -> None:
    display(Image(filename=str(results / "figures" / f"{stem}.png")))

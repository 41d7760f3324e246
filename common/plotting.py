"""One matplotlib style for all papers, and figure saving (PNG + PDF, reproducible bytes)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {
    "figure.figsize": (6.4, 4.0),
    "figure.dpi": 110,
    "savefig.dpi": 150,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "legend.frameon": False,
    "font.size": 9,
    "axes.titlesize": 10,
    "lines.linewidth": 1.4,
    "svg.hashsalt": "replication",
}


def apply_style() -> None:
    plt.rcParams.update(STYLE)


def new_figure(nrows: int = 1, ncols: int = 1, **kw):
    apply_style()
    return plt.subplots(nrows, ncols, constrained_layout=True, **kw)


def save_figure(fig, png_path: str | Path) -> None:
    """Save as PNG and PDF beside it, without time stamps, so reruns give the same bytes."""
    png_path = Path(png_path)
    png_path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png_path, metadata={"Software": None})
    fig.set_layout_engine("none")  # the layout is drawn: keep it for the PDF rather than solve it again
    fig.savefig(png_path.with_suffix(".pdf"), metadata={"CreationDate": None, "Producer": None})
    plt.close(fig)


def draw_figures(functions: dict, pngs: list[str], data, log) -> None:
    """Draw each figure of ``pngs`` (a figure rule's PNG outputs, named ``<figure>.png``) with the function
    of the same name in ``functions`` (a figure script's ``globals()``) from ``data``, saving its PNG and
    PDF, and log progress and time as it goes."""
    import time

    from common.workflow import Progress

    stems = [Path(p).stem for p in pngs]
    missing = sorted(set(stems) - set(functions))
    if missing:
        raise KeyError(f"no function draws figure(s) {missing}")
    progress = Progress(log, "figures", every_s=0.0)
    for i, (stem, png) in enumerate(zip(stems, pngs, strict=True), 1):
        t = time.perf_counter()
        functions[stem](data, png)
        progress(i, len(stems), f"{stem} in {time.perf_counter() - t:.2f} s")

"""Rule pN_sensitivity (a paper whose consistency block sets ``sobol_base_samples``): the seed rows at the
points of its Saltelli design -> sensitivity.csv/.md (per output, the two most-missed check rows and each
claim's margin, and per factor, each declared assumption and the seed, the first-order and total Sobol'
indices with their 95 % bootstrap intervals: ``common.sensitivity``) and a figure of them. The Markdown
table ends with the hash of the sweep's inputs."""

import json
import math
from pathlib import Path

import numpy as np
import yaml

from common import sensitivity
from common.plotting import new_figure, save_figure
from common.robustness import HASH_LINE
from common.tables import write_table
from common.workflow import rule_logger

#: the indices' axis: a share of variance lies in [0, 1]; estimates from few points stray a little beyond
SHOWN = (-0.3, 1.3)


def figure(table: list[dict], out, title: str) -> None:
    """One panel per output: each factor's first-order (filled) and total (open) index with its interval."""
    items = list(dict.fromkeys((r["part"], r["item"]) for r in table))
    cols = min(4, len(items))
    lines = math.ceil(len(items) / cols)
    fig, axes = new_figure(lines, cols, figsize=(3.6 * cols, 0.35 * 12 * lines + 0.6), squeeze=False)
    axes = axes.ravel()
    for ax, (part, item) in zip(axes, items, strict=False):
        rows = [r for r in table if (r["part"], r["item"]) == (part, item)]
        ax.set_title(f"{part}: {item}", fontsize=7)
        if not rows[0]["factor"]:  # no index: say why in the panel
            ax.text(0.5, 0.5, rows[0]["note"], ha="center", va="center", wrap=True, fontsize=7,
                    transform=ax.transAxes)  # fmt: skip
            ax.set_axis_off()
            continue
        y = np.arange(len(rows))
        for offset, kind, style in ((-0.18, "first", {"color": "C0"}),
                                    (0.18, "total", {"color": "white", "edgecolor": "C0"})):  # fmt: skip
            value = np.array([r[kind] for r in rows])
            err = np.array([[r[kind] - r[f"{kind}_low"], r[f"{kind}_high"] - r[kind]] for r in rows]).T
            ax.barh(y + offset, value, height=0.34, xerr=np.maximum(err, 0.0), error_kw={"lw": 0.7},
                    label={"first": "first order", "total": "total"}[kind], **style)  # fmt: skip
        ax.set_yticks(y, [r["factor"] for r in rows], fontsize=6)
        ax.invert_yaxis()
        ax.axvline(0.0, color="0.5", lw=0.6)
        ax.set_xlim(*SHOWN)  # an index is a share: what an estimate or interval puts outside is marked
        beyond = [r["factor"] for r in rows if max(r["total_high"], r["first_high"]) > SHOWN[1]]
        ax.set_xlabel("share of the output's variance" + (f"\n(beyond {SHOWN[1]}: {', '.join(beyond)})"
                                                          if beyond else ""), fontsize=7)  # fmt: skip
    for ax in axes[len(items) :]:
        ax.set_visible(False)
    axes[0].legend(fontsize=6, loc="lower right")
    fig.suptitle(title)
    save_figure(fig, out)


def main(smk):
    log = rule_logger(smk)
    published = yaml.safe_load(Path(smk.input.published).read_text())
    rows = [json.loads(Path(p).read_text()) for p in smk.input.rows]
    seed = published["consistency"]["design_seed"]
    table = sensitivity.index_rows(published, smk.params.points, rows, seed)
    stem = Path(smk.output.table).with_suffix("")
    write_table(table, stem, title=smk.params.title, digits=3)
    md = stem.with_suffix(".md")
    md.write_text(md.read_text() + "\n" + HASH_LINE.format(digest=smk.params.inputs_hash,
                                                          command=smk.params.refresh) + "\n")  # fmt: skip
    figure(table, smk.output.png, smk.params.figure_title)
    log.info("%d design points, %d outputs", len(rows), len({(r["part"], r["item"]) for r in table}))


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

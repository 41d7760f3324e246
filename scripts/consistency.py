"""Rule pN_consistency (a paper whose published.yaml declares a ``consistency:`` block): the consistency
samples' seed rows and the default plant's -> consistency.csv/.md (the samples run and consistent under each
rule, how many meet each calibration row alone, each held-out row and each claim at the default, on all
samples and on the consistent plants, each assumption's prior beside the consistent plants' range, and
where some samples lost a run, each assumption's range on those and on the rest: ``common.consistency``)
and a figure (the consistent plants' marginals against the priors; each held-out row's distribution, the
published value and the default marked). The Markdown table ends with the hash of the sweep's inputs."""

import json
import math
from pathlib import Path

import numpy as np
import yaml

from common import consistency
from common.plotting import new_figure, save_figure
from common.robustness import HASH_LINE, value_at
from common.tables import write_table
from common.workflow import rule_logger


def figure(published: dict, samples: list[dict], rows: list[dict], default: dict, sets: dict, out,
           title: str):  # fmt: skip
    """Top: each assumption's samples, all and consistent (closest rule), over its prior range. Below: each
    held-out row's values on all samples and on the consistent ones, the published value and the default's
    marked."""
    assumptions, spec = published["assumptions"], published["consistency"]
    _, held_out = consistency.split_rows(published["numbers"], spec)
    panels = len(assumptions) + len(held_out)
    cols = 5
    lines = math.ceil(panels / cols)
    fig, axes = new_figure(lines, cols, figsize=(3.2 * cols, 2.5 * lines))
    axes = np.atleast_1d(axes).ravel()
    closest = sets["closest"]
    for ax, a in zip(axes, assumptions, strict=False):
        values = np.array([s["changes"][a["key"]] for s in samples], float)
        bins = np.linspace(*a["range"], 11)
        ax.hist(values, bins=bins, color="0.8", label="all samples (prior)")
        ax.hist(values[closest], bins=bins, color="C0", label="consistent (closest)")
        ax.axvline(a["value"], color="k", lw=1.0, ls="--", label="default")
        ax.set(title=a["id"], xlabel=a["key"].split(".")[-1])
    for ax, n in zip(axes[len(assumptions):], held_out, strict=False):
        values = np.array([value_at(r, n["reproduced"]) for r in rows], float)
        finite = np.isfinite(values)
        beyond = 0
        if finite.any():  # the axis spans the central 90 % and the published value; the rest at its edges
            published_value = float(n["value"])
            lo = min(np.quantile(values[finite], 0.05), published_value)
            hi = max(np.quantile(values[finite], 0.95), published_value)
            hi = hi if hi > lo else lo + 1.0
            beyond = int(np.sum((values[finite] < lo) | (values[finite] > hi)))
            bins = np.linspace(lo, hi, 16)
            ax.hist(np.clip(values[finite], lo, hi), bins=bins, color="0.8", label="all samples")
            chosen = values[closest]
            ax.hist(np.clip(chosen[np.isfinite(chosen)], lo, hi), bins=bins, color="C0",
                    label="consistent (closest)")  # fmt: skip
        ax.axvline(float(n["value"]), color="C3", lw=1.4, label="published")
        ax.axvline(value_at(default, n["reproduced"]), color="k", lw=1.0, ls="--", label="default plant")
        if finite.any():
            ax.set_xlim(lo - 0.02 * (hi - lo), hi + 0.02 * (hi - lo))
        edges = f"; {beyond} beyond the axis, at its edges" if beyond else ""
        ax.set(title=f"held out: {n['id']}", xlabel=f"{n.get('unit', '')}{edges}")
    for ax in axes[panels:]:
        ax.set_visible(False)
    axes[0].legend(fontsize=6)
    if held_out:
        axes[len(assumptions)].legend(fontsize=6)
    fig.suptitle(title)
    save_figure(fig, out)


def main(smk):
    log = rule_logger(smk)
    published = yaml.safe_load(Path(smk.input.published).read_text())
    spec = published["consistency"]
    calibration, held_out = consistency.split_rows(published["numbers"], spec)
    rows = [json.loads(Path(p).read_text()) for p in smk.input.samples]
    samples = smk.params.samples
    default = json.loads(Path(smk.input.default).read_text())
    sets = consistency.consistent_sets(calibration, rows, spec)
    table = (consistency.count_rows(rows, sets)
             + consistency.calibration_rows(calibration, rows, default, sets)
             + consistency.held_out_rows(held_out, rows, default, sets)
             + consistency.claim_rows(published["claims"], rows, default, sets)
             + consistency.assumption_rows(published["assumptions"], samples, sets)
             + consistency.lost_run_rows(published["assumptions"], samples, rows))  # fmt: skip
    stem = Path(smk.output.table).with_suffix("")
    write_table(table, stem, title=smk.params.title)
    md = stem.with_suffix(".md")
    md.write_text(md.read_text() + "\n" + HASH_LINE.format(digest=smk.params.inputs_hash,
                                                          command=smk.params.refresh) + "\n")  # fmt: skip
    figure(published, samples, rows, default, sets, smk.output.png, smk.params.figure_title)
    log.info("%d samples; consistent: %s", len(rows), {k: len(v) for k, v in sets.items()})


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

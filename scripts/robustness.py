"""Rule pN_robustness: the variant rows and the seed sweep's rows -> robustness.csv/.md (every check row the
seed row carries: default, min and max over the assumptions' ends, the seed mean and 95 % interval),
robustness_claims.csv/.md (holds robustly / fragile (flipped by X) / fails robustly) and a tornado chart
of each assumption's effect on the paper's headline numbers (``common.robustness``). Both Markdown tables
end with the hash of the sweep's inputs (``robustness_registry.sweep_hash``)."""

import json
from pathlib import Path

import numpy as np
import yaml

from common.plotting import new_figure, save_figure
from common.robustness import HASH_LINE, claim_rows, number_rows, tornado_effects
from common.tables import write_table
from common.workflow import rule_logger


def tornado(published: dict, headline: list[str], variant_rows: dict, number_table: list, out, title: str):
    """One panel per headline number: each assumption's low and high end minus the default, largest first."""
    by_id = {n["id"]: n for n in published["numbers"]}
    defaults = {r["row"]: r["default"] for r in number_table}
    height = 0.35 * len(published["assumptions"]) + 1.6
    fig, axes = new_figure(1, len(headline), figsize=(4.2 * len(headline), height))
    for ax, nid in zip(np.atleast_1d(axes), headline, strict=True):
        effects = tornado_effects(by_id[nid], published["assumptions"], variant_rows, defaults[nid])
        effects.sort(key=lambda e: max(abs(e[1]), abs(e[2])))
        y = np.arange(len(effects))
        ax.barh(y, [e[1] for e in effects], color="C0", label="low end")
        ax.barh(y, [e[2] for e in effects], color="C3", alpha=0.7, label="high end")
        ax.axvline(0.0, color="k", lw=0.8)
        ax.set_yticks(y, [e[0] for e in effects], fontsize=7)
        ax.set(xlabel=f"change from the default {defaults[nid]:.4g} [{by_id[nid]['unit']}]", title=nid)
        ax.legend(fontsize=7)
    fig.suptitle(title)
    save_figure(fig, out)


def main(smk):
    log = rule_logger(smk)
    published = yaml.safe_load(Path(smk.input.published).read_text())
    rows = [json.loads(Path(p).read_text()) for p in smk.input.variants]
    variant_rows = {r["variant"]: r for r in rows}
    seed_rows = [json.loads(Path(p).read_text()) for p in smk.input.seeds]
    default = next(r for r in seed_rows if r["seed"] == smk.params.seed)
    numbers = number_rows(published["numbers"], default, variant_rows, seed_rows)
    claims = claim_rows(published["claims"], default, variant_rows, seed_rows)
    for c in claims:
        log.info("%s: %s", c["row"], c["robustness"])
    write_table(numbers, Path(smk.output.numbers).with_suffix(""), title=smk.params.titles["numbers"])
    write_table(claims, Path(smk.output.claims).with_suffix(""), title=smk.params.titles["claims"])
    stamp = HASH_LINE.format(digest=smk.params.inputs_hash, command=smk.params.refresh)
    for md in (smk.output.numbers_md, smk.output.claims_md):  # the staleness check reads it back
        Path(md).write_text(Path(md).read_text() + "\n" + stamp + "\n")
    tornado(
        published, smk.params.headline, variant_rows, numbers, smk.output.png, smk.params.titles["figure"]
    )


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

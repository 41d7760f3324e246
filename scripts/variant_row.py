"""Rules pN_variant_row and pN_reading_row (every paper with a robustness sweep): the paper's seed row at
the config's seed under one overlay of dotted config keys, saved as JSON: an assumption at one end of its
range (``common.robustness.variants``) or one declared reading (``common.readings.reading_variants``)."""

import json
from importlib import import_module

from common.overlays import apply_changes
from common.workflow import rule_logger, stage


def main(smk):
    log = rule_logger(smk)
    v = smk.params.variant
    seed_row = import_module(smk.params.module).seed_row
    cfg = apply_changes(smk.params.cfg, v["changes"])
    overlay = ", ".join(f"{k} = {value}" for k, value in v["changes"].items())
    with stage(log, f"{smk.wildcards.variant}: {overlay}, seed {smk.params.seed}"):
        row = seed_row(cfg, smk.params.seed)
    with open(smk.output.row, "w") as f:
        json.dump({**row, "variant": smk.wildcards.variant, **v}, f, indent=1)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

"""Rule pN_rows_<k> (every paper with a sweep): a chunk of the paper's sweep rows in one interpreter, each
the paper's seed row at one seed under one overlay of dotted config keys, saved as JSON where the sweep's
tables read it: a seed row (no overlay), an assumption at one end of its range
(``common.robustness.variants``), a declared reading (``common.readings.reading_variants``) at the config
seed or at a sweep seed. Each row's JSON holds the seed row, and for an overlay row its name and overlay.

A chunk, not a job per row: the libraries a row imports (torch alone about 3 s) would otherwise be loaded
once per row, which is most of a p1 or p3 row's time. Rows run in the chunk's order and share nothing but
the imported modules: each starts from the same config and draws from its own named streams, so a row's
numbers are the same in any chunk (the sweep's tables are diffed against the committed ones by the test
command)."""

import copy
import json
from importlib import import_module

from common.overlays import apply_changes
from common.workflow import rule_logger, stage


def main(smk):
    log = rule_logger(smk)
    seed_row = import_module(smk.params.module).seed_row
    rows = smk.params.rows
    for i, (spec, out) in enumerate(zip(rows, smk.output, strict=True)):
        cfg = apply_changes(copy.deepcopy(smk.params.cfg), spec["changes"])  # no row sees another's
        overlay = ", ".join(f"{k} = {v}" for k, v in spec["changes"].items()) or "no overlay"
        with stage(log, f"row {i + 1}/{len(rows)}, {spec['label']}: {overlay}, seed {spec['seed']}"):
            row = seed_row(cfg, spec["seed"])
        with open(out, "w") as f:
            json.dump({**row, **spec["extra"]}, f, indent=1)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

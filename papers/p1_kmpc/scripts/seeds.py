"""Rule p1_seeds: the per-seed rows of Table II's slack row (rule p1_seed_row) as one table, and how
many seeds each ordering holds at (is the ordering robust?)."""

import json
from pathlib import Path

from common.tables import write_table
from common.workflow import rule_logger
from papers.p1_kmpc import experiments as ex
from papers.p1_kmpc.registry import TABLES


def main(smk):
    log = rule_logger(smk)
    rows = [json.loads(Path(p).read_text()) for p in smk.input.rows]
    write_table(rows, Path(smk.output.table).with_suffix(""), title=TABLES["seed_sweep"].title)
    summary = ex.seed_summary(rows)
    for s in summary:
        log.info("%s: default seed %d, %d of %d other seeds", s["row"], s["default_seed_holding"],
                 s["other_seeds_holding"], s["other_seeds"])  # fmt: skip
    write_table(
        summary, Path(smk.output.summary).with_suffix(""), title=TABLES["seed_sweep_summary"].title
    )


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

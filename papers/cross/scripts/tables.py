"""Rule cross_tables: the method-by-plant table at each plant's config seed (``papers.cross.study``); the
seed sweep's and the variants' tables are rule cross_seed_tables'."""

from pathlib import Path

import yaml

from common.tables import write_table
from common.workflow import rule_logger
from papers.cross import study
from papers.cross.registry import TABLES


def main(smk):
    log = rule_logger(smk)
    cells = study.read_cells(smk.input.cells)
    published = {
        paper: yaml.safe_load(Path(f).read_text())
        for paper, f in zip(smk.params.papers, smk.input.published, strict=True)
    }
    rows = study.metric_rows(cells, published, smk.params.config_seeds)
    write_table(rows, Path(smk.output.table).with_suffix(""), title=TABLES["method_by_plant"])
    log.info("%d cells at their config seeds, %d rows", len(cells), len(rows))


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

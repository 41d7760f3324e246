"""Rule cross_tables: the method-by-plant table and the study's claims (``papers.cross.study``)."""

import json
from pathlib import Path

import yaml

from common.tables import write_table
from common.workflow import rule_logger
from papers.cross import study
from papers.cross.registry import TABLES


def main(smk):
    log = rule_logger(smk)
    cells = {}
    for path in smk.input.cells:
        data = study.read_cell(json.loads(Path(path).read_text()))
        cells[study.cell_name(data["method"], data["plant"])] = data
    published = {
        paper: yaml.safe_load(Path(f).read_text())
        for paper, f in zip(smk.params.papers, smk.input.published, strict=True)
    }
    claims = yaml.safe_load(Path(smk.input.claims).read_text())["claims"]
    config_seeds = smk.params.config_seeds
    rows = study.metric_rows(cells, published, config_seeds)
    write_table(rows, Path(smk.output.table).with_suffix(""), title=TABLES["method_by_plant"])
    judged = study.claim_rows(cells, claims, config_seeds, smk.params.seeds)
    write_table(judged, Path(smk.output.claims).with_suffix(""), title=TABLES["claims"])
    for c in judged:
        log.info("%s: holds %s, over seeds %s", c["id"], c["holds"], c["over_seeds"])
    variants = {}
    for name, path in zip(smk.params.variant_cells, smk.input.variant_cells, strict=True):
        variant, cell = name.split("/")
        data = json.loads(Path(path).read_text())
        variants.setdefault(variant, {})[cell] = study.read_cell(data, like=cells[cell])
    rows = study.variant_rows(cells, variants, claims, config_seeds)
    write_table(rows, Path(smk.output.variants).with_suffix(""), title=TABLES["variants"])


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

"""Rule cross_seed_tables: the study's sweep (``papers.cross.sweep``): every cell's metrics per seed, their
mean and 95 % t interval, the claims over the seeds (with Holm's adjustment), each declared variant's cells
and claims beside the default at the config seeds, and each family's methods over its plants and seeds
(interquartile mean of the normalised staircase error, probability of improvement:
``papers.cross.family_scores``; the runs that command nothing: ``papers.cross.idle_runs``); each Markdown
table ends with the hash of the sweep's inputs, which the staleness check reads back."""

import json
from pathlib import Path

import yaml

from common.robustness import HASH_LINE
from common.tables import write_table
from common.workflow import rule_logger
from papers.cross import family_scores, idle_runs, structure, study
from papers.cross.registry import TABLES
from papers.cross.sweep import SEED_TABLE_TITLES


def main(smk):
    log = rule_logger(smk)
    cells = study.read_cells(smk.input.cells)
    claims = yaml.safe_load(Path(smk.input.claims).read_text())["claims"]
    config_seeds = smk.params.config_seeds
    variants = {}
    for name, path in zip(smk.params.variant_cells, smk.input.variant_cells, strict=True):
        variant, cell = name.split("/")
        variants.setdefault(variant, {})[cell] = study.read_cell(json.loads(Path(path).read_text()),
                                                                 like=cells[cell])  # fmt: skip
    tables = {
        "seed_sweep": study.seed_rows(cells),
        "seed_summary": study.summary_rows(cells),
        "claims": study.claim_rows(cells, claims, config_seeds, smk.params.seeds),
        "variants": study.variant_rows(cells, variants, claims, config_seeds),
        "family_scores": idle_runs.with_idle_runs(
            family_scores.score_rows(cells, smk.params.seeds, smk.params.statistics),
            idle_runs.idle_counts(cells, smk.params.seeds, smk.params.statistics["commands_nothing"])),
        "improvement": family_scores.improvement_rows(cells, smk.params.seeds, smk.params.statistics),
        "structure": structure.structure_rows(cells, smk.params.seeds),
    }
    stamp = HASH_LINE.format(digest=smk.params.inputs_hash, command=smk.params.refresh)
    for name, rows in tables.items():
        stem = Path(smk.output[name]).with_suffix("")
        write_table(rows, stem, title={**TABLES, **SEED_TABLE_TITLES}[name])
        md = stem.with_suffix(".md")
        md.write_text(md.read_text() + "\n" + stamp + "\n")
    for c in tables["claims"]:
        log.info("%s: holds %s, over seeds %s, after Holm %s", c["id"], c["holds"], c["over_seeds"],
                 c["over_seeds_holm"])


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

"""Rule pN_readings: the default seed row, the reading rows and the assumption variants' rows -> the
readings matrix results/<paper>/readings.csv/.md (``common.readings.matrix``: every claim and check row
under every declared reading, whether any reading or variant changes its verdict, and the counts of
reproduced rows and holding claims per reading), and the sweep's long table results/<paper>/sweep_cells.csv
(``common.readings.sweep_cells``: every number and claim of every seed, variant and reading row, one line
each). A committed sweep's Markdown ends with its inputs' hash."""

import json
from pathlib import Path

import yaml

from common.readings import matrix, over_seeds_rows, sweep_cells
from common.robustness import HASH_LINE
from common.tables import markdown_table, write_table
from common.workflow import rule_logger


def main(smk):
    log = rule_logger(smk)
    published = yaml.safe_load(Path(smk.input.published).read_text())
    load = [json.loads(Path(p).read_text()) for p in (*smk.input.readings, *smk.input.variants)]
    readings = {r["variant"]: r for r in load if "reading" in r}
    variants = {r["variant"]: r for r in load if "reading" not in r}
    default = next(r for r in map(json.loads, map(Path.read_text, map(Path, smk.input.seeds)))
                   if r["seed"] == smk.params.seed)  # fmt: skip
    rows = matrix(published, default, readings, variants)
    for r in rows[-2:]:
        log.info("%s: %s", r["row"], {k: v for k, v in r.items() if k not in ("row", "discriminates")})
    write_table(rows, Path(smk.output.table).with_suffix(""), title=smk.params.title)
    legend = markdown_table(
        ["reading", "changes", "section", "rests on"],
        [
            [r["id"], ", ".join(f"{k} = {v}" for k, v in r["changes"].items()), r["section"], r["quote"]]
            for r in published["readings"]
        ],  # fmt: skip
        title="The readings (published.yaml, `readings:`); default: the config as it is",
    )
    seed_rows = [json.loads(Path(p).read_text()) for p in smk.input.seeds]
    seeds = {f"seed_{r['seed']}": r for r in seed_rows}
    at_seeds = {}
    for path in smk.input.seed_readings:
        row = json.loads(Path(path).read_text())
        at_seeds.setdefault(row["variant"], []).append(row)
    over = over_seeds_rows(published, seed_rows, at_seeds)
    if over:
        write_table(over, Path(smk.output.over_seeds).with_suffix(""), title=smk.params.over_seeds_title)
    else:  # no reading runs over the seeds: an empty table that says so
        Path(smk.output.over_seeds).write_text("row,reading,claim\n")
        none = "No reading of this paper is marked `over_seeds` in published.yaml."
        Path(smk.output.over_seeds_md).write_text(f"**{smk.params.over_seeds_title}**\n\n{none}\n")
    cells = sweep_cells(published, seeds | variants | readings
                        | {f"{r['variant']}@seed_{r['seed']}": r for rows in at_seeds.values() for r in rows})
    write_table(cells, Path(smk.output.cells).with_suffix(""), title=smk.params.cells_title, digits=6,
                markdown=False)
    stamp = HASH_LINE.format(digest=smk.params.inputs_hash, command=smk.params.refresh)
    md = Path(smk.output.table_md)
    md.write_text(md.read_text() + "\n" + legend + "\n" + stamp + "\n")
    md = Path(smk.output.over_seeds_md)
    md.write_text(md.read_text() + "\n" + stamp + "\n")


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

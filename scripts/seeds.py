"""Rule pN_seeds (every paper with a seed sweep): the seed rows -> the sweep table (one row per seed, each
claim of published.yaml judged at that seed, the runs that gave no numbers) and its summary
(``common.seeds``: every number's mean, t interval, median and order-statistic interval; each claim's
hold count with its exact interval and the seeds without numbers, its margin's median and interval and
the verdict). Titles come from the rule."""

import json
from pathlib import Path

import yaml

from common.seeds import judged_rows, summary
from common.tables import write_table
from common.workflow import rule_logger


def main(smk):
    log = rule_logger(smk)
    claims = yaml.safe_load(Path(smk.input.published).read_text())["claims"]
    rows = [json.loads(Path(p).read_text()) for p in smk.input.rows]
    table = Path(smk.output.table).with_suffix("")
    write_table(judged_rows(rows, claims), table, title=smk.params.titles["table"])
    summary_rows = summary(rows, claims)
    for s in summary_rows:
        if s["quantity"].startswith(("claim ", "margin ")):
            log.info("%s: %s", s["quantity"], s["verdict"])
    write_table(summary_rows, Path(smk.output.summary).with_suffix(""), title=smk.params.titles["summary"])


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

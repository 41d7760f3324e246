"""Rule pN_compare (every paper): published.yaml vs the paper's result tables -> comparison + claims."""

from pathlib import Path

from common.compare import summary, write_comparison
from common.tables import read_table
from common.workflow import rule_logger


def main(smk):
    log = rule_logger(smk)
    results_dir = Path(smk.output.comparison).parent
    write_comparison(smk.input.published, results_dir, Path(smk.output.comparison).with_suffix(""))
    log.info("verdicts: %s", summary(read_table(smk.output.comparison)))


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

"""Rule report: results/REPORT.md from every paper's comparison."""

from common.report import write_report
from common.workflow import rule_logger


def main(smk):
    log = rule_logger(smk)
    write_report(smk.params.papers, smk.output.report, smk.params.cross)
    log.info("wrote %s", smk.output.report)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

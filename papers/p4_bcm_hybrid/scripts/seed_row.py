"""Rule p4_seed_row: Table 1, Table 2 and every path run at one seed (the ``seed`` wildcard), every
claim's inputs with them (``papers.p4_bcm_hybrid.sweep.seed_row``)."""

from common.workflow import write_seed_row
from papers.p4_bcm_hybrid.sweep import seed_row

if "snakemake" in globals():
    write_seed_row(snakemake, seed_row, "factorial data, Table 1's trainings, the networks, ten path runs")  # noqa: F821

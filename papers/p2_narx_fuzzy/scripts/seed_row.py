"""Rule p2_seed_row: one seed of the sweep (records, NARX, Ku and Tu, the fuzzy loops near and far)."""

from common.workflow import write_seed_row
from papers.p2_narx_fuzzy.experiments import seed_row

if "snakemake" in globals():
    write_seed_row(snakemake, seed_row, "records, NARX, Ku, fuzzy loops near and far")  # noqa: F821

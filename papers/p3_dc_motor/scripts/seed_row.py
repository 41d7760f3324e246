"""Rule p3_seed_row: one seed of the sweep (both step runs, the four predictors, open loop, MPC runs)."""

from common.workflow import write_seed_row
from papers.p3_dc_motor.experiments import seed_row

if "snakemake" in globals():
    write_seed_row(snakemake, seed_row, "step runs, predictors, open loop, MPC runs")  # noqa: F821

"""Rule p1_seed_row: Table II and Fig. 11 at one seed (the ``seed`` wildcard), every claim's inputs with
them (``papers.p1_kmpc.sweep.seed_row``)."""

from common.workflow import write_seed_row
from papers.p1_kmpc.sweep import seed_row

if "snakemake" in globals():
    write_seed_row(snakemake, seed_row, "identify, run the cosine, the tight validation and the targets")  # noqa: F821

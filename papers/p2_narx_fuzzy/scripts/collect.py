"""Rule p2_collect: a multi-sine record on the simulated arm (eq. 1; Figs. 4, 5)."""

import numpy as np

from common.workflow import rule_logger, stage
from papers.p2_narx_fuzzy.experiments import collect


def main(smk):
    log = rule_logger(smk)
    record = smk.wildcards.record
    with stage(log, f"{record} record, {smk.params.cfg['excitation']['samples']} samples"):
        data = collect(smk.params.cfg, record)
    np.savez(smk.output.data, **data)
    lo, hi = data["x"].min(axis=0), data["x"].max(axis=0)
    log.info(
        "tip range x %.0f..%.0f, y %.0f..%.0f, z %.0f..%.0f mm", lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]
    )


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

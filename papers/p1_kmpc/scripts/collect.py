"""Rule p1_collect: the eq. (29) identification sweep, nine times, in one wire state (Fig. 7)."""

import numpy as np

from common.workflow import rule_logger, stage
from papers.p1_kmpc.experiments import collect_sweep


def main(smk):
    log = rule_logger(smk)
    state = smk.wildcards.state
    with stage(log, f"sweep x{smk.params.cfg['identification']['repetitions']}, {state} wires"):
        sweep = collect_sweep(smk.params.cfg, state)
    np.savez(smk.output.data, **sweep)
    width = np.abs(sweep["true"][:, :41][:, ::-1] - sweep["true"][:, 40:]).max()
    log.info("largest up/down difference of the true angle over the loop: %.4f rad", width)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

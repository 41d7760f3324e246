"""Rule p4_table1_training: Table 1's trainings of one network with one algorithm (the ``network`` and
``algorithm`` wildcards) at every hidden size, each logged as it finishes."""

import json
import time

import numpy as np

from common.workflow import rule_logger
from papers.p4_bcm_hybrid import experiments as ex


def main(smk):
    log = rule_logger(smk)
    name, algo = smk.wildcards.network, smk.wildcards.algorithm
    train, val = dict(np.load(smk.input.factorial)), dict(np.load(smk.input.validation))
    t0 = time.perf_counter()

    def progress(done, total, row):
        log.info("%s %s [%d/%d] %d hidden: validation MSE %.3g, %.2f s (%.1f s elapsed)", name, algo, done,
                 total, row["hidden"], row["val_mse"], row["time_s"], time.perf_counter() - t0)  # fmt: skip

    rows = ex.table1_trainings(smk.params.cfg, train, val, name, algo, progress)
    with open(smk.output.rows, "w") as f:
        json.dump(rows, f, indent=1)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

"""Rule p1_analysis: what Figs. 8, 9 and the Fig. 10 supplement draw and their tables read, computed
once from the identified models: the one-step prediction (Fig. 8), the MPC verification on the model
(Fig. 9) and each method's command against the slack loop (``inverse_maps``)."""

import numpy as np

from common.koopman import KoopmanPredictor
from common.nn import FittedNet
from common.workflow import rule_logger, stage
from papers.p1_kmpc import experiments as ex


def main(smk):
    log = rule_logger(smk)
    cfg = smk.params.cfg
    model = KoopmanPredictor.load(smk.input.kmpc)
    with stage(log, "one-step prediction, MPC verification, inverse maps"):
        one = ex.one_step_prediction(model, dict(np.load(smk.input.data)))
        ver = ex.verify_mpc(model, cfg)
        maps = ex.inverse_maps(cfg, model, FittedNet.load(smk.input.nn))
    np.savez(
        smk.output.analysis,
        **{f"one_step_{k}": v for k, v in one.items()},
        **{f"verification_{k}": v for k, v in ver.items()},
        **{f"inverse_{k}": v for k, v in maps.items()},
    )


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

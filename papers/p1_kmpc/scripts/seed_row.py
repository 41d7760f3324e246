"""Rule p1_seed_row: Table II's slack row at one seed (the ``seed`` wildcard), with two diagnostics: how
much K-MPC's command moves with the measured angle, and the plain receding-horizon KMPC (first input of
one solve per command) that does use the measurement."""

import json

from common.workflow import rule_logger, stage
from papers.p1_kmpc import experiments as ex


def main(smk):
    log = rule_logger(smk)
    cfg = {**smk.params.cfg, "seed": int(smk.wildcards.seed)}
    with stage(log, f"seed {cfg['seed']}: identify and run the slack cosine"):
        row = ex.seed_row(cfg)
    log.info("mean |error|: %s", {k: v for k, v in row.items() if k.endswith("_rad")})
    with open(smk.output.row, "w") as f:
        json.dump(row, f, indent=1)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

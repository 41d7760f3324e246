"""Rule p4_ablation: one ablation table (the ``ablation`` wildcard; ``papers.p4_bcm_hybrid.ablations``);
the MLP budget's is rule p4_ablation_mlp_budget's (``scripts/mlp_budget.py``)."""

import json
from pathlib import Path

import numpy as np

from common.tables import number, read_table, write_table
from common.workflow import rule_logger, stage
from papers.p4_bcm_hybrid import ablations, training
from papers.p4_bcm_hybrid.registry import ABLATIONS, TABLES


def rows_for(smk, name: str, cfg: dict, nets: dict) -> list[dict]:
    main = {Path(f).stem: dict(np.load(f)) for f in smk.input.main_runs}  # the method's own rows
    if name == "training_poses":
        sizes = json.loads(Path(smk.input.sizes).read_text())
        return ablations.training_poses(cfg, nets, dict(np.load(smk.input.factorial)), sizes, main)
    if name == "posture":
        return ablations.posture(cfg, nets, dict(np.load(smk.input.factorial)), main)
    if name == "gains":
        return ablations.gains(cfg, nets, main)
    if name == "base_motion":
        return ablations.base_motion(cfg, main)
    paths = {
        r["row"]: {k: number(v) for k, v in r.items() if k not in ("row", "path", "part", "loop")}
        for r in read_table(smk.input.path_errors)
    }
    return ablations.error_measures(
        cfg, nets, dict(np.load(smk.input.validation)), dict(np.load(smk.input.run)), paths
    )


def main(smk):
    log = rule_logger(smk)
    name = smk.wildcards.ablation
    nets = training.load_networks(Path(smk.input.models[0]).parent)
    with stage(log, f"ablation {name}"):
        rows = rows_for(smk, name, smk.params.cfg, nets)
    for r in rows:
        log.info("%s", r)
    write_table(rows, Path(smk.output.table).with_suffix(""), title=TABLES[ABLATIONS[name]])


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

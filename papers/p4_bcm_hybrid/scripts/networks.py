"""Rule p4_networks: Table 1 (SL vs MLP over hidden sizes, 96 trainings), the final networks at the best
sizes, and Table 2's FK / IK accuracy of this project."""

import json
from pathlib import Path

import numpy as np

from common.tables import write_table
from common.workflow import rule_logger, stage
from papers.p4_bcm_hybrid import experiments as ex


def main(smk):
    log = rule_logger(smk)
    cfg = smk.params.cfg
    train, val = dict(np.load(smk.input.factorial)), dict(np.load(smk.input.validation))
    with stage(log, "Table 1: 3 networks x 16 sizes x 2 algorithms"):
        rows = ex.table1(cfg, train, val)
    write_table(
        rows, Path(smk.output.all_runs).with_suffix(""), title="Table 1, every training (normalised MSE)"
    )
    best = ex.best_sizes(rows)
    summary = []
    for name in ex.NETWORKS:
        for algo in ("SL", "MLP"):
            b = best[(name, algo)]
            summary.append(
                {
                    "row": f"{name}_{algo}",
                    "network": name,
                    "algorithm": algo,
                    "hidden": b["hidden"],
                    "train_mse_1e5": 1e5 * b["train_mse"],
                    "val_mse_1e5": 1e5 * b["val_mse"],
                    "time_s": b["time_s"],
                }
            )
    write_table(
        summary, Path(smk.output.table1).with_suffix(""), title="Table 1: best size per network and algorithm"
    )
    with stage(log, "final networks"):
        nets = ex.fit_models(cfg, train, val, {n: best[(n, "SL")]["hidden"] for n in ex.NETWORKS})
    models = Path(smk.output.models)
    models.mkdir(parents=True, exist_ok=True)
    for name in ex.NETWORKS:
        (models / f"{name}.json").write_text(json.dumps(nets[name].to_dict()))
    nets["pressure"].save(models / "pressure.json")
    nets["forward"].save(models / "forward.json")
    acc = ex.accuracy(cfg, nets, val)
    log.info("FK %.2f mm, IK %.2f mm", acc["fk_mm"], acc["ik_mm"])
    write_table(
        [
            {
                "row": "present_project",
                "robot": "simulated PBHA",
                "model": "hybrid: PCC + SL-NN",
                "fk_mm": acc["fk_mm"],
                "ik_mm": acc["ik_mm"],
            }
        ],
        Path(smk.output.table2).with_suffix(""),
        title="Table 2: this project's FK and IK accuracy (mean)",
    )


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

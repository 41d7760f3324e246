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
    best = ex.best_sizes(rows)
    times = [{k: r[k] for k in ("network", "algorithm", "hidden", "time_s")} for r in rows]
    write_table(
        times, Path(smk.output.times).with_suffix(""), title="Table 1: training times on this machine"
    )
    # times vary from run to run: they stay out of the committed tables
    mse = [{k: v for k, v in r.items() if k != "time_s"} for r in rows]
    write_table(
        mse, Path(smk.output.all_runs).with_suffix(""), title="Table 1, every training (normalised MSE)"
    )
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
    cited = [
        {
            "row": c["work"],
            "source": "p4 Table 2 (transcribed)",
            "robot": c["robot"],
            "model": c["model"],
            "fk_mm": c["fk_mm"],
            "ik_mm": c["ik_mm"],
        }
        for c in smk.params.table2_cited
    ]
    ours = {
        "row": "present_project",
        "source": "this workflow",
        "robot": "simulated PBHA",
        "model": "hybrid: PCC + SL-NN",
        "fk_mm": acc["fk_mm"],
        "ik_mm": acc["ik_mm"],
    }
    write_table(
        cited + [ours],
        Path(smk.output.table2).with_suffix(""),
        title="Table 2: FK and IK accuracy (mean, mm): the paper's rows beside this project's",
    )


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

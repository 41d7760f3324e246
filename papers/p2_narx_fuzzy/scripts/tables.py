"""Rule p2_tables: the response of every closed loop (Figs. 13, 14) as numbers, the ultimate gain per axis
behind ZTI's gain ranges, the two targets against the training record, the far loop to targets part of
the way there, and the network ablation beside
the paper's network."""

import json
from pathlib import Path

import numpy as np

from common.nn import FittedNet
from common.simulate import Trajectory
from common.tables import read_table, write_table
from common.workflow import rule_logger
from papers.p2_narx_fuzzy.experiments import (
    far_approach_rows,
    goals_on_limits,
    response_metrics,
    target_rows,
    ultimate_gain_rows,
)
from papers.p2_narx_fuzzy.registry import RUNS, TABLES


def main(smk):
    log = rule_logger(smk)
    cfg = smk.params.cfg
    band = cfg["control"]["settle_band_mm"]
    rows = []
    for path in smk.input.runs:
        plant, target, gains = RUNS[Path(path).stem]
        traj = Trajectory.load(path)
        m = response_metrics(traj, band) | goals_on_limits(cfg, traj)
        settled = bool(m["settling_iterations"] <= 200)
        rows.append({"row": f"{plant}_{target}_{gains}", "plant": plant, "target": target, "gains": gains,
                     **m, "settled_within_200": settled})  # fmt: skip
        log.info("%s", rows[-1])
    write_table(rows, Path(smk.output.table).with_suffix(""), title=TABLES["control_response"])
    gains = ultimate_gain_rows(cfg, FittedNet.load(smk.input.model))
    for g in gains:
        log.info("%s: Ku %.4g, Tu %.3g s (%.2f samples)", g["row"], g["Ku"], g["Tu_s"], g["Tu_samples"])
    write_table(gains, Path(smk.output.gains).with_suffix(""), title=TABLES["ultimate_gain"])
    targets = target_rows(cfg, dict(np.load(smk.input.training)))
    write_table(targets, Path(smk.output.targets).with_suffix(""), title=TABLES["targets"])
    model = FittedNet.load(smk.input.model)
    far = far_approach_rows(cfg, model, dict(np.load(smk.input.training)))
    write_table(far, Path(smk.output.far_approach).with_suffix(""), title=TABLES["far_approach"])
    fit = {r["row"]: r for r in read_table(smk.input.fit)}
    paper = {
        "variant": "paper",
        "network": cfg["narx"]["network"],
        "division": cfg["narx"]["division"],
        "epochs": model.record.epochs,
        "stop": model.record.stop_reason,
        **{f"free_run_rmse_{a}_mm": float(fit[f"test_free_run_{a}"]["rmse_mm"]) for a in "xyz"},
    }
    ablation = [paper, *(json.loads(Path(p).read_text()) for p in smk.input.ablations)]
    write_table(ablation, Path(smk.output.ablation).with_suffix(""), title=TABLES["ablation_narx"])


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

"""Rule p3_spread: how much of the open-loop error is the bench's run-to-run spread. Identification and
validation runs are collected, the four models fitted and compared, at no spread, at the configured
spread and at the top of both spreads' ranges (published.yaml), for the config's seed and a few more."""

import copy
from pathlib import Path

from common.metrics import rmse
from common.tables import write_table
from common.workflow import rule_logger, stage
from papers.p3_dc_motor.experiments import fit_and_validate
from papers.p3_dc_motor.registry import TABLES


def open_loop_rmse(cfg: dict) -> dict:
    """Collect both step runs under ``cfg``, fit the four models, and score them on the validation run."""
    _, validation, fitted = fit_and_validate(cfg)
    measured = validation.y[:, 0]
    return {f"{name}_rmse_rpm": rmse(prediction, measured) for name, (_, prediction) in fitted.items()}


def main(smk):
    log = rule_logger(smk)
    cfg, study = smk.params.cfg, smk.params.cfg["validation"]["spread_study"]
    rows = []
    for setting, (supply_sd, friction_sd) in study["settings"].items():
        for seed in [cfg["seed"], *study["seeds"]]:
            c = copy.deepcopy(cfg)
            c["seed"] = seed
            c["plant"]["supply_voltage_sd_v"], c["plant"]["friction_sd"] = supply_sd, friction_sd
            with stage(log, f"{setting}, seed {seed}"):
                rows.append({"setting": f"{setting}, seed {seed}", "supply_voltage_sd_v": supply_sd,
                             "friction_sd": friction_sd, **open_loop_rmse(c)})  # fmt: skip
    write_table(rows, Path(smk.output.table).with_suffix(""), title=TABLES["ablation_open_loop_spread"])


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

"""Rule p3_table2: rise time, settling time, overshoot and RMSE of the four MPC runs (Table II)."""

from pathlib import Path

from common.simulate import Trajectory
from common.tables import write_table
from common.workflow import rule_logger
from papers.p3_dc_motor.experiments import closed_loop_metrics
from papers.p3_dc_motor.registry import PREDICTORS, TABLES


def main(smk):
    log = rule_logger(smk)
    rows = []
    for name, path in zip(PREDICTORS, smk.input.runs, strict=True):
        rows.append(
            {"predictor": name, **closed_loop_metrics(Trajectory.load(path), smk.params.cfg["stepinfo"])}
        )
        log.info("%s: %s", name, rows[-1])
    write_table(
        rows, Path(smk.output.table).with_suffix(""), title=TABLES["table2_closed_loop"]
    )


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

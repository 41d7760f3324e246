"""Rule p3_open_loop: every model driven by the step input of Fig. 7 beside the motor (Figs. 8, 9)."""

from pathlib import Path

import numpy as np

from common.recording import log_series, open_recording, send_blueprint
from common.simulate import Trajectory
from common.tables import write_table
from common.workflow import rule_logger
from papers.p3_dc_motor.experiments import open_loop_errors
from papers.p3_dc_motor.predictors import load_predictor
from papers.p3_dc_motor.registry import PREDICTORS, TABLES


def main(smk):
    log = rule_logger(smk)
    vcfg = smk.params.cfg["validation"]
    data = Trajectory.load(smk.input.data)
    t, y, u = data.t, data.y[:, 0], data.u[:-1, 0]
    predictions, rows = {}, []
    for name, path in zip(PREDICTORS, smk.input.models, strict=True):
        *_, simulate = load_predictor(path)
        predictions[name] = simulate(y[0], u)
        rows.append({"predictor": name, **open_loop_errors(t, y, predictions[name], **vcfg)})
        log.info("%s: open-loop RMSE %.3f RPM", name, rows[-1]["rmse_rpm"])
    np.savez(smk.output.run, t=t, y=y, u=u, **predictions)
    write_table(rows, Path(smk.output.table).with_suffix(""), title=TABLES["open_loop_rmse"])
    rec = open_recording(smk.output.rrd, "p3_dc_motor")
    log_series(rec, "/open_loop/motor/speed_rpm", t, y, "motor (measured)")
    for name, pred in predictions.items():
        log_series(rec, f"/open_loop/{name}/speed_rpm", t, pred, name)
        log_series(rec, f"/open_loop/{name}/error_rpm", t, y - pred, f"{name} error")
    send_blueprint(
        rec,
        {
            "Fig. 8: predicted vs true speed [RPM]": [
                f"/open_loop/{n}/speed_rpm" for n in ("motor", *PREDICTORS)
            ],
            "Fig. 9: prediction error [RPM]": [f"/open_loop/{n}/error_rpm" for n in PREDICTORS],
        },
    )
    rec.flush()


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

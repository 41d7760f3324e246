"""Rule p3_open_loop: every model driven by the input of the motor's validation run, beside the motor
(Sec. III-C, IV: "the same input voltage is applied to all the models along with the DC motor";
Figs. 8, 9), the same errors on the identification record itself (no run-to-run difference), and the
ablation of which record the comparison is read on."""

from pathlib import Path

import numpy as np

from common.metrics import rmse
from common.recording import log_series, open_recording, role_color, send_blueprint
from common.simulate import Trajectory
from common.tables import write_table
from common.workflow import rule_logger
from papers.p3_dc_motor.experiments import open_loop_errors, record_errors, transient_end
from papers.p3_dc_motor.predictors import load_predictor
from papers.p3_dc_motor.registry import PREDICTORS, TABLES


def ablation_rows(name, simulate, identification: Trajectory, validation: Trajectory) -> list[dict]:
    """The open-loop RMSE of one model under each reading of "the true velocity" and its alignment."""
    rows = []
    for reading, record in (("validation run (paper's reading)", validation),
                            ("identification record", identification)):  # fmt: skip
        pred = simulate(record.y[0, 0], record.u[:-1, 0])
        rows.append({
            "reading": f"{name}: {reading}", "rmse_measured_rpm": rmse(pred, record.y[:, 0]),
            "rmse_true_speed_rpm": rmse(pred, record.extras["output_speed_rpm"]),
        })  # fmt: skip
    pred = simulate(validation.y[0, 0], validation.u[:-1, 0])
    rows.append({
        "reading": f"{name}: validation run, model one sample late",
        "rmse_measured_rpm": rmse(pred[:-1], validation.y[1:, 0]),
        "rmse_true_speed_rpm": rmse(pred[:-1], validation.extras["output_speed_rpm"][1:]),
    })  # fmt: skip
    return rows


def main(smk):
    log = rule_logger(smk)
    vcfg = smk.params.cfg["validation"]
    identification = Trajectory.load(smk.input.data)
    validation = Trajectory.load(smk.input.validation)
    t, y, u = validation.t, validation.y[:, 0], validation.u[:-1, 0]
    t_settle = transient_end(t, y, vcfg["settling_threshold"])
    log.info("validation run settles (2 %%) at %.3f s: transient before, steady state after", t_settle)
    predictions, rows, on_identification, ablation = {}, [], [], []
    for name, path in zip(PREDICTORS, smk.input.models, strict=True):
        *_, simulate = load_predictor(path)
        predictions[name] = simulate(y[0], u)
        rows.append({"predictor": name, **open_loop_errors(t, y, predictions[name], t_settle),
                     "transient_end_s": t_settle})  # fmt: skip
        errors = record_errors(identification, simulate, vcfg["settling_threshold"])
        on_identification.append({"predictor": name, **errors})
        ablation += ablation_rows(name, simulate, identification, validation)
        log.info("%s: open-loop RMSE %.3f RPM", name, rows[-1]["rmse_rpm"])
    np.savez(smk.output.run, t=t, y=y, u=u, true_speed=validation.extras["output_speed_rpm"], **predictions)
    write_table(rows, Path(smk.output.table).with_suffix(""), title=TABLES["open_loop_rmse"])
    write_table(on_identification, Path(smk.output.identification).with_suffix(""),
                title=TABLES["open_loop_identification_rmse"])  # fmt: skip
    write_table(ablation, Path(smk.output.ablation).with_suffix(""), title=TABLES["ablation_open_loop"])
    rec = open_recording(smk.output.rrd, "p3_dc_motor")
    log_series(rec, "/open_loop/speed/motor_rpm", t, y, "motor (measured)", role_color("measured", 0))
    for i, (name, pred) in enumerate(predictions.items()):
        color = role_color("model", i)
        log_series(rec, f"/open_loop/speed/{name}_rpm", t, pred, name, color)
        log_series(rec, f"/open_loop/error/{name}_rpm", t, y - pred, f"{name} error", color)
    send_blueprint(
        rec,
        {
            "Fig. 8: predicted vs true speed [RPM]": [
                f"/open_loop/speed/{n}_rpm" for n in ("motor", *PREDICTORS)
            ],
            "Fig. 9: prediction error [RPM]": [f"/open_loop/error/{n}_rpm" for n in PREDICTORS],
        },
    )
    rec.flush()


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

"""Rule p4_path: one path (circle, double circle, Lissajous) open or closed loop at one update rate."""

from pathlib import Path

import numpy as np

from common.recording import log_backbones, log_series, open_recording, send_blueprint
from common.workflow import rule_logger, stage
from papers.p4_bcm_hybrid import experiments as ex
from papers.p4_bcm_hybrid.kinematics import backbone


def main(smk):
    log = rule_logger(smk)
    cfg = smk.params.cfg
    path_name, loop, hz = smk.wildcards.path, smk.wildcards.loop, float(smk.wildcards.hz)
    nets = ex.load_networks(Path(smk.input.models[0]).parent)
    path = ex.PATHS[path_name](cfg)
    with stage(log, f"{path_name}, {loop} loop, {hz} Hz"):
        run = ex.run_path(cfg, nets, path, hz, loop == "closed", f"{path_name}_{loop}_{hz}")
    np.savez(smk.output.run, **run)
    errors = ex.path_errors(cfg, path_name, run)
    for k, v in errors.items():
        log.info("%s: e_n from %.4f to %.4f, mean %.4f", k, v.min(), v.max(), v.mean())
    if "cond43" in run:
        log.info("condition (43) max %.4f, (44) max %.4f", run["cond43"].max(), run["cond44"].max())
    rec = open_recording(smk.output.rrd, "p4_bcm_hybrid")
    base = f"/{path_name}/{loop}_{smk.wildcards.hz}hz"
    t = np.arange(len(run["tips"])) / hz
    for i, a in enumerate("xyz"):
        log_series(rec, f"{base}/tip_{a}_mm", t, run["tips"][:, i], f"tip {a} [mm]")
        log_series(rec, f"{base}/target_{a}_mm", t, run["targets"][:, i], f"target {a} [mm]")
    shapes = []
    for arcs, b in zip(run["arcs"], run["base"], strict=True):
        frame = np.eye(4)
        frame[:2, 3] = b
        shapes.append(backbone(arcs, frame))
    log_backbones(rec, f"{base}/trunk", t, np.array(shapes))
    log_backbones(rec, f"{base}/base", t, np.column_stack([run["base"], np.zeros(len(t))])[:, None, :])
    send_blueprint(
        rec,
        {f"tip {a} [mm]": [f"{base}/tip_{a}_mm", f"{base}/target_{a}_mm"] for a in "xyz"},
        {"trunk and base (mm)": base},
    )
    rec.flush()


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

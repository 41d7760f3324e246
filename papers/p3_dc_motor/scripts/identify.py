"""Rule p3_identify: Koopman_1, _2, _3 (Table I, eqs. 3, 5, 6) and TF = tfest(data, 2, 0) (Sec. III-C)."""

from pathlib import Path

import numpy as np

from common.simulate import Trajectory
from common.tables import write_table
from common.workflow import rule_logger, stage
from papers.p3_dc_motor.predictors import fit_koopman, fit_tf
from papers.p3_dc_motor.registry import TABLES


def lift_formula(spec: list[dict]) -> str:
    parts = ["x"]
    for term in spec:
        if term["kind"] == "monomial":
            parts += [f"x^{p}" for p in term["powers"]]
        elif term["kind"] == "trigonometric":
            w = term.get("frequency", 1.0)
            arg = "x" if w == 1.0 else f"{w:g} x"
            parts += [f"sin({arg})", f"cos({arg})"]
        else:
            parts.append(f"{term['kind']}({term})")
    return "[" + ", ".join(parts) + "]^T"


def main(smk):
    log = rule_logger(smk)
    cfg = smk.params.cfg
    data = Trajectory.load(smk.input.data)
    y, u = data.y[:, 0], data.u[:-1, 0]
    models_dir = Path(smk.output.models[0]).parent
    table1 = []
    for name, spec in cfg["predictors"].items():
        with stage(log, f"EDMD {name}"):
            kp = fit_koopman(y, u, spec)
        kp.save(models_dir / f"{name}.json")
        Zx = kp.lift(y[:-1, None])
        eigenvalues = " ".join(f"{e:.4g}" for e in kp.eigenvalues)
        table1.append({
            "predictor": name, "g": lift_formula(spec), "Z_X": f"R^{Zx.shape[1]}x{Zx.shape[0]}",
            "cond_Z_X": float(np.linalg.cond(Zx)), "eigenvalues_A": eigenvalues,
        })  # fmt: skip
        log.info("%s: eigenvalues %s", name, kp.eigenvalues)
    with stage(log, "tfest 2 poles, 0 zeros"):
        tfp = fit_tf(y, u, cfg["plant"]["sample_time_s"])
    tfp.save(models_dir / "TF.json")
    log.info("TF: num %s den %s poles %s", tfp.tf.num, tfp.tf.den, tfp.tf.poles)
    write_table(table1, Path(smk.output.table1).with_suffix(""), title=TABLES["table1_observables"])
    b0, (_, a1, a0) = tfp.tf.num[0], tfp.tf.den
    poles = tfp.tf.poles
    write_table(
        [{"model": "TF", "b0": b0, "a1": a1, "a0": a0, "dc_gain_rpm_per_v": tfp.tf.dc_gain,
          "pole_1": float(poles[0].real), "pole_2": float(poles[1].real)}],
        Path(smk.output.tf_table).with_suffix(""), title=TABLES["tf_model"],
    )  # fmt: skip


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

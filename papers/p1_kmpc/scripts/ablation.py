"""Rule p1_ablation: the readings beside the method (``papers.p1_kmpc.ablations``: eq. 27's normalisation
and the ridge rule; the camera's noise; Figs. 8 and 9 at fixed ridges), and is it the data? K-MPC (both
ways of turning a solve into a command) and the NN, identified from the eq. (29) sweep (the recorded
default runs) and from random motor steps (identified and run here), on the slack cosine of Fig. 10; and,
as a bound, the recorded run of the inverse that knows the loop's branches and uses the measurement
(``BranchOracle``)."""

from pathlib import Path

import numpy as np

from common.koopman import KoopmanPredictor
from common.simulate import Trajectory
from common.tables import write_table
from common.workflow import rule_logger, stage
from papers.p1_kmpc import ablations
from papers.p1_kmpc import experiments as ex
from papers.p1_kmpc.registry import TABLES

METHODS = ("nn", "kmpc", "kmpc_first_input")


def row(data: str, method: str, pairs: int, ridge: float, stats: dict) -> dict:
    return {"row": f"{data}_{method}", "data": data, "method": method, "snapshot_pairs": pairs,
            "koopman_ridge": ridge, **stats}  # fmt: skip


def main(smk):
    log = rule_logger(smk)
    cfg = smk.params.cfg
    stats = {
        Path(p).stem.removeprefix("cosine_"): ex.error_stats(ex.tracking_errors(Trajectory.load(p)))
        for p in smk.input.runs
    }
    sweep_pairs = len(np.load(smk.input.data)["u"]) - 1
    ridge = KoopmanPredictor.load(smk.input.kmpc).ridge
    rows = [row("eq29_sweep", m, sweep_pairs, ridge, stats[m]) for m in METHODS]
    with stage(log, "identify from random motor steps and run the cosine"):
        data = ex.collect_random_steps(cfg)
        model, _, random_stats = ex.identify_and_run_cosine(cfg, data, METHODS)
    pairs = len(data["u"]) - 1
    rows += [row("random_steps", m, pairs, model.ridge, random_stats[m]) for m in METHODS]
    rows.append(row("plant_equations", "branch_oracle", 0, float("nan"), stats["branch_oracle"]))
    for r in rows:
        log.info("%s: mean |error| %.4f rad", r["row"], r["mean_abs_error_rad"])
    out = {Path(f).stem: Path(f).with_suffix("") for f in smk.output}
    write_table(rows, out["ablation_excitation"], title=TABLES["ablation_excitation"].title)
    with stage(log, "eq. (27)'s normalisation and the ridge rule"):
        rows = ablations.identification_ablation(cfg, dict(np.load(smk.input.data)))
    write_table(rows, out["ablation_identification"], title=TABLES["ablation_identification"].title)
    with stage(log, "the camera's noise"):
        rows = ablations.camera_ablation(cfg)
    write_table(rows, out["ablation_camera"], title=TABLES["ablation_camera"].title)
    with stage(log, "Figs. 8 and 9 at fixed ridges and input weights"):
        rows = ablations.ridge_ablation(cfg, dict(np.load(smk.input.data)))
    write_table(rows, out["ablation_ridge"], title=TABLES["ablation_ridge"].title)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

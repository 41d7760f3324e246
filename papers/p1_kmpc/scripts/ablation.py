"""Rule p1_ablation: is it the data? K-MPC (both ways of turning a solve into a command) and the NN,
identified from the eq. (29) sweep (the recorded default runs) and from random motor steps (identified
and run here), on the slack cosine of Fig. 10; and, as a bound, the recorded run of the inverse that
knows the loop's branches and uses the measurement (``BranchOracle``)."""

from pathlib import Path

from common.simulate import Trajectory
from common.tables import read_table, write_table
from common.workflow import rule_logger, stage
from papers.p1_kmpc import experiments as ex

METHODS = ("nn", "kmpc", "kmpc_first_input")


def row(data: str, method: str, pairs: int, ridge: float, run: Trajectory) -> dict:
    return {"row": f"{data}_{method}", "data": data, "method": method, "snapshot_pairs": pairs,
            "koopman_ridge": ridge, **ex.error_stats(ex.tracking_errors(run))}  # fmt: skip


def main(smk):
    log = rule_logger(smk)
    cfg = smk.params.cfg
    runs = {Path(p).stem.removeprefix("cosine_"): Trajectory.load(p) for p in smk.input.runs}
    ident = {r["quantity"]: r["value"] for r in read_table(smk.input.identification)}
    pairs, ridge = int(ident["snapshot pairs"]), float(ident["ridge chosen (smallest giving a stable A)"])
    rows = [row("eq29_sweep", m, pairs, ridge, runs[m]) for m in METHODS]
    with stage(log, "identify from random motor steps and run the cosine"):
        data = ex.collect_random_steps(cfg)
        model, net = ex.fit_model(cfg, data), ex.fit_nn(cfg, data)
        for m in METHODS:
            run = ex.run_cosine(cfg, m, "slack", model, net)
            rows.append(row("random_steps", m, len(data["u"]) - 1, float(model.ridge), run))
    rows.append(row("plant_equations", "branch_oracle", 0, float("nan"), runs["branch_oracle"]))
    for r in rows:
        log.info("%s: mean |error| %.4f rad", r["row"], r["mean_abs_error_rad"])
    write_table(
        rows,
        Path(smk.output.table).with_suffix(""),
        title="Excitation ablation (not in the paper): slack cosine, sweep or random-step data",
    )


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

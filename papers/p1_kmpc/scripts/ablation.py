"""Rule p1_ablation: is it the data? K-MPC (both ways of turning a solve into a command) and the NN,
identified from the eq. (29) sweep and from random motor steps, on the slack cosine of Fig. 10; and,
as a bound, the inverse that knows the loop's branches and uses the measurement (``BranchOracle``)."""

from pathlib import Path

from common.tables import write_table
from common.workflow import rule_logger, stage
from papers.p1_kmpc import experiments as ex

DATA = {"eq29_sweep": lambda cfg: ex.collect_sweep(cfg, "slack"), "random_steps": ex.collect_random_steps}
METHODS = ("nn", "kmpc", "kmpc_first_input")


def main(smk):
    log = rule_logger(smk)
    cfg = smk.params.cfg
    rows = []
    for name, collect in DATA.items():
        with stage(log, f"identify from {name} and run the cosine"):
            data = collect(cfg)
            model, net = ex.fit_model(cfg, data), ex.fit_nn(cfg, data)
            for m in METHODS:
                run = ex.run_cosine(cfg, m, "slack", model, net)
                rows.append(
                    {
                        "row": f"{name}_{m}",
                        "data": name,
                        "method": m,
                        "snapshot_pairs": len(data["u"]) - 1,
                        "koopman_ridge": float(model.ridge),
                        **ex.error_stats(ex.tracking_errors(run)),
                    }
                )
    oracle = ex.run_cosine(cfg, "branch_oracle", "slack")
    rows.append(
        {"row": "plant_branches_oracle", "data": "plant equations", "method": "branch_oracle",
         "snapshot_pairs": 0, "koopman_ridge": float("nan"), **ex.error_stats(ex.tracking_errors(oracle))}
    )  # fmt: skip
    for r in rows:
        log.info("%s: mean |error| %.4f rad", r["row"], r["mean_abs_error_rad"])
    write_table(
        rows,
        Path(smk.output.table).with_suffix(""),
        title="Excitation ablation (not in the paper): slack cosine, sweep or random-step data",
    )


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

"""Rule p1_seeds: Table II's slack row for the default seed and ten others (is the ordering robust?)."""

from pathlib import Path

from common.config import deep_merge
from common.tables import write_table
from common.workflow import rule_logger, stage
from papers.p1_kmpc import experiments as ex


def main(smk):
    log = rule_logger(smk)
    base = smk.params.cfg
    rows = []
    for seed in range(base["seed"], base["seed"] + smk.params.extra_seeds + 1):
        cfg = deep_merge(base, {"seed": seed})
        with stage(log, f"seed {seed}"):
            sweep = ex.collect_sweep(cfg, "slack")
            model, net = ex.fit_model(cfg, sweep), ex.fit_nn(cfg, sweep)
            err = {
                m: ex.error_stats(ex.tracking_errors(ex.run_cosine(cfg, m, "slack", model, net)))[
                    "mean_abs_error_rad"
                ]
                for m in ex.COSINE_METHODS
            }
        rows.append(
            {
                "seed": seed,
                "ridge": float(model.ridge),
                **{f"{m}_mean_abs_error_rad": v for m, v in err.items()},
                "kmpc_lt_nn_lt_method1": bool(err["kmpc"] < err["nn"] < err["method1"]),
                "kmpc_lt_method1": bool(err["kmpc"] < err["method1"]),
            }
        )
    held = sum(r["kmpc_lt_nn_lt_method1"] for r in rows)
    log.info("slack ordering K-MPC < NN < Method 1 holds for %d of %d seeds", held, len(rows))
    write_table(rows, Path(smk.output.table).with_suffix(""), title="Table II (slack) over seeds")


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

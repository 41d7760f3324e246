"""Rule p1_seeds: Table II's slack row for the default seed and ten others (is the ordering robust?),
with two diagnostics per seed: how much K-MPC's command moves with the measured angle, and the plain
receding-horizon KMPC (first input of one solve per command) that does use the measurement."""

from pathlib import Path

from common.config import deep_merge
from common.tables import write_table
from common.workflow import rule_logger, stage
from papers.p1_kmpc import experiments as ex

METHODS = (*ex.COSINE_METHODS, "kmpc_first_input")


def seed_row(cfg: dict) -> dict:
    model, net, stats = ex.identify_and_run_cosine(cfg, ex.collect_sweep(cfg, "slack"), METHODS)
    err = {m: s["mean_abs_error_rad"] for m, s in stats.items()}
    summary = {r["row"]: r for r in ex.inverse_map_summary(ex.inverse_maps(cfg, model, net))}
    return {
        "seed": cfg["seed"],
        "ridge": float(model.ridge),
        **{f"{m}_mean_abs_error_rad": v for m, v in err.items()},
        "kmpc_command_change_per_rad_measured": summary["kmpc"]["command_change_per_rad_of_measured_angle"],
        "kmpc_lt_nn_lt_method1": bool(err["kmpc"] < err["nn"] < err["method1"]),
        "kmpc_lt_method1": bool(err["kmpc"] < err["method1"]),
        "first_input_lt_nn_lt_method1": bool(err["kmpc_first_input"] < err["nn"] < err["method1"]),
    }


def main(smk):
    log = rule_logger(smk)
    base = smk.params.cfg
    rows = []
    for seed in range(base["seed"], base["seed"] + smk.params.extra_seeds + 1):
        with stage(log, f"seed {seed}"):
            rows.append(seed_row(deep_merge(base, {"seed": seed})))
    write_table(rows, Path(smk.output.table).with_suffix(""), title="Table II (slack) over seeds")
    others = rows[1:]
    summary = [
        {
            "row": key,
            "default_seed_holding": int(rows[0][key]),
            "other_seeds_holding": sum(r[key] for r in others),
            "other_seeds": len(others),
        }
        for key in ("kmpc_lt_nn_lt_method1", "kmpc_lt_method1", "first_input_lt_nn_lt_method1")
    ]
    for s in summary:
        log.info("%s: default seed %d, %d of %d other seeds", s["row"], s["default_seed_holding"],
                 s["other_seeds_holding"], s["other_seeds"])  # fmt: skip
    write_table(
        summary, Path(smk.output.summary).with_suffix(""), title="Orderings over seeds (Table II, slack)"
    )


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

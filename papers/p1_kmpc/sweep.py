"""p1's seed sweep (docs/ARCHITECTURE.md, "Seeds"): at one seed, the whole recipe of Table II and Fig. 11
(the slack sweep, the ridge chosen by config's rule, both fits, the cosine runs, Method 1 with tight wires,
the 21 targets, Fig. 8's one-step prediction and Fig. 9's verification on the model), so that every claim
and check row of published.yaml is judged at that seed as on the result tables."""

from __future__ import annotations

import numpy as np

from common.outcomes import guarded, judge_run, worst
from papers.p1_kmpc import experiments as ex
from papers.p1_kmpc import result_tables as rt
from papers.p1_kmpc.methods import RIDGE_RULES, NoStableRidge, choose_ridge
from papers.p1_kmpc.plant import angle_bound, make_plant

#: beside the paper's three cosine methods: the plain receding-horizon KMPC that uses the measurement
SEED_COSINE_METHODS = (*ex.COSINE_METHODS, "kmpc_first_input")


def keyed(rows: list[dict]) -> dict[str, dict]:
    return {r["row"]: r for r in rows}


def seed_row(cfg: dict, seed: int) -> dict:
    """One seed: the chosen ridge and A's spectral radius, Table II's rows, Fig. 11's maxima, the plain
    KMPC's cosine error and how much K-MPC's command moves with the measured angle; ``tables`` holds the
    values the claims read (common.seeds)."""
    cfg = {**cfg, "seed": int(seed)}
    sweep = ex.collect_sweep(cfg, "slack")
    model, net = ex.fit_model(cfg, sweep), ex.fit_nn(cfg, sweep)  # the ridge by config's rule
    bound = angle_bound(make_plant(cfg["plant"], "slack").p)
    runs, outcomes = {}, {}
    closed_loops = {f"cosine_{m}": (ex.run_cosine, (cfg, m, "slack", model, net), ex.cosine_reference(cfg))
                    for m in SEED_COSINE_METHODS}  # fmt: skip
    closed_loops |= {f"targets_{m}": (ex.run_targets, (cfg, m, model), ex.targets_reference(cfg))
                     for m in ex.TARGET_METHODS}  # fmt: skip
    for name, (run, args, reference) in closed_loops.items():
        traj, failed = guarded(run, *args)
        outcomes[name] = failed or judge_run(traj.extras["phi_rad"], bound, settled=None)
        runs[name] = ex.failed_run(reference) if failed else traj
    runs["fig6_tight_method1"] = ex.validate_tight(cfg)
    table2, fig11 = keyed(rt.table2_angle_error(cfg, runs, {})), keyed(rt.fig11_targets(cfg, runs, {}))
    first_input = ex.error_stats(ex.tracking_errors(runs["cosine_kmpc_first_input"]))
    maps = keyed(ex.inverse_map_summary(ex.inverse_maps(cfg, model, net)))
    ident = cfg["identification"]
    other = next(rule for rule in RIDGE_RULES if rule != ident["ridge_rule"])
    try:  # which ridge the other rule would pick: none where no ridge of the grid gives a stable A
        by_other = choose_ridge(sweep["measured"], sweep["u"][1:], {**ident, "ridge_rule": other})
    except NoStableRidge:
        by_other = float("nan")
    row = {
        "seed": int(seed),
        "ridge": model.ridge,
        "ridge_by_other_rule": by_other,
        "spectral_radius_A": float(np.abs(model.eigenvalues).max()),
    }
    for name, r in table2.items():
        row |= {
            f"{name}_mean_abs_error_rad": r["mean_abs_error_rad"],
            f"{name}_std_abs_error_rad": r["std_abs_error_rad"],
        }
    row["slack_kmpc_first_input_mean_abs_error_rad"] = first_input["mean_abs_error_rad"]
    for m in ex.TARGET_METHODS:
        row |= {f"fig11_{m}_max_{k}_error": fig11[m][f"max_{k}_error"] for k in ("angle", "x", "y")}
    row["kmpc_command_change_per_rad_measured"] = maps["kmpc"]["command_change_per_rad_of_measured_angle"]
    ver = ex.verify_mpc(model, cfg)
    analysis = {"one_step_error": ex.one_step_prediction(model, sweep)["error"],
                "verification_state": ver["state"], "verification_input": ver["input"]}  # fmt: skip
    row["tables"] = {
        "tables/table2_angle_error.csv": table2,
        "tables/fig11_targets.csv": fig11,
        "tables/fig8_fig9_kmpc.csv": keyed(rt.fig8_fig9_kmpc(cfg, runs, analysis)),
        "tables/fig6_tight_validation.csv": keyed(rt.fig6_tight_validation(cfg, runs, {})),
    }
    row["outcomes"] = run_outcomes(outcomes)
    return row


def run_outcomes(outcomes: dict[str, dict]) -> dict:
    """The closed-loop runs' outcomes keyed as the tables their numbers are in: Table II's slack rows
    (the cosine runs) and Fig. 11's rows (the target runs; the reduction by the worse of the two)."""
    table2 = {f"slack_{m}": outcomes[f"cosine_{m}"] for m in ex.COSINE_METHODS}
    fig11 = {m: outcomes[f"targets_{m}"] for m in ex.TARGET_METHODS}
    fig11["reduction_pct"] = worst(list(fig11.values()))
    return {"tables/table2_angle_error.csv": table2, "tables/fig11_targets.csv": fig11}

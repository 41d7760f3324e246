"""p4's seed row (docs/ARCHITECTURE.md, "Seeds"): at one seed, the whole recipe of Table 1, Table 2 and the
path runs of Sec. VI (the factorial campaign, the 96 trainings of Table 1 and the best sizes, the three SL
networks, the two LM networks, the ten path runs), so that every check row and claim of published.yaml is
judged at that seed exactly as on the result tables. About a minute of one core (docs/SPEED.md): too long
for every test run, so p4's seed and robustness sweep is committed with the hash of its inputs
(``robustness_registry.sweep_hash``)."""

from __future__ import annotations

from common.outcomes import COMPLETED, FAILED, guarded, judge_run, outcome, worst
from papers.p4_bcm_hybrid import campaign, measures, path_plans, tracking, training
from papers.p4_bcm_hybrid.path_tables import PARTS, path_error_rows, unplaced_rows
from papers.p4_bcm_hybrid.plant import make_plant, reach_bound, tip_from_base
from papers.p4_bcm_hybrid.registry import ALGORITHMS, LM_NETWORKS, NETWORKS, RUNS, TABLE2_RUN


def keyed(rows: list[dict]) -> dict[str, dict]:
    return {r["row"]: r for r in rows}


def trained_networks(cfg: dict, factorial: dict) -> tuple[list[dict], dict]:
    """Table 1's summary rows and the networks the paths run (the SL ones at Table 1's best SL sizes)."""
    train, val = campaign.factorial_split(factorial)
    trainings = [
        r for n in NETWORKS for a in ALGORITHMS for r in training.table1_trainings(cfg, train, val, n, a)
    ]
    table1 = training.table1_summary(training.table1_order(trainings))
    sizes = {r["network"]: r["hidden"] for r in table1 if r["algorithm"] == "SL"}
    nets = {n: training.fit_sl_network(cfg, train, val, n, sizes[n]) for n in NETWORKS}
    return table1, nets | {w: training.fit_lm_network(cfg, factorial, w) for w in LM_NETWORKS}


def placed_path(placed: dict, path_name: str, cfg: dict, tips) -> dict:
    """The path ``path_name`` on the factorial ``tips`` (``path_plans.PATHS``), placed once per seed row and
    kept in ``placed`` (its runs at every loop and rate share it: the placement searches the workspace's
    heights), or its ``OutsideWorkspace`` raised again; each run gets its own copy of the arrays."""
    if path_name not in placed:
        try:
            placed[path_name] = path_plans.PATHS[path_name](cfg, tips)
        except path_plans.OutsideWorkspace as e:
            placed[path_name] = e
    path = placed[path_name]
    if isinstance(path, path_plans.OutsideWorkspace):
        raise path
    return {k: v.copy() for k, v in path.items()}


def seed_row(cfg: dict, seed: int) -> dict:
    """One seed: Table 1's best sizes and MSEs, Table 2's FK and IK errors, every path's errors and the
    reductions with slower updates, how many path runs could not be placed in the trunk's workspace and
    how many gave no numbers (not placed, diverged or failed: their rows NaN), and each path run's outcome
    (``common.outcomes``: completed, diverged beyond the trunk's reach, or failed, an unplaced path among
    them); ``tables`` holds the numbers keyed as the result tables, ``outcomes`` the runs' outcomes keyed
    the same (common.seeds)."""
    cfg = {**cfg, "seed": int(seed)}
    factorial = campaign.factorial_data(cfg)
    table1, nets = trained_networks(cfg, factorial)
    bound = reach_bound(make_plant(cfg["plant"]).p)
    runs, unplaced, no_numbers, outcomes, placed = {}, [], [], {}, {}
    for name, (path_name, loop, hz) in RUNS.items():
        try:  # a variant's trunk may not reach where the text's rule places the double circle
            path = placed_path(placed, path_name, cfg, factorial["tip"])
        except path_plans.OutsideWorkspace as e:  # no run: it counts as failed, with the reason
            unplaced.append(name)
            no_numbers.append(name)
            outcomes[name] = outcome(FAILED, f"the path could not be placed: {e}")
            continue
        stream = f"{path_name}_{loop}_{hz}"
        result, failed = guarded(tracking.run_path, cfg, nets, path, hz, loop == "closed", stream)
        outcomes[name] = failed or judge_run(tip_from_base(result[1].extras), bound, settled=None)
        if outcomes[name]["outcome"] != COMPLETED:
            no_numbers.append(name)  # its rows NaN, as an unplaced run's
            continue
        runs[name] = result[0]
    rows = path_error_rows(cfg, runs)
    errors = keyed(rows + [r for name in no_numbers for r in unplaced_rows(name, list(rows[0]))])
    reductions = keyed(measures.reduction_rows(errors))
    if TABLE2_RUN in runs:
        table2 = keyed(
            measures.table2_rows(cfg["table2_cited"], measures.run_accuracy(cfg, runs[TABLE2_RUN]))
        )
    else:  # its run gave no numbers (its outcome says why)
        table2 = {"present_project": {"fk_mm": float("nan"), "ik_mm": float("nan")}}
    row = {"seed": int(seed), "paths_not_placed": len(unplaced), "path_runs_without_numbers": len(no_numbers)}
    row |= {f"{r['row']}_hidden": r["hidden"] for r in table1 if r["algorithm"] == "SL"}
    row |= {f"{r['row']}_val_mse_1e5": r["val_mse_1e5"] for r in table1}
    row |= {f"table2_{k}": table2["present_project"][k] for k in ("fk_mm", "ik_mm")}
    row["circle_closed_0.33_K_P_moved_rel"] = errors["circle_circle_closed_0.33"]["K_P_moved_rel_final"]
    for name in ("circle_circle_open_0.33", "circle_circle_closed_0.33", "lissajous_lissajous_open_0.33",
                 "lissajous_lissajous_closed_0.33"):  # fmt: skip
        row |= {f"{name}_abs_e_mean": errors[name]["abs_e_mean"],
                f"{name}_tip_error_mean_mm": errors[name]["tip_error_mean_mm"]}  # fmt: skip
    row["tables"] = {
        "tables/table1_networks.csv": keyed(table1),
        "tables/table2_accuracy.csv": table2,
        "tables/path_errors.csv": errors,
        "tables/update_rate_reductions.csv": reductions,
    }
    row["outcomes"] = run_outcomes(outcomes)
    return row


def run_outcomes(outcomes: dict[str, dict]) -> dict:
    """The path runs' outcomes keyed as the tables their numbers are in: each path_errors row of a run,
    Table 2's row of its run, and each reduction by the worst of the runs it compares."""
    by_row = {}
    for name, result in outcomes.items():
        path_name, loop, hz = RUNS[name]
        by_row |= {f"{path_name}_{part}_{loop}_{hz}": result for part in PARTS[path_name]}
    reductions = {}
    for name, pairs in measures.REDUCTIONS.items():
        compared = [by_row[r] for pair in pairs for r in pair if r in by_row]
        if compared:
            reductions[name] = worst(compared)
    table2 = {"present_project": outcomes[TABLE2_RUN]} if TABLE2_RUN in outcomes else {}
    return {"tables/path_errors.csv": by_row, "tables/table2_accuracy.csv": table2,
            "tables/update_rate_reductions.csv": reductions}  # fmt: skip

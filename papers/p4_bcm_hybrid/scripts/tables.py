"""Rule p4_tables: the error of every path run (e_n ranges and means, |e_n| of eq. 49), the reductions
with slower updates, and the convergence conditions (43)-(44)."""

from pathlib import Path

import numpy as np

from common.tables import write_table
from common.workflow import rule_logger
from papers.p4_bcm_hybrid import experiments as ex
from papers.p4_bcm_hybrid.registry import RUNS


def main(smk):
    log = rule_logger(smk)
    cfg = smk.params.cfg
    rows = []
    for p in smk.input.runs:
        path_name, loop, hz = RUNS[Path(p).stem]
        run = dict(np.load(p))
        tip_err = np.linalg.norm(run["tips"] - run["targets"], axis=1)
        for part, e in ex.path_errors(cfg, path_name, run).items():
            rows.append(
                {
                    "row": f"{path_name}_{part}_{loop}_{hz}",
                    "path": path_name,
                    "part": part,
                    "loop": loop,
                    "update_hz": hz,
                    "e_min": float(e.min()),
                    "e_max": float(e.max()),
                    "e_mean": float(e.mean()),
                    "abs_e_mean": float(np.abs(e).mean()),
                    "abs_e_max": float(np.abs(e).max()),
                    "tip_error_mean_mm": float(tip_err.mean()),
                    "tip_error_max_mm": float(tip_err.max()),
                    "travel_time_s": (len(tip_err) - 1) * float(run["step_s"]),
                    "cond43_max": float(run["cond43"].max()) if "cond43" in run else float("nan"),
                    "cond44_max": float(run["cond44"].max()) if "cond44" in run else float("nan"),
                }
            )
    write_table(rows, Path(smk.output.errors).with_suffix(""), title="Path errors (Figs. 13, 17, 20)")
    by = {r["row"]: r for r in rows}

    def reduction(a, b):
        return 100.0 * (1.0 - by[b]["abs_e_mean"] / by[a]["abs_e_mean"])

    red = [
        {
            "row": "circle_0.5_to_0.33",
            "reduction_pct": reduction("circle_circle_closed_0.5", "circle_circle_closed_0.33"),
        },
        {
            "row": "circle_0.33_to_0.2",
            "reduction_pct": reduction("circle_circle_closed_0.33", "circle_circle_closed_0.2"),
        },
        {
            "row": "double_0.5_to_0.33",
            "reduction_pct": 0.5
            * (
                reduction("double_first_closed_0.5", "double_first_closed_0.33")
                + reduction("double_second_closed_0.5", "double_second_closed_0.33")
            ),
        },
    ]
    write_table(
        red, Path(smk.output.reductions).with_suffix(""), title="Error reductions with slower updates (%)"
    )
    log.info("%s", red)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

"""Rule p1_tables: Table II, the Fig. 6, 8, 9 and 11 numbers, and the selective scheme's summary."""

from pathlib import Path

import numpy as np

from common.koopman import KoopmanPredictor
from common.nn import FittedNet
from common.simulate import Trajectory
from common.tables import write_table
from common.workflow import rule_logger
from papers.p1_kmpc import experiments as ex


def main(smk):
    log = rule_logger(smk)
    cfg = smk.params.cfg
    runs = {Path(p).stem: Trajectory.load(p) for p in smk.input.runs}
    out = {Path(p).stem: Path(p).with_suffix("") for p in smk.output if p.endswith(".csv")}
    fig6 = ex.tight_validation_errors(cfg, runs["fig6_tight_method1"])

    rows = [
        {
            "row": f"slack_{m}",
            "state": "slack",
            "algorithm": m,
            **ex.error_stats(ex.tracking_errors(runs[f"cosine_{m}"])),
        }
        for m in ex.COSINE_METHODS
    ]
    rows.append(
        {
            "row": "tight_method1",
            "state": "tight",
            "algorithm": "method1",
            **ex.error_stats(fig6["angle_error"]),
        }
    )
    write_table(rows, out["table2_angle_error"], title="Table II: angle error of the control algorithms")

    write_table(
        [
            {
                "row": "method1",
                "max_abs_angle_error_rad": float(fig6["angle_error"].max()),
                "max_displacement_error_mm": float(fig6["displacement_error"].max()),
                "mean_abs_angle_error_rad": float(fig6["angle_error"].mean()),
            }
        ],
        out["fig6_tight_validation"],
        title="Fig. 6: Method 1 with tight wires",
    )

    model = KoopmanPredictor.load(smk.input.kmpc)
    sweep = dict(np.load(smk.input.data))
    one = ex.one_step_prediction(model, sweep)
    ver = ex.verify_mpc(model, cfg)
    maps = ex.inverse_maps(cfg, model, FittedNet.load(smk.input.nn))
    target_input = cfg["plant"]["wire_states"]["slack"]["slack_from_pair"]["motor_angle_rad"]
    np.savez(
        smk.output.analysis,
        **{f"one_step_{k}": v for k, v in one.items()},
        **{f"verification_{k}": v for k, v in ver.items()},
        **{f"inverse_{k}": v for k, v in maps.items()},
    )
    write_table(
        ex.inverse_map_summary(maps),
        out["inverse_maps"],
        title="Each method's command for a reference angle, against the slack loop (motor rad; README)",
    )
    write_table(
        [
            {"row": "one_step_error_min_rad", "value": float(one["error"].min())},
            {"row": "one_step_error_max_rad", "value": float(one["error"].max())},
            {"row": "verification_final_state_rad", "value": float(ver["state"][-1])},
            {"row": "verification_final_input_rad", "value": float(ver["input"][-1])},
            {
                "row": "verification_input_error_pct",
                "value": float(100 * abs(ver["input"][-1] - target_input) / target_input),
            },
        ],
        out["fig8_fig9_kmpc"],
        title="Figs. 8 and 9: one-step prediction and MPC verification on the model",
    )

    errs = {m: ex.target_errors(cfg, runs[f"targets_{m}"]) for m in ex.TARGET_METHODS}
    rows = [
        {
            "row": m,
            **{f"max_{k}_error": float(v.max()) for k, v in e.items()},
            **{f"mean_{k}_error": float(v.mean()) for k, v in e.items()},  # not in the paper: context
        }
        for m, e in errs.items()
    ]
    rows.append(
        {
            "row": "reduction_pct",
            **{
                f"{stat}_{k}_error": float(100 * (1 - fn(errs["kmpc"][k]) / fn(errs["method1"][k])))
                for stat, fn in (("max", np.max), ("mean", np.mean))
                for k in ("angle", "x", "y")
            },
        }
    )
    write_table(rows, out["fig11_targets"], title="Fig. 11: 21 random targets, slack wires (rad, mm, mm)")

    rows = []
    for state in ("tight", "slack"):
        tr = runs[f"selective_{state}"]
        kmpc_share = float(tr.extras["mode_is_kmpc"].mean())
        err = ex.tracking_errors(tr)
        rows.append(
            {
                "row": state,
                "wires_judged_slack": bool(kmpc_share > 0),
                "setup_steps": int(np.isnan(tr.r[:-1, 0]).sum()),
                **ex.error_stats(err),
            }
        )
    write_table(rows, out["selective_scheme"], title="Selective scheme (Fig. 4) on the cosine reference")
    log.info("tables written")


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

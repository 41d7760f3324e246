"""p1's ablation tables (README): the readings of Sec. III-B and IV-C the paper leaves open, beside the
method. Each row reruns the slack recipe with one reading changed; the method's own row equals the
main tables."""

from __future__ import annotations

import numpy as np

from papers.p1_kmpc import experiments as ex
from papers.p1_kmpc.methods import RIDGE_RULES, fit_predictor, held_out_error

#: eq. (27)'s normalisation by the maximum (the method) and the min-max one (the previous reading)
NORMALISATIONS = ("max_abs", "min_max")

#: the camera of Sec. IV-A at no noise, as configured, and at the noisy end of both assumed ranges
CAMERA_SETTINGS = {
    "noise_free": {"edge_accuracy_px": 0.0},
    "configured": {},
    "far_and_pixel_edges": {"working_distance_mm": 500.0, "edge_accuracy_px": 1.0},
}


def condition_on_rank(Z: np.ndarray) -> float:
    """The largest over the smallest of the singular values that count towards the rank (numpy's
    tolerance): eq. (27)'s exact duplicate makes the plain condition number meaningless."""
    sv = np.linalg.svd(Z, compute_uv=False)
    return float(sv[0] / sv[np.linalg.matrix_rank(Z) - 1])


def identification_ablation(cfg: dict, sweep: dict) -> list[dict]:
    """Per lift normalisation and ridge rule: the lifted data's rank and condition number, the ridge and
    A's spectral radius, the held-out error at that ridge, Fig. 8's range, Fig. 9's end and Table II's
    K-MPC row on the slack cosine."""
    rows = []
    for normalisation in NORMALISATIONS:
        for rule in RIDGE_RULES:
            ident = {**cfg["identification"], "lift_normalisation": normalisation, "ridge_rule": rule}
            c = {**cfg, "identification": ident}
            model = ex.fit_model(c, sweep)
            Z = ex.lifted_data(model, sweep)
            one = ex.one_step_prediction(model, sweep)
            ver = ex.verify_mpc(model, c)
            stats = ex.error_stats(ex.tracking_errors(ex.run_cosine(c, "kmpc", "slack", model)))
            rows.append({
                "row": f"{normalisation}_{rule}", "lift_normalisation": normalisation, "ridge_rule": rule,
                "lifted_columns": Z.shape[1], "lifted_rank": int(np.linalg.matrix_rank(Z)),
                "lifted_condition_number": float(np.linalg.cond(Z)),
                "condition_number_on_rank": condition_on_rank(Z), "ridge": model.ridge,
                "spectral_radius_A": float(np.abs(model.eigenvalues).max()),
                "held_out_rmse_rad": held_out_error(
                    sweep["measured"], sweep["u"][1:], ident["legendre_order"], normalisation, model.ridge
                ),
                "one_step_error_min_rad": float(one["error"].min()),
                "one_step_error_max_rad": float(one["error"].max()),
                "verification_final_state_rad": float(ver["state"][-1]),
                "verification_final_input_rad": float(ver["input"][-1]),
                "kmpc_mean_abs_error_rad": stats["mean_abs_error_rad"],
                "kmpc_std_abs_error_rad": stats["std_abs_error_rad"],
            })  # fmt: skip
    return rows


def camera_ablation(cfg: dict) -> list[dict]:
    """Per camera setting: its tip noise, the sweep's one-step prediction range (Fig. 8) and Table II's slack
    rows, everything identified again from that camera's sweep."""
    from papers.p1_kmpc.plant import camera_noise_mm

    rows = []
    for name, change in CAMERA_SETTINGS.items():
        camera = {**cfg["plant"]["camera"], **change}
        c = {**cfg, "plant": {**cfg["plant"], "camera": camera}}
        sweep = ex.collect_sweep(c, "slack")
        model, _, stats = ex.identify_and_run_cosine(c, sweep, ex.COSINE_METHODS)
        one = ex.one_step_prediction(model, sweep)
        rows.append({
            "row": name, "working_distance_mm": camera["working_distance_mm"],
            "edge_accuracy_px": camera["edge_accuracy_px"], "tip_noise_mm": camera_noise_mm(camera),
            "ridge": model.ridge, "one_step_error_min_rad": float(one["error"].min()),
            "one_step_error_max_rad": float(one["error"].max()),
            **{f"{m}_mean_abs_error_rad": s["mean_abs_error_rad"] for m, s in stats.items()},
        })  # fmt: skip
    return rows


#: fixed ridges for the Fig. 8 and Fig. 9 rows: eq. (18) plain, through the unstable A's, the default's
#: 0.1 and one past it
FIXED_RIDGES = (0.0, 1e-4, 1e-3, 1e-2, 1e-1, 1.0)

#: the MPC's input weight next to none, beside the config's
SMALL_R = 1e-6


def ridge_ablation(cfg: dict, sweep: dict) -> list[dict]:
    """What Fig. 8's and Fig. 9's rows test: at each fixed ridge (A stable or not), with the config's input
    weight R and with R next to none, A's spectral radius, the held-out free-run error, Fig. 8's one-step
    range and Fig. 9's final state, final input and its error rate against the reference input."""
    ident = cfg["identification"]
    records, u = np.asarray(sweep["measured"], float), sweep["u"][1:]
    order, normalisation = ident["legendre_order"], ident["lift_normalisation"]
    reference_input = cfg["plant"]["wire_states"]["slack"]["slack_from_pair"]["motor_angle_rad"]
    rows = []
    for R in (cfg["mpc"]["R"], SMALL_R):
        c = {**cfg, "mpc": {**cfg["mpc"], "R": R}}
        for ridge in FIXED_RIDGES:
            model = fit_predictor(records.mean(axis=0), u, order, normalisation, ridge)
            one = ex.one_step_prediction(model, sweep)
            ver = ex.verify_mpc(model, c)
            final_input = float(ver["input"][-1])
            rows.append({
                "row": f"ridge_{ridge:g}_R_{R:g}", "ridge": ridge, "R": R,
                "spectral_radius_A": float(np.abs(model.eigenvalues).max()),
                "held_out_rmse_rad": held_out_error(records, u, order, normalisation, ridge),
                "one_step_error_min_rad": float(one["error"].min()),
                "one_step_error_max_rad": float(one["error"].max()),
                "verification_final_state_rad": float(ver["state"][-1]),
                "verification_final_input_rad": final_input,
                "verification_input_error_pct": 100.0 * abs(final_input - reference_input) / reference_input,
            })  # fmt: skip
    return rows

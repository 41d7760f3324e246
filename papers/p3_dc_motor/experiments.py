"""p3's experiments as functions of the config: step data (Sec. III-A), open-loop validation (Figs. 8, 9),
MPC tracking (Sec. III-D, Figs. 10, 11) and Table II's metrics. The rule scripts only do I/O around these.
"""

from __future__ import annotations

import numpy as np

from common.metrics import mean_abs_error, rmse, stepinfo
from common.mpc import LinearMPC, MPCController
from common.simulate import Trajectory, run_closed_loop, run_open_loop
from common.workflow import rng_for
from papers.p3_dc_motor.plant import make_plant
from papers.p3_dc_motor.predictors import load_predictor


def n_samples(duration_s: float, dt: float) -> int:
    return int(round(duration_s / dt))


def collect_step(cfg: dict) -> Trajectory:
    """Sec. III-A: full-duty step from standstill; u is recorded as PWM x 11.84 / 255 volts."""
    plant = make_plant(cfg["plant"])
    p = plant.p
    u = cfg["collect"]["pwm_duty"] * p.full_duty_voltage_v / p.pwm_levels
    n = n_samples(cfg["collect"]["duration_s"], plant.dt)
    return run_open_loop(plant, np.full(n, u), rng_for(cfg["seed"], "step_response"))


def open_loop_errors(t, y_true, y_model, transient_end_s: float, steady_start_s: float) -> dict:
    """Whole-record RMSE (Sec. IV), RMSE over the transient, mean |error| over the steady state."""
    transient, steady = t <= transient_end_s, t >= steady_start_s
    return {
        "rmse_rpm": rmse(y_model, y_true),
        "transient_rmse_rpm": rmse(y_model[transient], y_true[transient]),
        "steady_mean_abs_error_rpm": mean_abs_error(y_model[steady], y_true[steady]),
    }


def build_controller(mcfg: dict, model_path) -> MPCController:
    """The MPC of eq. (4) with one predictor; the same weights, horizon and bounds for all four."""
    A, B, C, state, _ = load_predictor(model_path)
    mpc = LinearMPC(
        A, B, C,
        horizon=mcfg["horizon"], Q=mcfg["Q"], R=mcfg["R"],
        u_min=mcfg["u_min_v"], u_max=mcfg["u_max_v"], y_min=mcfg["x_min_rpm"], y_max=mcfg["x_max_rpm"],
        soft_quadratic=mcfg["soft_penalty"], soft_linear=mcfg["soft_penalty"], eps=mcfg["solver_eps"],
    )  # fmt: skip
    return MPCController(mpc, state, offset_free=mcfg["offset_free"])


def run_mpc(cfg: dict, name: str, model_path) -> tuple[Trajectory, MPCController]:
    """Sec. III-D / Fig. 10: track the reference from standstill with one predictor."""
    plant = make_plant(cfg["plant"])
    mcfg = cfg["mpc"]
    controller = build_controller(mcfg, model_path)
    n = n_samples(mcfg["duration_s"], plant.dt)
    ref = np.full((n + 1, 1), mcfg["reference_rpm"])
    traj = run_closed_loop(plant, controller, ref, n, rng_for(cfg["seed"], f"mpc_{name}"))
    return traj, controller


def closed_loop_metrics(traj: Trajectory, scfg: dict) -> dict:
    """Table II: rise time, settling time, overshoot (MATLAB stepinfo) and RMSE against the reference."""
    y, r = traj.y[:, 0], traj.r[:, 0]
    yfinal = r[-1] if scfg["yfinal"] == "reference" else None
    info = stepinfo(traj.t, y, yfinal=yfinal, yinit=y[0], settling_threshold=scfg["settling_threshold"])
    return {
        "rise_time_s": info.rise_time,
        "settling_time_s": info.settling_time,
        "overshoot_pct": info.overshoot,
        "rmse_rpm": rmse(y, r),
    }

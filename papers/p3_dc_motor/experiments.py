"""p3's experiments as functions of the config: step data (Sec. III-A), open-loop validation (Figs. 8, 9),
MPC tracking (Sec. III-D, Figs. 10, 11) and Table II's metrics. The rule scripts only do I/O around these.
"""

from __future__ import annotations

import math

import numpy as np

from common.metrics import rmse, stepinfo
from common.mpc import KalmanMPCController, LinearMPC, MPCController
from common.outcomes import NOT_SETTLED, SETTLED, guarded, judge_run, kept_out, outcome
from common.simulate import Trajectory, run_closed_loop, run_open_loop
from common.workflow import rng_for
from papers.p3_dc_motor.plant import make_plant, speed_bound
from papers.p3_dc_motor.predictors import fit_predictors, predictor_parts


def n_samples(duration_s: float, dt: float) -> int:
    return int(round(duration_s / dt))


def with_conditions(traj: Trajectory, plant) -> Trajectory:
    """The run's bench conditions (drawn at reset) saved beside its samples."""
    traj.extras["supply_voltage_v"] = np.full(len(traj.t), plant.supply_v)
    traj.extras["friction_scale"] = np.full(len(traj.t), plant.friction_scale)
    return traj


def collect_step(cfg: dict, run: str) -> Trajectory:
    """Sec. III-A: full-duty step from standstill; u is recorded as PWM x 11.84 / 255 volts. Each run
    draws its own bench conditions (encoder phase, supply voltage, friction) from the seed."""
    plant = make_plant(cfg["plant"])
    p = plant.p
    u = cfg["collect"]["pwm_duty"] * p.full_duty_voltage_v / p.pwm_levels
    n = n_samples(cfg["collect"]["duration_s"], plant.dt)
    return with_conditions(run_open_loop(plant, np.full(n, u), rng_for(cfg["seed"], run)), plant)


def transient_end(t, y, settling_threshold: float) -> float:
    """Where a step response's transient ends and its steady state begins: its settling time (MATLAB
    stepinfo(y, t) defaults: final value = last sample, initial value 0); NaN where the response never
    moved (``StepInfo.reason``)."""
    return stepinfo(t, y, yinit=0.0, settling_threshold=settling_threshold).settling_time


def open_loop_errors(t, y_true, y_model, t_settle: float) -> dict:
    """Whole-record RMSE (Sec. IV), and RMSE over the transient (t < t_settle) and the steady state (NaN
    both where the response has no transient end: it never moved or never settled)."""
    transient = t < t_settle
    split = math.isfinite(t_settle) and 0 < transient.sum() < len(t)
    return {
        "rmse_rpm": rmse(y_model, y_true),
        "transient_rmse_rpm": rmse(y_model[transient], y_true[transient]) if split else math.nan,
        "steady_rmse_rpm": rmse(y_model[~transient], y_true[~transient]) if split else math.nan,
    }


def record_errors(record: Trajectory, simulate, settling_threshold: float) -> dict:
    """A model driven open loop by one record's input from its first measured speed, scored against that
    record (``open_loop_errors``, the transient ending at the record's own settling time, also given)."""
    t, y = record.t, record.y[:, 0]
    t_settle = transient_end(t, y, settling_threshold)
    return {**open_loop_errors(t, y, simulate(y[0], record.u[:-1, 0]), t_settle), "transient_end_s": t_settle}


def build_controller(mcfg: dict, controller: str, parts):
    """The MPC of eq. (4) with one predictor (its ``predictor_parts``) and one reading of the MPC block
    (config ``mpc.controllers``); the same weights, horizon and bounds for all four predictors."""
    A, B, C, state, _ = parts
    c = mcfg["controllers"][controller]
    mpc = LinearMPC(
        A, B, C,
        horizon=c["horizon"], Q=c["Q"], R=c["R_u"], moves=c["moves"], control_horizon=c["control_horizon"],
        R_du=c["R_du"], u_min=mcfg["u_min_v"], u_max=mcfg["u_max_v"],
        y_min=mcfg["x_min_rpm"], y_max=mcfg["x_max_rpm"],
        soft_quadratic=c["soft_quadratic"], soft_linear=c["soft_linear"], eps=mcfg["solver_eps"],
    )  # fmt: skip
    if c["estimator"] == "kalman":
        return KalmanMPCController(mpc)
    return MPCController(mpc, state, offset_free=True)


#: how the MPC runs draw the bench (config ``mpc.draws``): ``shared``, one draw of the run's conditions
#: (supply, friction, encoder phase) per seed for every predictor and every reading of the MPC block (the
#: paper's one motor, common random numbers); ``per_predictor``, each run its own draw (a reading)
MPC_DRAWS = ("shared", "per_predictor")


def mpc_stream(cfg: dict, controller: str, name: str) -> str:
    """The random stream an MPC run draws its bench from (``MPC_DRAWS``)."""
    draws = cfg["mpc"]["draws"]
    if draws not in MPC_DRAWS:
        raise ValueError(f"mpc.draws must be one of {MPC_DRAWS}, got {draws!r}")
    return "mpc" if draws == "shared" else f"mpc_{controller}_{name}"


def run_mpc(cfg: dict, controller: str, name: str, parts) -> tuple[Trajectory, object]:
    """Sec. III-D / Fig. 10: track the reference from standstill with one predictor (its parts), on the
    bench drawn by ``mpc_stream``."""
    plant = make_plant(cfg["plant"])
    mcfg = cfg["mpc"]
    ctrl = build_controller(mcfg, controller, parts)
    n = n_samples(mcfg["duration_s"], plant.dt)
    ref = np.full((n + 1, 1), mcfg["reference_rpm"])
    traj = run_closed_loop(plant, ctrl, ref, n, rng_for(cfg["seed"], mpc_stream(cfg, controller, name)))
    return with_conditions(traj, plant), ctrl


def step_metrics(t, y, r, scfg: dict, yfinal: str | None = None, rmse_from_s: float | None = None) -> dict:
    """Table II: rise time, settling time, overshoot (MATLAB stepinfo) and RMSE against the reference,
    by the readings of config ``stepinfo`` unless given here."""
    yfinal = scfg["yfinal"] if yfinal is None else yfinal
    rmse_from_s = scfg["rmse_from_s"] if rmse_from_s is None else rmse_from_s
    final = r[-1] if yfinal == "reference" else None
    info = stepinfo(t, y, yfinal=final, yinit=0.0, settling_threshold=scfg["settling_threshold"])
    window = t >= rmse_from_s - 1e-9
    return {
        "rise_time_s": info.rise_time,
        "settling_time_s": info.settling_time,
        "overshoot_pct": info.overshoot,
        "rmse_rpm": rmse(y[window], r[window]),
    }


def closed_loop_metrics(traj: Trajectory, scfg: dict) -> dict:
    """Table II's row of one run: the metrics on the measured speed (what the paper's scope saw) and,
    beside them, on the true output-shaft speed at the same samples."""
    r = traj.r[:, 0]
    measured = step_metrics(traj.t, traj.y[:, 0], r, scfg)
    true = step_metrics(traj.t, traj.extras["output_speed_rpm"], r, scfg)
    return {**measured, **{f"true_{k}": v for k, v in true.items()}}


def mpc_outcome(cfg: dict, traj: Trajectory, metrics: dict) -> dict:
    """What became of an MPC run (``common.outcomes``): diverged where the true output speed left the
    motor's physical bound (``plant.speed_bound`` at the run's supply), else settled where the measured
    speed's settling time is finite (Table II's own metric), not settled otherwise; the reason names each
    speed, measured or true, whose metrics stepinfo could not compute (a step of no size: the loop
    stalled on stiction)."""
    bound = speed_bound(make_plant(cfg["plant"]).p, float(traj.extras["supply_voltage_v"][0]))
    result = judge_run(traj.extras["output_speed_rpm"], bound, math.isfinite(metrics["settling_time_s"]))
    r = traj.r[:, 0]
    final = r[-1] if cfg["stepinfo"]["yfinal"] == "reference" else None
    speeds = {"measured speed": traj.y[:, 0], "true speed": traj.extras["output_speed_rpm"]}
    reasons = [f"{name}: {why}" for name, y in speeds.items()
               if (why := stepinfo(traj.t, y, yfinal=final, yinit=0.0).reason)]  # fmt: skip
    if not reasons or result["outcome"] not in (SETTLED, NOT_SETTLED):
        return result
    return outcome(result["outcome"], "; ".join(filter(None, [result["reason"], *reasons])))


#: Table II's metrics of one run (``closed_loop_metrics``), measured and true
TABLE2_METRICS = tuple(f"{kind}{k}" for kind in ("", "true_")
                       for k in ("rise_time_s", "settling_time_s", "overshoot_pct", "rmse_rpm"))  # fmt: skip


def fit_and_validate(cfg: dict) -> tuple[Trajectory, Trajectory, dict]:
    """Both step runs under ``cfg`` and the four predictors fitted on the identification run: the
    identification run, the validation run and {predictor: (its ``predictor_parts``, its open-loop
    prediction of the validation run from that run's input)} (Sec. III-C, IV)."""
    identification, validation = collect_step(cfg, "step_response"), collect_step(cfg, "validation_step")
    fitted = {}
    for name, model in fit_predictors(cfg, identification).items():
        parts = predictor_parts(model)
        fitted[name] = (parts, parts[4](validation.y[0, 0], validation.u[:-1, 0]))
    return identification, validation, fitted


def seed_row(cfg: dict, seed: int) -> dict:
    """One seed of the sweep: both step runs drawn, the four predictors fitted, their open-loop errors on
    the validation run and on the identification record itself, and Table II's metrics of their MPC runs
    with the paper's controller (on one bench draw, ``mpc_stream``), each MPC run's outcome
    (``mpc_outcome``; a failed solver's run has no numbers); ``tables`` holds the numbers keyed as the
    claims' ``uses`` read them, ``outcomes`` the runs' outcomes keyed the same (common.seeds)."""
    cfg = {**cfg, "seed": int(seed)}
    identification, validation, fitted = fit_and_validate(cfg)
    t, y = validation.t, validation.y[:, 0]
    threshold = cfg["validation"]["settling_threshold"]
    t_settle = transient_end(t, y, threshold)
    open_loop, on_identification, table2, outcomes, row = {}, {}, {}, {}, {"seed": int(seed)}
    for name, (parts, prediction) in fitted.items():
        open_loop[name] = open_loop_errors(t, y, prediction, t_settle)
        on_identification[name] = record_errors(identification, parts[4], threshold)
        result, failed = guarded(run_mpc, cfg, cfg["mpc"]["paper_controller"], name, parts)
        if failed is None:
            metrics = closed_loop_metrics(result[0], cfg["stepinfo"])
            outcomes[name] = mpc_outcome(cfg, result[0], metrics)
            table2[name] = kept_out(metrics, outcomes[name])
        else:
            outcomes[name], table2[name] = failed, dict.fromkeys(TABLE2_METRICS, math.nan)
        row[f"{name}_open_loop_rmse_rpm"] = open_loop[name]["rmse_rpm"]
        row |= {f"{name}_{k}": table2[name][k] for k in ("rise_time_s", "settling_time_s", "overshoot_pct",
                                                          "rmse_rpm")}  # fmt: skip
    row["tables"] = {"tables/open_loop_rmse.csv": open_loop, "tables/table2_closed_loop.csv": table2,
                     "tables/open_loop_identification_rmse.csv": on_identification}  # fmt: skip
    row["outcomes"] = {"tables/table2_closed_loop.csv": outcomes}
    return row

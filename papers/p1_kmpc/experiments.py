"""p1's experiments as functions of the config (Secs. IV-B to IV-E); rule scripts only do I/O around them.

Run convention: in a closed-loop run the command u[k] aims at the reference r[k], the plant settles, and
the camera's y[k+1] is compared with r[k] (``tracking_errors``).
"""

from __future__ import annotations

import numpy as np

from common.kinematics import planar_arc_angle, planar_arc_tip
from common.koopman import KoopmanPredictor
from common.metrics import mean_abs_error, std_abs_error
from common.simulate import Trajectory, run_closed_loop, run_open_loop
from common.workflow import rng_for
from papers.p1_kmpc.methods import (
    Method1,
    NNInverse,
    SelectiveController,
    fit_kmpc_model,
    kmpc_controller,
    kmpc_first_input,
    sweep_signal,
)
from papers.p1_kmpc.plant import make_plant

COSINE_METHODS = ("method1", "nn", "kmpc")
TARGET_METHODS = ("method1", "kmpc")


def method1(cfg: dict) -> Method1:
    """Method 1 with the design geometry of config's ``method1`` block (eq. 6's r and R1; the plant's are
    the built ones, equal by default: README)."""
    return Method1(cfg["method1"]["wire_offset_mm"], cfg["method1"]["reel_radius_mm"])


def sweep_rad(cfg: dict) -> np.ndarray:
    return sweep_signal() / cfg["identification"]["pulses_per_rad"]


def collect_repeated(cfg: dict, wire_state: str, u: np.ndarray, name: str) -> dict[str, np.ndarray]:
    """The motor commands ``u`` played ``repetitions`` times back to back on the plant; the angle measured
    after each command per repetition (``measured``), their mean (the data, Sec. IV-C: "the average values
    are used") and the true angles."""
    reps = cfg["identification"]["repetitions"]
    traj = run_open_loop(make_plant(cfg["plant"], wire_state), np.tile(u, reps), rng_for(cfg["seed"], name))
    measured = traj.y[1:, 0].reshape(reps, len(u))  # the angle after each command
    true = traj.extras["phi_rad"][1:].reshape(reps, len(u))
    return {"u": u, "measured": measured, "mean": measured.mean(axis=0), "true": true}


def collect_sweep(cfg: dict, wire_state: str) -> dict[str, np.ndarray]:
    """Sec. IV-C: the eq. (29) sweep, ``repetitions`` times; the averaged angles are the data."""
    return collect_repeated(cfg, wire_state, sweep_rad(cfg), f"sweep_{wire_state}")


def collect_random_steps(cfg: dict) -> dict[str, np.ndarray]:
    """The excitation ablation (not in the paper): ``random_steps`` motor angles drawn uniformly in
    +-u_max, played ``repetitions`` times as the sweep is; the same keys as ``collect_sweep``, so the same
    fits (and the same ridge rule) apply."""
    n, u_max = cfg["excitation_ablation"]["random_steps"], cfg["mpc"]["u_max_rad"]
    u = rng_for(cfg["seed"], "random_steps_input").uniform(-u_max, u_max, n)
    return collect_repeated(cfg, "slack", u, "random_steps")


def identification_pairs(sweep: dict) -> tuple[np.ndarray, np.ndarray]:
    """x[k] (angle after command k) and the command u[k+1] that moves it to x[k+1]: 80 snapshot pairs."""
    return sweep["mean"], sweep["u"][1:]


def lifted_data(model: KoopmanPredictor, sweep: dict) -> np.ndarray:
    """The lifted snapshot matrix of the fit (the regressors of eq. 15, without u)."""
    x, _ = identification_pairs(sweep)
    return model.lift(x[:-1, None])


def fit_nn(cfg: dict, sweep: dict):
    """Sec. IV-D: 80 samples, angle in, motor angle out, 10 hidden neurons, Levenberg-Marquardt."""
    from common.lm import train_lm  # torch: imported by the rules that train, not by every rule

    c = cfg["nn"]
    x, u = sweep["mean"][1:], sweep["u"][1:]
    return train_lm(
        x[:, None],
        u[:, None],
        c["hidden"],
        rng_for(cfg["seed"], "nn"),
        max_epochs=c["max_epochs"],
        val_fraction=c["val_fraction"],
        test_fraction=c["test_fraction"],
    )


def one_step_prediction(model: KoopmanPredictor, sweep: dict) -> dict[str, np.ndarray]:
    """Fig. 8: x_hat[k+1] = C (A Y(x[k]) + B u[k]) on the identification data."""
    x, u = identification_pairs(sweep)
    pred = model.one_step(x[:-1, None], u[:, None])[:, 0]
    return {"measured": x[1:], "predicted": pred, "error": pred - x[1:]}


def kmpc_receding(cfg: dict, model: KoopmanPredictor):
    """Fig. 9's receding steps on the model (``methods.RecedingInverse``)."""
    v = cfg["verification"]
    return kmpc_controller(model, cfg["mpc"], v["receding_steps"], v["relift"])


def kmpc(cfg: dict, model: KoopmanPredictor):
    """The command K-MPC sends to the motor (config's ``mpc.command``): the last input of Fig. 9's
    receding steps (``receding_inverse``, Secs. IV-C to IV-E) or the first input of one solve from the
    lifted measurement (``first_input``, Sec. III-B 2)."""
    if cfg["mpc"]["command"] == "first_input":
        return kmpc_first_input(model, cfg["mpc"])
    return kmpc_receding(cfg, model)


def fit_model(cfg: dict, sweep: dict) -> KoopmanPredictor:
    """The K-MPC predictor from the slack sweep's repetitions (eqs. 18, 26, 27; ridge by config's rule)."""
    return fit_kmpc_model(sweep["measured"], sweep["u"][1:], cfg["identification"])


def verify_mpc(model: KoopmanPredictor, cfg: dict) -> dict[str, np.ndarray]:
    """Fig. 9: receding-horizon MPC on the identified model itself, from the initial to the target angle."""
    v = cfg["verification"]
    states, inputs = kmpc_receding(cfg, model).plan(v["initial_rad"], v["target_rad"])
    return {"state": states, "input": inputs}


def tracking_errors(traj: Trajectory) -> np.ndarray:
    """y[k+1] - r[k]: the settled angle after each command against the reference that command aimed at."""
    return traj.y[1:, 0] - traj.r[:-1, 0]


def validate_tight(cfg: dict) -> Trajectory:
    """Sec. IV-B / Fig. 6: motor angles -pi/9..pi/9 in pi/180 steps on the tight plant (open loop)."""
    v = cfg["validation_tight"]
    u = np.arange(v["motor_min_rad"], v["motor_max_rad"] + v["motor_step_rad"] / 2, v["motor_step_rad"])
    return run_open_loop(make_plant(cfg["plant"], "tight"), u, rng_for(cfg["seed"], "fig6"))


def failed_run(reference) -> Trajectory:
    """A run a solver or numerical error stopped (``common.outcomes``): its reference, NaN for every
    measurement and command, so that every table row computed from it is NaN; its outcome says why."""
    r = np.asarray(reference, float).reshape(len(reference), -1)
    nan = np.full_like(r, np.nan)
    return Trajectory(t=np.arange(len(r), dtype=float), r=r, y=nan, u=nan.copy())


def tight_validation_errors(cfg: dict, traj: Trajectory) -> dict[str, np.ndarray]:
    """Fig. 6: Method 1's angle for each motor angle vs the measured angle, and the tip positions (eq. 1)."""
    u = traj.u[:-1, 0]
    theory = u / -method1(cfg).ratio
    measured = traj.y[1:, 0]
    L = cfg["plant"]["length_mm"]
    p_theory, p_measured = planar_arc_tip(L, theory), planar_arc_tip(L, measured)
    return {
        "motor": u,
        "theory": theory,
        "measured": measured,
        "angle_error": np.abs(measured - theory),
        "p_theory": p_theory,
        "p_measured": p_measured,
        "displacement_error": np.linalg.norm(p_measured - p_theory, axis=1),
    }


def cosine_reference(cfg: dict) -> np.ndarray:
    """Eq. (30) for i = 1..steps, padded with one NaN (no command follows the last measurement)."""
    c = cfg["cosine"]
    i = np.arange(1, c["steps"] + 1)
    ref = -np.deg2rad(c["amplitude_deg"]) * np.cos(np.pi / 18 * i)
    return np.append(ref, np.nan)[:, None]


def controller_for(cfg: dict, method: str, kmpc_model=None, nn=None):
    if method == "method1":
        return method1(cfg)
    if method == "nn":
        return NNInverse(nn)
    if method == "kmpc":
        return kmpc(cfg, kmpc_model)
    if method == "kmpc_first_input":
        return kmpc_first_input(kmpc_model, cfg["mpc"])
    if method == "branch_oracle":
        return BranchOracle(make_plant(cfg["plant"], "slack"), cfg["mpc"]["u_max_rad"])
    raise ValueError(
        f"unknown method {method!r}; allowed: method1, nn, kmpc, kmpc_first_input, branch_oracle"
    )


#: how the compared runs draw the camera's noise (config ``cosine.draws``, ``targets.draws``): ``shared``,
#: one noise sequence per seed and run family for every method (the paper's one rig, common random
#: numbers); ``per_method``, each method's run its own (a reading)
DRAWS = ("shared", "per_method")


def run_stream(section: dict, family: str, method: str) -> str:
    """The random stream a compared run draws from: ``family`` (e.g. 'cosine_slack') shared by every
    method, or ``family`` with the method's name in it, by the section's ``draws`` (``DRAWS``)."""
    if section["draws"] not in DRAWS:
        raise ValueError(f"draws must be one of {DRAWS}, got {section['draws']!r}")
    if section["draws"] == "shared":
        return family
    head, _, tail = family.partition("_")
    return f"{head}_{method}_{tail}" if tail else f"{head}_{method}"


def run_cosine(cfg: dict, method: str, wire_state: str, kmpc_model=None, nn=None) -> Trajectory:
    """Sec. IV-D / Fig. 10: the cosine reference of eq. (30), from a straight tube, on the noise of
    ``run_stream``."""
    ref = cosine_reference(cfg)
    plant = make_plant(cfg["plant"], wire_state)
    ctl = controller_for(cfg, method, kmpc_model, nn)
    stream = run_stream(cfg["cosine"], f"cosine_{wire_state}", method)
    return run_closed_loop(plant, ctl, ref, len(ref) - 1, rng_for(cfg["seed"], stream))


def identify_and_run_cosine(cfg: dict, data: dict, methods) -> tuple[KoopmanPredictor, object, dict]:
    """Table II's recipe on any identification data (``collect_sweep`` or ``collect_random_steps``): the
    K-MPC predictor and the NN fitted on ``data``, then the slack cosine run with each of ``methods``;
    returns the predictor, the net and each method's ``error_stats``."""
    model, net = fit_model(cfg, data), fit_nn(cfg, data)
    stats = {m: error_stats(tracking_errors(run_cosine(cfg, m, "slack", model, net))) for m in methods}
    return model, net, stats


def random_targets(cfg: dict) -> dict[str, np.ndarray]:
    """Sec. IV-E: "twenty-one sets of distal positions are randomly selected", then the angle of each by
    eq. (3). A 1-DoF tip's workspace is the curve of eq. (1)'s tips for |phi| <= max_abs_angle_rad; the
    positions are drawn uniformly along its length."""
    t, L = cfg["targets"], cfg["plant"]["length_mm"]
    grid = np.linspace(-t["max_abs_angle_rad"], t["max_abs_angle_rad"], 2001)
    along = np.concatenate(
        [[0.0], np.cumsum(np.linalg.norm(np.diff(planar_arc_tip(L, grid), axis=0), axis=1))]
    )
    drawn = rng_for(cfg["seed"], "targets").uniform(0.0, along[-1], t["count"])
    tip = planar_arc_tip(L, np.interp(drawn, along, grid))
    return {"tip": tip, "angle": planar_arc_angle(tip[:, 0], tip[:, 1])}


def targets_reference(cfg: dict) -> np.ndarray:
    """Fig. 11's reference, (targets + 1, 1): the targets one after another, then NaN (no command follows
    the last measurement)."""
    return np.append(random_targets(cfg)["angle"], np.nan)[:, None]


def run_targets(cfg: dict, method: str, kmpc_model=None) -> Trajectory:
    """Sec. IV-E / Fig. 11: the targets one after another on the slack plant, on the noise of
    ``run_stream``."""
    ref = targets_reference(cfg)
    plant = make_plant(cfg["plant"], "slack")
    ctl = controller_for(cfg, method, kmpc_model)
    stream = run_stream(cfg["targets"], "targets", method)
    return run_closed_loop(plant, ctl, ref, len(ref) - 1, rng_for(cfg["seed"], stream))


def target_errors(cfg: dict, traj: Trajectory) -> dict[str, np.ndarray]:
    """Fig. 11: |angle error|, and |x|, |y| errors of the tip computed from the measured angle by eq. (1)."""
    L = cfg["plant"]["length_mm"]
    target, measured = traj.r[:-1, 0], traj.y[1:, 0]
    d = np.abs(planar_arc_tip(L, measured) - planar_arc_tip(L, target))
    return {"angle": np.abs(measured - target), "x": d[:, 0], "y": d[:, 1]}


def selective_controller(cfg: dict) -> SelectiveController:
    """Fig. 4 with no Koopman operator yet: it identifies one itself if it finds the wires slack."""
    c = cfg["identification"]
    return SelectiveController(
        method1(cfg),
        u_max=cfg["mpc"]["u_max_rad"],
        slack_tolerance=cfg["selective"]["slack_tolerance"],
        sweep_rad=sweep_rad(cfg),
        repetitions=c["repetitions"],
        fit_model=lambda records, u: fit_kmpc_model(records, u[1:], c),
        make_kmpc=lambda model: kmpc(cfg, model),
    )


def run_selective(cfg: dict, wire_state: str) -> tuple[Trajectory, SelectiveController]:
    """The selective scheme on the cosine reference; its probe and identification steps come first."""
    ctl = selective_controller(cfg)
    ref_cos = cosine_reference(cfg)
    n_setup = 1 + (len(ctl.sweep) * ctl.repetitions if wire_state == "slack" else 0)  # probe, sweep
    ref = np.vstack([np.full((n_setup, 1), np.nan), ref_cos])
    plant = make_plant(cfg["plant"], wire_state)
    traj = run_closed_loop(plant, ctl, ref, len(ref) - 1, rng_for(cfg["seed"], f"selective_{wire_state}"))
    return traj, ctl


class BranchOracle:
    """A bound, not a method: the motor angle on the loop branch that reaches r from the measured side,
    computed from the plant's own equations (``motor_angle_on_branch``), within +-u_max. What a
    controller that knows the hysteresis and uses the measurement could at best do."""

    def __init__(self, plant, u_max: float):
        self.plant, self.u_max = plant, float(u_max)

    def reset(self) -> None:
        pass

    def step(self, y, r) -> np.ndarray:
        y0, r0 = float(np.asarray(y).reshape(-1)[0]), float(np.asarray(r).reshape(-1)[0])
        direction = 1 if r0 < y0 else -1  # phi must fall: the motor turns up
        u = self.plant.motor_angle_on_branch(r0, direction)
        return np.array([np.clip(u, -self.u_max, self.u_max)])


def inverse_maps(cfg: dict, model: KoopmanPredictor, net, offset_rad: float = 0.1, points: int = 41):
    """The motor angle each method commands for a reference angle r, beside the slack loop's branches.

    Why K-MPC and the NN tie in Table II (README): K-MPC's command is asked for twice, with the tube
    measured ``offset_rad`` above and below r; after the receding steps of Fig. 9 the stable predictor
    has forgotten where it started, so the two commands agree and K-MPC, like the NN and Method 1, is a
    static inverse r -> u. The loop's branches (``motor_angle_on_branch``) are what a hysteresis-aware
    inverse would need; a static one can at best sit between them.
    """
    amplitude = np.deg2rad(cfg["cosine"]["amplitude_deg"])
    r = np.linspace(-amplitude, amplitude, points)
    plant = make_plant(cfg["plant"], "slack")
    k, m1, nn = kmpc(cfg, model), method1(cfg), NNInverse(net)
    return {
        "reference": r,
        "branch_rising": np.array([plant.motor_angle_on_branch(x, 1) for x in r]),
        "branch_falling": np.array([plant.motor_angle_on_branch(x, -1) for x in r]),
        "method1": np.array([m1.step(None, [x])[0] for x in r]),
        "nn": np.array([nn.step(None, [x])[0] for x in r]),
        "kmpc_from_above": np.array([k.step([x + offset_rad], [x])[0] for x in r]),
        "kmpc_from_below": np.array([k.step([x - offset_rad], [x])[0] for x in r]),
        "offset_rad": np.float64(offset_rad),
    }


def inverse_map_summary(maps: dict[str, np.ndarray]) -> list[dict]:
    """Per method: how much its command moves with the measured angle, and its RMS distance (motor rad)
    from the loop's midline, beside the loop's half width: the distance to the branch the motor needs."""
    mid = (maps["branch_rising"] + maps["branch_falling"]) / 2
    half_width = (maps["branch_rising"] - maps["branch_falling"]) / 2

    def rms(a):
        return float(np.sqrt(np.mean(np.square(a))))

    rows = []
    for m, below, above in (
        ("method1", maps["method1"], maps["method1"]),
        ("nn", maps["nn"], maps["nn"]),
        ("kmpc", maps["kmpc_from_below"], maps["kmpc_from_above"]),
    ):
        command = (below + above) / 2
        rows.append(
            {
                "row": m,
                "command_change_per_rad_of_measured_angle": round(  # to 1e-6: the solver's eps is 1e-8
                    float(np.mean(np.abs(above - below)) / (2 * maps["offset_rad"])), 6
                ),
                "rms_from_loop_midline_rad": rms(command - mid),
            }
        )
    rows.append(
        {
            "row": "loop_half_width",
            "command_change_per_rad_of_measured_angle": float("nan"),
            "rms_from_loop_midline_rad": rms(half_width),
        }
    )
    return rows


def error_stats(errors: np.ndarray) -> dict[str, float]:
    """Table II: mean and standard deviation of the absolute angle error."""
    e = errors[np.isfinite(errors)]
    return {"mean_abs_error_rad": mean_abs_error(e, 0.0), "std_abs_error_rad": std_abs_error(e, 0.0)}

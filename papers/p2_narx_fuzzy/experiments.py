"""p2's experiments as functions of the config (Secs. 3, 4, 5); rule scripts only do I/O around them."""

from __future__ import annotations

import numpy as np

from common.metrics import rmse
from common.nn import input_jacobian
from common.outcomes import guarded, judge_run, kept_out
from common.relay import RelayCycle, relay_experiment
from common.simulate import Trajectory, run_closed_loop, run_open_loop
from common.sine_test import sine_crossover
from common.workflow import rng_for
from papers.p2_narx_fuzzy.fuzzy import TaskSpacePID
from papers.p2_narx_fuzzy.narx import (
    NarxPlant,
    fit_arx,
    fit_narx,
    free_run,
    one_step,
    regressors,
    static_gain,
)
from papers.p2_narx_fuzzy.plant import TendonArm, distance_from_base, make_plant, reach_bound
from papers.p2_narx_fuzzy.registry import GAIN_ABLATIONS


def multisine(
    cfg: dict, rng: np.random.Generator, inputs: int = 6
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eq. (1) per servo (``inputs`` of them; the arm has six): sum of sines with log-uniform frequencies in
    the band and random phases.

    Returns the signals (samples, inputs) [deg], their frequencies (inputs, n) [Hz] and amplitudes
    (inputs, n) [deg].
    """
    e = cfg["excitation"]
    dt = cfg["plant"]["sample_time_s"]
    t = np.arange(e["samples"]) * dt
    n = e["sines_per_servo"]
    f = np.exp(rng.uniform(np.log(e["min_frequency_hz"]), np.log(e["max_frequency_hz"]), (inputs, n)))
    phase = rng.uniform(0, 2 * np.pi, (inputs, n))
    A = np.full((inputs, n), e["amplitude_deg"] / n)
    q = e["centre_deg"] + np.einsum(
        "ij,tij->ti", A, np.sin(2 * np.pi * f[None] * t[:, None, None] + phase[None])
    )
    return q, f, A


def open_loop_record(plant, q: np.ndarray, rng: np.random.Generator) -> dict[str, np.ndarray]:
    """The goals q sent to ``plant`` one per sample and its outputs: x[k] is measured after q[k] (k >= 1)
    has been applied for one sample; x[0] is measured at the start, where q[0] stands for the rest state."""
    traj = run_open_loop(plant, q[1:], rng)
    tip = {"tip": traj.extras["tip_mm"]} if "tip_mm" in traj.extras else {}  # the true tip, if any
    return {"q": q, "x": traj.y, "t": traj.t, **tip}


#: the three records of Sec. 3.3-3.4, each an independent draw of the same multi-sine design: the network
#: trains on the first, its validation stop watches the second, its errors are reported on the third
RECORDS = ("training", "validation", "test")


def collect(cfg: dict, record: str) -> dict[str, np.ndarray]:
    """A multi-sine record on the arm (``record`` one of ``RECORDS``: independent draws)."""
    q, f, A = multisine(cfg, rng_for(cfg["seed"], f"excitation_{record}"))
    data = open_loop_record(make_plant(cfg["plant"]), q, rng_for(cfg["seed"], f"camera_{record}"))
    return data | {"frequencies_hz": f, "amplitudes_deg": A}


def narx_io(record: dict) -> tuple[np.ndarray, np.ndarray]:
    """(q(k), x(k)) of a record: x(k) is measured after the goal q(k) has been sent and the arm has moved
    for one sample, so x(k) depends on q(k), q(k-1), ... (how much on q(k) is the arm's, the servos'
    speed and the bending mode's); which of them the regressor takes is ``narx.current_input``."""
    return record["q"], record["x"]


def train(cfg: dict, record: dict, validation: dict, progress=None):
    """Table II's 18-10-3 NARX network (Sec. 3.3: a cascade-forward net, CFFNN, by default), trained by
    Levenberg-Marquardt on all of the training record's pairs with the validation stop on the separate
    validation record (``division: separate_record``), or on a random 70/15/15 division of the training
    record alone (``division: random``)."""
    c = cfg["narx"]
    q, x = narx_io(record)
    separate = None
    if c["division"] == "separate_record":
        separate = regressors(*narx_io(validation), delays=c["delays"], current_input=c["current_input"])
    return fit_narx(q, x, c["hidden"], rng_for(cfg["seed"], "narx"), c["current_input"],
                    max_epochs=c["max_epochs"],
                    val_fraction=c["val_fraction"], test_fraction=c["test_fraction"],
                    progress=progress, cascade=c["network"] == "cascade", validation=separate)  # fmt: skip


def validate(cfg: dict, net, record: dict) -> dict[str, np.ndarray]:
    """Figs. 10-12: one-step (series-parallel) and free-run (parallel) estimates of a record."""
    q, x, current = *narx_io(record), cfg["narx"]["current_input"]
    return {"measured": x, "one_step": one_step(net, q, x, current),
            "free_run": free_run(net, q, x[:2], current)}  # fmt: skip


def arx_baseline(cfg: dict, record: dict):
    """The linear ARX of ``narx.fit_arx`` on the training record, with the NARX's lags."""
    c = cfg["narx"]
    return fit_arx(*narx_io(record), delays=c["delays"], current_input=c["current_input"])


def fit_rows(cfg: dict, models: dict, records: dict) -> tuple[list[dict], dict[str, np.ndarray]]:
    """The NARX table: per model (``narx`` the network, ``arx`` the linear baseline) and record, one step
    ahead and in free run, RMSE and R per axis; rows ``<record>_<mode>_<axis>`` for the network,
    ``arx_<record>_<mode>_<axis>`` for the baseline; and the estimates, keyed alike."""
    rows, estimates = [], {}
    for model, m in models.items():
        prefix = "" if model == "narx" else f"{model}_"
        for name, record in records.items():
            est = validate(cfg, m, record)
            estimates |= {f"{prefix}{name}_{k}": v for k, v in est.items()}
            for mode in ("one_step", "free_run"):
                q = fit_quality(est["measured"], est[mode])
                rows += [{"row": f"{prefix}{name}_{mode}_{axis}", "model": model, "record": name,
                          "mode": mode, "axis": axis, "rmse_mm": float(q["rmse_mm"][i]),
                          "R": float(q["R"][i])}
                         for i, axis in enumerate("xyz")]  # fmt: skip
    return rows, estimates


def fit_quality(measured: np.ndarray, estimated: np.ndarray) -> dict[str, np.ndarray]:
    """Per axis: RMSE [mm] and the regression's R (Pearson correlation, as MATLAB's plotregression)."""
    m, e = measured[2:], estimated[2:]
    return {"rmse_mm": np.array([rmse(m[:, i], e[:, i]) for i in range(3)]),
            "R": np.array([np.corrcoef(m[:, i], e[:, i])[0, 1] for i in range(3)])}  # fmt: skip


def arm_at_home(cfg: dict) -> TendonArm:
    """The simulated arm settled at the servos' home goals (the excitation's centre)."""
    arm = make_plant(cfg["plant"])
    arm.reset(rng_for(cfg["seed"], "home"))
    for _ in range(40):
        arm.step(np.full(6, cfg["excitation"]["centre_deg"]))
    return arm


def narx_plant(cfg: dict, net, x_start: np.ndarray) -> NarxPlant:
    """The identified model as the loop's plant, at rest at the home goals, started from x_start (the
    arm's measured tip there) and run to its own steady state."""
    q_home = np.full(6, cfg["excitation"]["centre_deg"])
    dt, current = cfg["plant"]["sample_time_s"], cfg["narx"]["current_input"]
    x_home = NarxPlant(net, dt, q_home, x_start, current).steady_state(q_home)
    return NarxPlant(net, dt, q_home, x_home, current)


def damped_pinv(J: np.ndarray, damping: float) -> np.ndarray:
    """J^T (J J^T + damping I)^-1: the pseudo-inverse the controller maps task space to servos with
    (damping 0: the Moore-Penrose pseudo-inverse)."""
    if damping == 0:
        return np.linalg.pinv(J)
    return J.T @ np.linalg.inv(J @ J.T + damping * np.eye(J.shape[0]))


def ultimate_gain(A1, A2, B1, B2, Jp, dt: float, axis: int | None, k_max: float = 1e6) -> tuple[float, float]:
    """Ku and Tu of one axis' proportional loop through the linearised model (Ziegler-Nichols' test).

    x(k) = A1 x(k-1) + A2 x(k-2) + B1 q(k-1) + B2 q(k-2) with q = q_home + Jp g and g = -K S x, S picking
    the axis (the others open; axis None: all three at once): the state [x(k-1), x(k-2), g(k-1), g(k-2)]
    evolves by M(K). Ku is the
    gain at which M's spectral radius reaches 1 (bisection), Tu = 2 pi dt / angle of the eigenvalue that
    crosses (2 dt when it crosses at -1, the Nyquist frequency). (inf, nan) if no gain up to k_max does.
    """
    I3, Z3 = np.eye(3), np.zeros((3, 3))
    S = np.eye(3) if axis is None else np.diag(np.eye(3)[axis])
    row_x = np.hstack([A1, A2, B1 @ Jp, B2 @ Jp])

    def loop(K):
        return np.vstack([row_x, np.hstack([I3, Z3, Z3, Z3]), -K * S @ row_x, np.hstack([Z3, Z3, I3, Z3])])

    def radius(K):
        return np.abs(np.linalg.eigvals(loop(K))).max()

    if radius(0.0) >= 1.0:
        raise ValueError("the identified model is not stable at home: no ultimate gain")
    lo, hi = 0.0, 1.0
    while radius(hi) < 1.0:
        if hi > k_max:
            return np.inf, np.nan
        hi *= 2.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if radius(mid) < 1.0 else (lo, mid)
    lam = np.linalg.eigvals(loop(hi))
    crossing = lam[np.argmax(np.abs(lam))]
    angle = abs(np.angle(crossing))
    return hi, (2 * np.pi * dt / angle if angle > 1e-9 else np.inf)


def linearised_ultimate_gains(net, q_home: np.ndarray, x_home: np.ndarray, dt: float, damping: float,
                              mode: str = "per_axis"):  # fmt: skip
    """Ku, Tu per axis (arrays of 3) at home, of the identified model linearised there behind the
    pseudo-inverse of its static Jacobian. ``per_axis``: each axis' loop through the damped J^+ (the loop
    the controller closes); ``common_undamped``: one Ku, Tu for the three axes fed back together through
    the undamped J^+, repeated per axis."""
    D = input_jacobian(net, np.concatenate([q_home, q_home, x_home, x_home]))
    B1, B2, A1, A2 = D[:, :6], D[:, 6:12], D[:, 12:15], D[:, 15:18]
    J = static_gain(net, q_home, x_home)
    if mode == "common_undamped":
        ku, tu = ultimate_gain(A1, A2, B1, B2, damped_pinv(J, 0.0), dt, None)
        return np.full(3, ku), np.full(3, tu)
    Jp = damped_pinv(J, damping)
    ku, tu = zip(*(ultimate_gain(A1, A2, B1, B2, Jp, dt, axis) for axis in range(3)), strict=True)
    return np.array(ku), np.array(tu)


#: where Ku and Tu come from (config ``control.ultimate_cycle``): a relay experiment on the simulated arm
#: (as ZTI would run it on the rig), the same experiment on the identified model, the model linearised, or
#: sine tests on the arm at its phase crossover (``common.sine_test``)
ULTIMATE_CYCLES = ("relay_arm", "relay_narx", "narx_linearised", "sine_arm")


def relay_cycles(cfg: dict, net, plant_kind: str) -> list[RelayCycle]:
    """The relay experiment (``common.relay``) on each axis at home, on the simulated arm or on the
    identified model: the relay's +-d [mm] on one axis' task-space output, mapped to the servos through
    the controller's damped J^+ at home (the loop the PID closes, the other axes open), goals clipped to
    the servo range, about the tip measured at home."""
    c, dt = cfg["control"], cfg["plant"]["sample_time_s"]
    q_home, x_home = home_of(cfg, net)
    Jp = damped_pinv(static_gain(net, q_home, x_home), c["jacobian_damping"])
    cycles = []
    for axis in range(3):
        arm = arm_at_home(cfg)
        plant = _Continue(arm) if plant_kind == "arm" else narx_plant(cfg, net, arm.tip())
        y0 = plant.reset(rng_for(cfg["seed"], f"relay_{plant_kind}_{axis}"))[axis]

        def step(u, axis=axis, plant=plant):
            return plant.step(np.clip(q_home + Jp[:, axis] * u, c["servo_min_deg"], c["servo_max_deg"]))[axis]

        cycles.append(relay_experiment(step, y0, y0, c["relay_amplitude_mm"], c["relay_hysteresis_mm"],
                                       c["relay_samples"], dt))  # fmt: skip
    return cycles


def sine_cycles(cfg: dict, net) -> list:
    """Sine tests on each axis of the simulated arm at home (``common.sine_test.sine_crossover``), through
    the same damped J^+ and clip as ``relay_cycles``, the sine's amplitude the relay's first harmonic
    4 d / pi, ``control.sine_samples`` samples per frequency from a fresh arm, frequencies every 0.5 Hz up
    to Nyquist."""
    c, dt = cfg["control"], cfg["plant"]["sample_time_s"]
    q_home, x_home = home_of(cfg, net)
    Jp = damped_pinv(static_gain(net, q_home, x_home), c["jacobian_damping"])

    def fresh(axis):
        def make():
            plant = _Continue(arm_at_home(cfg))
            plant.reset(rng_for(cfg["seed"], f"sine_arm_{axis}"))
            return lambda u: plant.step(
                np.clip(q_home + Jp[:, axis] * u, c["servo_min_deg"], c["servo_max_deg"])
            )[axis]

        return make

    amplitude, grid = 4.0 * c["relay_amplitude_mm"] / np.pi, np.arange(0.5, 0.5 / dt, 0.5)
    return [sine_crossover(fresh(axis), amplitude, dt, c["sine_samples"], grid) for axis in range(3)]


def axis_ultimate_gains(cfg: dict, net, source: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(Ku, Tu [s], found) per axis from ``source`` (``ULTIMATE_CYCLES``); found: the relay detected a
    cycle (``RelayCycle.detected``), or the linearised loop has a finite Ku and Tu."""
    c, dt = cfg["control"], cfg["plant"]["sample_time_s"]
    if source == "narx_linearised":
        q_home, x_home = home_of(cfg, net)
        ku, tu = linearised_ultimate_gains(net, q_home, x_home, dt, c["jacobian_damping"])
        return ku, tu, np.isfinite(ku) & np.isfinite(tu)
    if source not in ULTIMATE_CYCLES:
        raise ValueError(f"control.ultimate_cycle must be one of {ULTIMATE_CYCLES}, got {source!r}")
    if source == "sine_arm":
        cycles = sine_cycles(cfg, net)
    else:
        cycles = relay_cycles(cfg, net, source.removeprefix("relay_"))
    return (np.array([r.ku for r in cycles]), np.array([r.tu_s for r in cycles]),
            np.array([r.detected for r in cycles]))  # fmt: skip


def ultimate_gains(cfg: dict, net) -> tuple[np.ndarray, np.ndarray]:
    """Ku, Tu (arrays of 3) the controller's gain ranges are set from, by ``control.ultimate_cycle`` (the
    source) and ``control.ultimate_gain`` (the rule):

    - ``common``: eq. (6)'s one range "K in [K_min, K_max]": the smallest Ku over the axes where a cycle
      was found, with that axis' Tu, for all three axes (the ranges then suit every axis' loop);
    - ``per_axis``: each axis its own Ku, Tu;
    - ``common_undamped`` (with ``narx_linearised`` only): the three axes fed back together through the
      undamped J^+ of the linearised model.
    """
    c = cfg["control"]
    source, rule = c["ultimate_cycle"], c["ultimate_gain"]
    if rule == "common_undamped":
        if source != "narx_linearised":
            raise ValueError("control.ultimate_gain common_undamped is a rule of the linearised model: it "
                             f"needs control.ultimate_cycle narx_linearised, not {source!r}")  # fmt: skip
        q_home, x_home = home_of(cfg, net)
        return linearised_ultimate_gains(net, q_home, x_home, cfg["plant"]["sample_time_s"], 0.0, rule)
    ku, tu, found = axis_ultimate_gains(cfg, net, source)
    if rule == "per_axis":
        return ku, tu
    if not found.any():
        raise ValueError(f"no ultimate cycle found on any axis by {source} (Ku {ku}, Tu {tu}): "
                         "Zhao-Tomizuka-Isaka's ranges are undefined")  # fmt: skip
    axis = int(np.argmin(np.where(found, ku, np.inf)))
    return np.full(3, ku[axis]), np.full(3, tu[axis])


def gain_ranges(ku, tu):
    """Zhao-Tomizuka-Isaka's ranges (per axis): Kp in [0.32, 0.6] Ku, Kd in [0.08, 0.15] Ku Tu."""
    ku, tu = np.asarray(ku, float), np.asarray(tu, float)
    return (0.32 * ku, 0.6 * ku), (0.08 * ku * tu, 0.15 * ku * tu)


def controller(cfg: dict, net, x_home: np.ndarray, gains: str, ultimate=None) -> TaskSpacePID:
    """The PID of Sec. 4 with ZTI's gain ranges, per axis, from the ultimate gains of the loop it closes
    (``ultimate``: the (Ku, Tu) of ``ultimate_gains`` where the caller has them already).

    The fuzzy inputs are normalised per axis by the trained workspace: e by the extent of the training
    record's outputs on that axis (the largest error a target inside it can cause), de/dt by that extent
    per ultimate period Tu of the axis.
    """
    c = cfg["control"]
    dt = cfg["plant"]["sample_time_s"]
    q_home = np.full(6, cfg["excitation"]["centre_deg"])
    ku, tu = ultimate_gains(cfg, net) if ultimate is None else ultimate
    if not np.all(np.isfinite(ku) & np.isfinite(tu)):
        raise ValueError(f"no finite ultimate gain and period on every axis (Ku {ku}, Tu {tu}): "
                         "Zhao-Tomizuka-Isaka's ranges are undefined")  # fmt: skip
    kp, kd = gain_ranges(ku, tu)
    e_range = net.y_map.hi - net.y_map.lo
    jac = lambda q, x: static_gain(net, q, x)  # noqa: E731
    q_min, q_max = c["servo_min_deg"], c["servo_max_deg"]
    return TaskSpacePID(dt, kp, kd, e_range, e_range / tu, jac, q_home, q_min, q_max,
                        scheduler=None if gains == "fixed" else c["scheduler"], fixed_alpha=c["fixed_alpha"],
                        damping=c["jacobian_damping"], integral=c["integral"], terms=c["terms"],
                        anti_windup=c["anti_windup"], integral_scale=c["integral_scale"])  # fmt: skip


def run_control(cfg: dict, net, plant_kind: str, target: str, gains: str, ultimate=None) -> Trajectory:
    """Figs. 13, 14: the target held for ``iterations`` steps, on the NARX model or on the simulated arm.
    ``gains``: 'fuzzy', 'fixed', or one of ``GAIN_ABLATIONS`` (the fuzzy PID with its config overrides);
    ``ultimate``: the config's (Ku, Tu), if already measured (not with a ``GAIN_ABLATIONS`` entry, whose
    overrides may change them)."""
    if gains in GAIN_ABLATIONS:
        if ultimate is not None:
            raise ValueError(f"{gains} overrides the control config: its Ku, Tu cannot be given")
        cfg = {**cfg, "control": cfg["control"] | GAIN_ABLATIONS[gains]}
        gains = "fuzzy"
    arm = arm_at_home(cfg)
    model = narx_plant(cfg, net, arm.tip())
    plant = model if plant_kind == "narx" else _Continue(arm)
    n = cfg["control"]["iterations"]
    ref = np.tile(target_of(cfg, target), (n + 1, 1))
    ctl = controller(cfg, net, model.x0, gains, ultimate)
    return run_closed_loop(plant, ctl, ref, n, rng_for(cfg["seed"], f"{plant_kind}_{target}_{gains}"))


class _Continue:
    """Wraps an arm already settled at home, so that the closed loop starts from there (reset = measure)."""

    outputs, inputs = TendonArm.outputs, TendonArm.inputs

    def __init__(self, arm: TendonArm):
        self.arm, self.dt = arm, arm.dt

    def reset(self, rng):
        """Measure where the arm stands; the cameras' noise from here on is drawn from ``rng``."""
        self.arm.rng = rng
        return self.arm._measure()

    def step(self, q):
        return self.arm.step(q)

    @property
    def true_state(self):
        return self.arm.true_state


def settling_iteration(inside: np.ndarray) -> float:
    """The first iteration from which ``inside`` holds to the end of the run (inf: the last sample is
    outside, the run never settled)."""
    outside = np.nonzero(~inside)[0]
    if outside.size == 0:
        return 0.0
    return np.inf if outside[-1] == len(inside) - 1 else float(outside[-1] + 1)


def response_metrics(traj: Trajectory, band_mm: float) -> dict[str, float]:
    """Figs. 13, 14 show x, and Sec. 5 judges x ("converges to the desired position (x=100mm)"): the
    iterations until x stays within the band, x's overshoot and final error; beside them the three-axis
    measures (every axis within the band, the final error's norm)."""
    err = np.abs(traj.y - traj.r)
    x, r = traj.y[:, 0], traj.r[0, 0]
    step = r - x[0]
    over = max(0.0, 100.0 * float(np.max((x - r) * np.sign(step))) / abs(step)) if step != 0 else 0.0
    return {"settling_iterations": settling_iteration(err[:, 0] <= band_mm), "x_overshoot_pct": over,
            "final_error_x_mm": float(err[-1, 0]),
            "settling_iterations_xyz": settling_iteration(np.all(err <= band_mm, axis=1)),
            "final_error_mm": float(np.linalg.norm(traj.y[-1] - traj.r[-1]))}  # fmt: skip


def goals_on_limits(cfg: dict, traj: Trajectory) -> dict[str, float]:
    """How many of a run's steps send some servo goal to the edge of the servo range, where the loop's
    output is clipped (``control.servo_min_deg``, ``servo_max_deg``): a loop that sits there most of the run
    is not the slow approach of Fig. 14."""
    c, u = cfg["control"], np.asarray(traj.u, float)
    on = np.any((u <= c["servo_min_deg"] + 1e-9) | (u >= c["servo_max_deg"] - 1e-9), axis=1)
    return {"goals_on_limit_steps": float(on.sum())}


#: the metrics of a loop that failed before it gave a response (``response_metrics``' and
#: ``goals_on_limits``' keys)
NO_RESPONSE = dict.fromkeys(("settling_iterations", "x_overshoot_pct", "final_error_x_mm",
                             "settling_iterations_xyz", "final_error_mm", "goals_on_limit_steps"),
                            np.nan)  # fmt: skip


def control_outcome(cfg: dict, traj: Trajectory) -> dict:
    """What became of a position loop (``common.outcomes``): diverged where the tip it reports left the
    arm's reach (``plant.reach_bound``; the NARX model as the plant can run away), else settled where x
    entered the band and stayed (Sec. 5's judgement, ``response_metrics``), not settled otherwise."""
    p = make_plant(cfg["plant"]).p
    inside = np.abs(traj.y[:, 0] - traj.r[:, 0]) <= cfg["control"]["settle_band_mm"]
    settled = bool(np.isfinite(settling_iteration(inside)))
    return judge_run(distance_from_base(p, traj.y), reach_bound(p), settled)


#: where the far target is put (config ``control.far_placement``): ``reachable``, the paper's point moved
#: to the nearest tip the arm reaches with its goals inside the excited servo range; ``as_published``, the
#: paper's coordinates in our frame (beyond any stroke the servos give)
FAR_PLACEMENTS = ("reachable", "as_published")


def reachable_nearest(cfg: dict, point) -> np.ndarray:
    """The tip at rest (``TendonArm.static_tip``) nearest ``point`` over servo goals inside the excited
    range, ``far_margin_deg`` within its ends: bounded least squares from the best of the range's 64
    corners."""
    e = cfg["excitation"]
    lo = e["centre_deg"] - e["amplitude_deg"] + cfg["control"]["far_margin_deg"]
    hi = e["centre_deg"] + e["amplitude_deg"] - cfg["control"]["far_margin_deg"]
    arm, point = make_plant(cfg["plant"]), np.asarray(point, float)

    def cost(q):
        return float(np.sum((arm.static_tip(q) - point) ** 2))

    from scipy.optimize import minimize

    corners = lo + (hi - lo) * np.array(np.meshgrid(*[[0.0, 1.0]] * 6)).reshape(6, -1).T
    start = min(corners, key=cost)
    best = minimize(cost, start, method="L-BFGS-B", bounds=[(lo, hi)] * 6)
    return arm.static_tip(best.x)


def target_of(cfg: dict, target: str) -> np.ndarray:
    """The target [mm] of the ``near`` or ``far`` loop (Sec. 5's points in our frame; the far one placed
    by ``control.far_placement``)."""
    c = cfg["control"]
    point = np.asarray(c[f"{target}_target_mm"], float)
    if target == "near" or c["far_placement"] == "as_published":
        return point
    if c["far_placement"] != "reachable":
        raise ValueError(f"control.far_placement must be one of {FAR_PLACEMENTS}, got {c['far_placement']!r}")
    return reachable_nearest(cfg, point)


def target_rows(cfg: dict, training: dict) -> list[dict]:
    """Each target, its distance to the nearest measured tip of the training record and to the nearest
    tip the arm reaches with goals in the excited servo range (0: reachable there), and the same distance
    for the paper's point as published."""
    from scipy.spatial import cKDTree

    tree = cKDTree(training["x"])
    rows = []
    for target in ("near", "far"):
        p, published = target_of(cfg, target), np.asarray(cfg["control"][f"{target}_target_mm"], float)
        reach = np.linalg.norm(reachable_nearest(cfg, p) - p)
        published_reach = np.linalg.norm(reachable_nearest(cfg, published) - published)
        rows.append({"row": target, "published_mm": str(cfg["control"][f"{target}_target_mm"]),
                     "x_mm": p[0], "y_mm": p[1], "z_mm": p[2], "to_training_mm": float(tree.query(p)[0]),
                     "to_reachable_mm": float(reach),
                     "published_to_reachable_mm": float(published_reach)})  # fmt: skip
    return rows


def far_approach_rows(cfg: dict, net, training: dict) -> list[dict]:
    """Whether the far loop's goals on the servo limits come from the target or from the gains: targets at
    ``control.far_approach_fractions`` of the way from the model's home tip to the far target, each run on
    the model with the fuzzy and with the fixed-gain PID (the config's Ku, Tu), with the target's distance
    to the training record, its steps with a goal on a limit and its x response (``response_metrics``)."""
    from scipy.spatial import cKDTree

    tree, ultimate = cKDTree(training["x"]), ultimate_gains(cfg, net)
    _, x_home = home_of(cfg, net)
    far, rows = target_of(cfg, "far"), []
    for fraction in cfg["control"]["far_approach_fractions"]:
        point = x_home + float(fraction) * (far - x_home)
        moved = {**cfg, "control": cfg["control"] | {"far_target_mm": point.tolist(),
                                                     "far_placement": "as_published"}}  # fmt: skip
        for gains in ("fuzzy", "fixed"):
            traj, failed = guarded(run_control, moved, net, "narx", "far", gains, ultimate)
            m, outcome = NO_RESPONSE, failed
            if failed is None:
                m = response_metrics(traj, cfg["control"]["settle_band_mm"]) | goals_on_limits(cfg, traj)
                outcome = control_outcome(moved, traj)
            rows.append({"row": f"{fraction:g}_{gains}", "fraction": float(fraction), "gains": gains,
                         "x_mm": point[0], "y_mm": point[1], "z_mm": point[2],
                         "to_training_mm": float(tree.query(point)[0]), "outcome": outcome["outcome"],
                         **kept_out(m, outcome)})  # fmt: skip
    return rows


def home_of(cfg: dict, net) -> tuple[np.ndarray, np.ndarray]:
    """(q_home, x_home): the servos' home goals and the identified model's steady tip there."""
    return np.full(6, cfg["excitation"]["centre_deg"]), narx_plant(cfg, net, arm_at_home(cfg).tip()).x0


def ultimate_gain_rows(cfg: dict, net) -> list[dict]:
    """Ku, Tu and ZTI's ranges per axis from every source: the relay experiment on the arm (with the
    cameras' noise and without it) and on the model (with the cycle's amplitude and whether it was
    found), sine tests on the arm at the phase crossover (the relay's cross-check: no describing
    function), the model linearised at home (through the damped J^+, and all axes through the undamped
    one), and what the controller uses (the config's source and rule). Each with the ultimate frequency
    1 / Tu against the excitation's band (``above_band``: the cycle is faster than anything the
    identification data held). ``Ti_mid_samples``: the PID's integral time Kp / Ki = alpha Kd / Kp (eq. 9)
    at mid-range gains and the fixed alpha, in samples."""
    c, dt = cfg["control"], cfg["plant"]["sample_time_s"]
    band_hz = cfg["excitation"]["max_frequency_hz"]
    sources = {}
    quiet = {**cfg, "plant": cfg["plant"] | {"camera_noise_mm": 0.0}}
    relays = {"relay on the arm": (cfg, "arm"), "relay on the arm, cameras noise-free": (quiet, "arm"),
              "relay on the narx": (cfg, "narx")}  # fmt: skip
    for source, (relay_cfg, kind) in relays.items():
        cycles = relay_cycles(relay_cfg, net, kind)
        sources[source] = tuple(
            [getattr(r, name) for r in cycles] for name in ("ku", "tu_s", "amplitude", "detected")
        )
    sine = sine_cycles(cfg, net)
    sources["sine test on the arm"] = ([r.ku for r in sine], [r.tu_s for r in sine], [np.nan] * 3,
                                       [r.detected for r in sine])  # fmt: skip
    q_home, x_home = home_of(cfg, net)
    linearised = (("linearised model, damped J+", c["jacobian_damping"], "per_axis"),
                  ("linearised model, all axes, undamped J+", 0.0, "common_undamped"))  # fmt: skip
    for name, damping, mode in linearised:
        ku, tu = linearised_ultimate_gains(net, q_home, x_home, dt, damping, mode)
        sources[name] = (ku, tu, [np.nan] * 3, list(np.isfinite(ku) & np.isfinite(tu)))
    ku, tu = ultimate_gains(cfg, net)
    sources[f"controller ({c['ultimate_cycle']}, {c['ultimate_gain']})"] = (ku, tu, [np.nan] * 3, [True] * 3)
    rows = []
    for source, (ku, tu, amplitude, found) in sources.items():
        ku, tu = np.asarray(ku, float), np.asarray(tu, float)
        (kp_lo, kp_hi), (kd_lo, kd_hi) = gain_ranges(ku, tu)
        ti = c["fixed_alpha"] * (kd_lo + kd_hi) / (kp_lo + kp_hi) / dt
        for i, axis in enumerate("xyz"):
            f_u = 1.0 / tu[i] if np.isfinite(tu[i]) and tu[i] > 0 else np.nan
            rows.append({"row": f"{axis}, {source}", "axis": axis, "source": source, "found": bool(found[i]),
                         "Ku": ku[i], "Tu_s": tu[i], "Tu_samples": tu[i] / dt, "f_u_hz": f_u,
                         "above_band": bool(f_u > band_hz), "relay_amplitude_mm": amplitude[i],
                         "Kp_min": kp_lo[i], "Kp_max": kp_hi[i], "Kd_min": kd_lo[i], "Kd_max": kd_hi[i],
                         "Ti_mid_samples": ti[i]})  # fmt: skip
    return rows


def seed_row(cfg: dict, seed: int) -> dict:
    """One seed of the sweep: the three records drawn, the paper's NARX trained (and the ARX baseline), their
    free-run errors on the test and the stopping record, Ku and Tu per axis, and the fuzzy loops on the
    model to the near and far targets."""
    cfg = {**cfg, "seed": int(seed)}
    records = {name: collect(cfg, name) for name in RECORDS}
    net = train(cfg, records["training"], records["validation"])
    models = {"narx": net, "arx": arx_baseline(cfg, records["training"])}
    scored = {name: records[name] for name in ("validation", "test")}
    fit_table, _ = fit_rows(cfg, models, scored)
    fit = {r["row"]: {"rmse_mm": r["rmse_mm"], "R": r["R"]} for r in fit_table if r["mode"] == "free_run"}
    ku, tu = ultimate_gains(cfg, net)
    row = {"seed": int(seed), "epochs": net.record.epochs,
           **{f"free_run_rmse_{a}_mm": fit[f"test_free_run_{a}"]["rmse_mm"] for a in "xyz"},
           **{f"stopping_record_rmse_{a}_mm": fit[f"validation_free_run_{a}"]["rmse_mm"] for a in "xyz"},
           **{f"arx_free_run_rmse_{a}_mm": fit[f"arx_test_free_run_{a}"]["rmse_mm"] for a in "xyz"},
           **{f"Ku_{a}": float(ku[i]) for i, a in enumerate("xyz")},
           **{f"Tu_{a}_s": float(tu[i]) for i, a in enumerate("xyz")}}  # fmt: skip
    runs, outcomes = {}, {}
    for target in ("near", "far"):
        name = f"narx_{target}_fuzzy"
        traj, failed = guarded(run_control, cfg, net, "narx", target, "fuzzy", (ku, tu))
        outcomes[name] = failed or control_outcome(cfg, traj)
        m = NO_RESPONSE
        if failed is None:
            m = response_metrics(traj, cfg["control"]["settle_band_mm"]) | goals_on_limits(cfg, traj)
        runs[name] = kept_out(m, outcomes[name])
        row |= {f"{target}_{k}": v for k, v in runs[name].items()}
    # what the claims and the robustness sweep read (common.seeds, common.robustness)
    c, dt = cfg["control"], cfg["plant"]["sample_time_s"]
    source = f"controller ({c['ultimate_cycle']}, {c['ultimate_gain']})"
    gains = {f"{a}, {source}": {"Ku": float(ku[i]), "Tu_samples": float(tu[i] / dt)}
             for i, a in enumerate("xyz")}  # fmt: skip
    row["tables"] = {"tables/control_response.csv": runs, "tables/narx_fit.csv": fit,
                     "tables/ultimate_gain.csv": gains}  # fmt: skip
    row["outcomes"] = {"tables/control_response.csv": outcomes}
    return row

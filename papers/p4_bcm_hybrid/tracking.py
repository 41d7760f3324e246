"""p4's closed and open loop along a path (Sec. IV-B, VI, Fig. 9): the trunk on its mobile base, the
tracker that turns each target into desired lengths and nominal pressures, the cascaded PI, a path run."""

from __future__ import annotations

import numpy as np

from common.simulate import Trajectory, run_closed_loop
from common.workflow import rng_for
from papers.p4_bcm_hybrid.control import P0_SELECTIONS, CascadedPI, HybridIK, length_jacobian
from papers.p4_bcm_hybrid.plant import PneumaticTrunk, make_plant, saturate
from papers.p4_bcm_hybrid.training import hybrid_ik


class MobileTrunk:
    """The trunk on its mobile base as a ``common.simulate`` plant: ``u`` = the six pressure commands
    [bar] and the base's (x, y) [mm]; ``y`` = the six measured lengths [mm] every sample and the OptiTrack
    tip [mm], measured once per update step (every ``tip_every`` samples, Sec. VI) and held in between."""

    outputs = (*(f"length{i}_mm" for i in range(1, 7)), "tip_x_mm", "tip_y_mm", "tip_z_mm")
    inputs = (*(f"pressure{i}_bar" for i in range(1, 7)), "base_x_mm", "base_y_mm")

    def __init__(self, trunk: PneumaticTrunk, tip_every: int):
        self.trunk, self.tip_every, self.dt = trunk, int(tip_every), trunk.dt

    def reset(self, rng: np.random.Generator) -> np.ndarray:
        """The trunk at rest at zero pressure, read once on reset and again as the run starts."""
        self.k, self.tip = 0, np.full(3, np.nan)
        self.trunk.reset(rng)
        return np.r_[self.trunk.measure_lengths(), self.tip]

    def step(self, u) -> np.ndarray:
        u = np.asarray(u, float)
        self.trunk.move_base(u[6:])
        lengths = self.trunk.step(u[:6])
        self.k += 1
        if self.k % self.tip_every == 0:
            self.tip = self.trunk.tip()
        return np.concatenate([lengths, self.tip])

    @property
    def true_state(self) -> dict[str, np.ndarray]:
        return {**self.trunk.true_state, "arcs": np.array(self.trunk.arcs)}


PRESSURE_ESTIMATES = ("running", "restart")


class PathTracker:
    """Sec. VI's controller: at the start of each update step (every ``n`` samples) the hybrid IK gives the
    desired lengths for the target relative to the base (``r`` = target [mm], base (x, y) [mm]), its
    posture selected as ``HybridIK.posture`` says (given the previous step's), and the pressure network the
    nominal P0, chosen among the solutions for the target by ``p0_selection``: ``"least_variation"`` (Sec.
    IV-B, the method) of least variation from the pressures the valves hold as the step starts (zero at the
    run's start, the trunk at rest), ``"least_norm"`` (a reading) from zero gauge pressure (both by
    ``HybridIK.nominal_pressures``, which moves the posture and so the desired lengths), ``"network"`` (a
    reading) the network's own for the IK's lengths. Open loop holds P0 for the step, closed loop
    runs the cascaded PI. ``pressure_estimate``: ``"running"`` (eq. 12, the method: P_hat(t) = P_hat(t-1)
    + Delta P_hat(t) is one recursion over the run, so a new step's P_hat is its P0 plus the correction the
    PI has built on the previous step's P0, P_hat - P0) or ``"restart"`` (a reading: P_hat set to each
    step's P0, the correction dropped). The base is commanded to the reference's position. ``desired``,
    ``postures`` and ``p0_feasible`` keep each step's lengths, posture and whether its P0 is in range."""

    references = ("target_x_mm", "target_y_mm", "target_z_mm", "base_target_x_mm", "base_target_y_mm")

    def __init__(self, ik: HybridIK, pressure_net, forward_net, pi: CascadedPI | None, n: int, p_max: float,
                 p0_selection: str = "least_variation", pressure_estimate: str = "running"):  # fmt: skip
        if p0_selection not in P0_SELECTIONS:
            raise ValueError(f"unknown P0 selection {p0_selection!r}; allowed: {P0_SELECTIONS}")
        if pressure_estimate not in PRESSURE_ESTIMATES:
            allowed = PRESSURE_ESTIMATES
            raise ValueError(f"unknown pressure estimate {pressure_estimate!r}; allowed: {allowed}")
        self.ik, self.pressure_net, self.forward_net, self.pi = ik, pressure_net, forward_net, pi
        self.n, self.p_max, self.p0_selection = int(n), p_max, p0_selection
        self.pressure_estimate = pressure_estimate

    def reset(self) -> None:
        self.k, self.epsilon, self.desired, self.postures, self.p0_feasible = 0, 1.0, [], [], []
        self.p_hat, self.p0 = np.zeros(6), None

    def nominal_pressures(self, target, l_d: np.ndarray, posture: np.ndarray) -> tuple[np.ndarray, ...]:
        """P0, the lengths and the posture it is for: the network's for the IK's lengths (``"network"``), or
        the selection of ``HybridIK.nominal_pressures``, the common mode taken from the forward network's
        full J (eq. 21) at the network's P0: its right singular vector of the smallest singular value, where
        that value is below 1 % of the largest."""
        p_net = self.pressure_net.predict(l_d[None, :])[0]
        if self.p0_selection == "network":
            self.p0_feasible.append(bool(np.all((p_net >= 0.0) & (p_net <= self.p_max))))
            return p_net, l_d, posture
        held = saturate(self.p_hat, self.p_max)[0] if self.p0_selection == "least_variation" else np.zeros(6)
        _, sv, Vt = np.linalg.svd(length_jacobian(self.forward_net, p_net, block_diagonal=False))
        common_mode = Vt[-1] if sv[-1] < 1e-2 * sv[0] else np.zeros(6)
        chosen = self.ik.nominal_pressures(target, posture, self.pressure_net, common_mode, held, self.p_max)
        self.p0_feasible.append(chosen.feasible)
        q = chosen.parameters[:6]
        return chosen.pressures, self.ik.lengths_of(q)[0], q

    def step(self, y, r) -> np.ndarray:
        l_a, target, base = np.asarray(y[:6], float), np.asarray(r[:3], float), np.asarray(r[3:5], float)
        if self.k % self.n == 0:
            previous = self.postures[-1] if self.postures else None
            relative = target - np.append(base, 0.0)
            l_d, posture = self.ik.lengths(relative, previous)
            p0, l_d, posture = self.nominal_pressures(relative, l_d, posture)
            running = self.pi is not None and self.pressure_estimate == "running" and self.p0 is not None
            self.p_hat = p0 + (self.p_hat - self.p0) if running else p0  # eq. (12) carried over, or restarted
            self.p0 = p0
            self.desired.append(l_d)
            self.postures.append(posture)
            if self.pi is not None:
                self.pi.start_step(l_d, l_a, self.p_hat, self.epsilon)
        if self.pi is not None:
            self.p_hat = self.pi.step(l_a, self.p_hat)
        self.k += 1
        self.epsilon = saturate(self.p_hat, self.p_max)[1]  # what the valves apply: eqs. (10)-(11)
        return np.concatenate([self.p_hat, base])


def cascaded_pi(cfg: dict, nets: dict) -> CascadedPI:
    """The cascaded PI of config's ``controller`` block."""
    c = cfg["controller"]
    p_max = cfg["plant"]["max_pressure_bar"]
    return CascadedPI(nets["forward"], c["eta"], c["w_p"], c["w_i"], c["k0"], p_max,
                      block_diagonal=c["block_diagonal_jacobian"], rule=c["gain_rule"],
                      integral=c["integral"], anti_windup=c["anti_windup"],
                      saturation=c["saturation"])  # fmt: skip


def steps_per_update(run: dict, dt: float) -> int:
    """The control periods of one update step of a path run (``run_path``) sampled every ``dt``."""
    return int(round(float(run["step_s"]) / dt))


def update_step_ends(run: dict, dt: float) -> np.ndarray:
    """The control periods (in the whole run, the untimed preposition steps first) at which each timed
    update step of a path run ends: where its ``tips`` were measured."""
    n = steps_per_update(run, dt)
    return n * (int(run["preposition_steps"]) + np.arange(1, len(run["tips"]) + 1))


def run_path(
    cfg: dict, nets: dict, path: dict, update_hz: float, closed_loop: bool, name: str
) -> tuple[dict[str, np.ndarray], Trajectory]:
    """Track a path point by point (Sec. VI) through ``common.simulate``: each target is held for one
    update step of ``n`` control periods, with the base where the path puts it. The tip is first moved to
    the path's first point and held there for ``preposition_steps`` update steps (Sec. VI-B: "the tip of
    the trunk is initially positioned at" the start), untimed; the timed run starts from there. Returns,
    per timed update step, the measured tip at its end, the trunk's arcs, the true lengths of every period
    and the desired ones, the gains' record; and the whole run, period by period (for the recording)."""
    dt = cfg["plant"]["sample_time_s"]
    n = int(1.0 / update_hz / dt + 1e-9)  # control periods per update step: 40, 60 (3 s at "0.33 Hz"), 100
    p_max = cfg["plant"]["max_pressure_bar"]
    pi = cascaded_pi(cfg, nets) if closed_loop else None
    c = cfg["controller"]
    tracker = PathTracker(hybrid_ik(cfg, nets), nets["pressure"], nets["forward"], pi, n, p_max,
                          c["p0_selection"], c["pressure_estimate"])  # fmt: skip
    pre = cfg["paths"]["preposition_steps"]
    points = np.hstack([path["targets"], path["base"]])
    points = np.vstack([np.repeat(points[:1], pre, axis=0), points])
    reference = np.repeat(points, n, axis=0)
    plant = MobileTrunk(make_plant(cfg["plant"]), n)
    traj = run_closed_loop(plant, tracker, np.vstack([reference, reference[-1:]]), len(reference),
                           rng_for(cfg["seed"], f"path_{name}"))  # fmt: skip
    timed = slice(pre, None)
    out = {
        "tips": traj.y[n::n, 6:9][timed],
        "targets": path["targets"],
        "base": path["base"],
        "arcs": traj.extras["arcs"][n::n][timed],
        "lengths": traj.extras["lengths_mm"][1:].reshape(len(points), n, 6)[timed],
        "desired": np.array(tracker.desired)[timed],
        "postures": np.array(tracker.postures)[timed],
        "p0_feasible": np.array(tracker.p0_feasible)[timed],
        "step_s": np.array(n * dt),
        "preposition_steps": np.array(pre),
        **{k: v for k, v in path.items() if k in ("circle", "centres", "radii", "touch_x_mm", "z_mm")},
    }
    if closed_loop:
        for key in pi.checks[0]:
            out[key] = np.array([ch[key] for ch in pi.checks])[timed]
    return out, traj

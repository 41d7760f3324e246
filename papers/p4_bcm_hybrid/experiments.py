"""p4's experiments as functions of the config (Secs. II, III, V, VI); the rule scripts do the I/O."""

from __future__ import annotations

import itertools
import time
from pathlib import Path

import numpy as np

from common.nn import FittedNet
from common.simulate import Trajectory, run_closed_loop
from common.workflow import rng_for
from papers.p4_bcm_hybrid.control import (
    P0_SELECTIONS,
    CascadedPI,
    HybridIK,
    arc_to_nn,
    length_jacobian,
)
from papers.p4_bcm_hybrid.kinematics import arc_parameters, forward, posture_from_rigid_bodies
from papers.p4_bcm_hybrid.networks import SigmoidNet, train_mlp_momentum, train_separate_learning
from papers.p4_bcm_hybrid.plant import PneumaticTrunk, make_plant, saturate
from papers.p4_bcm_hybrid.registry import ALGORITHMS, LM_NETWORKS, NETWORKS


def settle(trunk: PneumaticTrunk, pressures, samples: int) -> np.ndarray:
    """Hold a pressure command for ``samples`` control periods; return the measured lengths."""
    return trunk.hold(np.asarray(pressures, float), samples)


def pcc_poses(lengths: np.ndarray, d: float) -> dict[str, np.ndarray]:
    """x1, x2', x2 (eqs. 4-7) and both segments' arc parameters from measured lengths (n, 6)."""
    arcs1, arcs2 = arc_parameters(lengths[:, :3], d), arc_parameters(lengths[:, 3:], d)
    out = {"x1": [], "x2p": [], "x2": []}
    for a1, a2 in zip(arcs1, arcs2, strict=True):
        fk = forward([a1, a2])
        for k in out:
            out[k].append(fk[k])
    return {**{k: np.array(v) for k, v in out.items()}, "arc1": arcs1, "arc2": arcs2}


def steady_samples(cfg: dict, pressures: np.ndarray, name: str) -> dict[str, np.ndarray]:
    """Each pressure set applied after the previous one and held until steady (``settle_samples``); then
    the potentiometers' lengths and the OptiTrack's three rigid bodies (their markers), the tip being
    rigid body 3's centroid (Sec. V)."""
    trunk = make_plant(cfg["plant"])
    trunk.reset(rng_for(cfg["seed"], name))
    L, B = [], []
    for p in pressures:
        L.append(settle(trunk, p, cfg["data"]["settle_samples"]))
        B.append(trunk.rigid_bodies())
    bodies = np.array(B)
    return {"pressure": np.asarray(pressures, float), "lengths": np.array(L), "bodies": bodies,
            "tip": bodies[:, 2].mean(axis=1)}  # fmt: skip


def factorial_data(cfg: dict) -> dict[str, np.ndarray]:
    """Sec. V / Fig. 12: the 4^6 full-factorial pressure design (0, 0.6, 1.2, 1.8 bar), applied one after
    another; ``validation`` marks the held-out part of the campaign (``validation_fraction``, drawn from
    the seed), on which Table 1's validation MSE is measured."""
    pressures = np.array(list(itertools.product(cfg["data"]["levels_bar"], repeat=6)), float)
    data = steady_samples(cfg, pressures, "factorial")
    n_val = int(round(cfg["data"]["validation_fraction"] * len(pressures)))
    held = rng_for(cfg["seed"], "factorial_split").permutation(len(pressures))[:n_val]
    data["validation"] = np.isin(np.arange(len(pressures)), held)
    return data


def factorial_split(data: dict) -> tuple[dict, dict]:
    """The factorial campaign's training and held-out validation samples."""
    mask = np.asarray(data["validation"], bool)
    rows = {k: v for k, v in data.items() if k != "validation"}
    return {k: v[~mask] for k, v in rows.items()}, {k: v[mask] for k, v in rows.items()}


def random_data(cfg: dict, n: int, name: str) -> dict[str, np.ndarray]:
    """Fresh samples: random pressure sets in [0, 2] bar, applied one after another (the previous
    validation set; the IK-accuracy ablation reads it)."""
    pressures = rng_for(cfg["seed"], f"{name}_pressures").uniform(
        0.0, cfg["plant"]["max_pressure_bar"], (n, 6)
    )
    return steady_samples(cfg, pressures, name)


def clusters(cfg: dict) -> dict[str, np.ndarray]:
    """Fig. 4: the paper's four pressure sets, each applied ten times after a random earlier pressure set."""
    rng = rng_for(cfg["seed"], "clusters")
    trunk = make_plant(cfg["plant"])
    trunk.reset(rng)
    sets = np.array(cfg["data"]["cluster_sets_bar"])
    tips = np.zeros((len(sets), cfg["data"]["cluster_repeats"], 3))
    for i, p in enumerate(sets):
        for j in range(tips.shape[1]):
            settle(trunk, rng.uniform(0, 2, 6), cfg["data"]["settle_samples"])
            settle(trunk, p, cfg["data"]["settle_samples"])
            tips[i, j] = trunk.tip(noisy=False)
    return {"sets": sets, "tips": tips}


TRAINING_POSES = ("rigid_bodies", "pcc_of_lengths")


def measured_postures(cfg: dict, data: dict, poses: str | None = None) -> dict[str, np.ndarray]:
    """x1, x2', x2 of every sample: from the OptiTrack's rigid bodies (``"rigid_bodies"``, Sec. V, the
    method) or from the PCC model of the measured lengths (``"pcc_of_lengths"``, the ablation; no sag)."""
    poses = poses or cfg["networks"]["training_poses"]
    if poses == "rigid_bodies":
        return posture_from_rigid_bodies(data["bodies"])
    if poses == "pcc_of_lengths":
        return {k: v for k, v in pcc_poses(data["lengths"], cfg["plant"]["bellow_offset_mm"]).items()
                if k in ("x1", "x2p", "x2")}  # fmt: skip
    raise ValueError(f"unknown training_poses {poses!r}; allowed: {TRAINING_POSES}")


def network_data(cfg: dict, data: dict, poses: str | None = None) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Inputs and targets of NN_1, NN_2, NN_3 (Fig. 8): the postures as measured (``measured_postures``)
    and each segment's arc parameters from its measured lengths (eq. 2), which the IK turns back into
    lengths (eq. 2 inverted)."""
    q = measured_postures(cfg, data, poses)
    d = cfg["plant"]["bellow_offset_mm"]
    arc1, arc2 = arc_parameters(data["lengths"][:, :3], d), arc_parameters(data["lengths"][:, 3:], d)
    return {
        "NN1": (q["x2"], np.hstack([q["x1"], q["x2p"]])),
        "NN2": (q["x1"], arc_to_nn(arc1)),
        "NN3": (q["x2p"], arc_to_nn(arc2)),
    }


def hidden_sizes(cfg: dict) -> range:
    """Table 1's hidden-layer sizes: 2, 4, ..., 32."""
    c = cfg["networks"]
    return range(c["hidden_min"], c["hidden_max"] + 1, c["hidden_step"])


def table1_trainings(cfg: dict, train: dict, val: dict, name: str, algo: str, progress=None) -> list[dict]:
    """Table 1 for one network and one algorithm: a training at each hidden size (its own random stream,
    so any split of the 96 trainings into jobs gives the same rows), with its MSEs and its time.
    ``progress(done, total, note)`` (a ``common.workflow.Progress``) is called after each training."""
    c = cfg["networks"]
    (X, T), (Xv, Tv) = network_data(cfg, train)[name], network_data(cfg, val)[name]
    sizes = hidden_sizes(cfg)
    rows = []
    for h in sizes:
        rng = rng_for(cfg["seed"], f"{name}_{algo}_{h}")
        t0 = time.perf_counter()
        if algo == "SL":
            _, info = train_separate_learning(
                X,
                T,
                h,
                rng,
                lam=c["sl_lambda"],
                iterations=c["sl_iterations"],
                X_val=Xv,
                T_val=Tv,
                output_change=c["sl_output_change"],
            )
        else:
            _, info = train_mlp_momentum(X, T, h, rng, learning_rate=c["mlp_learning_rate"],
                                         momentum=c["mlp_momentum"], epochs=c["mlp_epochs"], X_val=Xv,
                                         T_val=Tv)  # fmt: skip
        rows.append({"network": name, "algorithm": algo, "hidden": h, "train_mse": info["train_mse"],
                     "val_mse": info["val_mse"], "time_s": time.perf_counter() - t0})  # fmt: skip
        if progress:
            progress(len(rows), len(sizes), f"{h} hidden: validation MSE {info['val_mse']:.3g}, "
                                            f"{rows[-1]['time_s']:.2f} s")  # fmt: skip
    return rows


def table1_order(rows: list[dict]) -> list[dict]:
    """Table 1's rows in the paper's order: network, then hidden size, then SL before MLP."""
    return sorted(rows, key=lambda r: (NETWORKS.index(r["network"]), r["hidden"],
                                       ALGORITHMS.index(r["algorithm"])))  # fmt: skip


def best_sizes(rows: list[dict]) -> dict[tuple[str, str], dict]:
    """The row with the lowest validation MSE per (network, algorithm)."""
    best = {}
    for r in rows:
        key = (r["network"], r["algorithm"])
        if key not in best or r["val_mse"] < best[key]["val_mse"]:
            best[key] = r
    return best


def table1_summary(rows: list[dict]) -> list[dict]:
    """Table 1: the best size per network and algorithm, MSEs in units of 1e-5 as the paper prints them."""
    best = best_sizes(rows)
    return [
        {"row": f"{name}_{algo}", "network": name, "algorithm": algo, "hidden": best[(name, algo)]["hidden"],
         "train_mse_1e5": 1e5 * best[(name, algo)]["train_mse"],
         "val_mse_1e5": 1e5 * best[(name, algo)]["val_mse"]}
        for name in NETWORKS for algo in ALGORITHMS
    ]  # fmt: skip


def fit_sl_network(cfg: dict, train: dict, val: dict, name: str, size: int):
    """One of the hybrid IK's three SL networks, at its best size from Table 1."""
    c = cfg["networks"]
    (X, T), (Xv, Tv) = network_data(cfg, train)[name], network_data(cfg, val)[name]
    net, _ = train_separate_learning(X, T, size, rng_for(cfg["seed"], f"{name}_final"), lam=c["sl_lambda"],
                                     iterations=c["sl_iterations"], X_val=Xv, T_val=Tv,
                                     output_change=c["sl_output_change"])  # fmt: skip
    return net


LM_STREAMS = {"pressure": "nn_p", "forward": "nn_f"}


def fit_lm_network(cfg: dict, train: dict, which: str, progress=None):
    """The LM networks lengths -> pressures (``pressure``: the nominal P0 of Sec. IV-B) and pressures ->
    lengths (``forward``: the Jacobian of eq. 21), MATLAB's ``trainlm``."""
    from common.lm import train_lm  # torch: imported by the rules that train, not by every rule

    c = cfg["networks"]
    X, Y = train["lengths"], train["pressure"]
    if which == "forward":
        X, Y = Y, X
    rng = rng_for(cfg["seed"], LM_STREAMS[which])
    return train_lm(X, Y, c["lm_hidden"], rng, max_epochs=c["lm_epochs"], progress=progress)


def hybrid_ik(cfg: dict, nets: dict) -> HybridIK:
    """Fig. 8's IK with eq. (9)'s posture selection as config says (``networks.posture_selection``), its
    penalty lambda the paper's 0.001 (``sl_lambda``)."""
    p, n = cfg["plant"], cfg["networks"]
    return HybridIK(nets["NN1"], nets["NN2"], nets["NN3"], p["bellow_offset_mm"], p["total_length_mm"],
                    penalty=n["sl_lambda"], select=n["posture_selection"])  # fmt: skip


def fk_error_mm(cfg: dict, lengths: np.ndarray, tips: np.ndarray) -> np.ndarray:
    """The FK model's error: the PCC tip of the measured lengths (eqs. 2-7) against the measured tip."""
    return np.linalg.norm(
        pcc_poses(np.atleast_2d(lengths), cfg["plant"]["bellow_offset_mm"])["x2"] - tips, axis=1
    )


def run_accuracy(cfg: dict, run: dict) -> dict[str, float]:
    """Table 2's two numbers as the paper takes them (Sec. VI-A: "the results for the circular trajectory
    ... with 0.33 Hz update frequency are compared with the existing models in Table 2"): on the
    closed-loop circle run, FK = mean |PCC tip of the measured lengths - measured tip| and IK = mean
    |measured tip - target|, at the end of each update step, in mm."""
    lengths = run["lengths"][:, -1]  # the true lengths at each step's end
    return {"fk_mm": float(fk_error_mm(cfg, lengths, run["tips"]).mean()),
            "ik_mm": float(np.linalg.norm(run["tips"] - run["targets"], axis=1).mean())}  # fmt: skip


def random_target_accuracy(cfg: dict, nets: dict, val: dict) -> dict[str, float]:
    """The previous reading of Table 2 (an ablation): on random validation samples, FK as above and IK =
    the PCC tip of the hybrid IK's lengths against the target, mean error in mm, no controller."""
    ik = hybrid_ik(cfg, nets)
    lengths = np.array([ik.lengths(t)[0] for t in val["tip"]])
    return {"fk_mm": float(fk_error_mm(cfg, val["lengths"], val["tip"]).mean()),
            "ik_mm": float(fk_error_mm(cfg, lengths, val["tip"]).mean())}  # fmt: skip


# ----------------------------------------------------------------------------------------- paths


def circle_path(cfg: dict, tips: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Sec. VI-A: 37 points, 10 deg apart, on a circle of radius 115 mm at z = 165 mm; base fixed (the
    factorial ``tips`` are not needed: the paper places it)."""
    c = cfg["paths"]["circle"]
    a = np.deg2rad(np.arange(0, 361, c["step_deg"]))
    pts = np.column_stack(
        [c["radius_mm"] * np.cos(a), c["radius_mm"] * np.sin(a), np.full(a.size, c["z_mm"])]
    )
    return {"targets": pts, "base": np.zeros((a.size, 2))}


class OutsideWorkspace(ValueError):
    """No factorial tip lies near the height and direction a path is placed at: the trunk does not reach
    there (e.g. with stiff bellows, ``plant.extension_mm_per_bar`` at its low end, and the double circle)."""


def workspace_reach(tips: np.ndarray, z: float, azimuth: float, band_mm: float, sector_deg: float) -> float:
    """The sampled workspace's horizontal reach at height z towards ``azimuth`` [rad]: the largest
    horizontal distance of the factorial tips (Fig. 12) within +-band_mm of z and +-sector_deg of it;
    ``OutsideWorkspace`` where there is none."""
    tips = np.asarray(tips, float)
    off = np.angle(np.exp(1j * (np.arctan2(tips[:, 1], tips[:, 0]) - azimuth)))
    near = (np.abs(tips[:, 2] - z) <= band_mm) & (np.abs(off) <= np.deg2rad(sector_deg))
    if not near.any():
        raise OutsideWorkspace(
            f"no factorial tip within {band_mm} mm of z = {z} mm and {sector_deg} deg of the azimuth"
        )
    return float(np.hypot(tips[near, 0], tips[near, 1]).max())


def inside_workspace(points: np.ndarray, tips: np.ndarray, band_mm: float, sector_deg: float) -> np.ndarray:
    """Whether each point lies within the sampled workspace's reach at its own height and azimuth."""
    return np.array([np.hypot(x, y) <= workspace_reach(tips, z, np.arctan2(y, x), band_mm, sector_deg)
                     for x, y, z in np.asarray(points, float)])  # fmt: skip


def double_circle_path(cfg: dict, tips: np.ndarray) -> dict[str, np.ndarray]:
    """Sec. VI-B: a 46 mm circle inside the workspace (clockwise) and a 25.5 mm one beside it outside
    (anticlockwise), from their touching point, where "the tip of the trunk is initially positioned". Placed
    by the text's rule on the simulated workspace: the touching point at the factorial workspace's reach
    along +x at height z (``workspace_reach``; ``touch_inset_mm`` inside it, 0 by the rule), so that the
    first circle lies inside it and the second outside; the base moves out along x only as far as needed
    to keep every relative target within the touching point's radius."""
    c = cfg["paths"]["double_circle"]
    r1, r2 = c["diameter1_mm"] / 2, c["diameter2_mm"] / 2
    reach = workspace_reach(tips, c["z_mm"], 0.0, c["workspace_band_mm"], c["workspace_sector_deg"])
    touch = reach - c["touch_inset_mm"]
    a = np.deg2rad(np.arange(0, 361, c["step_deg"]))
    big = np.column_stack([touch - r1 + r1 * np.cos(a), -r1 * np.sin(a)])  # clockwise from the touching point
    small = np.column_stack([touch + r2 - r2 * np.cos(a), -r2 * np.sin(a)])  # anticlockwise
    xy = np.vstack([big, small[1:]])
    base = np.column_stack([np.maximum(0.0, xy[:, 0] - touch), np.zeros(len(xy))])
    pts = np.column_stack([xy, np.full(len(xy), c["z_mm"])])
    which = np.r_[np.zeros(len(big)), np.ones(len(small) - 1)]
    return {
        "targets": pts,
        "base": base,
        "circle": which,
        "centres": np.array([[touch - r1, 0.0], [touch + r2, 0.0]]),
        "radii": np.array([r1, r2]),
        "touch_x_mm": np.array(touch),
    }


def lissajous_path(cfg: dict, tips: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Sec. VI-C, eqs. (47)-(48): x = A1 + A2 sin(a t), y = B1 + B2 sin(b t + delta), 193 points for t in
    [0, 2 pi]. The base moves along y only: the tip's target relative to the base stays on a circle of
    radius A2 (x = A2 sin(a t), y = -A2 cos(a t)), the base makes up the difference in y (Fig. 18); the
    factorial ``tips`` are not needed."""
    c = cfg["paths"]["lissajous"]
    t = np.linspace(0, 2 * np.pi, c["points"])
    x = c["A1"] + c["A2"] * np.sin(c["a"] * t)
    y = c["B1"] + c["B2"] * np.sin(c["b"] * t + c["delta"])
    y_rel = -c["A2"] * np.cos(c["a"] * t)
    base = np.column_stack([np.zeros_like(t), y - y_rel])
    return {"targets": np.column_stack([x, y, np.full(t.size, c["z_mm"])]), "base": base, "t": t}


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


class PathTracker:
    """Sec. VI's controller: at the start of each update step (every ``n`` samples) the hybrid IK gives the
    desired lengths for the target relative to the base (``r`` = target [mm], base (x, y) [mm]), its
    posture selected as ``HybridIK.posture`` says (given the previous step's), and the pressure network the
    nominal P0, chosen among the solutions for the target by ``p0_selection``: ``"least_variation"`` (Sec.
    IV-B, the method) of least variation from the pressures the valves hold as the step starts (zero at the
    run's start, the trunk at rest), ``"least_norm"`` (a reading) from zero gauge pressure (both by
    ``HybridIK.nominal_pressures``, which moves the posture and so the desired lengths), ``"network"`` (a
    reading) the network's own for the IK's lengths. Open loop holds P0 for the step, closed loop
    runs the cascaded PI from it. The base is commanded to the reference's position. ``desired``,
    ``postures`` and ``p0_feasible`` keep each step's lengths, posture and whether its P0 is in range."""

    references = ("target_x_mm", "target_y_mm", "target_z_mm", "base_target_x_mm", "base_target_y_mm")

    def __init__(self, ik: HybridIK, pressure_net, forward_net, pi: CascadedPI | None, n: int, p_max: float,
                 p0_selection: str = "least_variation"):  # fmt: skip
        if p0_selection not in P0_SELECTIONS:
            raise ValueError(f"unknown P0 selection {p0_selection!r}; allowed: {P0_SELECTIONS}")
        self.ik, self.pressure_net, self.forward_net, self.pi = ik, pressure_net, forward_net, pi
        self.n, self.p_max, self.p0_selection = int(n), p_max, p0_selection

    def reset(self) -> None:
        self.k, self.epsilon, self.desired, self.postures, self.p0_feasible = 0, 1.0, [], [], []
        self.p_hat = np.zeros(6)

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
            self.p_hat, l_d, posture = self.nominal_pressures(relative, l_d, posture)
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
    tracker = PathTracker(hybrid_ik(cfg, nets), nets["pressure"], nets["forward"], pi, n, p_max,
                          cfg["controller"]["p0_selection"])  # fmt: skip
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
        **{k: v for k, v in path.items() if k in ("circle", "centres", "radii", "touch_x_mm")},
    }
    if closed_loop:
        for key in pi.checks[0]:
            out[key] = np.array([ch[key] for ch in pi.checks])[timed]
    return out, traj


def circle_error(tips: np.ndarray, centre, radius: float) -> np.ndarray:
    """e_n = (r_d - r_a) / r_d, r_a the tip's distance from the circle's centre in its plane (Sec. VI-A)."""
    r_a = np.hypot(tips[:, 0] - centre[0], tips[:, 1] - centre[1])
    return (radius - r_a) / radius


PATHS = {"circle": circle_path, "double": double_circle_path, "lissajous": lissajous_path}


def path_errors(cfg: dict, path_name: str, run: dict) -> dict[str, np.ndarray]:
    """The paper's error of each path: e_n per circle (signed), |e_n| of eq. (49) for the Lissajous."""
    if path_name == "circle":
        c = cfg["paths"]["circle"]
        return {"circle": circle_error(run["tips"], (0.0, 0.0), c["radius_mm"])}
    if path_name == "double":
        return {label: circle_error(run["tips"][run["circle"] == i], run["centres"][i], run["radii"][i])
                for i, label in enumerate(("first", "second"))}  # fmt: skip
    c = cfg["paths"]["lissajous"]
    return {"lissajous": lissajous_error(run, c["A2"], abs(c["B2"]))}


def radial_errors_mm(cfg: dict, path_name: str, run: dict) -> dict[str, np.ndarray]:
    """The errors of ``path_errors`` in mm: e_n r_d per circle (the radial error), and for the Lissajous the
    planar distance |(x_d - x_a, y_d - y_a)| that eq. (49) normalises."""
    if path_name == "circle":
        return {"circle": path_errors(cfg, path_name, run)["circle"] * cfg["paths"]["circle"]["radius_mm"]}
    if path_name == "double":
        e = path_errors(cfg, path_name, run)
        return {label: e[label] * run["radii"][i] for i, label in enumerate(("first", "second"))}
    d = run["targets"] - run["tips"]
    return {"lissajous": np.hypot(d[:, 0], d[:, 1])}


#: Sec. VI-A/B's reductions with slower updates: (row, the slower and faster runs' rows of path_errors)
REDUCTIONS = {
    "circle_0.5_to_0.33": [("circle_circle_closed_0.5", "circle_circle_closed_0.33")],
    "circle_0.33_to_0.2": [("circle_circle_closed_0.33", "circle_circle_closed_0.2")],
    "double_0.5_to_0.33": [("double_first_closed_0.5", "double_first_closed_0.33"),
                           ("double_second_closed_0.5", "double_second_closed_0.33")],
}  # fmt: skip


def reduction_rows(by_row: dict[str, dict]) -> list[dict]:
    """Each reduction on the quantity the text reads it from and on the other one: of the e_n range
    (max - min; Sec. VI-A's 53 % and 8 % follow from its printed ranges: 1 - 0.07 / 0.15, 1 - 0.064 / 0.07)
    and of the mean |e_n| (Sec. VI-B's "reduced the average error by almost 70 %"); a double circle's
    reduction is the mean over its two circles."""

    def reduction(pairs, column):
        return float(np.mean([100.0 * (1.0 - by_row[b][column] / by_row[a][column]) for a, b in pairs]))

    return [{"row": name, "reduction_of_range_pct": reduction(pairs, "e_range"),
             "reduction_of_mean_abs_pct": reduction(pairs, "abs_e_mean")}
            for name, pairs in REDUCTIONS.items()]  # fmt: skip


#: the closed-loop runs at the lower update rate that Sec. VII's "+-1.5 % of the manipulator length" covers
WITHIN_ROWS = ("circle_circle_closed_0.33", "double_first_closed_0.33", "double_second_closed_0.33",
               "lissajous_lissajous_closed_0.33")  # fmt: skip


def lissajous_error(run: dict, A: float, B: float) -> np.ndarray:
    """Eq. (49): |e_n| = sqrt(((x_d - x_a) / A)^2 + ((y_d - y_a) / B)^2)."""
    d = run["targets"] - run["tips"]
    return np.hypot(d[:, 0] / A, d[:, 1] / B)


def load_networks(model_dir: str | Path) -> dict:
    """The networks the hybrid IK and the cascaded PI run, from ``model_dir``/<name>.json."""
    model_dir = Path(model_dir)
    nets = {n: SigmoidNet.load(model_dir / f"{n}.json") for n in NETWORKS}
    return nets | {n: FittedNet.load(model_dir / f"{n}.json") for n in LM_NETWORKS}


def table2_rows(cited: list[dict], acc: dict[str, float]) -> list[dict]:
    """Table 2: the paper's transcribed rows, and this project's FK and IK accuracy beside them."""
    rows = [{"row": c["work"], "source": "p4 Table 2 (transcribed)", "robot": c["robot"], "model": c["model"],
             "fk_mm": c["fk_mm"], "ik_mm": c["ik_mm"]} for c in cited]  # fmt: skip
    rows.append({"row": "present_project", "source": "this workflow", "robot": "simulated PBHA",
                 "model": "hybrid: PCC + SL-NN", "fk_mm": acc["fk_mm"], "ik_mm": acc["ik_mm"]})  # fmt: skip
    return rows

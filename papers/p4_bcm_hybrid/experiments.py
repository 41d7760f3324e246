"""p4's experiments as functions of the config (Secs. II, III, V, VI); the rule scripts do the I/O."""

from __future__ import annotations

import itertools
import time
from pathlib import Path

import numpy as np

from common.nn import FittedNet
from common.simulate import Trajectory, run_closed_loop
from common.workflow import rng_for
from papers.p4_bcm_hybrid.control import CascadedPI, HybridIK, arc_to_nn
from papers.p4_bcm_hybrid.kinematics import arc_parameters, forward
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


def factorial_data(cfg: dict) -> dict[str, np.ndarray]:
    """Sec. V / Fig. 12: the 4^6 full-factorial pressure design (0, 0.6, 1.2, 1.8 bar), applied one after
    another, each held until steady; lengths by the potentiometers, the tip by the OptiTrack."""
    trunk = make_plant(cfg["plant"])
    trunk.reset(rng_for(cfg["seed"], "factorial"))
    levels = cfg["data"]["levels_bar"]
    n_settle = cfg["data"]["settle_samples"]
    P, L, X = [], [], []
    for p in itertools.product(levels, repeat=6):
        L.append(settle(trunk, np.array(p), n_settle))
        P.append(p)
        X.append(trunk.tip())
    return {"pressure": np.array(P), "lengths": np.array(L), "tip": np.array(X)}


def random_data(cfg: dict, n: int, name: str) -> dict[str, np.ndarray]:
    """Fresh samples: random pressure sets in [0, 2] bar, applied one after another (validation)."""
    rng = rng_for(cfg["seed"], name)
    trunk = make_plant(cfg["plant"])
    trunk.reset(rng)
    P, L, X = [], [], []
    for p in rng.uniform(0.0, cfg["plant"]["max_pressure_bar"], size=(n, 6)):
        L.append(settle(trunk, p, cfg["data"]["settle_samples"]))
        P.append(p)
        X.append(trunk.tip())
    return {"pressure": np.array(P), "lengths": np.array(L), "tip": np.array(X)}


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


def network_data(cfg: dict, data: dict) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Inputs and targets of NN_1, NN_2, NN_3 (Fig. 8), from the PCC poses of the measured lengths."""
    poses = pcc_poses(data["lengths"], cfg["plant"]["bellow_offset_mm"])
    return {
        "NN1": (poses["x2"], np.hstack([poses["x1"], poses["x2p"]])),
        "NN2": (poses["x1"], arc_to_nn(poses["arc1"])),
        "NN3": (poses["x2p"], arc_to_nn(poses["arc2"])),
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
                X, T, h, rng, lam=c["sl_lambda"], iterations=c["sl_iterations"], X_val=Xv, T_val=Tv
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
                                     iterations=c["sl_iterations"], X_val=Xv, T_val=Tv)  # fmt: skip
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
    p = cfg["plant"]
    return HybridIK(nets["NN1"], nets["NN2"], nets["NN3"], p["bellow_offset_mm"], p["total_length_mm"])


def accuracy(cfg: dict, nets: dict, val: dict) -> dict[str, float]:
    """Table 2's two numbers for this project: FK (PCC of the measured lengths vs the measured tip) and IK
    (the tip the PCC model gives for the hybrid IK's lengths vs the target), mean error in mm."""
    d = cfg["plant"]["bellow_offset_mm"]
    fk = pcc_poses(val["lengths"], d)["x2"]
    ik_lengths = hybrid_ik(cfg, nets).lengths(val["tip"])
    ik = pcc_poses(np.atleast_2d(ik_lengths), d)["x2"]
    return {
        "fk_mm": float(np.mean(np.linalg.norm(fk - val["tip"], axis=1))),
        "ik_mm": float(np.mean(np.linalg.norm(ik - val["tip"], axis=1))),
    }


# ----------------------------------------------------------------------------------------- paths


def circle_path(cfg: dict) -> dict[str, np.ndarray]:
    """Sec. VI-A: 37 points, 10 deg apart, on a circle of radius 115 mm at z = 165 mm; base fixed."""
    c = cfg["paths"]["circle"]
    a = np.deg2rad(np.arange(0, 361, c["step_deg"]))
    pts = np.column_stack(
        [c["radius_mm"] * np.cos(a), c["radius_mm"] * np.sin(a), np.full(a.size, c["z_mm"])]
    )
    return {"targets": pts, "base": np.zeros((a.size, 2))}


def double_circle_path(cfg: dict) -> dict[str, np.ndarray]:
    """Sec. VI-B: a 46 mm circle inside the workspace (clockwise) and a 25.5 mm one beside it outside
    (anticlockwise), from their touching point; the base moves out along x only as far as needed to keep
    every relative target within the touching point's radius (``reach``)."""
    c = cfg["paths"]["double_circle"]
    r1, r2 = c["diameter1_mm"] / 2, c["diameter2_mm"] / 2
    touch = c["touch_x_mm"]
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
    }


def lissajous_path(cfg: dict) -> dict[str, np.ndarray]:
    """Sec. VI-C, eqs. (47)-(48): x = A1 + A2 sin(a t), y = B1 + B2 sin(b t + delta), 193 points for t in
    [0, 2 pi]. The base moves along y only: the tip's target relative to the base stays on a circle of
    radius A2 (x = A2 sin(a t), y = -A2 cos(a t)), the base makes up the difference in y (Fig. 18)."""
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
        return np.r_[lengths, self.tip]

    @property
    def true_state(self) -> dict[str, np.ndarray]:
        return {**self.trunk.true_state, "arcs": np.array(self.trunk.arcs)}


class PathTracker:
    """Sec. VI's controller: at the start of each update step (every ``n`` samples) the hybrid IK gives the
    desired lengths for the target relative to the base (``r`` = target [mm], base (x, y) [mm]) and the
    pressure network the nominal P0; open loop holds P0 for the step, closed loop runs the cascaded PI
    from it. The base is commanded to the reference's position. ``desired`` keeps each step's lengths."""

    references = ("target_x_mm", "target_y_mm", "target_z_mm", "base_target_x_mm", "base_target_y_mm")

    def __init__(self, ik: HybridIK, pressure_net, pi: CascadedPI | None, n: int, p_max: float):
        self.ik, self.pressure_net, self.pi, self.n, self.p_max = ik, pressure_net, pi, int(n), p_max

    def reset(self) -> None:
        self.k, self.epsilon, self.desired = 0, 1.0, []

    def step(self, y, r) -> np.ndarray:
        l_a, target, base = np.asarray(y[:6], float), np.asarray(r[:3], float), np.asarray(r[3:5], float)
        if self.k % self.n == 0:
            l_d = self.ik.lengths(target - np.append(base, 0.0))
            self.p_hat = self.pressure_net.predict(l_d[None, :])[0]
            self.desired.append(l_d)
            if self.pi is not None:
                self.pi.start_step(l_d, l_a, self.p_hat, self.epsilon)
        if self.pi is not None:
            self.p_hat = self.pi.step(l_a, self.p_hat)
        self.k += 1
        self.epsilon = saturate(self.p_hat, self.p_max)[1]  # what the valves apply: eqs. (10)-(11)
        return np.r_[self.p_hat, base]


def run_path(
    cfg: dict, nets: dict, path: dict, update_hz: float, closed_loop: bool, name: str
) -> tuple[dict[str, np.ndarray], Trajectory]:
    """Track a path point by point (Sec. VI) through ``common.simulate``: each target is held for one
    update step of ``n`` control periods, with the base where the path puts it. Returns, per update step,
    the measured tip at its end, the trunk's arcs, the true lengths of every period and the desired ones;
    and the whole run, period by period (for the recording)."""
    dt = cfg["plant"]["sample_time_s"]
    n = int(1.0 / update_hz / dt + 1e-9)  # control periods per update step: 40, 60 (3 s at "0.33 Hz"), 100
    c = cfg["controller"]
    p_max = cfg["plant"]["max_pressure_bar"]
    pi = CascadedPI(nets["forward"], c["eta"], c["w_p"], c["w_i"], c["k0"], p_max,
                    block_diagonal=c["block_diagonal_jacobian"]) if closed_loop else None  # fmt: skip
    tracker = PathTracker(hybrid_ik(cfg, nets), nets["pressure"], pi, n, p_max)
    reference = np.repeat(np.hstack([path["targets"], path["base"]]), n, axis=0)
    plant = MobileTrunk(make_plant(cfg["plant"]), n)
    traj = run_closed_loop(plant, tracker, np.vstack([reference, reference[-1:]]), len(reference),
                           rng_for(cfg["seed"], f"path_{name}"))  # fmt: skip
    out = {
        "tips": traj.y[n::n, 6:9],
        "targets": path["targets"],
        "base": path["base"],
        "arcs": traj.extras["arcs"][n::n],
        "lengths": traj.extras["lengths_mm"][1:].reshape(len(path["targets"]), n, 6),
        "desired": np.array(tracker.desired),
        "step_s": np.array(n * dt),
    }
    if closed_loop:
        out["cond43"] = np.array([ch["cond43"] for ch in pi.checks])
        out["cond44"] = np.array([ch["cond44"] for ch in pi.checks])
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
        path = double_circle_path(cfg)
        out = {}
        for i, label in enumerate(("first", "second")):
            m = path["circle"] == i
            out[label] = circle_error(run["tips"][m], path["centres"][i], path["radii"][i])
        return out
    c = cfg["paths"]["lissajous"]
    return {"lissajous": lissajous_error(run, c["A2"], abs(c["B2"]))}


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

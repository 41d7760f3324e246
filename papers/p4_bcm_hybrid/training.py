"""p4's networks (Sec. III-B, V-A, Table 1, Fig. 8): the postures and arc parameters they learn, Table 1's
trainings over hidden sizes, the hybrid IK's SL networks and the two LM networks."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from common.nn import FittedNet
from common.workflow import rng_for
from papers.p4_bcm_hybrid.campaign import pcc_poses
from papers.p4_bcm_hybrid.control import HybridIK, arc_to_nn
from papers.p4_bcm_hybrid.kinematics import arc_parameters, posture_from_rigid_bodies
from papers.p4_bcm_hybrid.networks import SigmoidNet, train_mlp_momentum, train_separate_learning
from papers.p4_bcm_hybrid.registry import ALGORITHMS, LM_NETWORKS, NETWORKS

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


def initial_stream(cfg: dict, name: str, algo: str, h: int) -> str:
    """The random stream a Table 1 training at ``h`` hidden neurons draws its initial weights from. By
    default (``networks.init_draws: shared``) one per network and size, both algorithms starting from the
    same W1 (both draw it first), so an SL and an MLP row of one size differ by their training alone; its
    name is the one the SL trainings always had, so the SL rows are what they were. ``own``: one per
    algorithm as well (a reading)."""
    return f"{name}_SL_{h}" if cfg["networks"]["init_draws"] == "shared" else f"{name}_{algo}_{h}"


def table1_trainings(cfg: dict, train: dict, val: dict, name: str, algo: str, progress=None) -> list[dict]:
    """Table 1 for one network and one algorithm: a training at each hidden size (its own random stream,
    so any split of the 96 trainings into jobs gives the same rows), with its MSEs and its time.
    ``progress(done, total, note)`` (a ``common.workflow.Progress``) is called after each training."""
    c = cfg["networks"]
    (X, T), (Xv, Tv) = network_data(cfg, train)[name], network_data(cfg, val)[name]
    sizes = hidden_sizes(cfg)
    rows = []
    for h in sizes:
        rng = rng_for(cfg["seed"], initial_stream(cfg, name, algo, h))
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
                keep=c["sl_keep"],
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
                                     output_change=c["sl_output_change"], keep=c["sl_keep"])  # fmt: skip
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


def load_networks(model_dir: str | Path) -> dict:
    """The networks the hybrid IK and the cascaded PI run, from ``model_dir``/<name>.json."""
    model_dir = Path(model_dir)
    nets = {n: SigmoidNet.load(model_dir / f"{n}.json") for n in NETWORKS}
    return nets | {n: FittedNet.load(model_dir / f"{n}.json") for n in LM_NETWORKS}

"""p4's measurement campaigns on the simulated trunk (Sec. V, Figs. 4 and 12): the 4^6 full-factorial
design held to steady state, the held-out split, random pressure sets, the hysteresis clusters."""

from __future__ import annotations

import itertools

import numpy as np

from common.workflow import rng_for
from papers.p4_bcm_hybrid.kinematics import arc_parameters, forward
from papers.p4_bcm_hybrid.plant import PneumaticTrunk, make_plant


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


def held_out(n_sets: int, fraction: float, seed: int) -> np.ndarray:
    """Which of a factorial campaign's ``n_sets`` sets are held out for Table 1's validation (a mask):
    ``fraction`` of them, drawn from the seed's ``factorial_split`` stream."""
    n_val = int(round(fraction * n_sets))
    held = rng_for(seed, "factorial_split").permutation(n_sets)[:n_val]
    return np.isin(np.arange(n_sets), held)


def factorial_data(cfg: dict, pressures: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Sec. V / Fig. 12: the 4^6 full-factorial pressure design (0, 0.6, 1.2, 1.8 bar), applied one after
    another; ``validation`` marks the held-out part of the campaign (``held_out``: ``validation_fraction``
    of it, drawn from the seed), on which Table 1's validation MSE is measured. ``pressures``: the sets to
    apply in the design's place (a budget's part of it, ``papers.cross.factorial.design``)."""
    if pressures is None:
        pressures = np.array(list(itertools.product(cfg["data"]["levels_bar"], repeat=6)), float)
    data = steady_samples(cfg, pressures, "factorial")
    data["validation"] = held_out(len(pressures), cfg["data"]["validation_fraction"], cfg["seed"])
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

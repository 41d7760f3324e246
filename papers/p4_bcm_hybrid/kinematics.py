"""PBHA kinematics (p4 Sec. III-A): arc parameters <-> bellow lengths (eq. 2 and its inverse) and the
piecewise-constant-curvature forward kinematics (eqs. 3-7)."""

from __future__ import annotations

import numpy as np

from common.kinematics import chained_backbone

PSI = np.deg2rad([0.0, 120.0, 240.0])  # bellow n at angle psi_n around the backbone (Fig. 2(b))


def arc_parameters(lengths, d: float) -> np.ndarray:
    """Eq. (2): (s, beta, kappa) of a segment from its three bellow lengths; d = bellow offset (r_s)."""
    l1, l2, l3 = np.moveaxis(np.asarray(lengths, float), -1, 0)
    s = (l1 + l2 + l3) / 3.0
    beta = np.arctan2(np.sqrt(3.0) * (l3 - l2), l2 + l3 - 2.0 * l1)
    root = np.sqrt(np.maximum(l1**2 + l2**2 + l3**2 - l1 * l2 - l2 * l3 - l3 * l1, 0.0))
    kappa = 2.0 * root / ((l1 + l2 + l3) * d)
    return np.stack([s, beta, kappa], axis=-1)


def bellow_lengths(arc, d: float) -> np.ndarray:
    """Inverse of eq. (2), l_mn = g^-1(xi_m): l_n = s (1 - d kappa cos(beta - psi_n)).

    The segment bends towards its shortest bellow (away from the pressurised, longer ones).
    """
    s, beta, kappa = np.moveaxis(np.asarray(arc, float), -1, 0)
    phase = beta[..., None] - PSI
    return s[..., None] * (1.0 - d * kappa[..., None] * np.cos(phase))


def segment_transform(arc) -> np.ndarray:
    """Eq. (3): 4x4 transform from a segment's base to its head for xi = (s, beta, kappa)."""
    s, beta, kappa = (float(v) for v in arc)
    a = kappa * s
    cb, sb, ca, sa = np.cos(beta), np.sin(beta), np.cos(a), np.sin(a)
    if kappa > 1e-9:
        p = np.array([cb * (1 - ca) / kappa, sb * (1 - ca) / kappa, sa / kappa])
    else:
        p = np.array([cb * s * a / 2, sb * s * a / 2, s])
    return np.array(
        [[ca * cb, -sb, sa * cb, p[0]], [ca * sb, cb, sa * sb, p[1]], [-sa, 0.0, ca, p[2]], [0, 0, 0, 1.0]]
    )


def forward(arcs, base=None) -> dict[str, np.ndarray]:
    """Eqs. (4)-(7): x1 (segment-1 head, world), x2' (segment-2 head in its base frame), x2 (tip, world)."""
    T0 = np.eye(4) if base is None else np.asarray(base, float)
    T1 = segment_transform(arcs[0])
    T2 = segment_transform(arcs[1])
    Tw1 = T0 @ T1
    Tw2 = Tw1 @ T2
    return {"x1": Tw1[:3, 3], "x2p": T2[:3, 3], "x2": Tw2[:3, 3], "T1": Tw1, "T2": Tw2}


def backbone(arcs, base=None, n: int = 10) -> np.ndarray:
    """Points along both segments (for plots and 3-D recordings), (2 n + 1, 3), by eq. (3) per segment."""

    def partial(arc, f):
        s, beta, kappa = arc
        return segment_transform((s * f, beta, kappa))

    return chained_backbone(partial, arcs, base, n)

"""PBHA kinematics (p4 Sec. III-A): arc parameters <-> bellow lengths (eq. 2 and its inverse) and the
piecewise-constant-curvature forward kinematics (eqs. 3-7)."""

from __future__ import annotations

import functools

import numpy as np

from common.kinematics import chained_backbone

PSI = np.deg2rad([0.0, 120.0, 240.0])  # bellow n at angle psi_n around the backbone (Fig. 2(b))


def triple(values) -> tuple:
    """The three components along the last axis of ``values``: numpy scalars of a 3-vector (whose
    functions then take numpy's scalar paths), views of a batch (..., 3)."""
    a = np.asarray(values, float)
    return tuple(a.T) if a.ndim <= 2 else tuple(np.moveaxis(a, -1, 0))


def last_axis(*columns) -> np.ndarray:
    """The arrays (or scalars) ``columns`` side by side along a new last axis (``np.stack(columns,
    axis=-1)``'s values, without its per-column copies)."""
    out = np.empty(np.shape(columns[0]) + (len(columns),))
    for i, column in enumerate(columns):
        out[..., i] = column
    return out


def arc_parameters(lengths, d: float) -> np.ndarray:
    """Eq. (2): (s, beta, kappa) of a segment from its three bellow lengths; d = bellow offset (r_s)."""
    l1, l2, l3 = triple(lengths)
    s = (l1 + l2 + l3) / 3.0
    beta = np.arctan2(np.sqrt(3.0) * (l3 - l2), l2 + l3 - 2.0 * l1)
    root = np.sqrt(np.maximum(l1**2 + l2**2 + l3**2 - l1 * l2 - l2 * l3 - l3 * l1, 0.0))
    kappa = 2.0 * root / ((l1 + l2 + l3) * d)
    return last_axis(s, beta, kappa)


def bellow_lengths(arc, d: float) -> np.ndarray:
    """Inverse of eq. (2), l_mn = g^-1(xi_m): l_n = s (1 - d kappa cos(beta - psi_n)).

    The segment bends towards its shortest bellow (away from the pressurised, longer ones).
    """
    s, beta, kappa = triple(arc)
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


def arcs_to_points(points) -> np.ndarray:
    """The constant-curvature arcs (s, beta, kappa) (n, 3) from a base at the origin, tangent to z, whose
    heads lie at ``points`` (n, 3) (eq. 3's position column inverted): beta = atan2(y, x),
    kappa = 2 rho / |p|^2 and alpha = 2 atan2(rho, z) with rho = hypot(x, y), s = alpha / kappa (s = |p|
    when straight)."""
    x, y, z = np.asarray(points, float).T
    rho = np.hypot(x, y)
    bent = rho >= 1e-9
    arcs = np.empty((len(x), 3))
    if np.count_nonzero(bent) == len(bent):  # every row bent: the values the general case below selects,
        # without computing the straight ones
        arcs[:, 2] = 2.0 * rho / (rho**2 + z**2)
        arcs[:, 0] = 2.0 * np.arctan2(rho, z) / arcs[:, 2]
        arcs[:, 1] = np.arctan2(y, x)
        return arcs
    arcs[:, 2] = np.where(bent, 2.0 * rho / (rho**2 + z**2), 0.0)
    arcs[:, 0] = np.where(bent, 2.0 * np.arctan2(rho, z) / np.where(bent, arcs[:, 2], 1.0),
                          np.linalg.norm(points, axis=1))  # fmt: skip
    arcs[:, 1] = np.where(bent, np.arctan2(y, x), 0.0)
    return arcs


def _frame_terms(arcs) -> tuple[np.ndarray, ...]:
    """The terms eq. (3) is built of for a batch of arcs (n, 3): s, kappa, alpha = kappa s and the cosines
    and sines of beta and alpha."""
    s, beta, kappa = np.asarray(arcs, float).T
    a = kappa * s
    return s, kappa, a, np.cos(beta), np.sin(beta), np.cos(a), np.sin(a)


def _heads(terms) -> np.ndarray:
    """Eq. (3)'s head positions (n, 3) from ``_frame_terms``."""
    s, kappa, a, cb, sb, ca, sa = terms
    bent = kappa > 1e-9
    p = np.empty((len(s), 3))
    if np.count_nonzero(bent) == len(bent):  # every row bent: the values the general case below selects,
        # without computing the straight ones
        p[:, 0], p[:, 1], p[:, 2] = cb * (1 - ca) / kappa, sb * (1 - ca) / kappa, sa / kappa
    else:
        k = np.where(bent, kappa, 1.0)
        p[:, 0] = np.where(bent, cb * (1 - ca) / k, cb * s * a / 2)
        p[:, 1] = np.where(bent, sb * (1 - ca) / k, sb * s * a / 2)
        p[:, 2] = np.where(bent, sa / k, s)
    return p


def segment_frames(arcs) -> tuple[np.ndarray, np.ndarray]:
    """Eq. (3) for a batch of arcs (n, 3): the rotations (n, 3, 3) and head positions (n, 3)."""
    terms = _frame_terms(arcs)
    _, _, _, cb, sb, ca, sa = terms
    R = np.empty((len(cb), 3, 3))
    R[:, 0, 0], R[:, 0, 1], R[:, 0, 2] = ca * cb, -sb, sa * cb
    R[:, 1, 0], R[:, 1, 1], R[:, 1, 2] = ca * sb, cb, sa * sb
    R[:, 2, 0], R[:, 2, 1], R[:, 2, 2] = -sa, 0.0, ca
    return R, _heads(terms)


def compose_arcs(arc1, arc2) -> np.ndarray:
    """Eqs. (4)-(7) for a batch: the tips (n, 3) of segments with arcs ``arc1`` and ``arc2`` (n, 3)."""
    R1, p1 = segment_frames(arc1)
    p2 = _heads(_frame_terms(arc2))  # segment 2's rotation is not needed for the tip
    return np.einsum("nij,nj->ni", R1, p2) + p1


def compose_postures(x1, x2p) -> np.ndarray:
    """x2 = f(x1, x2') (eqs. 4-7) for a batch of postures x1, x2' (n, 3) -> tips (n, 3): the tip from
    segment 1's head x1 and segment 2's head in its base frame, the hub's orientation being that of the
    constant-curvature arc to x1 (eq. 3)."""
    return compose_arcs(arcs_to_points(x1), arcs_to_points(x2p))


#: the three markers of a rigid body at 0, 120 and 240 deg around the backbone, anticlockwise seen
#: along +z (Sec. V), in the section's plane
MARKER_ANGLES = np.deg2rad([0.0, 120.0, 240.0])


@functools.cache
def _markers_in_body(radius: float) -> np.ndarray:
    """The three markers (3, 3) in their body's frame, at ``radius`` (read-only: one array per radius)."""
    local = np.column_stack([radius * np.cos(MARKER_ANGLES), radius * np.sin(MARKER_ANGLES), np.zeros(3)])
    local.flags.writeable = False
    return local


def marker_positions(T, radius: float) -> np.ndarray:
    """The three markers (3, 3) of a rigid body fixed to the section with frame ``T`` (4x4)."""
    T = np.asarray(T)
    return _markers_in_body(float(radius)) @ T[:3, :3].T + T[:3, 3]


def _dot(a, b) -> np.ndarray:
    """Dot products along the last axis, summed in order (x, y, z)."""
    return (a * b).sum(axis=-1)


def rigid_body_pose(markers) -> tuple[np.ndarray, np.ndarray]:
    """Sec. V: a rigid body's centroid (x(c), y(c), z(c)) = the markers' mean, and its frame: z the unit
    normal V12 x V13 (normalised: the paper's cross product of unit vectors has length sin 60 deg), x the
    direction to marker 1 in the plane, y = z x x. ``markers`` (3, 3) or a batch (..., 3, 3) -> centroids
    (..., 3) and frames (..., 3, 3)."""
    m = np.asarray(markers, float)
    c = m.mean(axis=-2)
    z = np.cross(m[..., 1, :] - m[..., 0, :], m[..., 2, :] - m[..., 0, :])
    z /= np.sqrt(_dot(z, z))[..., None]
    x = m[..., 0, :] - c
    x -= _dot(x, z)[..., None] * z
    x /= np.sqrt(_dot(x, x))[..., None]
    return c, np.stack([x, np.cross(z, x), z], axis=-1)


def posture_from_rigid_bodies(bodies) -> dict[str, np.ndarray]:
    """x1, x2' and x2 (eqs. 4-7) from the three rigid bodies (3, 3, 3) or a batch (n, 3, 3, 3): rigid body
    1 at the base of segment 1, 2 at the base of segment 2, 3 at the tip (Sec. V), expressed in rigid
    body 1's frame."""
    b = np.asarray(bodies, float)
    (c1, R1), (c2, R2), (c3, _) = (rigid_body_pose(b[..., i, :, :]) for i in range(3))

    def local(R, v):  # R^T v, summed in order
        return (R * v[..., :, None]).sum(axis=-2)

    return {"x1": local(R1, c2 - c1), "x2p": local(R2, c3 - c2), "x2": local(R1, c3 - c1)}

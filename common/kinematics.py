"""Constant-curvature kinematics shared by the continuum-robot papers."""

from __future__ import annotations

import numpy as np


def planar_arc_tip(length: float, phi) -> np.ndarray:
    """Tip (x, y) of a planar constant-curvature arc of the given length bent by the angle phi (= 2 theta).

    p1 eq. (1): P = L / (2 theta) [1 - cos 2 theta, sin 2 theta]; the straight limit phi -> 0 gives (0, L).
    Returns shape (..., 2).
    """
    phi = np.asarray(phi, float)
    small = np.abs(phi) < 1e-9
    safe = np.where(small, 1.0, phi)
    x = np.where(small, length * phi / 2.0, length / safe * (1.0 - np.cos(phi)))
    y = np.where(small, length * (1.0 - phi**2 / 6.0), length / safe * np.sin(phi))
    return np.stack([x, y], axis=-1)


def planar_arc_angle(x, y) -> np.ndarray:
    """Bending angle 2 theta of the arc whose tip is at (x, y): p1 eq. (3), 2 arcsin(x / sqrt(x^2 + y^2))."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    return 2.0 * np.arcsin(x / np.hypot(x, y))


def planar_arc_backbone(length: float, phi: float, n: int = 20) -> np.ndarray:
    """n points along the arc from base to tip, as (n, 3) with z = 0 (for 3-D replay)."""
    s = np.linspace(0.0, 1.0, n)
    xy = planar_arc_tip(length * s, phi * s)
    return np.column_stack([xy, np.zeros(n)])


def cc_transform(bend, length: float) -> np.ndarray:
    """4x4 transform from a constant-curvature section's base to its tip (Webster and Jones, eq. 3).

    ``bend`` = theta * (cos phi, sin phi): the bending angle theta in the plane at angle phi from x.
    Tip position L / theta [(1 - cos theta) cos phi, (1 - cos theta) sin phi, sin theta]; rotation by
    theta about the axis (-sin phi, cos phi, 0). The straight limit is handled by series expansions.
    """
    bx, by = float(bend[0]), float(bend[1])
    theta = np.hypot(bx, by)
    c, s = (bx / theta, by / theta) if theta > 1e-12 else (1.0, 0.0)
    if theta < 1e-6:
        a = length * theta / 2.0  # L (1 - cos t) / t
        h = length * (1.0 - theta**2 / 6.0)  # L sin t / t
    else:
        a = length * (1.0 - np.cos(theta)) / theta
        h = length * np.sin(theta) / theta
    axis = np.array([-s, c, 0.0])
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    R = np.eye(3) + np.sin(theta) * K + (1.0 - np.cos(theta)) * K @ K
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = [a * c, a * s, h]
    return T


def chained_backbone(segment_transform, segments, base=None, points_per_segment: int = 12) -> np.ndarray:
    """Points along segments in series, (n, 3), base first: ``segment_transform(segment, f)`` is the 4x4
    transform from a segment's base to the point at fraction f of it (f = 1: its head)."""
    T = np.eye(4) if base is None else np.asarray(base, float)
    pts = [T[:3, 3].copy()]
    for segment in segments:
        for f in np.linspace(0.0, 1.0, points_per_segment + 1)[1:]:
            pts.append((T @ segment_transform(segment, f))[:3, 3])
        T = T @ segment_transform(segment, 1.0)
    return np.array(pts)


def pcc_backbone(bends, lengths, base=None, points_per_section: int = 12) -> np.ndarray:
    """Points along a piecewise-constant-curvature robot of ``cc_transform`` sections, (n, 3), base first."""

    def partial(section, f):
        bend, length = section
        return cc_transform(np.asarray(bend) * f, length * f)

    return chained_backbone(partial, zip(bends, lengths, strict=True), base, points_per_section)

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

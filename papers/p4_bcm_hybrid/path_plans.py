"""p4's paths (Sec. VI, Figs. 13, 16, 18): the circle, the double circle and the Lissajous curve with the
base's motion, placed on the workspace the factorial campaign samples."""

from __future__ import annotations

import numpy as np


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


def workspace_ring(tips: np.ndarray, z: float, azimuth: float, band_mm: float, sector_deg: float) -> tuple:
    """The sampled workspace's ring at height z towards ``azimuth`` [rad]: the least and the largest
    horizontal distance (inner, outer radius) of the factorial tips (Fig. 12) within +-band_mm of z and
    +-sector_deg of it; ``OutsideWorkspace`` where there is none."""
    tips = np.asarray(tips, float)
    off = np.angle(np.exp(1j * (np.arctan2(tips[:, 1], tips[:, 0]) - azimuth)))
    near = (np.abs(tips[:, 2] - z) <= band_mm) & (np.abs(off) <= np.deg2rad(sector_deg))
    if not near.any():
        raise OutsideWorkspace(
            f"no factorial tip within {band_mm} mm of z = {z} mm and {sector_deg} deg of the azimuth"
        )
    r = np.hypot(tips[near, 0], tips[near, 1])
    return float(r.min()), float(r.max())


def workspace_reach(tips: np.ndarray, z: float, azimuth: float, band_mm: float, sector_deg: float) -> float:
    """The sampled workspace's horizontal reach (its ring's outer radius, ``workspace_ring``)."""
    return workspace_ring(tips, z, azimuth, band_mm, sector_deg)[1]


def ring_clearance(points: np.ndarray, tips: np.ndarray, band_mm: float, sector_deg: float) -> np.ndarray:
    """Per point (x, y, z): how far inside the sampled workspace's ring (``workspace_ring``) at its own
    height and azimuth it lies, min(r - inner, outer - r) [mm]: negative outside the ring (beyond the reach
    or in the hole it leaves around the axis), minus infinity where no factorial tip lies near."""
    P, T = np.atleast_2d(np.asarray(points, float)), np.asarray(tips, float)
    # only tips within the band of some point can be near one: the rest (most of the 4^6, for points at
    # one height) are left out before the points x tips comparison, with a margin, so no near tip is lost
    margin = band_mm + 1.0
    T = T[(T[:, 2] >= P[:, 2].min() - margin) & (T[:, 2] <= P[:, 2].max() + margin)]
    r_tip = np.hypot(T[:, 0], T[:, 1])
    turn = np.arctan2(T[:, 1], T[:, 0])[None, :] - np.arctan2(P[:, 1], P[:, 0])[:, None]
    off = (turn + np.pi) % (2 * np.pi) - np.pi  # the tips' azimuth from each point's, in [-pi, pi)
    near = (np.abs(T[None, :, 2] - P[:, 2:3]) <= band_mm) & (np.abs(off) <= np.deg2rad(sector_deg))
    inner = np.where(near, r_tip, np.inf).min(axis=1)
    outer = np.where(near, r_tip, -np.inf).max(axis=1)
    r = np.hypot(P[:, 0], P[:, 1])
    with np.errstate(invalid="ignore"):  # no tip near: inf - inf, replaced below
        clearance = np.minimum(r - inner, outer - r)
    return np.where(near.any(axis=1), clearance, -np.inf)


def inside_workspace(points: np.ndarray, tips: np.ndarray, band_mm: float, sector_deg: float) -> np.ndarray:
    """Whether each point lies within the sampled workspace's ring at its own height and azimuth."""
    return ring_clearance(points, tips, band_mm, sector_deg) >= 0.0


HEIGHT_RULES = {"double_circle": ("first_circle_inside", "fixed"), "lissajous": ("most_clearance", "fixed")}


def candidate_heights(tips: np.ndarray, from_z: float, step_mm: float = 1.0) -> np.ndarray:
    """Heights within the factorial tips' range, every ``step_mm``, ordered by their distance from
    ``from_z`` (nearest first; below before above at equal distance)."""
    z = np.asarray(tips, float)[:, 2]
    grid = np.arange(np.ceil(z.min()), np.floor(z.max()) + step_mm / 2, step_mm)
    return grid[np.lexsort((grid, np.abs(grid - from_z)))]


def double_circle_at(cfg: dict, tips: np.ndarray, z: float) -> dict[str, np.ndarray]:
    """The double circle at height z (``double_circle_path``)."""
    c, w = cfg["paths"]["double_circle"], cfg["paths"]["workspace"]
    r1, r2 = c["diameter1_mm"] / 2, c["diameter2_mm"] / 2
    touch = workspace_reach(tips, z, 0.0, w["band_mm"], w["sector_deg"])
    a = np.deg2rad(np.arange(0, 361, c["step_deg"]))
    big = np.column_stack([touch - r1 + r1 * np.cos(a), -r1 * np.sin(a)])  # clockwise from the touching point
    small = np.column_stack([touch + r2 - r2 * np.cos(a), -r2 * np.sin(a)])  # anticlockwise
    xy = np.vstack([big, small[1:]])
    which = np.r_[np.zeros(len(big)), np.ones(len(small) - 1)]
    reach = touch - c["second_inset_mm"]  # where the base puts the second circle's targets
    base_x = np.where(which == 1, np.maximum(0.0, xy[:, 0] - reach), 0.0)
    return {
        "targets": np.column_stack([xy, np.full(len(xy), z)]),
        "base": np.column_stack([base_x, np.zeros(len(xy))]),
        "circle": which,
        "centres": np.array([[touch - r1, 0.0], [touch + r2, 0.0]]),
        "radii": np.array([r1, r2]),
        "touch_x_mm": np.array(touch),
        "z_mm": np.array(z),
    }


def double_circle_path(cfg: dict, tips: np.ndarray) -> dict[str, np.ndarray]:
    """Sec. VI-B: a 46 mm circle chosen "from the workspace" (clockwise) and a 25.5 mm one beside it
    "outside the workspace" (anticlockwise), from their touching point, where "the tip of the trunk is
    initially positioned". Placed on the workspace the factorial tips sample: the touching point on its
    reach along +x, so the second circle lies outside; the height (the text gives none) by
    ``height``: ``"first_circle_inside"`` (the method's rule) the height nearest Sec. VI-A's circle
    height at which every point of the first circle lies inside the ring (``ring_clearance`` >= 0:
    within the reach and outside the hole around the axis), ``"fixed"`` (a reading) ``fixed_z_mm``. For
    the second circle the base moves out along x just far enough that each target relative to the base
    comes back to the reach ("planned such that the desired target point on the smaller circular path
    comes within the workspace of the trunk with minimum base movement"), ``second_inset_mm`` inside it
    (0 by the text's minimum; more: a reading). ``OutsideWorkspace`` where no height holds the first
    circle."""
    c, w = cfg["paths"]["double_circle"], cfg["paths"]["workspace"]
    if c["height"] == "fixed":
        return double_circle_at(cfg, tips, c["fixed_z_mm"])
    for z in candidate_heights(tips, cfg["paths"]["circle"]["z_mm"]):
        try:
            path = double_circle_at(cfg, tips, float(z))
        except OutsideWorkspace:
            continue
        first = path["targets"][path["circle"] == 0]
        if np.all(ring_clearance(first, tips, w["band_mm"], w["sector_deg"]) >= -1e-9):
            return path
    raise OutsideWorkspace("no height of the sampled workspace holds the double circle's first circle")


def lissajous_height(cfg: dict, tips: np.ndarray) -> float:
    """The Lissajous' height (the text gives none): ``height`` ``"most_clearance"`` (the method's rule, from
    Sec. VI-C: the circles of radius A2 "lie within the workspace when the base frame origin is positioned
    at the center of the circle") the height at which the relative targets, on that circle, lie furthest
    inside the sampled ring (the largest least ``ring_clearance``, the nearest Sec. VI-A's circle height
    among equals); ``"fixed"`` (a reading) ``fixed_z_mm``. ``OutsideWorkspace`` where no height holds the
    circle."""
    c, w = cfg["paths"]["lissajous"], cfg["paths"]["workspace"]
    if c["height"] == "fixed":
        return float(c["fixed_z_mm"])
    t = np.linspace(0, 2 * np.pi, c["points"])
    circle = np.column_stack([c["A2"] * np.sin(c["a"] * t), -c["A2"] * np.cos(c["a"] * t)])
    circle = np.unique(np.round(circle, 9), axis=0)  # a / b = 2 runs the circle twice
    best, best_z = -np.inf, None
    for z in candidate_heights(tips, cfg["paths"]["circle"]["z_mm"]):
        points = np.column_stack([circle, np.full(len(circle), z)])
        clearance = ring_clearance(points, tips, w["band_mm"], w["sector_deg"]).min()
        if clearance > best:
            best, best_z = clearance, float(z)
    if best_z is None or best < 0.0:
        raise OutsideWorkspace(f"no height of the sampled workspace holds the Lissajous' {c['A2']} mm circle")
    return best_z


def lissajous_path(cfg: dict, tips: np.ndarray) -> dict[str, np.ndarray]:
    """Sec. VI-C, eqs. (47)-(48): x = A1 + A2 sin(a t), y = B1 + B2 sin(b t + delta), 193 points for t in
    [0, 2 pi]. The base moves along y only: the tip's target relative to the base stays on a circle of
    radius A2 (x = A2 sin(a t), y = -A2 cos(a t)), the base makes up the difference in y (Fig. 18); at the
    height of ``lissajous_height``."""
    c = cfg["paths"]["lissajous"]
    z = lissajous_height(cfg, tips)
    t = np.linspace(0, 2 * np.pi, c["points"])
    x = c["A1"] + c["A2"] * np.sin(c["a"] * t)
    y = c["B1"] + c["B2"] * np.sin(c["b"] * t + c["delta"])
    y_rel = -c["A2"] * np.cos(c["a"] * t)
    base = np.column_stack([np.zeros_like(t), y - y_rel])
    return {"targets": np.column_stack([x, y, np.full(t.size, z)]), "base": base, "t": t, "z_mm": np.array(z)}


PATHS = {"circle": circle_path, "double": double_circle_path, "lissajous": lissajous_path}

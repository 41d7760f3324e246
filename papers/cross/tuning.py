"""How a transferred MPC's weights meet a plant they were not chosen for (config.yaml ``tuning``): as its
paper set them (``paper_weights``, the study's default: the method as published) or scaled by the ranges
(``range_scaled``, Bryson's rule relative to the paper's own rig).

Bryson's rule weighs each signal by the inverse square of its range, so a weight the paper chose on its rig
is the paper's weight in range units: on a plant whose output range is a times the paper's and whose input
range is b times, a weight on a squared output (Q, and the soft output bound's quadratic slack) is divided
by a^2, one on a squared input or input move (R, R_u, R_du) by b^2, and the soft bound's linear slack by a.
The horizons, the bounds' roles and the estimator are the paper's. On the method's own plant both rules
are the paper's weights.
"""

from __future__ import annotations

TUNINGS = ("paper_weights", "range_scaled")


def _span(lo: float, hi: float) -> float:
    return float(hi) - float(lo)


def range_ratios(own_u: tuple, own_y: tuple, plant) -> tuple[float, float]:
    """(a, b): the plant's output range over the paper's own (``own_y``), its input range over ``own_u``."""
    return _span(*plant.y_range) / _span(*own_y), _span(*plant.u_range) / _span(*own_u)


def p1_mpc(p1cfg: dict, plant, tuning: str) -> dict:
    """p1's eq. (28) ``mpc`` block on ``plant`` (its input range), its Q and R by ``tuning``; p1's own
    ranges: the motor's +-u_max_rad and the bending limit's +-bend_limit_rad (Secs. IV-B, IV-C)."""
    if tuning not in TUNINGS:
        raise ValueError(f"unknown tuning {tuning!r}; allowed: {TUNINGS}")
    m = {**p1cfg["mpc"], "input_range": plant.u_range}
    if tuning == "range_scaled":
        u_max, limit = m["u_max_rad"], p1cfg["plant"]["bend_limit_rad"]
        a, b = range_ratios((-u_max, u_max), (-limit, limit), plant)
        m |= {"Q": m["Q"] / a**2, "R": m["R"] / b**2}
    return m


def p3_mpc(p3cfg: dict, plant, tuning: str) -> dict:
    """p3's ``mpc`` block on ``plant`` (its input and output bounds), the weights of the controller its
    Table II uses by ``tuning``; p3's own ranges: u in [u_min_v, u_max_v], x in [x_min_rpm, x_max_rpm]."""
    if tuning not in TUNINGS:
        raise ValueError(f"unknown tuning {tuning!r}; allowed: {TUNINGS}")
    own = p3cfg["mpc"]
    (u_lo, u_hi), (y_lo, y_hi) = plant.u_range, plant.y_range
    m = {**own, "u_min_v": u_lo, "u_max_v": u_hi, "x_min_rpm": y_lo, "x_max_rpm": y_hi}
    if tuning == "range_scaled":
        a, b = range_ratios((own["u_min_v"], own["u_max_v"]), (own["x_min_rpm"], own["x_max_rpm"]), plant)
        name = own["paper_controller"]
        c = own["controllers"][name]
        scaled = {"Q": c["Q"] / a**2, "soft_quadratic": c["soft_quadratic"] / a**2,
                  "soft_linear": c["soft_linear"] / a, "R_u": c["R_u"] / b**2,
                  "R_du": c["R_du"] / b**2}  # fmt: skip
        m["controllers"] = {**own["controllers"], name: {**c, **scaled}}
    return m

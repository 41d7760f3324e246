"""Simulated plant of p1: a 1-DoF notched Nitinol tube bent by two antagonistic wires on one motor reel.

Quasi-static, as the paper's experiments are ("when the manipulator's deformation is stable, the data
is collected"): each ``step(u)`` sets the motor angle u [rad], the tube moves to its new equilibrium,
the camera measures. The bending angle phi = 2 theta is the only state, and the only memory.

Mechanics (b = -phi, the bend towards wire 1, so that a positive motor angle gives a negative phi as in
the paper's Fig. 9). The reel (radius R1) winds wire 1 in by R1 u and pays wire 2 out by as much; under
the constant-curvature assumption the wires' paths shorten / lengthen by r b (p1 eq. 5). Each wire is a
tension-only spring (stiffness k_w) with a slack length s that grows with wear:

    T1 = k_w max(0, R1 u - r b - s),   T2 = k_w max(0, -R1 u + r b - s)
    net torque on the tube  tau(b) = r (T1 - T2) - K_b b

The tube has bending stiffness K_b and Coulomb friction (wires in their channels, notch faces): it
sticks while |tau(b)| <= tau_f and otherwise slides to the b where tau(b) = +-tau_f. tau is strictly
decreasing in b, so that b is unique (found by bracketing). With s = 0 the motor-angle -> angle map is
nearly linear (Fig. 6); with s > 0 both wires can be slack at once and friction holds the tube where
the last taut wire left it, so the map shows a hysteresis loop that is wide near zero and narrow at
large motor angles, where the springback exceeds the friction (Fig. 7). The notches close at
+-bend_limit_rad (a hard stop).

Camera: the tip position (eq. 1) plus Gaussian noise of the edge extraction; the angle is recovered by
eq. (3). The noise comes from the sensor chain of Sec. IV-A (``camera_noise_mm``): the D435's colour
sensor (its datasheet: 1920 px across a 69.4 deg horizontal field) at a working distance, and Halcon's
edge accuracy in pixels; the last two are not stated (assumptions, README).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from common.kinematics import planar_arc_angle, planar_arc_tip
from common.outcomes import Bound


@dataclass(frozen=True)
class ManipulatorParameters:
    """The plant's parameters. Their values, units and sources are written once, in config.yaml's
    ``plant`` block (its schema requires every one); ``make_plant`` builds the plant from it."""

    length_mm: float
    wire_offset_mm: float
    reel_radius_mm: float
    wire_stiffness_n_per_mm: float
    bending_stiffness_nmm_per_rad: float
    friction_torque_nmm: float
    bend_limit_rad: float
    camera_noise_mm: float
    slack_mm: float  # of the wire state, config.yaml's wire_states: 0 when tight

    def method1_gain(self) -> float:
        """phi / u of Method 1 (eq. 6 with i = 1): phi = -(R1 / r) u."""
        return -self.reel_radius_mm / self.wire_offset_mm

    def slack_for_pair(self, motor_angle: float, phi: float) -> float:
        """The slack s that puts (u, phi) on the loading branch (wire 1 taut and sliding, wire 2 slack)."""
        b = -phi
        k, r = self.wire_stiffness_n_per_mm, self.wire_offset_mm
        return (
            self.reel_radius_mm * motor_angle
            - r * b
            - (self.bending_stiffness_nmm_per_rad * b + self.friction_torque_nmm) / (r * k)
        )


def camera_noise_mm(camera: dict) -> float:
    """The tip-position noise (standard deviation, mm, per axis) of the camera chain: one pixel's footprint
    on the tube at the working distance d, 2 d tan(FOV / 2) / width, times the edge accuracy in pixels."""
    footprint = 2.0 * camera["working_distance_mm"] * np.tan(np.deg2rad(camera["horizontal_fov_deg"]) / 2)
    return float(footprint / camera["image_width_px"] * camera["edge_accuracy_px"])


class SlackWireManipulator:
    """The p1 plant (Plant interface): ``step(motor angle [rad]) -> measured bending angle [rad]``."""

    outputs = ("angle_rad",)
    inputs = ("motor_angle_rad",)

    def __init__(self, params: ManipulatorParameters, dt: float = 1.0):
        self.p, self.dt = params, float(dt)

    def tensions(self, u: float, b: float) -> tuple[float, float]:
        p = self.p
        pull = p.reel_radius_mm * u - p.wire_offset_mm * b
        t1 = p.wire_stiffness_n_per_mm * max(0.0, pull - p.slack_mm)
        t2 = p.wire_stiffness_n_per_mm * max(0.0, -pull - p.slack_mm)
        return t1, t2

    def torque(self, u: float, b: float) -> float:
        t1, t2 = self.tensions(u, b)
        return self.p.wire_offset_mm * (t1 - t2) - self.p.bending_stiffness_nmm_per_rad * b

    def equilibrium(self, u: float, b: float) -> float:
        """The bend after the motor moves to u, starting from bend b (stick, or slide to |tau| = tau_f)."""
        tf, lim = self.p.friction_torque_nmm, self.p.bend_limit_rad
        tau = self.torque(u, b)
        if abs(tau) <= tf:
            return b
        target = tf if tau > 0 else -tf
        end = lim if tau > 0 else -lim
        if (self.torque(u, end) - target) * (tau - target) > 0:
            return end  # the notches close before the torques balance
        from scipy.optimize import brentq  # here: a rule that only tables p1's runs need not import it

        return brentq(lambda x: self.torque(u, x) - target, b, end, xtol=1e-12)

    def motor_angle_on_branch(self, phi: float, direction: int) -> float:
        """The motor angle at which the tube, driven with the motor turning up (+1) or down (-1), slides
        through the bend angle ``phi``: the loading (+1) and unloading (-1) branches of the loop, from
        tau(b) = +-tau_f solved for u (the wires' dead zone inverted). Noise-free, without the stops.
        """
        if direction not in (1, -1):
            raise ValueError(f"direction must be +1 (motor turning up) or -1, got {direction}")
        p, b = self.p, -float(phi)
        tension_difference = (p.bending_stiffness_nmm_per_rad * b + direction * p.friction_torque_nmm) / (
            p.wire_offset_mm * p.wire_stiffness_n_per_mm
        )  # (T1 - T2) / k_w, the stretch of the taut wire
        pull = np.sign(tension_difference) * p.slack_mm + tension_difference
        return float((pull + p.wire_offset_mm * b) / p.reel_radius_mm)

    def reset(self, rng: np.random.Generator) -> np.ndarray:
        self.rng = rng
        self.b = 0.0
        self.u = 0.0
        return self._measure()

    def _measure(self) -> np.ndarray:
        tip = planar_arc_tip(self.p.length_mm, -self.b)
        noisy = tip + self.rng.normal(0.0, self.p.camera_noise_mm, size=2)
        self.measured_tip = noisy
        return np.array([planar_arc_angle(*noisy)])

    def step(self, u) -> np.ndarray:
        self.u = float(np.asarray(u).reshape(-1)[0])
        self.b = self.equilibrium(self.u, self.b)
        return self._measure()

    @property
    def phi(self) -> float:
        return -self.b

    @property
    def true_state(self) -> dict[str, float]:
        t1, t2 = self.tensions(self.u, self.b)
        return {"phi_rad": -self.b, "motor_angle_rad": self.u, "tension1_n": t1, "tension2_n": t2}


def angle_bound(p: ManipulatorParameters) -> Bound:
    """The tube's physical bound: its bending angle never exceeds the notches' hard stop
    (``bend_limit_rad``); a run beyond it is one the tube cannot make (``common.outcomes``)."""
    return Bound("the tube's true bending angle [rad]", p.bend_limit_rad, "the notches close there")


def make_plant(plant_cfg: dict, wire_state: str) -> SlackWireManipulator:
    """The plant of config.yaml's ``plant`` block in its ``tight`` or ``slack`` wire state (one plant,
    two settings of its slack length: given, or calibrated to pass a data pair), its camera noise from the
    ``camera`` block."""
    cfg = dict(plant_cfg)
    state = cfg.pop("wire_states")[wire_state]
    noise = camera_noise_mm(cfg.pop("camera"))
    params = ManipulatorParameters(**cfg, camera_noise_mm=noise, slack_mm=float(state.get("slack_mm", 0.0)))
    if "slack_from_pair" in state:
        pair = state["slack_from_pair"]
        slack = params.slack_for_pair(pair["motor_angle_rad"], pair["deformation_rad"])
        params = replace(params, slack_mm=float(slack))
    return SlackWireManipulator(params)

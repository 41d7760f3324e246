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

Camera: the tip position (eq. 1) plus Gaussian pixel noise; the angle is recovered by eq. (3), as Halcon
does from the images.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import brentq

from common.kinematics import planar_arc_angle, planar_arc_tip


@dataclass(frozen=True)
class ManipulatorParameters:
    """Every parameter with its source; config.yaml's ``plant`` block overrides these."""

    length_mm: float = (
        41.0  # inferred: Fig. 6 max displacement / max angle error = 1.0775 / 0.0526 = L |dP/dphi|
    )
    wire_offset_mm: float = 4.0  # r: wires inside the 8.8 mm bore (Sec. II), 0.4 mm from the wall
    reel_radius_mm: float = 6.0  # R1: +-pi/9 of motor (Sec. IV-B) for the +-pi/6 bending limit: r/R1 = 2/3
    wire_stiffness_n_per_mm: float = 100.0  # 0.45 mm steel rope, EA ~ 15 kN over a ~150 mm path
    bending_stiffness_nmm_per_rad: float = 40.0  # notched Nitinol joint: ~20 N mm to bend 0.5 rad
    friction_torque_nmm: float = 10.0  # tau_f = 0.25 rad x K_b: the loop of Fig. 7 is wide near zero
    slack_mm: float = 0.0  # 0 = tight; the slack state's value is set in config (see README)
    bend_limit_rad: float = np.pi / 6  # Sec. IV-C: "the limit deformation angle is about +-pi/6"
    camera_noise_mm: float = 0.05  # tip-position noise: ~0.1 mm pixels, half-pixel edge accuracy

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


class SlackWireManipulator:
    """The p1 plant (Plant interface): ``step(motor angle [rad]) -> measured bending angle [rad]``."""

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


def make_plant(plant_cfg: dict, wire_state: str) -> SlackWireManipulator:
    """The plant of config.yaml in its ``tight`` or ``slack`` wire state (one plant, two settings)."""
    cfg = dict(plant_cfg)
    states = cfg.pop("wire_states")
    params = ManipulatorParameters(**cfg)
    state = states[wire_state]
    if "slack_mm" in state:
        slack = state["slack_mm"]
    else:
        pair = state["slack_from_pair"]
        slack = params.slack_for_pair(pair["motor_angle_rad"], pair["deformation_rad"])
    return SlackWireManipulator(replace(params, slack_mm=float(slack)))

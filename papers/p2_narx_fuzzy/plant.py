"""Simulated plant of p2: a two-section, six-tendon continuum arm (Table 1) on six AX-12 servos.

Kinematics: piecewise constant curvature. Section j (length L_j) has the bend vector u_j = theta_j
(cos phi_j, sin phi_j). A tendon at angle psi and radius d shortens its path by d (cos psi, sin psi) . u
over every section it runs through; the proximal tendons (psi = 0, 120, 240 deg) end at the middle
spacer, the distal ones (psi = 60, 180, 300 deg) run through the proximal section to the tip.

Statics: a servo reels its tendon in by p_i = r_spool q_i (plus a pretension offset); the tendon is a
tension-only spring, T_i = k_t max(0, p_i - d g_i . u). The equilibrium bend u* minimises
    E(u) = 1/2 u^T (K_b - K_g) u + 1/2 k_t sum_i max(0, p_i - d g_i . u)^2
with K_b = EI / L per section (1 mm steel backbone, E = 203 GPa) and K_g the linearised gravity
softening of the upright arm (spacer and backbone weight): E is piecewise quadratic, solved exactly by
an active-set iteration over the taut tendons.

Dynamics: the arm's first bending mode, lightly damped, follows the equilibrium:
    u'' = w^2 (u* - u) - 2 zeta w u'     (exact discretisation over each 0.05 s sample).

Servos (Dynamixel AX-12): goal position in units of 300/1024 deg, moving at most ``servo_speed_deg_s``,
stopping within the compliance margin. Cameras: two webcams triangulate the tip with Gaussian noise.
Frame: the arm's base at ``base_mm``, pointing up (+z); see README for why.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from common.kinematics import cc_transform, pcc_backbone
from common.outcomes import Bound
from papers.p2_narx_fuzzy.registry import SERVO_SIGNALS, TIP_SIGNALS

PROXIMAL_DEG = (0.0, 120.0, 240.0)
DISTAL_DEG = (60.0, 180.0, 300.0)


@dataclass(frozen=True)
class ArmParameters:
    """The plant's parameters. Their values, units and sources are written once, in config.yaml's
    ``plant`` block (its schema requires every one); ``make_plant`` builds the plant from it."""

    section_length_mm: float
    backbone_diameter_mm: float
    youngs_modulus_gpa: float
    tendon_radius_mm: float
    tendon_stiffness_n_per_mm: float
    pretension_mm: float
    spool_radius_mm: float
    linear_mass_g_per_mm: float
    mode_frequency_hz: float
    mode_damping: float
    servo_speed_deg_s: float
    servo_resolution_deg: float
    servo_margin_units: int
    camera_noise_mm: float
    base_x_mm: float
    base_y_mm: float
    base_z_mm: float

    @property
    def bending_stiffness(self) -> float:
        """EI / L [N mm / rad] of one section."""
        second_moment = np.pi * self.backbone_diameter_mm**4 / 64.0
        return self.youngs_modulus_gpa * 1e3 * second_moment / self.section_length_mm

    def gravity_softening(self) -> np.ndarray:
        """Linearised gravity stiffness of the upright arm per section [N mm / rad] (negative spring).

        A uniform section (weight w per length) bent by theta lowers its own weight's potential by
        w L^2 theta^2 / 24, a stiffness of -w L^2 / 12; the distal section's weight w L, carried at the
        proximal tip, adds -w L^2 / 2 to the proximal section.
        """
        w = self.linear_mass_g_per_mm * 9.81e-3  # N / mm
        L = self.section_length_mm
        own = w * L**2 / 12.0
        return np.array([own + w * L * L / 2.0, own])


def tendon_geometry(radius: float) -> np.ndarray:
    """G (6 x 4): path shortening of tendon i = radius * G[i] . [u1x, u1y, u2x, u2y]."""
    G = np.zeros((6, 4))
    for i, psi in enumerate(np.deg2rad(PROXIMAL_DEG)):
        G[i, :2] = np.cos(psi), np.sin(psi)
    for i, psi in enumerate(np.deg2rad(DISTAL_DEG)):
        G[3 + i, :2] = G[3 + i, 2:] = np.cos(psi), np.sin(psi)
    return radius * G


def equilibrium(pull: np.ndarray, G: np.ndarray, K: np.ndarray, k_t: float, iters: int = 20) -> np.ndarray:
    """The bend u* minimising E(u): active-set iteration on the taut tendons (exact for a fixed set)."""
    taut = np.ones(len(pull), bool)
    for _ in range(iters):
        Ga = G[taut]
        u = np.linalg.solve(K + k_t * Ga.T @ Ga, k_t * Ga.T @ pull[taut])
        new = pull - G @ u > 0
        if np.array_equal(new, taut):
            return u
        taut = new
    return u


class TendonArm:
    """The p2 plant (Plant interface): ``step(6 servo goals [deg]) -> tip x, y, z [mm]`` every ``dt``."""

    outputs = TIP_SIGNALS
    inputs = SERVO_SIGNALS

    def __init__(self, params: ArmParameters, dt: float):
        self.p, self.dt = params, float(dt)
        self.G = tendon_geometry(params.tendon_radius_mm)
        kb = params.bending_stiffness
        self.K = np.diag(np.repeat(kb - params.gravity_softening(), 2))
        w = 2 * np.pi * params.mode_frequency_hz
        z = params.mode_damping
        # mode state [u, u'] (8), input u* (4): exact ZOH discretisation over one sample
        Ac = np.block([[np.zeros((4, 4)), np.eye(4)], [-(w**2) * np.eye(4), -2 * z * w * np.eye(4)]])
        Bc = np.vstack([np.zeros((4, 4)), w**2 * np.eye(4)])
        M = expm(np.block([[Ac, Bc], [np.zeros((4, 12))]]) * self.dt)
        self._Ad, self._Bd = M[:8, :8], M[:8, 8:]
        self.base = np.eye(4)
        self.base[:3, 3] = [params.base_x_mm, params.base_y_mm, params.base_z_mm]
        self._tip_key, self._tip = b"", np.zeros(3)  # the last bend's tip (``tip``)

    def reset(self, rng: np.random.Generator) -> np.ndarray:
        self.rng = rng
        self.q = np.zeros(6)  # servo positions [deg]
        self.mode = np.zeros(8)
        self._settled_q, self._settled_bend = self.q.copy(), self.equilibrium_bend(self.q)
        self.mode[:4] = self._settled_bend
        return self._measure()

    def equilibrium_bend(self, q: np.ndarray) -> np.ndarray:
        p = self.p
        pull = p.pretension_mm + p.spool_radius_mm * np.deg2rad(q)
        return equilibrium(pull, self.G, self.K, p.tendon_stiffness_n_per_mm)

    def tensions(self) -> np.ndarray:
        p = self.p
        pull = p.pretension_mm + p.spool_radius_mm * np.deg2rad(self.q)
        return p.tendon_stiffness_n_per_mm * np.maximum(0.0, pull - self.G @ self.mode[:4])

    def _servo_move(self, goal: np.ndarray) -> None:
        p = self.p
        res = p.servo_resolution_deg
        goal = np.round(np.asarray(goal, float) / res) * res
        err = goal - self.q
        step = np.clip(err, -p.servo_speed_deg_s * self.dt, p.servo_speed_deg_s * self.dt)
        self.q = np.where(np.abs(err) <= p.servo_margin_units * res, self.q, self.q + step)

    def tip(self) -> np.ndarray:
        """The tip [mm] of the arm as it is bent now (``tip_of``), computed once per bend: the cameras and
        ``true_state`` read it at every sample."""
        key = self.mode[:4].tobytes() + self.base.tobytes()
        if key != self._tip_key:
            self._tip_key, self._tip = key, self.tip_of(self.mode[:4])
        return self._tip.copy()

    def tip_of(self, u: np.ndarray) -> np.ndarray:
        """The tip [mm] of the arm bent by u = [u1x, u1y, u2x, u2y] (piecewise constant curvature)."""
        L = self.p.section_length_mm
        return (self.base @ cc_transform(u[:2], L) @ cc_transform(u[2:], L))[:3, 3]

    def static_tip(self, q: np.ndarray) -> np.ndarray:
        """The tip [mm] at rest under the servo positions q [deg]: the equilibrium bend's tip."""
        return self.tip_of(self.equilibrium_bend(np.asarray(q, float)))

    def backbone(self) -> np.ndarray:
        u = self.mode[:4]
        L = self.p.section_length_mm
        return pcc_backbone([u[:2], u[2:]], [L, L], base=self.base)

    def _measure(self) -> np.ndarray:
        return self.tip() + self.rng.normal(0.0, self.p.camera_noise_mm, 3)

    def step(self, goal) -> np.ndarray:
        self._advance(goal)
        return self._measure()

    def hold(self, goal, samples: int) -> np.ndarray:
        """``goal`` held for ``samples`` samples and the cameras read once, at the end: the arm moves as
        under ``samples`` calls of ``step``, whose cameras' noise draws it skips. Once a sample leaves the
        servos where they were, every later one does too (the same goal and positions give the same
        move), so from there only the mode moves, towards the same bend: the same arithmetic."""
        left = int(samples)
        while left > 0:
            before = self.q
            self._advance(goal)
            left -= 1
            if np.array_equal(self.q, before):
                break
        pull = self._Bd @ self._settled_bend  # what _advance adds every sample with the servos still
        for _ in range(left):
            self.mode = self._Ad @ self.mode + pull
        return self._measure()

    def _advance(self, goal) -> None:
        """One sample: the servos move towards ``goal``, the mode towards the equilibrium of their positions
        (solved again only where they moved: the same positions give the same bend)."""
        self._servo_move(goal)
        if not np.array_equal(self.q, self._settled_q):
            self._settled_q, self._settled_bend = self.q.copy(), self.equilibrium_bend(self.q)
        self.mode = self._Ad @ self.mode + self._Bd @ self._settled_bend

    @property
    def true_state(self) -> dict[str, np.ndarray]:
        return {"tip_mm": self.tip(), "servo_deg": self.q.copy(), "bend_rad": self.mode[:4].copy(),
                "tension_n": self.tensions()}  # fmt: skip


def reach_bound(p: ArmParameters) -> Bound:
    """The arm's physical bound: no tip of the arm lies farther from its base than the backbone is long
    (two sections; a bent arc's chord is shorter than the arc), and the arm at rest stands nearly straight,
    its tip at that length, so a model of it errs past the length by its own error (a few mm, the
    free-run RMSE). The bound is twice the length: nothing the arm or a model of it does within its
    errors comes near it, a run beyond it (an identified model used as the plant running away) is one
    the arm cannot make (``common.outcomes``)."""
    return Bound("the tip's distance from the arm's base [mm]", 2.0 * 2.0 * p.section_length_mm,
                 "twice the backbone's length of two sections")  # fmt: skip


def distance_from_base(p: ArmParameters, tips) -> np.ndarray:
    """Each tip's distance [mm] from the arm's base (what ``reach_bound`` bounds)."""
    base = np.array([p.base_x_mm, p.base_y_mm, p.base_z_mm])
    return np.linalg.norm(np.asarray(tips, float) - base, axis=1)


def make_plant(plant_cfg: dict) -> TendonArm:
    """The arm of config.yaml's ``plant`` block (units in the keys), sampled at ``sample_time_s``."""
    c = dict(plant_cfg)
    dt = c.pop("sample_time_s")
    return TendonArm(ArmParameters(**c), dt)

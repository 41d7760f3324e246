"""p4's method on p2's arm: the arm's constant-curvature model as p4's IK reads it, checked against p2's own
plant (its tendon geometry G and its cc_transform frames), and the sensors p4's recipe fits to the arm."""

import numpy as np
import pytest

from common.config import load_paper_config
from papers.cross import p4_arm
from papers.p2_narx_fuzzy.plant import make_plant, tendon_geometry
from papers.p4_bcm_hybrid.kinematics import posture_from_rigid_bodies

ROOT = "papers"


@pytest.fixture(scope="module")
def cfgs():
    return load_paper_config(f"{ROOT}/p2_narx_fuzzy"), load_paper_config(f"{ROOT}/p4_bcm_hybrid")


def bends(n: int, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).normal(0.0, 0.5, (n, 4))


def test_the_route_lengths_are_p2s_tendon_shortening_and_eq2_inverts_them(cfgs):
    arm = make_plant(cfgs[0]["plant"])
    L, d = arm.p.section_length_mm, arm.p.tendon_radius_mm
    routes = np.r_[[L] * 3, [2 * L] * 3]
    for u in bends(20):
        arc1, arc2 = p4_arm.arcs_of_bends(u, L)
        lengths = p4_arm.tendon_lengths(arc1, arc2, d)
        np.testing.assert_allclose(lengths, routes - tendon_geometry(d) @ u, atol=1e-9)
        back1, back2 = p4_arm.tendon_arcs(lengths, d)
        np.testing.assert_allclose(p4_arm.tendon_lengths(back1, back2, d), lengths, atol=1e-9)
        np.testing.assert_allclose([back1[0], back2[0]], [L, L], atol=1e-9)  # eq. (2)'s s: the section's


def test_the_arms_two_section_tip_is_p2s_cc_transform_chain_not_p4s_twisted_frames(cfgs):
    arm = make_plant(cfgs[0]["plant"])
    L = arm.p.section_length_mm
    u = bends(30, seed=1)
    arcs = [p4_arm.arcs_of_bends(b, L) for b in u]
    tips = p4_arm.arm_tips(np.array([a for a, _ in arcs]), np.array([b for _, b in arcs]))
    expected = np.array([arm.tip_of(b) - arm.base[:3, 3] for b in u])
    np.testing.assert_allclose(tips, expected, atol=1e-9)


def test_the_fitted_sensors_read_the_arms_bends_and_the_ik_reaches_its_own_tip(cfgs):
    p2cfg, p4cfg = cfgs
    quiet = {**p4cfg["plant"], "length_noise_mm": 0.0, "marker_error_mm": 0.0}
    rig = p4_arm.InstrumentedArm(make_plant(p2cfg["plant"]), quiet, 100.0)
    rig.reset(np.random.default_rng(0))
    y = rig.hold([90.0, 0.0, 30.0, 0.0, 60.0, 0.0], 60)
    u = rig.arm.mode[:4]
    np.testing.assert_allclose(y[6:], rig.arm.tip(), atol=1e-9)  # rigid body 3's centroid: the tip
    arc1, arc2 = p4_arm.tendon_arcs(y[:6], rig.d)
    np.testing.assert_allclose(np.r_[arc1[2] * arc1[0], arc2[2] * arc2[0]],
                               [np.hypot(*u[:2]), np.hypot(*u[2:])], atol=1e-9)  # fmt: skip
    q = posture_from_rigid_bodies(rig.rigid_bodies())
    ik = p4_arm.ArmIK(None, None, None, rig.d, 2 * rig.L)
    residual = ik.reach_residual(np.r_[q["x1"], q["x2p"]], q["x2"])
    np.testing.assert_allclose(residual, 0.0, atol=1e-8)  # the measured posture reaches the measured tip


def test_the_goals_are_brought_into_the_servos_range_as_eq11_brings_pressures(cfgs):
    p2cfg, p4cfg = cfgs
    rig = p4_arm.InstrumentedArm(make_plant(p2cfg["plant"]), p4cfg["plant"], 100.0)
    rig.reset(np.random.default_rng(0))
    rig.hold([200.0, -50.0, 100.0, 0.0, 0.0, 0.0], 40)
    np.testing.assert_allclose(rig.arm.q, [100.0, 0.0, 50.0, 0.0, 0.0, 0.0], atol=0.3)  # scaled by 1/2

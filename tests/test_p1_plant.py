"""The p1 plant: constant-curvature kinematics round-trip, tension-only wires, and a hysteresis loop
that grows with slack and vanishes (to the friction band) when the wires are tight."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from common.config import load_paper_config
from common.kinematics import planar_arc_angle, planar_arc_backbone, planar_arc_tip
from papers.p1_kmpc.methods import sweep_signal
from papers.p1_kmpc.plant import SlackWireManipulator, make_plant

#: the configured plant with tight wires; tests vary one parameter of it
TIGHT = make_plant(load_paper_config(Path(__file__).parents[1] / "papers" / "p1_kmpc")["plant"], "tight").p


def test_cc_forward_then_inverse_kinematics_round_trips(rng):
    phi = np.concatenate([rng.uniform(-1.5, 1.5, 500), [0.0, 1e-12, -1e-12]])
    tip = planar_arc_tip(41.0, phi)
    np.testing.assert_allclose(planar_arc_angle(tip[:, 0], tip[:, 1]), phi, atol=1e-9)


def test_arc_has_the_given_length_and_a_tangent_turning_by_phi():
    pts = planar_arc_backbone(41.0, 0.8, n=2001)
    assert np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)) == pytest.approx(41.0, rel=1e-6)
    start, end = pts[1] - pts[0], pts[-1] - pts[-2]
    turn = np.arctan2(start[1], start[0]) - np.arctan2(end[1], end[0])
    assert turn == pytest.approx(0.8, abs=1e-3)


def sweep_loop(slack_mm: float) -> float:
    """Largest difference between the down and the up branch of the true angle over the eq. 29 sweep."""
    plant = SlackWireManipulator(dataclasses.replace(TIGHT, slack_mm=slack_mm))
    plant.reset(np.random.default_rng(0))
    u = sweep_signal() / (1000 * 180 / np.pi)
    phis = []
    for v in u:
        plant.step(v)
        phis.append(plant.phi)
    phis = np.array(phis)
    up, down = phis[:41], phis[40:][::-1]
    return float(np.max(np.abs(down - up)))


def test_loop_width_grows_with_slack_and_is_small_when_tight():
    widths = [sweep_loop(s) for s in (0.0, 0.1, 0.2, 0.3)]
    assert widths[0] < 0.02  # the friction band only
    assert all(a < b for a, b in zip(widths, widths[1:], strict=False))
    assert widths[-1] > 5 * widths[0]


def test_wires_never_push(rng):
    plant = SlackWireManipulator(dataclasses.replace(TIGHT, slack_mm=0.25))
    plant.reset(rng)
    for u in rng.uniform(-0.35, 0.35, 300):
        plant.step(u)
        s = plant.true_state
        assert s["tension1_n"] >= 0.0 and s["tension2_n"] >= 0.0
        assert min(s["tension1_n"], s["tension2_n"]) == 0.0  # antagonists never both pull at rest


def test_the_notches_stop_the_bend():
    plant = SlackWireManipulator(TIGHT)
    plant.reset(np.random.default_rng(0))
    plant.step(2.0)
    assert plant.phi == pytest.approx(-TIGHT.bend_limit_rad)


def test_camera_noise_comes_from_the_tip_position_only():
    quiet = SlackWireManipulator(dataclasses.replace(TIGHT, camera_noise_mm=0.0))
    quiet.reset(np.random.default_rng(0))
    y = quiet.step(0.2)[0]
    assert y == pytest.approx(quiet.phi, abs=1e-12)


@pytest.mark.parametrize("direction", [1, -1])
@pytest.mark.parametrize("phi", [-0.4, -0.1, 0.05, 0.3])
def test_the_loop_branches_are_where_the_driven_tube_comes_to_rest(phi, direction):
    """From 0.1 rad on the side the motor drives away from, the branch's motor angle stops the tube at phi."""
    plant = SlackWireManipulator(dataclasses.replace(TIGHT, slack_mm=0.23))
    u = plant.motor_angle_on_branch(phi, direction)
    start = -(phi + 0.1 * direction)  # b = -phi; the motor turning up (+1) increases b
    assert plant.equilibrium(u, start) == pytest.approx(-phi, abs=1e-9)
    assert plant.motor_angle_on_branch(phi, 1) > plant.motor_angle_on_branch(phi, -1)  # a loop

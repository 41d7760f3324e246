"""p4's method on p2's arm: the hybrid IK (Fig. 8) with the arm's tendon routing in place of the trunk's
bellows, the command network of least variation (Sec. IV-B) and the Jacobian-tuned cascaded PI on the
measured actuator lengths (eqs. 12-15, 22-23), identified on the arm by p4's recipe (Sec. V).

p4's method reads two sensors its rig has: wire potentiometers along the actuators (the lengths, every
sample) and the OptiTrack's three rigid bodies on the base, the hub and the tip (the postures NN_1 learns,
and the tip). p2's arm has a camera on the tip only; the study fits it with p4's sensors at p4's own values
(its config's ``length_noise_mm``, ``marker_radius_mm``, ``marker_error_mm``): a potentiometer along each
tendon's route, and p4's marker triangles on the base, the middle spacer and the tip. Both are read from
the arm's own state (its bends), through its own constant-curvature geometry.

The arm's constant-curvature model is p4's with the tendon routing of p2's Sec. 2: a tendon at angle psi
and radius d is shortened by d theta cos(beta - psi) over every section it runs through, which for one
section is eq. (2)'s bellows l = s (1 - d kappa cos(beta - psi)). The proximal tendons (0, 120, 240 deg)
end at the spacer; the distal ones (60, 180, 300 deg) run through both sections, so that eq. (2) gives
section 2's arc from what is left of their lengths after section 1's share. The arm's sections keep their
length (a steel backbone): where p4 restores its central wire's s1 + s2 = L, the arm's IK sets s1 = s2 = L_j.
The arm's spacer frame does not twist about the backbone (``common.kinematics.cc_transform``), where p4's
eq. (3) turns the hub's frame by beta: the arm's reach residual composes the sections in the arm's frames.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from common.kinematics import cc_transform
from common.simulate import run_closed_loop
from common.workflow import rng_for
from papers.cross import factorial
from papers.cross.task_space import TaskPlant, staircase_reference
from papers.p2_narx_fuzzy import experiments as p2
from papers.p4_bcm_hybrid import campaign as p4_campaign
from papers.p4_bcm_hybrid import tracking as p4_tracking
from papers.p4_bcm_hybrid import training as p4_training
from papers.p4_bcm_hybrid.control import HybridIK, arc_to_nn, nn_to_arc
from papers.p4_bcm_hybrid.kinematics import (
    arc_parameters,
    arcs_to_points,
    bellow_lengths,
    marker_positions,
    posture_from_rigid_bodies,
    segment_frames,
)
from papers.p4_bcm_hybrid.networks import train_separate_learning
from papers.p4_bcm_hybrid.plant import make_plant as make_p4_plant
from papers.p4_bcm_hybrid.plant import saturate
from papers.p4_bcm_hybrid.registry import LM_NETWORKS, NETWORKS

#: the distal tendons' angles (60, 180, 300 deg) are eq. (2)'s bellows angles (0, 120, 240 deg) turned by this
DISTAL_TURN = np.deg2rad(60.0)


def _turned(arc, angle: float) -> np.ndarray:
    """Arcs (..., 3) with beta less ``angle``: an arc seen from a frame turned by ``angle`` about z."""
    a = np.array(arc, float)
    a[..., 1] -= angle
    return a


def tendon_lengths(arc1, arc2, d: float) -> np.ndarray:
    """The six tendons' route lengths (..., 6) [mm] of arcs (s, beta, kappa) of both sections: the proximal
    ones eq. (2) inverted over section 1, the distal ones over section 1 and section 2 at 60 deg on."""
    distal = bellow_lengths(_turned(arc1, DISTAL_TURN), d) + bellow_lengths(_turned(arc2, DISTAL_TURN), d)
    return np.concatenate([bellow_lengths(arc1, d), distal], axis=-1)


def tendon_arcs(lengths, d: float) -> tuple[np.ndarray, np.ndarray]:
    """Both sections' arcs from the six route lengths (eq. 2 per section): section 1's from the proximal
    tendons, section 2's from the distal ones less section 1's share of them (``tendon_lengths``
    inverted)."""
    lengths = np.asarray(lengths, float)
    arc1 = arc_parameters(lengths[..., :3], d)
    arc2 = arc_parameters(lengths[..., 3:] - bellow_lengths(_turned(arc1, DISTAL_TURN), d), d)
    arc2[..., 1] += DISTAL_TURN
    return arc1, arc2


def arcs_of_bends(u: np.ndarray, section_length: float) -> tuple[np.ndarray, np.ndarray]:
    """p2's bend vectors u = [u1x, u1y, u2x, u2y] (theta (cos phi, sin phi) per section) as arcs."""
    u = np.asarray(u, float)

    def arc(b):
        return np.array([section_length, np.arctan2(b[1], b[0]), np.hypot(b[0], b[1]) / section_length])

    return arc(u[:2]), arc(u[2:])


def arm_tips(arc1, arc2) -> np.ndarray:
    """The tips (n, 3) of the arm's two sections with arcs (n, 3) each, from its base: section 2 in the
    spacer's frame, which turns about the axis of the bend without twisting (``cc_transform``; p4's eq. (3)
    frame turned back by beta)."""
    R1, p1 = segment_frames(arc1)
    _, p2_local = segment_frames(arc2)
    c, s = np.cos(arc1[:, 1]), np.sin(arc1[:, 1])
    untwisted = np.column_stack([c * p2_local[:, 0] + s * p2_local[:, 1],
                                 -s * p2_local[:, 0] + c * p2_local[:, 1], p2_local[:, 2]])  # fmt: skip
    return np.einsum("nij,nj->ni", R1, untwisted) + p1


@dataclass
class ArmIK(HybridIK):
    """p4's hybrid IK (Fig. 8, ``HybridIK``) on the arm: NN_1 tip -> (x1, x2'), NN_2 and NN_3 each section's
    arc, the six tendon lengths by the arm's routing (``tendon_lengths``) with each section at its length
    L_j = total_length / 2; the reach residual in the arm's frames (``arm_tips``) and s_j - L_j."""

    def lengths_of(self, postures) -> np.ndarray:
        postures = np.atleast_2d(postures)
        v1, v2 = self.nn2.predict(postures[:, :3]), self.nn3.predict(postures[:, 3:])
        v1[:, 0] = v2[:, 0] = self.total_length / 2.0  # the bend (theta cos, theta sin) kept, s = L_j
        return tendon_lengths(nn_to_arc(v1), nn_to_arc(v2), self.d)

    def reach_residuals(self, Q, tip) -> np.ndarray:
        arc1, arc2 = arcs_to_points(Q[:, :3]), arcs_to_points(Q[:, 3:])
        half = self.total_length / 2.0
        return np.column_stack([arm_tips(arc1, arc2) - tip, arc1[:, 0] - half, arc2[:, 0] - half])


class InstrumentedArm:
    """p2's arm with p4's sensors: six servo goals [deg] in (brought into the servos' range as p4's valves
    bring pressures into theirs, eq. 11), the six tendons' potentiometer lengths [mm] and the OptiTrack tip
    [mm] (rigid body 3's centroid, in the cameras' frame) out every sample."""

    outputs = (*(f"length{i}_mm" for i in range(1, 7)), "tip_x_mm", "tip_y_mm", "tip_z_mm")

    def __init__(self, arm, p4_plant_cfg: dict, goal_max: float):
        self.arm, self.dt, self.inputs, self.goal_max = arm, arm.dt, arm.inputs, float(goal_max)
        sensors = make_p4_plant(p4_plant_cfg).p
        self.length_noise, self.marker_radius = sensors.length_noise_mm, sensors.marker_radius_mm
        self.marker_sigma = sensors.marker_sigma_mm
        self.L, self.d = arm.p.section_length_mm, arm.p.tendon_radius_mm

    def reset(self, rng: np.random.Generator) -> np.ndarray:
        self.arm.reset(rng)
        self.rng = rng
        return self._measure()

    def step(self, goals) -> np.ndarray:
        self.arm.step(self._in_range(goals))
        return self._measure()

    def hold(self, goals, samples: int) -> np.ndarray:
        """``goals`` held for ``samples`` samples; the sensors read at the end."""
        self.arm.hold(self._in_range(goals), samples)
        return self._measure()

    def _in_range(self, goals) -> np.ndarray:
        """The goals eq. (11) brings into [0, goal_max]."""
        return saturate(np.asarray(goals, float), self.goal_max)[0]

    def lengths(self) -> np.ndarray:
        return tendon_lengths(*arcs_of_bends(self.arm.mode[:4], self.L), self.d)

    def rigid_bodies(self) -> np.ndarray:
        """The three marker triangles (3, 3, 3) on the base, the spacer and the tip, with p4's noise."""
        u = self.arm.mode[:4]
        T1 = self.arm.base @ cc_transform(u[:2], self.L)
        frames = (self.arm.base, T1, T1 @ cc_transform(u[2:], self.L))
        bodies = np.array([marker_positions(T, self.marker_radius) for T in frames])
        return bodies + self.rng.normal(0.0, self.marker_sigma, bodies.shape)

    def _measure(self) -> np.ndarray:
        lengths = self.lengths() + self.rng.normal(0.0, self.length_noise, 6)
        return np.concatenate([lengths, self.rigid_bodies()[2].mean(axis=0)])

    @property
    def true_state(self) -> dict[str, np.ndarray]:
        return {**self.arm.true_state, "lengths_mm": self.lengths()}


def instrumented(plant: TaskPlant, p4cfg: dict) -> InstrumentedArm:
    """The task plant's arm with p4's sensors, its goals' top the servos' (``plant.u_range``, from 0 as
    eq. (11)'s pressures are)."""
    if plant.u_range[0] != 0.0:
        raise ValueError(f"{plant.name}'s inputs start at {plant.u_range[0]}: eq. (11) saturates from 0")
    return InstrumentedArm(plant.make(), p4cfg["plant"], plant.u_range[1])


def levels(plant: TaskPlant, p4cfg: dict) -> np.ndarray:
    """p4's factorial levels (0, 0.6, 1.2, 1.8 bar of 0-2 bar) at the same fractions of the servos' range."""
    return plant.scaled(np.asarray(p4cfg["data"]["levels_bar"]) / p4cfg["plant"]["max_pressure_bar"])


def factorial_data(plant: TaskPlant, p4cfg: dict, sets: int | None = None) -> dict[str, np.ndarray]:
    """p4's campaign (``campaign.factorial_data``) on the arm: the 4^6 full-factorial goals (or the
    ``sets`` of them a budget keeps, ``factorial.design``), applied one after another and each held
    ``settle_samples``; then the lengths, the rigid bodies, the tip (rigid body 3's centroid, here in the
    arm's base frame: rigid body 1's); the held-out part as p4 draws it."""
    arm = instrumented(plant, p4cfg)
    arm.reset(rng_for(p4cfg["seed"], "factorial"))
    goals = factorial.design(levels(plant, p4cfg), sets, p4cfg["seed"])
    lengths, bodies = [], []
    for g in goals:
        lengths.append(arm.hold(g, p4cfg["data"]["settle_samples"])[:6])
        bodies.append(arm.rigid_bodies() - arm.arm.base[:3, 3])
    bodies = np.array(bodies)
    held = p4_campaign.held_out(len(goals), p4cfg["data"]["validation_fraction"], p4cfg["seed"])
    return {"pressure": goals, "lengths": np.array(lengths), "bodies": bodies,
            "tip": bodies[:, 2].mean(axis=1), "validation": held}  # fmt: skip


def network_data(data: dict, d: float) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """NN_1-NN_3's inputs and targets (``training.network_data`` on the arm): the rigid bodies' postures
    and each section's arc from the measured lengths by the arm's routing (``tendon_arcs``)."""
    q = posture_from_rigid_bodies(data["bodies"])
    arc1, arc2 = tendon_arcs(data["lengths"], d)
    return {"NN1": (q["x2"], np.hstack([q["x1"], q["x2p"]])), "NN2": (q["x1"], arc_to_nn(arc1)),
            "NN3": (q["x2p"], arc_to_nn(arc2))}  # fmt: skip


def sl_network(p4cfg: dict, train: tuple, val: tuple, name: str):
    """One SL network at the size of Table 1's sweep with the lowest validation MSE (its trainings drawn as
    ``training.table1_trainings`` draws them), trained again from the final stream as
    ``training.fit_sl_network`` trains it."""
    c = p4cfg["networks"]

    def trained(h, stream):
        return train_separate_learning(*train, h, rng_for(p4cfg["seed"], stream), lam=c["sl_lambda"],
                                       iterations=c["sl_iterations"], X_val=val[0], T_val=val[1],
                                       output_change=c["sl_output_change"], keep=c["sl_keep"])  # fmt: skip

    best = min(p4_training.hidden_sizes(p4cfg), key=lambda h: trained(h, f"{name}_SL_{h}")[1]["val_mse"])
    return trained(best, f"{name}_final")[0], best


def networks(plant: TaskPlant, p4cfg: dict, sets: int | None = None) -> tuple[dict, dict[str, float]]:
    """The five networks by p4's recipe on the arm's campaign (of ``sets`` goal sets at a budget), and the
    SL sizes chosen."""
    data = factorial_data(plant, p4cfg, sets)
    train, val = p4_campaign.factorial_split(data)
    d = plant.cfg["plant"]["tendon_radius_mm"]
    xy_train, xy_val = network_data(train, d), network_data(val, d)
    nets, sizes = {}, {}
    for name in NETWORKS:
        nets[name], sizes[f"{name}_hidden"] = sl_network(p4cfg, xy_train[name], xy_val[name], name)
    return nets | {w: p4_training.fit_lm_network(p4cfg, data, w) for w in LM_NETWORKS}, sizes


class InBaseFrame:
    """p4's ``PathTracker`` on the arm: each target [mm] in the cameras' frame taken into the arm's base
    frame (rigid body 1's, in which NN_1 learned the tip), the base standing still; the six goals out."""

    def __init__(self, tracker: p4_tracking.PathTracker, base_mm: np.ndarray):
        self.tracker, self.base = tracker, np.asarray(base_mm, float)
        self.references = ("target_x_mm", "target_y_mm", "target_z_mm")

    def reset(self) -> None:
        self.tracker.reset()

    def step(self, y, r) -> np.ndarray:
        return self.tracker.step(y, np.r_[np.asarray(r[:3], float) - self.base, 0.0, 0.0])[:6]


def tracker(plant: TaskPlant, p4cfg: dict, nets: dict, n: int) -> InBaseFrame:
    """p4's controller (``tracking.PathTracker`` with the ``ArmIK`` and the cascaded PI of p4's config),
    a new target every ``n`` samples; the goals' top p4's p_max of eqs. (10)-(11)."""
    top = plant.u_range[1]
    cfg = {**p4cfg, "plant": {**p4cfg["plant"], "max_pressure_bar": top}}
    a, nn = plant.cfg["plant"], p4cfg["networks"]
    ik = ArmIK(nets["NN1"], nets["NN2"], nets["NN3"], a["tendon_radius_mm"], 2.0 * a["section_length_mm"],
               penalty=nn["sl_lambda"], select=nn["posture_selection"])  # fmt: skip
    pi = p4_tracking.cascaded_pi(cfg, nets)
    c = p4cfg["controller"]
    inner = p4_tracking.PathTracker(ik, nets["pressure"], nets["forward"], pi, n, top, c["p0_selection"],
                                    c["pressure_estimate"])  # fmt: skip
    base = np.array([a["base_x_mm"], a["base_y_mm"], a["base_z_mm"]])
    return InBaseFrame(inner, base)


def near(plant: TaskPlant, p4cfg: dict, nets: dict, n: int, stream: str):
    """p2's own task (Fig. 13): the near target held for p2's ``iterations`` samples from the arm at rest
    (p2's home goals, all equal, leave it as straight), a new update step every ``n`` samples, noise from
    ``stream``; p2's metrics
    of the measured tip (``experiments.response_metrics``), and the tip error split in two: the arm's tip
    at the last step's desired lengths (its constant-curvature model, ``tendon_arcs``) from the target,
    the IK's share, and the largest gap between the true and the desired lengths at the end, the PI's;
    and the update steps whose P0 of least variation found no goals in range (``NominalPressures.feasible``:
    the step then starts from the previous goals, for eq. 11 to bring into range)."""
    c = plant.cfg["control"]
    target = p2.target_of(plant.cfg, "near")
    ctl = tracker(plant, p4cfg, nets, n)
    traj = run_closed_loop(instrumented(plant, p4cfg), ctl, np.tile(target, (c["iterations"] + 1, 1)),
                           c["iterations"], rng_for(plant.cfg["seed"], stream))  # fmt: skip
    desired = ctl.tracker.desired[-1]
    arc1, arc2 = tendon_arcs(desired, ctl.tracker.ik.d)
    ik_tip = arm_tips(arc1[None], arc2[None])[0] + ctl.base
    split = {"ik_tip_error_mm": float(np.linalg.norm(ik_tip - target)),
             "length_error_max_mm": float(np.abs(traj.extras["lengths_mm"][-1] - desired).max()),
             "p0_out_of_range_steps": int(np.sum(~np.array(ctl.tracker.p0_feasible)))}  # fmt: skip
    return p2.response_metrics(replace(traj, y=traj.y[:, -3:]), c["settle_band_mm"]) | split, traj


def staircase(plant: TaskPlant, p4cfg: dict, nets: dict, targets: np.ndarray, hold: int, pre: int,
              stream: str):  # fmt: skip
    """The shared task as p4 runs a path: each target one update step of ``hold`` samples after ``pre``
    untimed steps at the first, noise from ``stream``; the measured tips at the end of each timed step and
    the run."""
    reference = staircase_reference(targets, hold, pre)
    traj = run_closed_loop(instrumented(plant, p4cfg), tracker(plant, p4cfg, nets, hold), reference,
                           len(reference) - 1, rng_for(plant.cfg["seed"], stream))  # fmt: skip
    return traj.y[hold::hold, -3:][pre : pre + len(targets)], traj

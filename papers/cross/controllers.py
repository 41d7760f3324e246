"""The study's own controllers, beside the papers' methods: the do-nothing baseline, the nameplate inverse
p1's Method 1 becomes on a plant without its kinematic model, and the offset-free correction put behind a
static inverse (``papers.cross.cells``, ``task_cells``)."""

from __future__ import annotations

import numpy as np

from papers.cross.siso import SisoPlant


class DoNothing:
    """The baseline every method on a plant is set beside: the input ``u`` held whatever the reference
    (``rest_input``: where the plant rests); what a method that commands next to nothing scores."""

    def __init__(self, u):
        self.u = np.atleast_1d(np.asarray(u, float))

    def reset(self) -> None:
        pass

    def step(self, y, r) -> np.ndarray:
        return self.u.copy()


def rest_input(plant: SisoPlant) -> np.ndarray:
    """A SISO plant's input at rest: 0 (the wire's motor at its zero, the motor unpowered), or the end of
    its input range nearest 0."""
    lo, hi = plant.u_range
    return np.array([min(max(0.0, lo), hi)])


class OffsetFree:
    """A controller behind the plain offset-free correction (the study's, not a paper's): p1's three methods
    invert the reference statically (their command does not move with the measured output), so a plant
    whose output sits off their model stays off. The correction takes the reference the last command aimed
    at, r'(k-1), as the model's prediction of y(k), the difference d(k) = y(k) - r'(k-1) as a constant
    disturbance, and aims the next command at r'(k) = r(k) - d(k) (r'(0) = r(0)): at a constant reference and
    disturbance the output then settles on the reference. Which of a method's errors is its model's and
    which its structure's (static inverse or feedback) is then two cells' difference."""

    def __init__(self, controller):
        self.controller, self.aimed = controller, None

    def reset(self) -> None:
        self.controller.reset()
        self.aimed = None

    def step(self, y, r) -> np.ndarray:
        r = np.asarray(r, float).reshape(-1)
        aim = r if self.aimed is None else r - (np.asarray(y, float).reshape(-1)[: len(r)] - self.aimed)
        self.aimed = aim
        return self.controller.step(y, aim)


class NameplateInverse:
    """Method 1's kind of controller on a plant without its kinematic model: the static inverse from the
    plant's design data, no identification (p1's Method 1 is eq. (6), the motor angle from the wire
    geometry r / R1; a DC motor's design data are its nameplate, the input range driving the output range
    linearly: u = u_lo + (r - y_lo) (u_hi - u_lo) / (y_hi - y_lo), clipped to the input range)."""

    def __init__(self, plant: SisoPlant):
        self.u_range, self.y_range = plant.u_range, plant.y_range

    def reset(self) -> None:
        pass

    def step(self, y, r) -> np.ndarray:
        (u_lo, u_hi), (y_lo, y_hi) = self.u_range, self.y_range
        u = u_lo + (float(np.asarray(r).reshape(-1)[0]) - y_lo) * (u_hi - u_lo) / (y_hi - y_lo)
        return np.array([min(max(u, u_lo), u_hi)])

"""p4's hybrid IK (Fig. 8) and the cascaded PI of Sec. IV (eqs. 12-15, 22-23, convergence checks 43-44)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from common.nn import FittedNet, input_jacobian
from papers.p4_bcm_hybrid.kinematics import arcs_to_points, bellow_lengths, compose_arcs, last_axis, triple
from papers.p4_bcm_hybrid.networks import SigmoidNet


def arc_to_nn(arc: np.ndarray) -> np.ndarray:
    """(s, beta, kappa) -> (s, kappa s cos beta, kappa s sin beta): continuous where beta wraps or is
    undefined (straight segment), so that a network can learn it; ``nn_to_arc`` inverts it."""
    s, beta, kappa = triple(arc)
    return np.stack([s, kappa * s * np.cos(beta), kappa * s * np.sin(beta)], axis=-1)


def nn_to_arc(v: np.ndarray) -> np.ndarray:
    s, bx, by = triple(v)
    return last_axis(s, np.arctan2(by, bx), np.hypot(bx, by) / s)


POSTURE_SELECTIONS = ("network", "nearest_network", "nearest_previous")


@dataclass
class HybridIK:
    """Fig. 8: NN_1 tip x2 -> (x1, x2'); NN_2 x1 -> xi_1; NN_3 x2' -> xi_2; lengths by eq. (2) inverted.
    The total length is then restored to L (the central wire) by shifting both segments' lengths.

    Which posture (Sec. III-B): the tip -> posture map is many-valued, and eq. (9) puts "the penalty term"
    lambda (||dx1||^2 + ||dx2'||^2) into NN_1's SL training risk "to select a particular solution from
    multiple possible solutions" (``train_separate_learning``). ``select`` names the reading:

    - ``"network"`` (the method): NN_1's output as it is, trained with eq. (9); no posture solved at run time;
    - ``"nearest_network"`` (a reading): a numerical IK at run time, which the text does not use: the posture,
      within NN_1's output range (the bounds Omega_min, Omega_max), that reaches the tip (eqs. 4-7,
      ``compose_postures``) with the central wire's total length, nearest in eq. (9)'s penalty to NN_1's
      own output for the target;
    - ``"nearest_previous"`` (a reading): the same, nearest to the posture selected at the previous path
      point (NN_1's output where there is none); it drifts along the family of postures that reach a tip.
    """

    nn1: SigmoidNet
    nn2: SigmoidNet
    nn3: SigmoidNet
    d: float
    total_length: float
    penalty: float = 1e-3
    select: str = "network"

    def posture(self, tip, previous=None) -> np.ndarray:
        """(x1, x2') for one target tip, selected as the class docstring says."""
        if self.select not in POSTURE_SELECTIONS:
            raise ValueError(f"unknown posture selection {self.select!r}; allowed: {POSTURE_SELECTIONS}")
        tip = np.asarray(tip, float)
        guess = self.nn1.predict(tip[None, :])[0]
        if self.select == "network":
            return guess
        lo, hi = self.nn1.y_map.lo, self.nn1.y_map.hi  # Omega_min, Omega_max: the trained range
        use_previous = self.select == "nearest_previous" and previous is not None
        anchor = np.asarray(previous, float) if use_previous else guess
        weight = np.sqrt(self.penalty)
        from scipy.optimize import least_squares  # here: most rules import this module without solving

        def residuals(Q):  # reach and penalty of a batch of postures (k, 6), a row each
            return np.hstack([self.reach_residuals(Q, tip), weight * (Q - anchor)])

        def displaced(_, postures):  # the forward differences' displaced postures evaluated in one batch
            return list(residuals(np.array(list(postures))))

        return least_squares(lambda q: residuals(q[None, :])[0], np.clip(anchor, lo, hi), bounds=(lo, hi),
                             xtol=1e-10, workers=displaced).x  # fmt: skip

    def reach_residual(self, q, tip) -> np.ndarray:
        """[mm] The PCC tip of posture q = (x1, x2') minus the target (eqs. 4-7), and s1 + s2 - L."""
        return self.reach_residuals(np.asarray(q, float)[None, :], tip)[0]

    def reach_residuals(self, Q, tip) -> np.ndarray:
        """``reach_residual`` for a batch of postures Q (n, 6) -> (n, 4)."""
        arc1, arc2 = arcs_to_points(Q[:, :3]), arcs_to_points(Q[:, 3:])
        out = np.empty((len(Q), 4))
        out[:, :3] = compose_arcs(arc1, arc2) - tip
        out[:, 3] = arc1[:, 0] + arc2[:, 0] - self.total_length
        return out

    def nominal_pressures(
        self, tip, posture, pressure_net, common_mode, reference, p_max: float
    ) -> NominalPressures:
        """Sec. IV-B's P0 of least pressure variation from ``reference`` among the solutions for ``tip``: the
        postures reaching it (within NN_1's output range), each with the pressure network's set for its
        lengths moved along ``common_mode`` (the pressure direction that moves no length, or zeros), from
        the IK's ``posture`` (``least_variation_pressures``); parameters (x1, x2', c)."""
        n = np.asarray(common_mode, float)

        def pressure_of(X):
            return pressure_net.predict(self.lengths_of(X[:, :6])) + X[:, 6:7] * n

        lo, hi = self.nn1.y_map.lo, self.nn1.y_map.hi
        x0 = np.r_[np.clip(posture, lo, hi), 0.0]
        bounds = [*zip(lo, hi, strict=True), (-p_max, p_max)]  # the common mode: less than the range
        reach = lambda X: self.reach_residuals(X[:, :6], tip)  # noqa: E731
        return least_variation_pressures(pressure_of, reach, x0, reference, p_max, bounds)

    def lengths_of(self, postures) -> np.ndarray:
        """The six bellow lengths of postures (n, 6) by NN_2, NN_3 and eq. (2) inverted, total length L."""
        postures = np.atleast_2d(postures)
        lengths = np.empty((len(postures), 6))
        lengths[:, :3] = bellow_lengths(nn_to_arc(self.nn2.predict(postures[:, :3])), self.d)
        lengths[:, 3:] = bellow_lengths(nn_to_arc(self.nn3.predict(postures[:, 3:])), self.d)
        excess = (lengths[:, :3].sum(1) / 3 + lengths[:, 3:].sum(1) / 3 - self.total_length) / 2.0  # means
        return lengths - excess[:, None]

    def lengths(self, tip, previous=None) -> tuple[np.ndarray, np.ndarray]:
        """The desired lengths for a target tip and the posture selected on the way."""
        q = self.posture(tip, previous)
        return self.lengths_of(q)[0], q


def length_jacobian(forward_net: FittedNet, pressures: np.ndarray, block_diagonal: bool) -> np.ndarray:
    """J = dl/dP (eq. 21) from the forward network. With ``block_diagonal`` the off-diagonal 3x3 blocks are
    zeroed as the paper states; but with the central wire (s1 + s2 = L) pressurising one segment does
    shorten the other, and the full J also carries the common mode (all six pressures together) that
    moves no length, which the pseudo-inverse then leaves alone (see README)."""
    J = input_jacobian(forward_net, np.asarray(pressures, float))
    if block_diagonal:
        J[:3, 3:] = 0.0
        J[3:, :3] = 0.0
    return J


P0_SELECTIONS = ("least_variation", "least_norm", "network")


@dataclass
class NominalPressures:
    """A step's nominal pressure set P0 (Sec. IV-B), the parameters it was found at, and whether a set in
    [0, p_max] that reaches the target was found (else the start's, for eq. 11 to saturate)."""

    pressures: np.ndarray
    parameters: np.ndarray
    feasible: bool


def least_variation_pressures(pressure_of, reach_of, x0, reference, p_max: float, bounds) -> NominalPressures:
    """Sec. IV-B's selection of P0: "Since multiple solutions may exist for the desired tip pose, a penalty
    regularization is performed to select an optimal actuation pressure set ... [the] Euclidian norm ... the
    minimum pressure variation required to reach a target position".

    Over the parameters x of the solutions (for a batch X (k, len(x)): ``pressure_of(X)`` their pressure
    sets, ``reach_of(X)`` residuals zero where they reach the target; ``bounds`` a (low, high) per
    parameter), from ``x0``: min ||P(x) - reference||^2 s.t. reach(x) = 0 and 0 <= P(x) <= p_max (Sec.
    IV-A's range), by SLSQP, the derivatives by forward differences in one batch. Where it finds none, x0
    and its pressures, ``feasible`` False."""
    x0 = np.asarray(x0, float)
    reference = np.asarray(reference, float)
    cache: dict[bytes, tuple[np.ndarray, ...]] = {}

    def at(x):  # P(x), dP/dx, reach(x), dreach/dx and the range's constraint and its Jacobian, from one
        key = np.asarray(x, float).tobytes()  # batch per point for the objective and constraints
        if key not in cache:
            h = 1e-7 * np.maximum(1.0, np.abs(x))
            X = np.empty((len(x) + 1, len(x)))
            X[0], X[1:] = x, x + np.diag(h)
            P, R = pressure_of(X), reach_of(X)
            dP = ((P[1:] - P[0]) / h[:, None]).T
            cache[key] = (P[0], dP, R[0], ((R[1:] - R[0]) / h[:, None]).T,
                          np.concatenate([P[0], p_max - P[0]]), np.concatenate([dP, -dP]))  # fmt: skip
        return cache[key]

    def variation(x):
        return float(np.sum((at(x)[0] - reference) ** 2))

    def variation_gradient(x):
        P, dP = at(x)[:2]
        return 2.0 * dP.T @ (P - reference)

    reach = {"type": "eq", "fun": lambda x: at(x)[2], "jac": lambda x: at(x)[3]}
    in_range = {"type": "ineq", "fun": lambda x: at(x)[4], "jac": lambda x: at(x)[5]}
    from scipy.optimize import minimize  # here: most rules import this module without solving

    result = minimize(variation, x0, jac=variation_gradient, method="SLSQP", bounds=bounds,
                      constraints=[reach, in_range], options={"maxiter": 200, "ftol": 1e-10})  # fmt: skip
    if not result.success:
        return NominalPressures(pressure_of(x0[None, :])[0], x0, False)
    return NominalPressures(pressure_of(result.x[None, :])[0], result.x, True)


GAIN_RULES = ("accumulating", "reset")
INTEGRALS = ("per_update_step", "run_long")
SATURATIONS = ("eq11", "per_channel")


class CascadedPI:
    """Eqs. (12)-(15): P_hat(t) = P_hat(t-1) + K_P e(t) + K_I e_I(t), e = l_d - l_a, every sample, the
    integral e_I of eq. (15) summed from each update step's start (``integral="per_update_step"``: each
    point of Sec. IV-B's "piece-wise (or step-through) position control" is a position problem of its own,
    and "the integral control is only used to reduce steady-state error" in it) or from the run's start
    (``"run_long"``, eq. 15's sum from zeta = 1 read as the run's first sample), held while the pressures
    are saturated (``anti_windup``, not in the text).

    ``saturation``: ``"eq11"`` (Sec. IV-A) returns the controller's P_hat as it is, for the valves' low-level
    controller to bring into [0, p_max] by eq. (11) (``plant.saturate``: negatives to 0, all scaled by
    p_max / P_max when one exceeds p_max), so that the epsilon of eqs. (20)-(23) is P_allowable / P_max
    there; ``"per_channel"`` (a reading) clips each channel of P_hat to [0, p_max] first, so that eq. (11)
    never scales.

    The gains change at the start of each update step only (Sec. VI-A: "adjusted at the start of each
    update step ... kept constant within an update step"), with J = dl/dP (eq. 21) from the forward
    network at the nominal pressures (block-diagonal as Sec. IV-B states, or full) and W_P = w_p I,
    W_I = w_i I. Two rules (``rule``):

    - ``"accumulating"`` (eq. 19, the method): K <- K + dK, "repeated until dK_P and dK_I nearly approach
      zero"; dK_P = eta eps J^T W_P e(t+n) e(t)^T (eq. 22) and dK_I likewise with e_I (eq. 23), where t is
      the previous update step's start and t + n now, n samples later (the error the previous target
      left, n the samples per update step: the horizon over which a pressure change acts within one
      step). The first step starts from K_P0 = k0 J^+ and K_I0 = 0.
    - ``"reset"`` (the ablation, the previous reading): K_P = k0 J^+ + dK_P and K_I = dK_I afresh at every
      step, with the error the step starts with for both e(t) and e(t+n), and the integral as it stands
      for both e_I(t) and e_I(t+n). The rule resets the gains only; which integral runs is ``integral``.

    ``checks`` keeps, per step, the convergence conditions (43)-(44) and how far the gains have moved.
    """

    def __init__(self, forward_net: FittedNet, eta: float, w_p: float, w_i: float, k0: float, p_max: float,
                 block_diagonal: bool = True, rule: str = "accumulating", integral: str = "per_update_step",
                 anti_windup: bool = True, saturation: str = "eq11"):  # fmt: skip
        if rule not in GAIN_RULES:
            raise ValueError(f"unknown gain rule {rule!r}; allowed: {GAIN_RULES}")
        if integral not in INTEGRALS:
            raise ValueError(f"unknown integral {integral!r}; allowed: {INTEGRALS}")
        if saturation not in SATURATIONS:
            raise ValueError(f"unknown saturation {saturation!r}; allowed: {SATURATIONS}")
        self.saturation = saturation
        self.net, self.eta, self.w_p, self.w_i, self.k0, self.p_max = forward_net, eta, w_p, w_i, k0, p_max
        self.block_diagonal, self.rule, self.integral, self.anti_windup = (
            block_diagonal,
            rule,
            integral,
            anti_windup,
        )
        self.e_int = np.zeros(6)
        self.K_P, self.K_P0, self.K_I, self._start = None, None, np.zeros((6, 6)), None
        self.checks: list[dict] = []

    def start_step(self, l_d, l_a, p_hat, epsilon: float) -> None:
        J = length_jacobian(self.net, p_hat, self.block_diagonal)
        l_a = np.asarray(l_a, float)
        e_new = np.asarray(l_d, float) - l_a
        if self.rule == "reset":
            e_t, e_tn, i_t, i_tn = e_new, e_new, self.e_int, self.e_int
        elif self._start is None:
            e_t = e_tn = i_t = i_tn = np.zeros(6)
        else:
            (e_t, i_t), e_tn, i_tn = self._start, self.l_d - l_a, self.e_int
        dK_P = self.eta * epsilon * J.T @ (self.w_p * e_tn)[:, None] @ e_t[None, :]  # eq. 22
        dK_I = self.eta * epsilon * J.T @ (self.w_i * i_tn)[:, None] @ i_t[None, :]  # eq. 23
        if self.rule == "reset":
            self.K_P0 = self.k0 * np.linalg.pinv(J, rcond=1e-2)
            self.K_P, self.K_I = self.K_P0 + dK_P, dK_I
        else:
            if self.K_P is None:  # K_P0 = k0 J^+ once, at the first step; the gains accumulate from it
                self.K_P0 = self.k0 * np.linalg.pinv(J, rcond=1e-2)
                self.K_P = self.K_P0.copy()
            self.K_P, self.K_I = self.K_P + dK_P, self.K_I + dK_I
            self._start = (e_new, self.e_int.copy())
        if self.integral == "per_update_step":
            self.e_int = np.zeros(6)
        self.l_d = np.asarray(l_d, float)
        H = J @ J.T  # what J = C A^(n-1) B makes of eq. (36)'s C A^(n-1) B J^T; the text names it J^T J,
        # which for a square J has the same eigenvalues, so conditions (43)-(44) take the same values
        eta1, eta2 = self.eta * float(e_t @ e_t), self.eta * float(i_t @ i_t)  # eq. (30)
        eye, scale = np.eye(6), np.linalg.norm(self.K_P0)
        self.checks.append({
            "cond43": float(np.linalg.norm(eye - epsilon * eta1 * H.T * self.w_p, 2)),
            "cond44": float(np.linalg.norm(eye - epsilon * eta2 * H.T * self.w_i, 2)),
            "dK_P_rel": float(np.linalg.norm(dK_P) / scale),
            "K_P_moved_rel": float(np.linalg.norm(self.K_P - self.K_P0) / scale),
            "K_I_rel": float(np.linalg.norm(self.K_I) / scale),
        })  # fmt: skip

    def step(self, l_a, p_hat) -> np.ndarray:
        e = self.l_d - np.asarray(l_a, float)  # eq. 14
        p_new = np.asarray(p_hat, float) + self.K_P @ e + self.K_I @ (self.e_int + e)  # eqs. 12-13
        saturated = bool(np.any(p_new < 0.0) or np.any(p_new > self.p_max))
        if not self.anti_windup or not saturated:
            self.e_int = self.e_int + e  # eq. 15; held while the pressures are saturated (anti-windup)
        return np.clip(p_new, 0.0, self.p_max) if self.saturation == "per_channel" else p_new

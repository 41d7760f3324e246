"""p1's controllers: Method 1 (eqs. 3-6), the NN inverse model, K-MPC (eqs. 18, 26-28) and the selective
scheme of Fig. 4. What each sees: Method 1 and the NN map the reference alone to a motor angle (the
paper: "based on the reference trajectory, the motor angles are calculated"); K-MPC starts each
optimisation from the lifted camera measurement z[1] = Y(x[k]) (eq. 28). The same for tight and slack.
"""

from __future__ import annotations

import numpy as np

from common.koopman import Dictionary, KoopmanPredictor, LiftedState, edmd_with_input
from common.mpc import LinearMPC, MPCController
from common.nn import FittedNet


def sweep_signal(n_half: int = 40, step_pulses: int = 1000, start_pulses: int = -20000) -> np.ndarray:
    """Eq. (29), in motor pulses: up from -20000 to 20000 in steps of 1000 (x in [0, 40]), then back."""
    x = np.arange(2 * n_half + 1)
    up = start_pulses + step_pulses * x
    return np.where(x <= n_half, up, 2 * (start_pulses + step_pulses * n_half) - up)


class NoStableRidge(ValueError):
    """The smallest-stable ridge rule found no ridge in the grid whose A is stable."""


class Method1:
    """Eq. (6) with i = 1: the motor angle u = -(r / R1) phi_ref for the reference bending angle."""

    def __init__(self, wire_offset_mm: float, reel_radius_mm: float):
        self.ratio = wire_offset_mm / reel_radius_mm

    def reset(self) -> None:
        pass

    def step(self, y, r) -> np.ndarray:
        return np.array([-self.ratio * float(np.asarray(r).reshape(-1)[0])])


class NNInverse:
    """The 1-10-1 network of Sec. IV-D: bending angle in, motor angle out (reference only)."""

    def __init__(self, net: FittedNet):
        self.net = net

    def reset(self) -> None:
        pass

    def step(self, y, r) -> np.ndarray:
        return self.net.predict(np.atleast_1d(np.asarray(r, float)).reshape(1, 1))[0]


RIDGE_RULES = ("smallest_stable", "held_out_repetition")


def kmpc_lift(order: int, normalisation: str) -> Dictionary:
    """Eq. (27)'s state part: [x, e P_1(x / e), ..., e P_order(x / e)] with e = max |x| (``"max_abs"``, the
    paper), or the min-max normalised Legendre block (``"min_max"``, the ablation)."""
    return Dictionary.from_spec([{"kind": "legendre", "order": order, "normalisation": normalisation}])


def fit_predictor(
    x: np.ndarray, u: np.ndarray, order: int, normalisation: str, ridge: float
) -> KoopmanPredictor:
    """Eqs. (18), (26), (27) on the snapshot pairs (x[k], u[k]) -> x[k+1]: EDMD by minimum-norm least
    squares (eq. 18's pseudo-inverse) with the input block e (u / e) = u, plus ``ridge`` ||[A B]||^2."""
    x = np.asarray(x, float).reshape(-1, 1)
    u = np.asarray(u, float).reshape(-1, 1)[: len(x) - 1]
    return edmd_with_input(x[:-1], x[1:], u, kmpc_lift(order, normalisation), ridge=ridge)


def held_out_error(records: np.ndarray, u: np.ndarray, order: int, normalisation: str, ridge: float) -> float:
    """Leave one repetition of the sweep out: fit on the mean of the others (as the paper fits on the mean
    of all nine), predict the held-out repetition free-running from its first angle with the sweep's
    inputs (z[i+1] = A z[i] + B u[i], the prediction eq. 28 optimises over), RMSE over its samples; the
    mean over the folds. Identification data only."""
    records = np.asarray(records, float)
    errors = []
    for j in range(len(records)):
        model = fit_predictor(np.delete(records, j, axis=0).mean(axis=0), u, order, normalisation, ridge)
        predicted = model.simulate([records[j, 0]], np.asarray(u, float)[: records.shape[1] - 1, None])[:, 0]
        errors.append(np.sqrt(np.mean((predicted[1:] - records[j, 1:]) ** 2)))
    error = float(np.mean(errors))
    return error if np.isfinite(error) else float("inf")


def choose_ridge(records: np.ndarray, u: np.ndarray, ident: dict) -> float:
    """The regularisation of eq. (17) ("regularization may need to be carried out", Sec. III-B), by a rule
    fixed in config and applied alike at every seed, on the identification sweep alone:

    - ``"smallest_stable"`` (the default, the reading nearest the text): the smallest value whose A,
      fitted on the mean sweep, has every eigenvalue inside the unit circle: eq. (18)'s plain
      pseudo-inverse (ridge 0) wherever that A is stable, regularised only as far as stability needs
      (Sec. III-B judges the model by the eigenvalues of (18));
    - ``"held_out_repetition"`` (a reading, the repository's own rule): the ``ridge_grid`` value with the
      smallest ``held_out_error`` (the smallest such value on a tie).
    """
    rule, grid = ident["ridge_rule"], sorted(ident["ridge_grid"])
    order, normalisation = ident["legendre_order"], ident["lift_normalisation"]
    if rule == "held_out_repetition":
        if len(records) < 2:
            raise ValueError("the held-out-repetition ridge rule needs at least two repetitions of the sweep")
        errors = [held_out_error(records, u, order, normalisation, r) for r in grid]
        return float(grid[int(np.argmin(errors))])
    if rule == "smallest_stable":
        mean = np.asarray(records, float).mean(axis=0)
        for ridge in grid:
            if np.abs(fit_predictor(mean, u, order, normalisation, ridge).eigenvalues).max() < 1.0:
                return float(ridge)
        raise NoStableRidge(f"no ridge in {grid} gives a stable Koopman predictor; extend ridge_grid")
    raise ValueError(f"unknown ridge_rule {rule!r}; allowed: {RIDGE_RULES}")


def fit_kmpc_model(records: np.ndarray, u: np.ndarray, ident: dict) -> KoopmanPredictor:
    """The K-MPC predictor of Sec. IV-C: the ridge chosen by ``choose_ridge`` on the repetitions, then
    eq. (18) on their mean (the paper: "the average values are used as the experimental data").

    ``records`` is (repetitions, samples): the angle after each sweep command; ``u`` the sweep's commands
    from the second on (u[k] moves x[k] to x[k+1]).
    """
    ridge = choose_ridge(records, u, ident)
    mean = np.asarray(records, float).mean(axis=0)
    return fit_predictor(mean, u, ident["legendre_order"], ident["lift_normalisation"], ridge)


class RecedingInverse:
    """K-MPC as p1 uses it: the motor angle for a reference, computed by receding-horizon MPC (eq. 28)
    on the Koopman predictor itself, as Fig. 9 verifies it: start from the lifted measurement
    z[1] = Y(x[k]), solve, advance the *model* one step with the first input, repeat ``receding_steps``
    times; the last input is sent to the motor. Between the steps the model's next angle is lifted again
    (``relift``, the repository's reading: the text does not say) or the lifted state propagates as
    z+ = A z + B u (Sec. III-B 2: "The outputs of the predictive horizon are the lifted states").
    """

    def __init__(self, model: KoopmanPredictor, mpc: LinearMPC, receding_steps: int, relift: bool = True):
        self.model, self.mpc, self.n, self.relift = model, mpc, int(receding_steps), bool(relift)
        self.lifted = LiftedState(model.lift)

    def reset(self) -> None:
        pass

    def plan(self, x0: float, r: float) -> tuple[np.ndarray, np.ndarray]:
        """Model states and inputs of the receding steps (Fig. 9)."""
        x, xs, us = float(x0), [float(x0)], []
        z = self.lifted([x])
        for _ in range(self.n):
            u = self.mpc.solve(z, r, 0.0)
            z = self.model.A @ z + self.model.B @ u
            x = float((self.model.C @ z)[0])
            if self.relift:
                z = self.lifted([x])
            xs.append(x)
            us.append(float(u[0]))
        return np.array(xs), np.array(us)

    def step(self, y, r) -> np.ndarray:
        _, us = self.plan(float(np.asarray(y).reshape(-1)[0]), float(np.asarray(r).reshape(-1)[0]))
        return us[-1:]


def kmpc_mpc(model: KoopmanPredictor, mcfg: dict) -> LinearMPC:
    """Eq. (28): Q, R, horizon N and box bounds on the motor angle (E z + F u <= b with E = 0): +-u_max_rad,
    or [u_min, u_max] where ``mcfg`` names an ``input_range`` (the method run on another plant's input).

    The motor bound is rarely active here, so OSQP runs without polishing, to ``solver_eps`` (1e-8).
    """
    u_min, u_max = mcfg.get("input_range", (-mcfg["u_max_rad"], mcfg["u_max_rad"]))
    return LinearMPC(
        model.A, model.B, model.C,
        horizon=mcfg["horizon"], Q=mcfg["Q"], R=mcfg["R"],
        u_min=u_min, u_max=u_max, eps=mcfg["solver_eps"], polish=False,
    )  # fmt: skip


def kmpc_controller(
    model: KoopmanPredictor, mcfg: dict, receding_steps: int, relift: bool
) -> RecedingInverse:
    """K-MPC as the paper's Figs. 9-11 use it (``RecedingInverse`` on the MPC of eq. 28)."""
    return RecedingInverse(model, kmpc_mpc(model, mcfg), receding_steps, relift)


def kmpc_first_input(model: KoopmanPredictor, mcfg: dict) -> MPCController:
    """Plain receding-horizon KMPC (Korda and Mezic, the paper's ref. [20]): one solve of eq. (28) per
    command from the lifted measurement, its first input to the motor, no offset correction: Sec. III-B 2's
    receding-horizon controller, read as the command K-MPC sends (``mpc.command: first_input``, a
    reading); the seed sweep also runs it beside K-MPC at every seed.
    """
    return MPCController(kmpc_mpc(model, mcfg), LiftedState(model.lift), offset_free=False)


class SelectiveController:
    """Fig. 4: probe with u_max, judge the wires from the measured angle, then Method 1 or K-MPC.

    Judgement: the wires are slack when the angle measured at u_max falls short of Method 1's prediction
    by more than ``slack_tolerance`` (a fraction of it). If K-MPC is needed and no Koopman operator
    exists yet, the controller first plays the identification sweep (eq. 29) ``repetitions`` times,
    identifies the operator from the measured repetitions with ``fit_model(records, u)`` (eq. 18), and then
    controls with ``make_kmpc(model)``. ``modes`` records each step's mode.
    """

    def __init__(self, method1: Method1, u_max: float, slack_tolerance: float, sweep_rad, repetitions: int,
                 fit_model, make_kmpc, model: KoopmanPredictor | None = None):  # fmt: skip
        self.method1, self.u_max, self.tol = method1, u_max, slack_tolerance
        self.sweep, self.repetitions = np.asarray(sweep_rad, float), repetitions
        self.fit_model, self.make_kmpc, self.model = fit_model, make_kmpc, model
        self.reset()

    def reset(self) -> None:
        self.phase, self.modes, self.kmpc, self.wires_slack = "probe", [], None, None
        self._queue: list[float] = []
        self._measured: list[float] = []

    def _judge(self, y0: float) -> None:
        expected = self.u_max / -self.method1.ratio  # Method 1's angle at u_max
        self.wires_slack = abs(y0) < (1.0 - self.tol) * abs(expected)
        if not self.wires_slack:
            self.phase = "method1"
        elif self.model is None:
            self.phase = "collect"
            self._queue = list(np.tile(self.sweep, self.repetitions))
        else:
            self._start_kmpc()

    def _start_kmpc(self) -> None:
        self.phase = "kmpc"
        self.kmpc = self.make_kmpc(self.model)
        self.kmpc.reset()

    def step(self, y, r) -> np.ndarray:
        y0 = float(np.asarray(y).reshape(-1)[0])
        if self.phase == "probe":
            self.phase = "judge"
            return self._emit("probe", self.u_max)
        if self.phase == "judge":
            self._judge(y0)
        if self.phase == "collect":
            if len(self._queue) < len(self.sweep) * self.repetitions:
                self._measured.append(y0)  # the angle after the previous sweep command
            if self._queue:
                return self._emit("collect", self._queue.pop(0))
            records = np.reshape(self._measured, (self.repetitions, len(self.sweep)))
            self.model = self.fit_model(records, self.sweep)
            self._start_kmpc()
        if self.phase == "method1":
            return self._emit("method1", self.method1.step(y, r)[0])
        return self._emit("kmpc", self.kmpc.step(y, r)[0])

    def _emit(self, mode: str, u: float) -> np.ndarray:
        self.modes.append(mode)
        return np.array([u])

"""Simulated plant of p3: a 12 V, 260 RPM, 160:1 encoder gear motor behind an L298 driver.

Physics (motor side, SI units), integrated exactly over sub-steps of ``substep_s`` (zero-order hold of
the voltage and of the friction torque over each sub-step, matrix exponential of the linear part):

    L di/dt = V - R i - Ke w                       armature circuit
    J dw/dt = Kt i - b w - Tc sign(w)              rotor + reflected gearbox inertia, viscous + Coulomb
    d theta/dt = w                                  motor-shaft angle

Coulomb friction sticks the rotor at w = 0 while |Kt i| <= Tc (a dead zone of about Tc R / Kt volts).
The driver: the commanded voltage becomes an 8-bit PWM value, round(u 255 / 11.84), saturated to
0..255, and the motor sees 11.84 V x duty (p3 Sec. III-A: 11.84 V measured at full duty).

Measurement (p3 Sec. II-E, Fig. 3): channel c1 of a 3-pulse-per-revolution encoder on the motor shaft
(480 rising edges per output revolution = 3 x 160); rising edges are counted, the count difference
over a window of k samples gives counts/s, then RPS = counts/s / 480, RPM = 60 RPS, then a first-order
low-pass filter, all sampled at 0.1 s. The only roughness in the measured speed is the edge count's
quantisation (60 / (480 k Ts) RPM per count); the encoder's angular phase at start is drawn from the rng.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

RPM_PER_RAD_S = 60.0 / (2.0 * np.pi)


@dataclass(frozen=True)
class MotorParameters:
    """The plant's parameters. Their values, units and sources are written once, in config.yaml's
    ``plant`` block (its schema requires every one); ``make_plant`` builds the plant from it."""

    rated_voltage_v: float
    rated_speed_rpm: float
    gear_ratio: float
    pulses_per_motor_rev: int
    full_duty_voltage_v: float
    pwm_levels: int
    resistance_ohm: float
    inductance_h: float
    no_load_current_a: float
    coulomb_share: float
    mechanical_time_constant_s: float
    substep_s: float

    @property
    def torque_constant(self) -> float:
        """Kt = Ke [V s/rad = N m/A] from the rating: 12 V = R I0 + Ke w_no_load."""
        w_nl = self.rated_speed_rpm * self.gear_ratio / RPM_PER_RAD_S
        return (self.rated_voltage_v - self.resistance_ohm * self.no_load_current_a) / w_nl

    @property
    def friction(self) -> tuple[float, float]:
        """(Tc [N m], b [N m s/rad]): the no-load torque Kt I0 split into Coulomb and viscous parts."""
        w_nl = self.rated_speed_rpm * self.gear_ratio / RPM_PER_RAD_S
        t_nl = self.torque_constant * self.no_load_current_a
        return self.coulomb_share * t_nl, (1.0 - self.coulomb_share) * t_nl / w_nl

    @property
    def inertia(self) -> float:
        """J [kg m^2] from the mechanical time constant tau_m = J R / (Kt Ke)."""
        return self.mechanical_time_constant_s * self.torque_constant**2 / self.resistance_ohm


def _zoh(Ac: np.ndarray, Bc: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    n, m = Bc.shape
    M = np.zeros((n + m, n + m))
    M[:n, :n], M[:n, n:] = Ac, Bc
    E = expm(M * h)
    return E[:n, :n], E[:n, n:]


class EncoderDCMotor:
    """The p3 plant: ``step(u_volts) -> measured RPM`` every ``dt`` (Plant interface of common/)."""

    outputs = ("speed_rpm",)  # the encoder chain's measured output-shaft speed
    inputs = ("input_v",)  # the commanded voltage, before the 8-bit PWM

    def __init__(self, params: MotorParameters, dt: float, count_window_samples: int, lowpass_tau_s: float):
        if count_window_samples < 1:
            raise ValueError("count_window_samples must be >= 1")
        self.p, self.dt, self.window = params, float(dt), int(count_window_samples)
        self.n_sub = int(round(dt / params.substep_s))
        if not np.isclose(self.n_sub * params.substep_s, dt):
            raise ValueError(f"dt {dt} s must be a multiple of substep_s {params.substep_s} s")
        self.lowpass_a = float(np.exp(-dt / lowpass_tau_s)) if lowpass_tau_s > 0 else 0.0
        R, L, k, J = params.resistance_ohm, params.inductance_h, params.torque_constant, params.inertia
        self.tc, b = params.friction
        h = params.substep_s
        # moving: state [i, w, theta], inputs [V, friction torque]
        Ac = np.array([[-R / L, -k / L, 0.0], [k / J, -b / J, 0.0], [0.0, 1.0, 0.0]])
        Bc = np.array([[1.0 / L, 0.0], [0.0, 1.0 / J], [0.0, 0.0]])
        self._Ad, self._Bd = _zoh(Ac, Bc, h)
        # stuck (w = 0): only the current moves
        self._a_stuck = np.exp(-R / L * h)
        self.counts_per_output_rev = params.pulses_per_motor_rev * params.gear_ratio

    def reset(self, rng: np.random.Generator) -> np.ndarray:
        self.x = np.zeros(3)  # i [A], w [rad/s], theta [rad]
        self.phase = float(rng.uniform())  # encoder edge position at start, in pulses
        self.edges = 0  # rising edges counted on c1
        self.count_history = [0] * (self.window + 1)
        self.filtered = 0.0
        self.voltage = 0.0
        self.raw_rpm = 0.0
        return np.array([0.0])

    def driver_voltage(self, u: float) -> float:
        """L298 + 8-bit PWM: commanded volts -> duty 0..255 -> volts at the motor."""
        p = self.p
        duty = np.clip(np.round(u * p.pwm_levels / p.full_duty_voltage_v), 0, p.pwm_levels)
        return float(duty * p.full_duty_voltage_v / p.pwm_levels)

    def _edge_index(self, theta: float) -> int:
        return int(np.floor(theta * self.p.pulses_per_motor_rev / (2 * np.pi) + self.phase))

    def _substep(self, v: float) -> None:
        i, w, _ = self.x
        k = self.p.torque_constant
        if w == 0.0 and abs(k * i) <= self.tc:
            self.x[0] = self._a_stuck * i + (1 - self._a_stuck) * v / self.p.resistance_ohm
            return
        direction = np.sign(w) if w != 0.0 else np.sign(k * i)
        nxt = self._Ad @ self.x + self._Bd @ np.array([v, -self.tc * direction])
        if w != 0.0 and np.sign(nxt[1]) != np.sign(w):
            nxt[1] = 0.0  # friction stops the rotor inside the sub-step
        self.x = nxt

    def step(self, u) -> np.ndarray:
        self.voltage = self.driver_voltage(float(np.asarray(u).reshape(-1)[0]))
        for _ in range(self.n_sub):
            before = self._edge_index(self.x[2])
            self._substep(self.voltage)
            # one channel only (c2 unconnected): an edge crossed either way is counted
            self.edges += abs(self._edge_index(self.x[2]) - before)
        self.count_history = [*self.count_history[1:], self.edges]
        counts_per_s = (self.count_history[-1] - self.count_history[0]) / (self.window * self.dt)
        self.raw_rpm = 60.0 * counts_per_s / self.counts_per_output_rev
        self.filtered = self.lowpass_a * self.filtered + (1 - self.lowpass_a) * self.raw_rpm
        return np.array([self.filtered])

    @property
    def true_state(self) -> dict[str, float]:
        return {
            "current_a": float(self.x[0]),
            "output_speed_rpm": float(self.x[1] * RPM_PER_RAD_S / self.p.gear_ratio),
            "motor_voltage_v": self.voltage,
            "unfiltered_rpm": self.raw_rpm,
        }


def make_plant(plant_cfg: dict) -> EncoderDCMotor:
    """The motor of config.yaml's ``plant`` block (units in the keys), with its speed measurement chain."""
    c = dict(plant_cfg)
    dt = c.pop("sample_time_s")
    window = c.pop("count_window_samples")
    tau = c.pop("lowpass_time_constant_s")
    return EncoderDCMotor(MotorParameters(**c), dt, window, tau)

"""Simulated plant of p3: a 12 V, 260 RPM, 160:1 encoder gear motor behind an L298 driver.

Physics (motor side, SI units), integrated exactly over sub-steps of ``substep_s`` (zero-order hold of
the voltage and of the friction torque over each sub-step, matrix exponential of the linear part):

    L di/dt = V - R i - Ke w                       armature circuit
    J dw/dt = Kt i - b w - Tc sign(w)              rotor + reflected gearbox inertia, viscous + Coulomb
    d theta/dt = w                                  motor-shaft angle

Coulomb friction sticks the rotor at w = 0 while |Kt i| <= Tc (a dead zone of about Tc R / Kt volts).
The driver: the commanded voltage becomes an 8-bit PWM value, round(u 255 / 11.84) (the gain block of
Sec. III-A), saturated to 0..255, and the motor sees the run's supply voltage x duty.

What changes from one run on the bench to the next (``BenchSpread``, drawn from the run's generator at
``reset``): the encoder's angular phase, the voltage at full duty (around the 11.84 V measured once,
Sec. III-A) and the friction torques (gearbox lubrication and temperature). The measurement is
``EncoderChain``, the blocks of Sec. II-E and Fig. 3.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from common.outcomes import Bound

RPM_PER_RAD_S = 60.0 / (2.0 * np.pi)
TWO_PI = 2 * np.pi


def _sign(value: float) -> float:
    """np.sign of a Python float (1.0, -1.0 or 0.0), without numpy's per-call cost."""
    return 1.0 if value > 0.0 else -1.0 if value < 0.0 else 0.0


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


@dataclass(frozen=True)
class BenchSpread:
    """Run-to-run variation on the bench, as standard deviations of normal draws around the nominal values
    (config.yaml ``plant``; declared assumptions in published.yaml)."""

    supply_voltage_sd_v: float  # of the voltage at full duty
    friction_sd: float  # relative, of both friction torques (Coulomb and viscous)


class EncoderChain:
    """The speed measurement of p3 Sec. II-E and Fig. 3, block by block, evaluated at each 0.1 s sample:

    1. external interrupt + function-call subsystem: ``counts(t)``, the rising edges of c1 counted so far
       (the plant counts them exactly, edge by edge, between samples);
    2. rate transition: the count held at the sample instant (the latest value, no added delay);
    3. delay of k samples: ``counts(t - k)``; counts/s = (counts(t) - counts(t - k)) / k with k in seconds,
       which is the mean speed over the last k samples, i.e. the speed k / 2 samples ago;
    4. RPS = counts/s / counts per rotation (480 at the output shaft), RPM = 60 RPS;
    5. a first-order low-pass y[n] = a y[n-1] + (1 - a) x[n], a = exp(-Ts / tau) (tau = 0: no filter),
       which lags by about tau more.

    One edge in the window is 60 / (480 k) RPM: 1.25 RPM at k = 0.1 s.
    """

    def __init__(self, counts_per_rev: float, dt: float, window_samples: int, lowpass_tau_s: float):
        if window_samples < 1:
            raise ValueError("count_window_samples must be >= 1")
        if lowpass_tau_s < 0:
            raise ValueError("lowpass_time_constant_s must be >= 0")
        self.counts_per_rev, self.dt, self.window = float(counts_per_rev), float(dt), int(window_samples)
        self.lowpass_a = float(np.exp(-dt / lowpass_tau_s)) if lowpass_tau_s > 0 else 0.0
        self.reset()

    @property
    def window_s(self) -> float:
        """k of Sec. II-E, in seconds."""
        return self.window * self.dt

    @property
    def rpm_per_count(self) -> float:
        return 60.0 / (self.counts_per_rev * self.window_s)

    def reset(self) -> None:
        self.delayed = deque([0] * (self.window + 1), maxlen=self.window + 1)
        self.raw_rpm = 0.0
        self.filtered = 0.0

    def sample(self, counts: int) -> float:
        """The measured RPM at this sample, from the interrupt subsystem's running count."""
        self.delayed.append(int(counts))  # rate transition, then the k-sample delay line
        counts_per_s = (self.delayed[-1] - self.delayed[0]) / self.window_s
        self.raw_rpm = 60.0 * counts_per_s / self.counts_per_rev
        self.filtered = self.lowpass_a * self.filtered + (1.0 - self.lowpass_a) * self.raw_rpm
        return self.filtered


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

    def __init__(self, params: MotorParameters, chain: EncoderChain, bench: BenchSpread):
        self.p, self.chain, self.bench, self.dt = params, chain, bench, chain.dt
        self.n_sub = int(round(self.dt / params.substep_s))
        if not np.isclose(self.n_sub * params.substep_s, self.dt):
            raise ValueError(f"dt {self.dt} s must be a multiple of substep_s {params.substep_s} s")
        R, L, k, J = params.resistance_ohm, params.inductance_h, params.torque_constant, params.inertia
        self._b_nominal = params.friction[1]
        self._k = params.torque_constant  # a property of the parameters: computed once, not every sub-step
        h = params.substep_s
        self._Ac = np.array([[-R / L, -k / L, 0.0], [k / J, 0.0, 0.0], [0.0, 1.0, 0.0]])
        self._Bc = np.array([[1.0 / L, 0.0], [0.0, 1.0 / J], [0.0, 0.0]])
        # stuck (w = 0): only the current moves
        self._a_stuck = np.exp(-R / L * h)
        self._set_conditions(params.full_duty_voltage_v, 1.0)

    def _set_conditions(self, supply_v: float, friction_scale: float) -> None:
        """This run's voltage at full duty and friction (the viscous term enters the linear part)."""
        self.supply_v, self.friction_scale = float(supply_v), float(friction_scale)
        self.tc = self.p.friction[0] * friction_scale
        Ac = self._Ac.copy()
        Ac[1, 1] = -self._b_nominal * friction_scale / self.p.inertia
        self._Ad, self._Bd = _zoh(Ac, self._Bc, self.p.substep_s)

    def reset(self, rng: np.random.Generator) -> np.ndarray:
        self.x = np.zeros(3)  # i [A], w [rad/s], theta [rad]
        self.phase = float(rng.uniform())  # encoder edge position at start, in pulses
        supply = self.p.full_duty_voltage_v + self.bench.supply_voltage_sd_v * rng.standard_normal()
        friction = max(0.0, 1.0 + self.bench.friction_sd * rng.standard_normal())
        self._set_conditions(supply, friction)
        self.edges = 0  # rising edges counted on c1
        self.chain.reset()
        self.voltage = 0.0
        return np.array([0.0])

    def driver_voltage(self, u: float) -> float:
        """L298 + 8-bit PWM: commanded volts -> duty 0..255 (gain 255 / 11.84) -> this run's volts."""
        p = self.p
        duty = np.clip(np.round(u * p.pwm_levels / p.full_duty_voltage_v), 0, p.pwm_levels)
        return float(duty * self.supply_v / p.pwm_levels)

    def step(self, u) -> np.ndarray:
        """One sample: the driver's voltage held over the sample's sub-steps, each the exact update of the
        linear part with Coulomb friction's ZOH input for the rotor's direction, the rotor stuck while
        |Kt i| <= Tc, stopped where friction reverses it within a sub-step; the encoder's edges counted at
        each sub-step. The branches read Python floats; the update is the matrix product on the array."""
        v = self.voltage = self.driver_voltage(float(np.asarray(u).reshape(-1)[0]))
        Ad, Bd, tc, k, a_stuck = self._Ad, self._Bd, self.tc, self._k, self._a_stuck
        stuck_input = (1 - a_stuck) * v / self.p.resistance_ohm
        pulses, phase = self.p.pulses_per_motor_rev, self.phase  # edge: floor(theta pulses / 2 pi + phase)
        drives = {}  # Bd [v, -Tc sign(w)]: one per direction within the sample
        x = self.x
        i, w, theta = x.tolist()
        before = math.floor(theta * pulses / TWO_PI + phase)
        edges = self.edges
        for _ in range(self.n_sub):
            if w == 0.0 and abs(k * i) <= tc:
                i = a_stuck * i + stuck_input
                x[0] = i
            else:
                direction = _sign(w) if w != 0.0 else _sign(k * i)
                drive = drives.get(direction)
                if drive is None:
                    drive = drives[direction] = Bd @ np.array([v, -tc * direction])
                x = Ad @ x + drive
                i, w_next, theta = x.tolist()
                if w != 0.0 and _sign(w_next) != _sign(w):
                    x[1] = w_next = 0.0  # friction stops the rotor inside the sub-step
                w = w_next
            after = math.floor(theta * pulses / TWO_PI + phase)
            edges += abs(after - before)  # one channel only (c2 unconnected): an edge either way counts
            before = after
        self.x, self.edges = x, edges
        return np.array([self.chain.sample(edges)])

    @property
    def true_state(self) -> dict[str, float]:
        return {
            "current_a": float(self.x[0]),
            "output_speed_rpm": float(self.x[1] * RPM_PER_RAD_S / self.p.gear_ratio),
            "motor_voltage_v": self.voltage,
            "unfiltered_rpm": self.chain.raw_rpm,
        }


def speed_bound(p: MotorParameters, supply_v: float) -> Bound:
    """The motor's physical bound: the output shaft never turns faster than the no-load speed the run's
    supply voltage gives with no friction and no current (V / Ke, through the gear), the most any duty
    can drive it to; a run beyond it is one the motor cannot make (``common.outcomes``)."""
    limit = supply_v / p.torque_constant * RPM_PER_RAD_S / p.gear_ratio
    return Bound("the output shaft's true speed [RPM]", limit,
                 f"the frictionless no-load speed at the run's supply of {supply_v:.4g} V")  # fmt: skip


def make_plant(plant_cfg: dict) -> EncoderDCMotor:
    """The motor of config.yaml's ``plant`` block (units in the keys), with its speed measurement chain
    and its run-to-run spread."""
    c = dict(plant_cfg)
    dt = c.pop("sample_time_s")
    window = c.pop("count_window_samples")
    tau = c.pop("lowpass_time_constant_s")
    bench = BenchSpread(c.pop("supply_voltage_sd_v"), c.pop("friction_sd"))
    params = MotorParameters(**c)
    chain = EncoderChain(params.pulses_per_motor_rev * params.gear_ratio, dt, window, tau)
    return EncoderDCMotor(params, chain, bench)

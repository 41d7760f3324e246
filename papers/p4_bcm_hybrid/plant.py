"""Simulated plant of p4: the two-segment, six-bellow pneumatic trunk (PBHA) of a Robotino-XT.

Input stage: the commanded pressures pass the low-level saturation of eqs. (10)-(11) (negative -> 0;
if any exceeds 2 bar all are scaled by 2 / max), then a first-order pressure response (time constant
``pressure_tau_s``: about 2 s to settle, Sec. V "similar to a first-order system").

Bellows: each extends with pressure through a rate-independent Prandtl-Ishlinskii hysteresis (a
weighted sum of play operators of the pressure, with memory), from its unpressurised length. The
central steel wire keeps s1 + s2 = L: it is pretensioned (the bellows' free lengths add up to more than
L), and its tension shortens every bellow by the same amount so that the segments' mean lengths add up
to L (Sec. II, eq. 2 and the note below it). Each segment's shape is then the circular arc its three
lengths define (eq. 2), plus a self-weight sag: each segment's bend grows towards its head's horizontal
offset by ``sag_rad_per_m`` per metre of that offset (the trunk's weight bends it further outwards).

Sensors: wire potentiometers measure the six lengths with Gaussian noise (used by the controller). The
OptiTrack sees three rigid bodies of three markers each (Sec. V: at the base of segment 1, the base of
segment 2 and the tip), every marker with Gaussian reconstruction noise whose mean 3-D error is the
paper's 0.137 mm; a body's centroid is the backbone point, so the tip is rigid body 3's centroid.

Mobile base (Sec. VI-B/C): the Robotino's own position control follows the commanded (x, y) as a
critically damped second-order system (``base_bandwidth_hz``), and the trunk feels the base's
acceleration through one lightly damped sway mode of its tip (``sway_frequency_hz``,
``sway_damping``): d'' + 2 zeta w d' + w^2 d = -a_base, the lumped first bending mode; the paper leaves
these inertia forces unmodelled ("an un-modeled dynamics"), so both are assumptions.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import expm

from common.outcomes import Bound
from papers.p4_bcm_hybrid.kinematics import arc_parameters, forward, marker_positions, segment_transform


@dataclass(frozen=True)
class TrunkParameters:
    """The plant's parameters. Their values, units and sources are written once, in config.yaml's
    ``plant`` block (its schema requires every one); ``make_plant`` builds the plant from it."""

    total_length_mm: float
    bellow_offset_mm: float
    free_length_mm: float
    extension_mm_per_bar: float
    play_thresholds_bar: tuple
    play_weights: tuple
    pressure_tau_s: float
    max_pressure_bar: float
    sag_rad_per_m: float
    length_noise_mm: float
    marker_radius_mm: float
    marker_error_mm: float
    base_bandwidth_hz: float
    sway_frequency_hz: float
    sway_damping: float

    @property
    def marker_sigma_mm(self) -> float:
        """Per-axis standard deviation of a marker whose mean 3-D error is ``marker_error_mm``
        (the mean of a 3-D Gaussian's norm is sigma sqrt(8 / pi))."""
        return self.marker_error_mm / np.sqrt(8.0 / np.pi)


def base_and_sway_model(p: TrunkParameters, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """The exact zero-order-hold discretisation of one horizontal axis: state (b, b', d, d') of the base
    position b, following its command c critically damped at ``base_bandwidth_hz``, and the tip's sway d
    driven by the base's acceleration (module docstring). Returns (Ad, Bd) for x+ = Ad x + Bd c."""
    wb, w, z = 2 * np.pi * p.base_bandwidth_hz, 2 * np.pi * p.sway_frequency_hz, p.sway_damping
    A = np.array(
        [[0, 1, 0, 0], [-(wb**2), -2 * wb, 0, 0], [0, 0, 0, 1], [wb**2, 2 * wb, -(w**2), -2 * z * w]]
    )
    B = np.array([0.0, wb**2, 0.0, -(wb**2)])
    M = np.zeros((5, 5))
    M[:4, :4], M[:4, 4] = A, B
    E = expm(M * dt)
    return E[:4, :4], E[:4, 4]


def saturate(p_hat: np.ndarray, p_max: float) -> tuple[np.ndarray, float]:
    """Eqs. (10)-(11): negatives -> 0; if any > p_max, scale all by p_max / max. Returns (P, epsilon)."""
    p = np.maximum(np.asarray(p_hat, float), 0.0)
    peak = p.max()
    if peak > p_max:
        eps = p_max / peak
        return eps * p, eps
    return p, 1.0


@dataclass
class PlayHysteresis:
    """Prandtl-Ishlinskii operator per bellow: y = w0 P + sum_i w_i play_{r_i}(P), with memory."""

    thresholds: np.ndarray
    weights: np.ndarray
    state: np.ndarray = field(default=None)

    def reset(self, n: int, p0: np.ndarray | None = None) -> None:
        self.state = (
            np.zeros((n, len(self.thresholds)))
            if p0 is None
            else np.repeat(p0[:, None], len(self.thresholds), 1)
        )

    def __call__(self, p: np.ndarray) -> np.ndarray:
        r = self.thresholds[None, :]
        self.state = np.clip(self.state, p[:, None] - r, p[:, None] + r)
        w0 = 1.0 - self.weights.sum()
        return w0 * p + self.state @ self.weights


class PneumaticTrunk:
    """The p4 plant (Plant interface): ``step(6 pressure commands [bar]) -> 6 measured lengths [mm]``."""

    def __init__(self, params: TrunkParameters, dt: float):
        self.p, self.dt = params, float(dt)
        self.a = float(np.exp(-dt / params.pressure_tau_s))
        self.hyst = PlayHysteresis(np.array(params.play_thresholds_bar), np.array(params.play_weights))
        self.Ad, self.Bd = base_and_sway_model(params, dt)
        self._held_base: dict[int, tuple[np.ndarray, np.ndarray]] = {}  # samples -> (Ad^samples, sum Ad^k Bd)
        self.base_state = np.zeros((4, 2))  # (b, b', d, d') per axis x, y
        self.base_command = np.zeros(2)

    def reset(self, rng: np.random.Generator, p0=None) -> np.ndarray:
        self.rng = rng
        self.pressure = np.zeros(6) if p0 is None else np.asarray(p0, float).copy()
        self.hyst.reset(6, self.pressure)
        self.base_state, self.base_command = np.zeros((4, 2)), np.zeros(2)
        self.epsilon = 1.0
        self.command = self.pressure.copy()
        self._update_shape(self.hyst(self.pressure))
        return self.measure_lengths()

    def _update_shape(self, effective_bar: np.ndarray) -> None:
        p = self.p
        free = p.free_length_mm + p.extension_mm_per_bar * effective_bar
        shortening = (free[:3].sum() / 3 + free[3:].sum() / 3 - p.total_length_mm) / 2.0  # the wire's pull
        self.lengths = free - max(shortening, 0.0)
        self.arcs = self.arcs_of_lengths(self.lengths)

    def arcs_of_lengths(self, lengths) -> list[tuple]:
        """The two segments' arcs the trunk takes at these six bellow lengths: eq. (2), then the sag."""
        d = self.p.bellow_offset_mm
        return self._sag([arc_parameters(lengths[:3], d), arc_parameters(lengths[3:], d)])

    def tip_of_lengths(self, lengths) -> np.ndarray:
        """The (noise-free) tip the trunk reaches, on a still base, when its bellows have these lengths."""
        return forward(self.arcs_of_lengths(np.asarray(lengths, float)))["x2"]

    def _sag(self, arcs):
        """Self-weight: each segment bends further towards where its head already leans."""
        out = []
        base = np.eye(4)
        for s, beta, kappa in arcs:
            head = base @ segment_transform((s, beta, kappa))  # the segment's head frame (eq. 3)
            lean = (head[:3, 3] - base[:3, 3])[:2] @ base[:2, :2]  # horizontal offset in the segment's frame
            bend = kappa * s * np.array([np.cos(beta), np.sin(beta)]) + self.p.sag_rad_per_m * lean / 1000.0
            theta = np.hypot(*bend)
            out.append((s, float(np.arctan2(bend[1], bend[0])), theta / s))
            base = head
        return out

    def measure_lengths(self) -> np.ndarray:
        return self.lengths + self.rng.normal(0.0, self.p.length_noise_mm, 6)

    @property
    def base_xy(self) -> np.ndarray:
        return self.base_state[0].copy()

    @property
    def sway_xy(self) -> np.ndarray:
        return self.base_state[2].copy()

    def _frames(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The frames of the base (where it is), the hub and the tip (eqs. 4-7)."""
        base = np.eye(4)
        base[:2, 3] = self.base_state[0]
        fk = forward(self.arcs, base)
        return base, fk["T1"], fk["T2"]

    def _tip_body(self, tip_frame: np.ndarray) -> np.ndarray:
        """Rigid body 3's markers (3, 3) on the tip, displaced by the sway."""
        body = marker_positions(tip_frame, self.p.marker_radius_mm)
        body[:, :2] += self.base_state[2]
        return body

    def rigid_bodies(self, noisy: bool = True) -> np.ndarray:
        """The OptiTrack's three rigid bodies (3 bodies, 3 markers, xyz) on the base, the hub and the
        tip, the base where it is and the tip body displaced by the sway."""
        base, hub, tip = self._frames()
        r = self.p.marker_radius_mm
        bodies = np.array([marker_positions(base, r), marker_positions(hub, r), self._tip_body(tip)])
        if noisy:
            bodies = bodies + self.rng.normal(0.0, self.p.marker_sigma_mm, bodies.shape)
        return bodies

    def tip(self, noisy: bool = True) -> np.ndarray:
        """The tip as the OptiTrack measures it: rigid body 3's centroid (noise-free: only that body)."""
        if not noisy:
            return self._tip_body(self._frames()[2]).mean(axis=0)
        return self.rigid_bodies(noisy)[2].mean(axis=0)

    def move_base(self, xy) -> None:
        """Command the base's position; the Robotino's controller moves it there (``advance_base``)."""
        self.base_command = np.asarray(xy, float).copy()

    def advance_base(self, samples: int = 1) -> None:
        """The base and the tip's sway mode over ``samples`` control periods under the held command:
        x+ = Ad^samples x + sum_k<samples Ad^k Bd c (``step`` and ``hold`` make it; so does the sway
        ablation, which moves the base without the bellows)."""
        if samples not in self._held_base:  # the command held: Ad^samples and the sum of Ad^k Bd, k < samples
            Bd = self.Bd
            if samples > 1:
                Bd = sum(np.linalg.matrix_power(self.Ad, k) @ self.Bd for k in range(samples))
            self._held_base[samples] = (np.linalg.matrix_power(self.Ad, samples), Bd)
        Ad, Bd = self._held_base[samples]
        self.base_state = Ad @ self.base_state + np.outer(Bd, self.base_command)

    def hold(self, p_hat, samples: int) -> np.ndarray:
        """``samples`` steps of one command at once: the first-order pressure has a closed form, and the
        hysteresis is rate-independent and sees a monotone path per bellow, so one update is exact."""
        self.command, self.epsilon = saturate(p_hat, self.p.max_pressure_bar)
        self.pressure = self.command + self.a**samples * (self.pressure - self.command)
        self._update_shape(self.hyst(self.pressure))
        self.advance_base(samples)
        return self.measure_lengths()

    def step(self, p_hat) -> np.ndarray:
        self.command, self.epsilon = saturate(p_hat, self.p.max_pressure_bar)
        self.pressure = self.a * self.pressure + (1.0 - self.a) * self.command
        self._update_shape(self.hyst(self.pressure))
        self.advance_base()
        return self.measure_lengths()

    @property
    def true_state(self) -> dict[str, np.ndarray]:
        return {
            "lengths_mm": self.lengths.copy(),
            "pressure_bar": self.pressure.copy(),
            "tip_mm": self.tip(noisy=False),
            "base_mm": self.base_xy,
            "sway_mm": self.sway_xy,
        }


def reach_bound(p: TrunkParameters) -> Bound:
    """The trunk's physical bound: its tip body's centroid lies no farther from the base than both
    segments' backbones at their longest (every bellow at the fully pressurised free length: an arc is
    never shorter than its chord), plus one marker radius (the body around the backbone's end), measured
    with the base's sway taken out: a run beyond it is one the trunk cannot make (``common.outcomes``)."""
    longest = 2.0 * (p.free_length_mm + p.extension_mm_per_bar * p.max_pressure_bar)
    return Bound("the tip's distance from the base, sway removed [mm]", longest + p.marker_radius_mm,
                 "two segments of bellows at full pressure, plus the tip body's marker radius")  # fmt: skip


def tip_from_base(states: dict[str, np.ndarray]) -> np.ndarray:
    """A run's true tip distance from its base, sample by sample, the sway taken out (what ``reach_bound``
    bounds): ``states`` are the run's true-state extras (tip_mm, base_mm, sway_mm)."""
    tip = np.asarray(states["tip_mm"], float).copy()
    tip[:, :2] -= np.asarray(states["base_mm"], float) + np.asarray(states["sway_mm"], float)
    return np.linalg.norm(tip, axis=1)


def make_plant(plant_cfg: dict) -> PneumaticTrunk:
    """The trunk of config.yaml's ``plant`` block (units in the keys), sampled at ``sample_time_s``."""
    c = dict(plant_cfg)
    dt = c.pop("sample_time_s")
    c["play_thresholds_bar"] = tuple(c["play_thresholds_bar"])
    c["play_weights"] = tuple(c["play_weights"])
    return PneumaticTrunk(TrunkParameters(**c), dt)

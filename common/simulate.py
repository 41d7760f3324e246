"""One closed-loop simulator for any plant and any controller, and the run it returns (docs/ARCHITECTURE.md,
"Interfaces")."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from common.finite import require_finite
from common.interfaces import Controller, Plant


@dataclass
class Trajectory:
    """A run, sample by sample: ``y[k]`` is measured at ``t[k]``, then ``u[k]`` is applied until ``t[k+1]``.

    ``extras`` holds the plant's true state and anything else a paper wants to plot, one array per name,
    sampled like ``y``. ``names`` gives each column of ``y``, ``u`` and ``r`` a name with its unit as the
    last word (``angle_rad``, ``servo1_deg``: the config's convention), for recordings and plots.
    """

    t: np.ndarray
    r: np.ndarray
    y: np.ndarray
    u: np.ndarray
    extras: dict[str, np.ndarray] = field(default_factory=dict)
    names: dict[str, tuple[str, ...]] = field(default_factory=dict)

    def save(self, path: str | Path) -> None:
        """Write the run as one ``.npz`` (extras prefixed ``x_``, column names ``n_``)."""
        arrays = {"t": self.t, "r": self.r, "y": self.y, "u": self.u}
        arrays.update({f"x_{k}": v for k, v in self.extras.items()})
        arrays.update({f"n_{k}": np.array(v, dtype=str) for k, v in self.names.items()})
        np.savez(path, **arrays)

    @classmethod
    def load(cls, path: str | Path) -> Trajectory:
        with np.load(path) as f:
            extras = {k[2:]: f[k] for k in f.files if k.startswith("x_")}
            names = {k[2:]: tuple(str(n) for n in f[k]) for k in f.files if k.startswith("n_")}
            return cls(t=f["t"], r=f["r"], y=f["y"], u=f["u"], extras=extras, names=names)


def reference_name(output: str) -> str:
    """The reference of an output signal: ``angle_rad`` -> ``angle_reference_rad``."""
    quantity, _, unit = output.rpartition("_")
    return f"{quantity}_reference_{unit}" if quantity else f"{output}_reference"


def signal_names(plant, controller, r_width: int) -> dict[str, tuple[str, ...]]:
    """Column names of a run: the plant's ``outputs`` and ``inputs``, the controller's ``references`` or,
    if it names none and the reference is as wide as the output, the outputs' references."""
    names = {"y": tuple(getattr(plant, "outputs", ())), "u": tuple(getattr(plant, "inputs", ()))}
    refs = getattr(controller, "references", None)
    if refs is None and r_width and r_width == len(names["y"]):
        refs = tuple(reference_name(n) for n in names["y"])
    if refs:
        names["r"] = tuple(refs)
    return {k: v for k, v in names.items() if v}


def _as_vector(a) -> np.ndarray:
    return np.atleast_1d(np.asarray(a, dtype=float))


def run_closed_loop(
    plant: Plant,
    controller: Controller,
    reference: Callable[[int], np.ndarray] | np.ndarray | None,
    n_steps: int,
    rng: np.random.Generator,
) -> Trajectory:
    """Run ``n_steps`` control periods and return ``n_steps + 1`` measured samples.

    At step k the controller sees y[k] and r[k] and returns u[k]; the plant then advances one ``dt``.
    The last sample y[n_steps] is measured but no input follows it (``u`` is padded with NaN there).
    ``reference`` is an array of shape (n_steps + 1, p), a function of the step index, or None for an
    open-loop run (the controller then receives an empty reference). A NaN or infinity in a command or in
    the plant's true state stops the run (``common.finite.NonFiniteError``, naming the step and signal); a
    measurement may be NaN where the plant has none yet (p4's tip before its first update step).
    """
    if n_steps <= 0:
        raise ValueError(f"n_steps must be positive, got {n_steps}")
    if reference is None:
        ref = lambda k: np.empty(0)  # noqa: E731
    elif callable(reference):
        ref = reference
    else:
        table = np.asarray(reference, float)
        ref = table.__getitem__
    controller.reset()
    y = _as_vector(plant.reset(rng))
    ys, us, rs, states = [], [], [], []
    run = f"{type(controller).__name__} on {type(plant).__name__}"
    for k in range(n_steps + 1):
        r = _as_vector(ref(k))
        ys.append(y)
        rs.append(r)
        state = dict(plant.true_state)
        if not all(np.isfinite(np.asarray(v, dtype=float)).all() for v in state.values()):
            for name, value in state.items():  # the message, built only when it is needed
                require_finite(value, f"the plant's state {name!r}", f"{run}, step {k}")
        states.append(state)
        if k == n_steps:
            break
        u = _as_vector(controller.step(y, r))
        if not np.isfinite(u).all():
            require_finite(u, f"the command u {getattr(plant, 'inputs', '')}".rstrip(), f"{run}, step {k}")
        us.append(u)
        y = _as_vector(plant.step(u))
    us.append(np.full_like(us[-1], np.nan))
    extras = {name: np.array([s[name] for s in states]) for name in states[0]}
    r = np.array(rs)
    return Trajectory(
        t=np.arange(n_steps + 1) * plant.dt, r=r, y=np.array(ys), u=np.array(us), extras=extras,
        names=signal_names(plant, controller, r.shape[1]),
    )  # fmt: skip


def run_open_loop(plant: Plant, inputs: np.ndarray, rng: np.random.Generator) -> Trajectory:
    """Apply a given input sequence (shape (n, m)) and return the n + 1 measured samples."""
    inputs = np.atleast_2d(np.asarray(inputs, float).T).T
    sequence = iter(inputs)

    class _Replay:
        def reset(self) -> None:
            pass

        def step(self, y, r):
            return next(sequence)

    return run_closed_loop(plant, _Replay(), None, len(inputs), rng)

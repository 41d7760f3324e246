"""The two interfaces every paper's plant and controller implement (docs/ARCHITECTURE.md, "Interfaces")."""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np


@runtime_checkable
class Plant(Protocol):
    """A simulated plant: sampled at ``dt``, returns the *measured* output after its sensor model.

    ``true_state`` exposes the physical state (for plots and recordings), never used by a controller.
    """

    dt: float

    def reset(self, rng: np.random.Generator) -> np.ndarray: ...

    def step(self, u: np.ndarray) -> np.ndarray: ...

    @property
    def true_state(self) -> dict[str, float | np.ndarray]: ...


@runtime_checkable
class Controller(Protocol):
    """A sampled controller: ``step(y, r)`` maps the measured output and the reference to an input."""

    def reset(self) -> None: ...

    def step(self, y: np.ndarray, r: np.ndarray) -> np.ndarray: ...

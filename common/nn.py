"""Small feed-forward networks in numpy: MATLAB-style fitting nets (``mapminmax``, one tanh hidden layer,
linear outputs; ``cascadeforwardnet`` adds weights from the inputs straight to the outputs) once trained,
with their input Jacobian and MATLAB's random data division.

``FittedNet`` is what ``common.lm.train_lm`` (MATLAB's ``trainlm``, in torch) returns: plain weight
arrays, so that loading, predicting and the input Jacobian need no torch, and a control loop that calls
the net every sample pays no framework overhead.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


@dataclass
class MinMax:
    """``mapminmax``: y = 2 (x - lo) / (hi - lo) - 1 per column (constant columns map to 0)."""

    lo: np.ndarray
    hi: np.ndarray
    span: np.ndarray = field(init=False, repr=False)  # hi - lo, 1 where constant: computed once

    def __post_init__(self):
        span = self.hi - self.lo
        self.span = np.where(span > 0, span, 1.0)

    @classmethod
    def fit(cls, X: np.ndarray) -> MinMax:
        return cls(X.min(axis=0), X.max(axis=0))

    def forward(self, X):
        return 2.0 * (X - self.lo) / self.span - 1.0

    def inverse(self, Z):
        return (Z + 1.0) * self.span / 2.0 + self.lo


@dataclass
class TrainingRecord:
    epochs: int = 0
    stop_reason: str = ""
    train_mse: list[float] = field(default_factory=list)
    val_mse: list[float] = field(default_factory=list)
    best_epoch: int = 0


@dataclass
class FittedNet:
    """A trained fitting net y = W2 tanh(W1 xn + b1) + b2 [+ W0 xn] on normalised xn, outputs mapped back
    by ``y_map``; ``predict`` works in physical units, rows are samples. ``W0`` (outputs, inputs) is the
    cascade-forward net's direct input-to-output layer (MATLAB ``cascadeforwardnet``), None for a plain
    feed-forward net."""

    W1: np.ndarray  # (hidden, inputs)
    b1: np.ndarray  # (hidden,)
    W2: np.ndarray  # (outputs, hidden)
    b2: np.ndarray  # (outputs,)
    x_map: MinMax
    y_map: MinMax
    record: TrainingRecord
    W0: np.ndarray | None = None  # (outputs, inputs): cascade-forward only

    @property
    def shape(self) -> tuple[int, int, int]:
        """(inputs, hidden neurons, outputs)."""
        return self.W1.shape[1], self.W1.shape[0], self.W2.shape[0]

    def predict(self, X: np.ndarray) -> np.ndarray:
        X = np.atleast_2d(np.asarray(X, float).T).T
        Xn = self.x_map.forward(X)
        out = np.tanh(Xn @ self.W1.T + self.b1) @ self.W2.T + self.b2
        if self.W0 is not None:
            out = out + Xn @ self.W0.T
        return self.y_map.inverse(out)

    def save(self, path: str | Path) -> None:
        d = {
            **{k: getattr(self, k).tolist() for k in ("W1", "b1", "W2", "b2")},
            "x_map": [self.x_map.lo.tolist(), self.x_map.hi.tolist()],
            "y_map": [self.y_map.lo.tolist(), self.y_map.hi.tolist()],
            "record": self.record.__dict__,
        }
        if self.W0 is not None:
            d["W0"] = self.W0.tolist()
        Path(path).write_text(json.dumps(d))

    @classmethod
    def load(cls, path: str | Path) -> FittedNet:
        d = json.loads(Path(path).read_text())
        x_map, y_map = (MinMax(np.array(lo), np.array(hi)) for lo, hi in (d["x_map"], d["y_map"]))
        weights = (np.array(d[k], float) for k in ("W1", "b1", "W2", "b2"))
        W0 = np.array(d["W0"], float) if "W0" in d else None
        return cls(*weights, x_map, y_map, TrainingRecord(**d["record"]), W0)


def input_jacobian(fit: FittedNet, x: np.ndarray) -> np.ndarray:
    """d outputs / d inputs (K x I) of a fitted one-hidden-layer net at x, in physical units."""
    z = fit.x_map.forward(np.asarray(x, float))
    h = np.tanh(fit.W1 @ z + fit.b1)
    dz_dx = 2.0 / fit.x_map.span
    dy_dn = fit.y_map.span / 2.0
    through_hidden = fit.W2 * (1.0 - h**2)
    if fit.W0 is None:
        return dy_dn[:, None] * through_hidden @ (fit.W1 * dz_dx[None, :])
    return dy_dn[:, None] * (through_hidden @ fit.W1 + fit.W0) * dz_dx[None, :]


def divide_random(n: int, rng: np.random.Generator, val: float = 0.15, test: float = 0.15):
    """``dividerand``: random train / validation / test index sets."""
    order = rng.permutation(n)
    n_val, n_test = int(round(val * n)), int(round(test * n))
    return np.sort(order[n_val + n_test :]), np.sort(order[:n_val]), np.sort(order[n_val : n_val + n_test])

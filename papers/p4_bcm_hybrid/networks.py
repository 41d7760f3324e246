"""p4's sigmoid networks (eq. 8) and their two trainers: separate learning (SL, Sec. III-B) and the
momentum-trained multilayer perceptron it is compared with (Table 1)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from common.finite import require_finite
from common.nn import MinMax


def _sigmoid_inplace(z: np.ndarray) -> np.ndarray:
    """The logistic 1 / (1 + exp(-z)) overwriting ``z`` (a temporary)."""
    np.negative(z, out=z)
    np.exp(z, out=z)
    z += 1.0
    return np.divide(1.0, z, out=z)


def _with_bias(A: np.ndarray) -> np.ndarray:
    """[A 1]: the constant input appended (the values ``np.hstack`` gives, without its temporaries)."""
    out = np.empty((len(A), A.shape[1] + 1))
    out[:, :-1] = A
    out[:, -1] = 1.0
    return out


@dataclass
class SigmoidNet:
    """A three-layer network r = W2^T f1(W1^T p) (p4 eq. 8): sigmoid hidden layer, linear output, biases
    as an appended constant input; inputs and outputs min-max normalised; outputs bounded to the
    training range (p4 Sec. V-A: "the output must be bounded")."""

    W1: np.ndarray
    W2: np.ndarray
    x_map: MinMax
    y_map: MinMax

    def hidden(self, Xn: np.ndarray) -> np.ndarray:
        return _sigmoid_inplace(_with_bias(Xn) @ self.W1)

    def forward_normalised(self, Xn: np.ndarray) -> np.ndarray:
        return _with_bias(self.hidden(Xn)) @ self.W2

    def predict(self, X: np.ndarray) -> np.ndarray:
        X = np.atleast_2d(np.asarray(X, float))
        Y = self.forward_normalised(self.x_map.forward(X))
        return self.y_map.inverse(np.minimum(np.maximum(Y, -1.0, out=Y), 1.0, out=Y))  # bounded to [-1, 1]

    def save(self, path: str | Path) -> None:
        """JSON at full precision, like every model of the project (``FittedNet.save``)."""
        d = {
            "W1": self.W1.tolist(),
            "W2": self.W2.tolist(),
            "x_map": [self.x_map.lo.tolist(), self.x_map.hi.tolist()],
            "y_map": [self.y_map.lo.tolist(), self.y_map.hi.tolist()],
        }
        Path(path).write_text(json.dumps(d))

    @classmethod
    def load(cls, path: str | Path) -> SigmoidNet:
        d = json.loads(Path(path).read_text())
        return cls(
            np.array(d["W1"]),
            np.array(d["W2"]),
            MinMax(*map(np.array, d["x_map"])),
            MinMax(*map(np.array, d["y_map"])),
        )


def _mse(net: SigmoidNet, Xn, Tn) -> float:
    return float(np.mean((net.forward_normalised(Xn) - Tn) ** 2))


def sl_output_weights(Ha: np.ndarray, Tn: np.ndarray, lam: float, output_change: bool) -> np.ndarray:
    """The H-O sub-network's W2, the minimiser of eq. (9): 1/2 sum_l ||T_l - r_l||^2 + 1/2 lambda
    (||W2||^2 + Delta Omega) with r = [H 1] W2, Delta Omega = sum_l ||r_(l+1) - r_l||^2 the squared change
    of the output (x1 and x2' for NN_1, xi for NN_2 and NN_3) from one training scenario to the next
    (``output_change``; the training samples in the order the campaign took them; without it the plain
    damped least squares). Its gradient,
    -Ha^T (T - Ha W2) + lambda W2 + lambda (D Ha)^T (D Ha) W2, vanishes at the solution of
    (Ha^T Ha + lambda I + lambda (D Ha)^T (D Ha)) W2 = Ha^T T."""
    A = Ha.T @ Ha + lam * np.eye(Ha.shape[1])
    if output_change:
        DH = np.diff(Ha, axis=0)
        A = A + lam * (DH.T @ DH)
    return np.linalg.solve(A, Ha.T @ Tn)


SL_KEEPS = ("best_validation", "last")


def train_separate_learning(
    X,
    T,
    n_hidden: int,
    rng,
    lam: float = 1e-3,
    iterations: int = 60,
    X_val=None,
    T_val=None,
    output_change: bool = True,
    keep: str = "best_validation",
) -> tuple[SigmoidNet, dict]:
    """The layer-by-layer "separate learning" (SL) scheme p4 cites [48] and describes (Sec. III-B).

    Inferred from p4's description (it does not spell the algorithm out): the network is split into the
    hidden->output and input->hidden sub-networks, trained in turn. (1) H-O: with the hidden outputs H
    fixed, W2 minimises eq. (9)'s risk, the penalty lambda on ||W2||^2 and on the output's change between
    consecutive training scenarios (``sl_output_weights``; ``output_change=False`` drops that term, a
    reading). (2) The ideal hidden values H* minimise ||H* W2 - T||^2 + lambda ||H* - H||^2
    per sample (a Newton step on the risk with respect to H), clipped into the sigmoid's range. (3) I-H:
    W1 fits the pre-activations logit(H*) by damped least squares. Repeated ``iterations`` times; the
    weights with the lowest validation (or training) MSE are kept. No random hidden targets, no
    perturbation: "divide and conquer". ``keep``: ``"best_validation"`` keeps the round with the lowest
    validation (or training) MSE ("the SL algorithm attempts to eliminate over-fitting and under-fitting"),
    so its reported validation MSE is that of the record the round was chosen on; ``"last"`` (a reading)
    keeps the last round.
    """
    if keep not in SL_KEEPS:
        raise ValueError(f"unknown SL round choice {keep!r}; allowed: {SL_KEEPS}")
    X, T = np.atleast_2d(np.asarray(X, float)), np.atleast_2d(np.asarray(T, float))
    x_map, y_map = MinMax.fit(X), MinMax.fit(T)
    Xn, Tn = x_map.forward(X), y_map.forward(T)
    Xa = np.hstack([Xn, np.ones((len(Xn), 1))])
    has_val = X_val is not None
    Xv, Tv = (
        (x_map.forward(np.atleast_2d(X_val)), y_map.forward(np.atleast_2d(T_val))) if has_val else (Xn, Tn)
    )
    W1 = rng.normal(0.0, 1.0 / np.sqrt(Xa.shape[1]), size=(Xa.shape[1], n_hidden))
    gram_x = Xa.T @ Xa + lam * np.eye(Xa.shape[1])  # step (3)'s normal matrix: the same every round
    best, best_mse, history = None, np.inf, []
    for _ in range(iterations):
        H = _sigmoid_inplace(Xa @ W1)
        Ha = _with_bias(H)
        W2 = sl_output_weights(Ha, Tn, lam, output_change)
        net = SigmoidNet(W1.copy(), W2, x_map, y_map)
        fit = float(np.mean((Ha @ W2 - Tn) ** 2))  # _mse(net, Xn, Tn): Xa is [Xn 1], H its hidden layer
        v = _mse(net, Xv, Tv) if has_val else fit
        history.append((fit, v))
        if v < best_mse or keep == "last":
            best, best_mse = net, v
        Wh, b2 = W2[:-1], W2[-1]
        H_star = np.linalg.solve(Wh @ Wh.T + lam * np.eye(n_hidden), (Wh @ (Tn - b2).T + lam * H.T)).T
        H_star = np.clip(H_star, 1e-3, 1 - 1e-3)
        W1 = np.linalg.solve(gram_x, Xa.T @ np.log(H_star / (1 - H_star)))
        require_finite(np.r_[W1.ravel(), W2.ravel()], "the weights", f"SL training, round {len(history)}")
    return best, {
        "train_mse": _mse(best, Xn, Tn),
        "val_mse": best_mse if has_val else np.nan,
        "history": history,
    }


def train_mlp_momentum(
    X,
    T,
    n_hidden: int,
    rng,
    learning_rate: float = 0.01,
    momentum: float = 0.5,
    epochs: int = 2000,
    X_val=None,
    T_val=None,
) -> tuple[SigmoidNet, dict]:
    """The plain multilayer-perceptron baseline: full-batch back-propagation with momentum (p4 Sec. V-A:
    learning rate 0.01 and momentum 0.5 from its grid search) on the same network and normalisation.

    The products are numpy's; the logistic and its derivative H (1 - H) times the back-propagated error
    are torch's vectorised kernels (``torch.sigmoid``, ``sigmoid_backward``) on the same arrays, which
    numpy's scalar exp made half of the training's time (benchmarks/trainers.py). Torch's exp differs from
    libm's by at most one unit in the last place on a few values; the weights after 1000 epochs agree to
    about 1e-15 relative."""
    import torch  # here: the networks' predictions (every path run) need no torch

    X, T = np.atleast_2d(np.asarray(X, float)), np.atleast_2d(np.asarray(T, float))
    x_map, y_map = MinMax.fit(X), MinMax.fit(T)
    Xn, Tn = x_map.forward(X), y_map.forward(T)
    Xa = np.hstack([Xn, np.ones((len(Xn), 1))])
    W1 = rng.normal(0.0, 1.0 / np.sqrt(Xa.shape[1]), size=(Xa.shape[1], n_hidden))
    W2 = rng.normal(0.0, 1.0 / np.sqrt(n_hidden + 1), size=(n_hidden + 1, Tn.shape[1]))
    v1, v2 = np.zeros_like(W1), np.zeros_like(W2)
    n = len(Xn)
    Ha = np.ones((n, n_hidden + 1))  # [H 1], H written into it each epoch
    H, Z, back = (np.empty((n, n_hidden)) for _ in range(3))  # torch writes into these arrays' memory
    H_t, Z_t, back_t = (torch.from_numpy(a) for a in (H, Z, back))
    for epoch in range(1, epochs + 1):  # in place: the same arithmetic with fewer copies
        np.matmul(Xa, W1, out=Z)
        torch.sigmoid(Z_t, out=H_t)
        Ha[:, :-1] = H
        err = Ha @ W2
        err -= Tn
        g2 = Ha.T @ err
        g2 /= n
        np.matmul(err, W2[:-1].T, out=Z)  # the error back-propagated to the hidden outputs
        torch.ops.aten.sigmoid_backward.grad_input(Z_t, H_t, grad_input=back_t)  # times H (1 - H)
        g1 = Xa.T @ back
        g1 /= n
        v2 *= momentum
        v2 -= learning_rate * g2
        v1 *= momentum
        v1 -= learning_rate * g1
        W2 += v2
        W1 += v1
        if not (np.isfinite(W1).all() and np.isfinite(W2).all()):
            require_finite(np.r_[W1.ravel(), W2.ravel()], "the weights", f"MLP training, epoch {epoch}")
    net = SigmoidNet(W1, W2, x_map, y_map)
    has_val = X_val is not None
    val = (
        _mse(net, x_map.forward(np.atleast_2d(X_val)), y_map.forward(np.atleast_2d(T_val)))
        if has_val
        else np.nan
    )
    return net, {"train_mse": _mse(net, Xn, Tn), "val_mse": val}

"""MATLAB's ``trainlm`` for the fitting nets of ``common.nn``, in torch (float64, one thread).

MATLAB's fitting networks, which p1 (and p2, p4) use: inputs and targets mapped to [-1, 1] per channel
(``mapminmax``), one tanh hidden layer, a linear output layer, Nguyen-Widrow initial weights, random
70/15/15 division into training/validation/test samples, and ``trainlm``: each epoch solves
(J^T J + mu I) dw = -J^T e, mu starting at 1e-3, x0.1 after a step that lowers the error and x10 until
one does, stopping at ``max_epochs``, ``mu > mu_max`` or after ``max_fail`` epochs in a row without a
lower validation error (the weights of the best validation epoch are kept). ``cascade=True`` trains
MATLAB's ``cascadeforwardnet`` instead: the same net plus weights W0 from the inputs straight to the
linear outputs (appended to the weight vector, drawn uniform in [-1, 1] after the others, so a plain
net's initial weights do not change). With no hidden neuron the cascade net is the linear least-squares
fit (tested). No library ships this
trainer for torch, so it is written here, with J^T J and J^T e in closed form and in blocks, J never
formed (``gauss_newton``; the tests check it against ``torch.func.jacrev``'s J). Small problems run
faster on one thread on 2 cores.
"""

from __future__ import annotations

import numpy as np
import torch

from common.finite import require_finite
from common.nn import FittedNet, MinMax, TrainingRecord, divide_random

torch.set_num_threads(1)
DTYPE = torch.float64


def nguyen_widrow(shape: tuple[int, int, int], rng: np.random.Generator, cascade: bool = False):
    """Nguyen-Widrow initial hidden weights for inputs in [-1, 1], output weights and biases uniform in
    [-1, 1]; returned as the weight vector [W1, b1, W2, b2 (, W0)] that ``jacobian`` uses."""
    n_in, n_hidden, n_out = shape
    beta = 0.7 * n_hidden ** (1.0 / n_in)
    W = rng.uniform(-1, 1, size=(n_hidden, n_in))
    W *= beta / np.linalg.norm(W, axis=1, keepdims=True)
    b = beta * np.linspace(-1, 1, n_hidden) * np.sign(W[:, 0]) if n_hidden > 1 else np.zeros(n_hidden)
    W2 = rng.uniform(-1, 1, size=(n_out, n_hidden))
    b2 = rng.uniform(-1, 1, size=n_out)
    parts = [W.ravel(), b, W2.ravel(), b2]
    if cascade:
        parts.append(rng.uniform(-1, 1, size=n_out * n_in))
    return torch.from_numpy(np.concatenate(parts))


def unflatten(w: torch.Tensor, shape: tuple[int, int, int]):
    """(W1, b1, W2, b2, W0) of a weight vector; W0 is None for a plain feed-forward net."""
    n_in, n_h, n_out = shape
    sizes = [n_h * n_in, n_h, n_out * n_h, n_out]
    cascade = len(w) > sum(sizes)
    parts = torch.split(w, [*sizes, n_out * n_in] if cascade else sizes)
    W1, b1, W2, b2 = parts[:4]
    W0 = parts[4].view(n_out, n_in) if cascade else None
    return W1.view(n_h, n_in), b1, W2.view(n_out, n_h), b2, W0


def forward(w: torch.Tensor, X: torch.Tensor, shape):
    """Outputs (n, K) and hidden activations (n, H) of the net with weight vector w."""
    W1, b1, W2, b2, W0 = unflatten(w, shape)
    h = torch.tanh(X @ W1.T + b1)
    out = h @ W2.T + b2
    return (out if W0 is None else out + X @ W0.T), h


def parameter_order(shape: tuple[int, int, int], cascade: bool) -> torch.Tensor:
    """Where each weight of the blocked order sits in the weight vector [W1, b1, W2, b2 (, W0)]: first the
    hidden layer by neuron h, its inputs then its bias, (W1[h, :], b1[h]); then the output layer by output
    k, (W2[k, :], b2[k] (, W0[k, :]))."""
    n_in, n_h, n_out = shape
    hidden = [[h * n_in + i for i in range(n_in)] + [n_h * n_in + h] for h in range(n_h)]
    start = n_h * (n_in + 1)
    output = [[start + k * n_h + j for j in range(n_h)] + [start + n_out * n_h + k]
              + ([start + n_out * (n_h + 1) + k * n_in + i for i in range(n_in)] if cascade else [])
              for k in range(n_out)]  # fmt: skip
    return torch.tensor([i for block in hidden + output for i in block])


def gauss_newton(w: torch.Tensor, X: torch.Tensor, e: torch.Tensor, shape) -> tuple[torch.Tensor, ...]:
    """J^T J and J^T e of the residuals e (n, K) = net(X) - Y, J = d vec(outputs) / d w, for
    y = W2 tanh(W1 x + b1) + b2 [+ W0 x], in blocks and without forming J (n K x P).

    With a = tanh', Z[n, (h, i)] = a[n, h] [x_n, 1]_i and F[n] = [tanh(.)_n, 1 (, x_n)] the features of
    every output: the hidden block is (W2^T W2)[h, h'] (Z^T Z)[(h, i), (h', i')], the output block
    delta(k, k') F^T F, the cross block W2[k', h] (Z^T F)[(h, i), f]; J^T e is
    sum_n Z[n, (h, i)] (e W2)[n, h] and F^T e over (f, k). The same sums as J^T J, in K times fewer
    products for the hidden block."""
    W1, b1, W2, b2, W0 = unflatten(w, shape)
    (n, n_in), (_, n_h, n_out) = X.shape, shape
    h = torch.tanh(X @ W1.T + b1)
    ones = torch.ones((n, 1), dtype=w.dtype)
    Z = ((1.0 - h**2)[:, :, None] * torch.cat([X, ones], 1)[:, None, :]).reshape(n, -1)  # (n, H (I + 1))
    F = torch.cat([h, ones] + ([] if W0 is None else [X]), 1)  # (n, f)
    m, f = n_in + 1, F.shape[1]
    G = torch.repeat_interleave(torch.repeat_interleave(W2.T @ W2, m, 0), m, 1)
    hidden = G * (Z.T @ Z)
    W2_rows = torch.repeat_interleave(W2.T, m, 0)  # (H (I + 1), K): W2[k, h] on the rows of neuron h
    cross = ((Z.T @ F)[:, None, :] * W2_rows[:, :, None]).reshape(len(Z.T), n_out * f)
    output = torch.block_diag(*[F.T @ F] * n_out)
    A = torch.cat([torch.cat([hidden, cross], 1), torch.cat([cross.T, output], 1)], 0)
    g = torch.cat([(Z.view(n, n_h, m) * (e @ W2)[:, :, None]).sum(0).reshape(-1), (F.T @ e).T.reshape(-1)])
    order = parameter_order(shape, W0 is not None)
    JtJ, Jte = torch.empty_like(A), torch.empty_like(g)
    JtJ[order[:, None], order[None, :]] = A
    Jte[order] = g
    return JtJ, Jte


def train_lm(
    X: np.ndarray,
    Y: np.ndarray,
    n_hidden: int,
    rng: np.random.Generator,
    max_epochs: int = 1000,
    mu: float = 1e-3,
    mu_dec: float = 0.1,
    mu_inc: float = 10.0,
    mu_max: float = 1e10,
    max_fail: int = 6,
    goal: float = 0.0,
    min_grad: float = 1e-7,
    val_fraction: float = 0.15,
    test_fraction: float = 0.15,
    progress=None,
    cascade: bool = False,
    validation: tuple[np.ndarray, np.ndarray] | None = None,
) -> FittedNet:
    """Fit Y ~ net(X) (rows are samples) by Levenberg-Marquardt on the normalised MSE (``trainlm``).
    ``progress(epoch, max_epochs, note)``, if given, is called after every epoch. With no validation
    fraction, every sample trains and the weights of the last epoch are kept (``divideFcn = ''``).
    ``validation = (X_val, Y_val)``, a separate record, replaces the random division: every row of X
    trains, the validation stop watches the separate record (MATLAB ``divideind`` over both)."""
    X = np.atleast_2d(np.asarray(X, float).T).T
    Y = np.atleast_2d(np.asarray(Y, float).T).T
    require_finite(X, "the inputs X", "Levenberg-Marquardt training")
    require_finite(Y, "the targets Y", "Levenberg-Marquardt training")
    x_map, y_map = MinMax.fit(X), MinMax.fit(Y)
    Xn, Yn = torch.from_numpy(x_map.forward(X)), torch.from_numpy(y_map.forward(Y))
    if validation is None:
        tr, va, _ = divide_random(len(X), rng, val_fraction, test_fraction)
        sets = {"train": (Xn, Yn, tr), "val": (Xn, Yn, va)}
    else:
        Xv, Yv = (np.atleast_2d(np.asarray(a, float).T).T for a in validation)
        Xvn, Yvn = torch.from_numpy(x_map.forward(Xv)), torch.from_numpy(y_map.forward(Yv))
        tr, va = np.arange(len(X)), np.arange(len(Xv))
        sets = {"train": (Xn, Yn, tr), "val": (Xvn, Yvn, va)}
    shape = (X.shape[1], n_hidden, Y.shape[1])
    w = nguyen_widrow(shape, rng, cascade)

    def residual(w, which):
        Xs, Ys, idx = sets[which]
        return (forward(w, Xs[idx], shape)[0] - Ys[idx]).reshape(-1)

    def mse(w, which):
        return float(torch.mean(residual(w, which) ** 2))

    record = TrainingRecord()
    has_val = len(va) > 0
    best_w, best_val, fails = w.clone(), mse(w, "val") if has_val else np.inf, 0
    err = mse(w, "train")
    eye = torch.eye(len(w), dtype=DTYPE)
    for epoch in range(1, max_epochs + 1):
        JtJ, g = gauss_newton(w, Xn[tr], residual(w, "train").view(len(tr), -1), shape)
        if float(torch.linalg.norm(g)) < min_grad:
            record.stop_reason = "minimum gradient"
            break
        while mu <= mu_max:
            step = torch.linalg.solve(JtJ + mu * eye, -g)
            new_err = mse(w + step, "train")
            if new_err < err:
                w, err, mu = w + step, new_err, mu * mu_dec
                break
            mu *= mu_inc
        else:
            record.stop_reason = "mu reached its maximum"
            break
        record.train_mse.append(err)
        record.epochs = epoch
        if progress:
            progress(epoch, max_epochs, f"training MSE {err:.3g}, mu {mu:.1e}")
        if has_val:
            v = mse(w, "val")
            record.val_mse.append(v)
            if v < best_val:
                best_w, best_val, fails, record.best_epoch = w.clone(), v, 0, epoch
            else:
                fails += 1
                if fails >= max_fail:
                    record.stop_reason = "validation stop"
                    break
        else:
            best_w, record.best_epoch = w.clone(), epoch
        if err <= goal:
            record.stop_reason = "performance goal met"
            break
    else:
        record.stop_reason = "maximum epochs"
    require_finite(best_w.numpy(), "the weights", f"Levenberg-Marquardt training, epoch {record.best_epoch}")
    W1, b1, W2, b2, W0 = (None if t is None else t.numpy().copy() for t in unflatten(best_w, shape))
    return FittedNet(W1, b1, W2, b2, x_map, y_map, record, W0)

"""Aggregates of a method's runs over several tasks (plants) and seeds, after Agarwal et al., "Deep
reinforcement learning at the edge of the statistical precipice", NeurIPS 2021 (the rliable library):
the interquartile mean of normalised scores, the probability of improvement of one method over another,
and stratified bootstrap intervals of either (docs/ARCHITECTURE.md, "Statistics over seeds").

Scores here are errors: lower is better. Each task's runs are one row per seed, one column per method;
a bootstrap resample draws seeds with replacement within each task, the same seeds for every method (the
methods ran on the same plant draw and noise at a seed, so their pairing is kept; rliable resamples each
method's runs apart).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

#: the level of every bootstrap interval
LEVEL = 0.95


def interquartile_mean(scores) -> float:
    """The interquartile mean: the mean of the middle half of every score, pooled over tasks and seeds
    (``scipy.stats.trim_mean(scores, 0.25)``, rliable's ``aggregate_iqm``); infinite where an infinite
    score lies in the middle half."""
    v = np.sort(np.asarray(scores, float).ravel())
    if np.isnan(v).any():
        raise ValueError("interquartile_mean: a NaN score has no rank")
    cut = int(0.25 * len(v))
    return float(np.mean(v[cut : len(v) - cut]))


def probability_of_improvement(x_tasks: Sequence, y_tasks: Sequence) -> float:
    """P(X < Y) for errors: on each task the share of run pairs (x_i, y_j) with x_i < y_j, ties counted
    half (the Mann-Whitney U over n m), averaged over tasks (rliable's ``probability_of_improvement``, with
    lower better)."""
    shares = []
    for x, y in zip(x_tasks, y_tasks, strict=True):
        x, y = np.asarray(x, float)[:, None], np.asarray(y, float)[None, :]
        shares.append(float(np.mean(x < y) + 0.5 * np.mean(x == y)))
    return float(np.mean(shares))


def stratified_bootstrap(
    statistic: Callable[[list[np.ndarray]], float],
    tasks: Sequence[np.ndarray],
    resamples: int,
    rng: np.random.Generator,
    level: float = LEVEL,
) -> tuple[float, float]:
    """The percentile interval of ``statistic`` over ``resamples`` stratified bootstrap resamples: each
    task's rows (its seeds) drawn with replacement within the task, as many as it has; the bounds are
    order statistics of the resampled values (no interpolation, so infinite values stay bounds)."""
    values = np.empty(resamples)
    for b in range(resamples):
        values[b] = statistic([t[rng.integers(0, len(t), len(t))] for t in tasks])
    low, high = np.quantile(values, [(1 - level) / 2, (1 + level) / 2], method="inverted_cdf")
    return float(low), float(high)

"""Joint samples of a paper's declared assumptions (docs/ARCHITECTURE.md, "Statistics over seeds"): every
assumption moved at once, each within its declared range, by a Latin hypercube (``scipy.stats.qmc``), so
that a seed row can be run on combinations the one-at-a-time robustness sweep never tries.

Each assumption is drawn from its prior (``prior_kind``): an assumption whose value and ends are integers
(a window in samples, a count) as an integer, each of its values equally likely; a positive scalar range
spanning a factor of ten or more log-uniformly (each decade as likely); any other uniformly on its range. A
vector assumption moves element by element along its range, one coordinate of the design for the whole
vector (its elements keep their proportions).
"""

from __future__ import annotations

import math

import numpy as np

from common.overlays import apply_changes


def _is_integer(a: dict) -> bool:
    return all(isinstance(v, int) and not isinstance(v, bool) for v in (a["value"], *a["range"]))


#: a positive range at least this wide (high / low) is drawn log-uniformly
LOG_UNIFORM_SPAN = 10.0


def prior_kind(a: dict) -> str:
    """How an assumption is drawn: ``integer``, ``log_uniform`` or ``uniform`` (the module docstring)."""
    if _is_integer(a):
        return "integer"
    low, high = a["range"]
    scalar = not isinstance(low, list | tuple)
    if scalar and low > 0 and high / low >= LOG_UNIFORM_SPAN:
        return "log_uniform"
    return "uniform"


def overlay_at(assumptions: list[dict], point) -> dict:
    """The overlay (dotted config key -> value) at one point of the unit cube, a coordinate per assumption,
    each mapped through its prior (``prior_kind``): the inverse of its distribution function."""
    changes = {}
    for a, u in zip(assumptions, point, strict=True):
        low, high = (np.asarray(end, float) for end in a["range"])
        kind = prior_kind(a)
        if kind == "integer":
            changes[a["key"]] = int(a["range"][0] + min(int(u * (a["range"][1] - a["range"][0] + 1)),
                                                        a["range"][1] - a["range"][0]))  # fmt: skip
        elif kind == "log_uniform":
            changes[a["key"]] = float(math.exp(math.log(low) + u * (math.log(high) - math.log(low))))
        else:
            value = low + u * (high - low)
            changes[a["key"]] = value.tolist() if value.ndim else float(value)
    return changes


def joint_samples(assumptions: list[dict], n: int, seed: int) -> list[dict]:
    """``n`` overlays (dotted config key -> value), one per row of a Latin hypercube over the
    assumptions' priors (``overlay_at``) drawn with ``seed``."""
    from scipy.stats import qmc

    unit = qmc.LatinHypercube(d=len(assumptions), seed=seed).random(n)
    return [overlay_at(assumptions, point) for point in unit]


def sampled_configs(cfg: dict, assumptions: list[dict], n: int, seed: int) -> list[dict]:
    """The config under each of ``joint_samples``' overlays."""
    return [apply_changes(cfg, changes) for changes in joint_samples(assumptions, n, seed)]

"""Joint samples of a paper's declared assumptions (docs/ARCHITECTURE.md, "Statistics over seeds"): every
assumption moved at once, each within its declared range, by a Latin hypercube (``scipy.stats.qmc``), so
that a seed row can be run on combinations the one-at-a-time robustness sweep never tries.

An assumption whose value and ends are integers (a window in samples, a count) is drawn as an integer,
each of its values equally likely; a vector assumption moves element by element along its range, one
coordinate of the design for the whole vector (its elements keep their proportions).
"""

from __future__ import annotations

import numpy as np

from common.overlays import apply_changes


def _is_integer(a: dict) -> bool:
    return all(isinstance(v, int) and not isinstance(v, bool) for v in (a["value"], *a["range"]))


def joint_samples(assumptions: list[dict], n: int, seed: int) -> list[dict]:
    """``n`` overlays (dotted config key -> value), one per row of a Latin hypercube over the
    assumptions' ranges drawn with ``seed``."""
    from scipy.stats import qmc

    unit = qmc.LatinHypercube(d=len(assumptions), seed=seed).random(n)
    samples = []
    for point in unit:
        changes = {}
        for a, u in zip(assumptions, point, strict=True):
            low, high = (np.asarray(end, float) for end in a["range"])
            if _is_integer(a):
                changes[a["key"]] = int(a["range"][0] + min(int(u * (a["range"][1] - a["range"][0] + 1)),
                                                            a["range"][1] - a["range"][0]))  # fmt: skip
            else:
                value = low + u * (high - low)
                changes[a["key"]] = value.tolist() if value.ndim else float(value)
        samples.append(changes)
    return samples


def sampled_configs(cfg: dict, assumptions: list[dict], n: int, seed: int) -> list[dict]:
    """The config under each of ``joint_samples``' overlays."""
    return [apply_changes(cfg, changes) for changes in joint_samples(assumptions, n, seed)]

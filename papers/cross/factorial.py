"""p4's factorial campaign (Sec. V: the 4^6 full factorial of its pressure levels, each set held until steady)
as the study runs it on either task-space plant, at p4's own length or at an identification budget.

At a budget the campaign keeps that many of the 4096 sets, drawn without replacement from the plant's seed
(stream ``factorial_budget``) and applied in the full design's order, so that a smaller budget's sets are
a sub-sequence of the full campaign's and the held-out part is drawn as p4 draws it, from the sets kept
(``campaign.held_out``: ``validation_fraction`` of them, stream ``factorial_split``). With
every set kept (``sets`` None or 4096) the design is p4's own, in its order.
"""

from __future__ import annotations

import itertools

import numpy as np

from common.workflow import rng_for


def design(levels, sets: int | None, seed: int) -> np.ndarray:
    """The campaign's sets (n, 6): p4's full factorial of ``levels`` in its order, or the ``sets`` of them
    a budget keeps (the module docstring)."""
    full = np.array(list(itertools.product(levels, repeat=6)), float)
    if sets is None or sets >= len(full):
        return full
    if sets < 2:
        raise ValueError(f"a factorial campaign at a budget keeps two sets (one held out), not {sets}")
    kept = np.sort(rng_for(seed, "factorial_budget").permutation(len(full))[:sets])
    return full[kept]


def sets_at_budget(samples: int, settle_samples: int) -> int:
    """The number of sets a budget of ``samples`` plant samples holds, each held ``settle_samples``."""
    return max(2, round(int(samples) / int(settle_samples)))

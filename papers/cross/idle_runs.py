"""Runs that did nothing the task asks for: a method's normalised staircase error
(``family_scores.normalised_scores``, a failed run scored as the plant left at rest) within
``statistics.commands_nothing`` of the do-nothing baseline's, or above it. Such a run is an outcome, counted
per method over its family's plants and seeds, k of n with the exact 95 % interval, beside the family
scores (a model that commands next to nothing scores the plant at rest, which a mean error alone does not
tell from a poor controller)."""

from __future__ import annotations

import numpy as np

from common.consistency import fraction_text
from papers.cross.family_scores import normalised_scores
from papers.cross.registry import FAMILIES


def idle_counts(cells: dict, seeds: list[int], within: float) -> dict[tuple[str, str], str]:
    """Per (family, method): 'k of n [lo, hi]', the runs whose normalised staircase error is at least
    1 - ``within`` (a failed run among them: it scores 1)."""
    counts = {}
    for family in FAMILIES:
        tasks, methods, _ = normalised_scores(cells, family, seeds, "do_nothing")
        for j, method in enumerate(methods):
            scores = np.concatenate([t[:, j] for t in tasks])
            counts[(family, method)] = fraction_text(int(np.sum(scores >= 1.0 - within)), len(scores))
    return counts


def with_idle_runs(score_rows: list[dict], counts: dict[tuple[str, str], str]) -> list[dict]:
    """The family score rows (``family_scores.score_rows``), each with its method's ``commands_nothing``."""
    return [{**r, "commands_nothing": counts[(r["family"], r["method"])]} for r in score_rows]

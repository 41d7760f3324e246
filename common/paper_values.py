"""A paper's published numbers by id, for the figures and notebooks that draw them beside ours (labelled
"paper"): read from its ``published.yaml``, never typed into a plot."""

from __future__ import annotations

from pathlib import Path

import yaml


def published_numbers(path: str | Path) -> dict[str, dict]:
    """Every row of ``numbers:`` in the published.yaml at ``path``, by its id."""
    return {n["id"]: n for n in yaml.safe_load(Path(path).read_text())["numbers"]}

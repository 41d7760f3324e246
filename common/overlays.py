"""Config overlays: a copy of a paper's config with dotted keys set, as a robustness variant (an
assumption at one end of its range) or a reading (docs/ARCHITECTURE.md, "Readings") applies them. Kept
apart from the statistics that summarise the rows, so that the rules computing a row import nothing of
how rows are summarised."""

from __future__ import annotations

import copy


def with_value(cfg: dict, key: str, value) -> dict:
    """A deep copy of ``cfg`` with the dotted ``key`` set to ``value`` (it must exist already)."""
    out = copy.deepcopy(cfg)
    *parents, leaf = key.split(".")
    parent = out
    for part in parents:
        parent = parent[part]
    if leaf not in parent:
        raise KeyError(f"config key {key!r} is not in the rule's config sections")
    parent[leaf] = value
    return out


def apply_changes(cfg: dict, changes: dict) -> dict:
    """A deep copy of ``cfg`` with every dotted key of ``changes`` set (each must exist already)."""
    out = cfg
    for key, value in changes.items():
        out = with_value(out, key, value)
    return out

"""The study's declared variants (config.yaml ``variants``): each changes one factor of a paper's config or
of the study's own, and runs through the cells it names; checked before any rule runs."""

from __future__ import annotations

from pathlib import Path

from common.config import ConfigError, deep_merge, load_yaml, validate
from papers.cross.registry import CELLS


def checked(variants: dict, paper_cfgs: dict, cross: dict) -> dict:
    """``variants`` after checking that every cell each names runs (``registry.CELLS``) and that each
    config it changes (``paper_cfgs``: paper -> its whole config; ``cross``: the study's) still passes its
    schema, so a variant cannot set a key its paper does not have."""
    for name, v in variants.items():
        unknown = sorted(set(v["cells"]) - set(CELLS))
        if unknown:
            raise ConfigError(f"cross.variants.{name}.cells: no such cell {unknown}; cells: {list(CELLS)}")
        for paper, change in v["changes"].items():
            base = cross if paper == "cross" else paper_cfgs[paper]
            schema = load_yaml(Path(f"papers/{paper}/config.schema.yaml").read_text())
            validate(deep_merge(base, change), schema, f"{paper} under cross.variants.{name}")
    return variants


def configs_under(changes: dict, paper_cfgs: dict, cross: dict) -> tuple[dict, dict]:
    """The papers' configs (or the sections of them a rule reads) and the study's own, with a variant's
    ``changes`` merged in."""
    papers = {paper: deep_merge(cfg, changes.get(paper, {})) for paper, cfg in paper_cfgs.items()}
    return papers, deep_merge(cross, changes.get("cross", {}))

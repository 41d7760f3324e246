"""The configs a cell's rule passes: the sections of the method's and the plant's papers' configs that a
cell reads, and the study's declared variants (config.yaml ``variants``), each changing one factor of a
paper's config or of the study's own and run through the cells it names, checked before any rule runs."""

from __future__ import annotations

from pathlib import Path

from common.config import ConfigError, deep_merge, load_yaml, validate
from common.workflow import sections
from papers.cross.registry import CELLS, METHODS, PLANTS, RECIPE_PAPER

#: the config sections a cell reads, per paper (as a method's paper, or as a plant's)
SECTIONS = {
    "p1_kmpc": ("seed", "plant", "method1", "identification", "nn", "mpc", "verification", "cosine"),
    "p2_narx_fuzzy": ("seed", "plant", "excitation", "narx", "control"),
    "p3_dc_motor": ("seed", "plant", "collect", "predictors", "mpc", "stepinfo"),
    "p4_bcm_hybrid": ("seed", "plant", "data", "networks", "controller", "paths"),
}


def cell_configs(method: str, plant: str, paper_cfgs: dict) -> dict:
    """The configs of the method's paper, of its recipe's paper and of the plant's paper (``paper_cfgs``:
    paper -> its whole config), only the sections a cell reads: a change anywhere else reruns no cell."""
    m = METHODS[method]
    papers = {m.paper, RECIPE_PAPER.get(m.recipe, ""), PLANTS[plant]} - {""}  # a baseline has no paper
    if m.paper == "p3_dc_motor":  # recipes.step_excitation: multisine replaces the step by p2's eq. (1)
        papers.add("p2_narx_fuzzy")
    return {p: sections(paper_cfgs[p], *SECTIONS[p]) for p in sorted(papers)}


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


def variant_cell_configs(variant: dict, method: str, plant: str, paper_cfgs: dict, cross: dict):
    """(the papers' configs, the study's) of a cell under a declared ``variant``."""
    return configs_under(variant["changes"], cell_configs(method, plant, paper_cfgs), cross)


def own_models(cell: str, models: dict[str, list[str]], variant: dict | None = None) -> list[str]:
    """The files of the paper's own trained models a cell reads at its config seed (``models``: cell -> its
    paper's model files), none where a ``variant`` changes that paper's config (its models are not the
    variant's)."""
    paper = METHODS[cell.split("@")[0]].paper
    if variant is not None and paper in variant["changes"]:
        return []
    return models.get(cell, [])

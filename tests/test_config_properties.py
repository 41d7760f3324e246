"""A property test over every paper's config schema (hypothesis, hypothesis-jsonschema): configs drawn
from the schema itself pass the project's validator on their own, and as overrides merged into the shipped
config load or raise ``ConfigError`` naming a key (a merge can combine two alternatives of a ``oneOf``);
overrides drawn from its complement (a leaf of the shipped config replaced
by a wrong type, an out-of-range or non-finite number, or an unknown key added at any level) either load
or raise ``ConfigError`` naming a key under the paper, never another exception. Both go through
``load_paper_config`` as the Snakefile calls it, the second also through ``typed`` (``--config``'s
strings)."""

import copy

import pytest
import yaml
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from hypothesis_jsonschema import from_schema

from common.config import ConfigError, load_paper_config, load_yaml, typed, validate

PAPERS = ("p1_kmpc", "p2_narx_fuzzy", "p3_dc_motor", "p4_bcm_hybrid")
#: bounded in examples, and no shrinking (a failing example is printed as drawn): under a minute in all
BOUNDED = settings(max_examples=25, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True,
                   phases=[Phase.explicit, Phase.generate])  # fmt: skip


def paper_dir(paper):
    from pathlib import Path

    return Path(__file__).parents[1] / "papers" / paper


def generation_schema(paper) -> dict:
    """The paper's schema with ``any_number`` as JSON's ``number`` (hypothesis-jsonschema knows the standard
    types only) and every number finite, as the project's validator reads ``number``."""
    text = (paper_dir(paper) / "config.schema.yaml").read_text().replace("any_number", "number")
    return load_yaml(text)


def leaves(cfg, path=()):
    """Every leaf's key path in a config (list items by index)."""
    if isinstance(cfg, dict):
        for k, v in cfg.items():
            yield from leaves(v, (*path, k))
    elif isinstance(cfg, list) and cfg:
        for i, v in enumerate(cfg):
            yield from leaves(v, (*path, i))
    else:
        yield path


def dicts(cfg, path=()):
    if isinstance(cfg, dict):
        yield path
        for k, v in cfg.items():
            yield from dicts(v, (*path, k))


def set_at(cfg, path, value):
    out = copy.deepcopy(cfg)
    node = out
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    return out


BAD_VALUES = st.one_of(
    st.sampled_from([float("nan"), float("inf"), float("-inf"), 1e300, -1e300, -1, 0, None, True, "", "ten"]),
    st.lists(st.integers(), max_size=3),
    st.dictionaries(st.text(max_size=5), st.integers(), max_size=2),
    st.integers(min_value=-(10**12), max_value=10**12),
)


def as_command_line(value):
    """A config as snakemake's ``--config`` hands it over: every scalar as its YAML text (``.nan``, ``.inf``,
    ``null``, ``true``, ...), lists and mappings kept."""
    if isinstance(value, dict):
        return {k: as_command_line(v) for k, v in value.items()}
    if isinstance(value, list):
        return [as_command_line(v) for v in value]
    return yaml.safe_dump(value, default_flow_style=True).removesuffix("...\n").strip()


def check_refused_or_loaded(paper, override):
    try:
        load_paper_config(paper_dir(paper), override)
    except ConfigError as err:
        assert f"{paper}." in str(err), f"the error names no key: {err}"


@pytest.mark.parametrize("paper", PAPERS)
def test_configs_drawn_from_the_schema_pass_and_load_or_name_a_key(paper):
    schema = load_yaml((paper_dir(paper) / "config.schema.yaml").read_text())

    @BOUNDED
    @given(from_schema(generation_schema(paper)))
    def drawn(cfg):
        validate(cfg, schema, paper)  # what the schema allows, the project's validator accepts
        check_refused_or_loaded(paper, cfg)

    drawn()


@pytest.mark.parametrize("paper", PAPERS)
def test_overrides_from_the_schemas_complement_raise_config_error_naming_a_key(paper):
    base = load_yaml((paper_dir(paper) / "config.yaml").read_text())
    paths = sorted(leaves(base), key=str)
    levels = sorted(dicts(base), key=str)

    @BOUNDED
    @given(st.sampled_from(paths), BAD_VALUES, st.booleans())
    def replaced_leaf(path, value, through_command_line):
        override = set_at(base, path, value)
        if through_command_line:  # --config passes every scalar as a string; typed gives it its YAML type
            override = typed(as_command_line(override))
        check_refused_or_loaded(paper, override)

    @BOUNDED
    @given(st.sampled_from(levels), st.text(min_size=1, max_size=8), st.integers())
    def unknown_key(path, key, value):
        node = base
        for k in path:
            node = node[k]
        if key in node:
            return
        override = set_at(base, (*path, key), value) if path else {**base, key: value}
        with pytest.raises(ConfigError, match=paper):
            load_paper_config(paper_dir(paper), override)

    replaced_leaf()
    unknown_key()

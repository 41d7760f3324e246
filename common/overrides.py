"""Config overrides from a command line (``snakemake --config <paper>='{...}'``, ``bash run.sh try``), read
with YAML 1.2 numbers; a text that is not YAML stops with one line naming the paper and the position."""

from __future__ import annotations

import yaml

from common.config import ConfigError, load_yaml, typed


def yaml_error_line(paper: str, error: yaml.YAMLError) -> str:
    """One line for a YAML error in a paper's overrides: its line, column and what the parser expected."""
    mark = getattr(error, "problem_mark", None)
    where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
    return f"{paper}: the overrides are not YAML: {where}{getattr(error, 'problem', None) or error}"


def parsed_overrides(paper: str, value):
    """``value`` as the workflow reads it (``common.config.typed``: a string parsed as YAML), a YAML error
    raised as a one-line ``ConfigError``."""
    try:
        return typed(value)
    except yaml.YAMLError as e:
        raise ConfigError(yaml_error_line(paper, e)) from None


def nested(overrides: dict) -> dict:
    """Dotted keys (``plant.resistance_ohm: 20``) as the nested mapping the config has."""
    out: dict = {}
    for key, value in overrides.items():
        *parents, leaf = str(key).split(".")
        node = out
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = nested(value) if isinstance(value, dict) else value
    return out


def mapping_overrides(paper: str, text: str) -> dict:
    """A mapping of config keys (nested or dotted) from ``text``; a YAML error or anything but a non-empty
    mapping as a one-line ``ConfigError``."""
    try:
        parsed = load_yaml(text)
    except yaml.YAMLError as e:
        raise ConfigError(yaml_error_line(paper, e)) from None
    if not isinstance(parsed, dict) or not parsed:
        raise ConfigError(f"{paper}: the overrides must be a YAML mapping of config keys, got {text!r}")
    return nested(parsed)

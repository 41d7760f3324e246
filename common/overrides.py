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


class ConfigSlice(dict):
    """A rule's config slice as its script reads it (``snakemake.params.cfg``; a plain dict once unpickled
    in the script), with a constant repr: Snakemake decides that a job's params changed, and says so in the
    job's reason, by comparing each param's repr, so this one never reruns a job nor fills a reason with the
    whole slice; the ``key=value`` params beside it (``config_params``) do both, one leaf each."""

    def __repr__(self) -> str:
        return "ConfigSlice(its leaves are the key=value params)"

    def __reduce__(self):
        return (dict, (dict(self),))


def leaves(mapping: dict, prefix: str = "") -> dict[str, object]:
    """The leaves of a nested mapping by dotted key (``plant.resistance_ohm``); a list is a leaf."""
    out: dict[str, object] = {}
    for key, value in mapping.items():
        if isinstance(value, dict) and value:
            out |= leaves(value, f"{prefix}{key}.")
        else:
            out[f"{prefix}{key}"] = value
    return out


def config_params(slice_: dict, slice_of=None) -> dict:
    """A rule's params for the config it reads: ``cfg``, the slice (a ``ConfigSlice``), and one param per
    leaf, ``key_<i>``, whose value is the text ``key=value``, so that a job whose leaf changed (by a
    ``--config`` override or an edit of config.yaml) reruns, and its reason names the key with the value
    before and now, not the whole config. Splat into the rule (``params: **config_params(...)``).

    ``slice_of(wildcards)``, where a rule's jobs read different parts of ``slice_``: each job's own slice,
    its ``cfg``; the leaf params of ``slice_`` that a job's slice does not hold are then empty for that
    job, so a change there reruns none of its jobs but those that read it."""
    union = leaves(slice_)
    texts = {key: f"{key}={value!r}" for key, value in union.items()}
    if slice_of is None:
        return {"cfg": ConfigSlice(slice_)} | {f"key_{i}": text for i, text in enumerate(texts.values())}

    held_by_job: dict[tuple, dict[str, object]] = {}  # each job's leaves, computed once

    def leaf_param(key: str, text: str):
        def value(wildcards) -> str:
            job = tuple(sorted(wildcards.items()))
            if job not in held_by_job:
                held_by_job[job] = leaves(slice_of(wildcards))
            return text if key in held_by_job[job] else ""

        return value

    return {"cfg": lambda wildcards: ConfigSlice(slice_of(wildcards))} | {
        f"key_{i}": leaf_param(key, text) for i, (key, text) in enumerate(texts.items())
    }

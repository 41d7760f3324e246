"""Paper configs: load ``config.yaml``, merge command-line overrides, validate against the JSON schema.

Called by the Snakefile before any rule runs, so a bad config stops the workflow with a message that
names the key and what it allows. Every number must be finite: NaN passes every ``minimum`` and
``maximum``, so the schemas' ``number`` type is read as a finite number, and a key whose value may be NaN
or infinite says so with the type ``any_number`` (and a comment why).
"""

from __future__ import annotations

import copy
import math
import re
from pathlib import Path

import yaml


def _import_jsonschema():
    """jsonschema without its IRI format checker: when ``rfc3987_syntax`` is installed (jupyter's extras
    pull it in), jsonschema imports it for the ``iri`` formats, and it compiles 38 lark grammars on import,
    2.4 s of every workflow start and every cluster job. No schema here names a ``format``, so the module
    is hidden from that one import (jsonschema skips a format whose checker fails to import) and restored
    for whoever imports it later."""
    import sys

    hidden = "rfc3987_syntax" not in sys.modules
    if hidden:
        sys.modules["rfc3987_syntax"] = None  # an import of a None entry raises ImportError
    try:
        import jsonschema
    finally:
        if hidden:
            del sys.modules["rfc3987_syntax"]
    return jsonschema


jsonschema = _import_jsonschema()


class ConfigError(ValueError):
    pass


class Yaml12Loader(yaml.SafeLoader):
    """PyYAML's safe loader with YAML 1.2's numbers: PyYAML resolves floats by YAML 1.1, where an
    exponent needs a sign and a dot (``1.0e6`` and ``1e-3`` stay strings); YAML 1.2's core schema, and
    every user, reads them as numbers."""


Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)


def load_yaml(text: str):
    """YAML text with YAML 1.2 numbers (``Yaml12Loader``)."""
    return yaml.load(text, Loader=Yaml12Loader)


def deep_merge(base: dict, override: dict) -> dict:
    out = copy.deepcopy(base)
    for k, v in (override or {}).items():
        out[k] = deep_merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def typed(value):
    """Command-line overrides with their YAML types: snakemake's ``--config`` parses a nested value with
    YAML's BaseLoader, which leaves every scalar a string (``p1_kmpc='{seed: 4}'`` gives seed '4')."""
    if isinstance(value, dict):
        return {k: typed(v) for k, v in value.items()}
    if isinstance(value, list):
        return [typed(v) for v in value]
    if isinstance(value, str):
        return load_yaml(value) if value.strip() else value
    return value


def _allowed(error: jsonschema.ValidationError) -> str:
    s = error.schema
    if error.validator == "additionalProperties":
        return f"allowed keys: {sorted(s.get('properties', {}))}"
    if error.validator == "enum":
        return f"allowed values: {s['enum']}"
    finite = "number" in (s["type"] if isinstance(s.get("type"), list) else [s.get("type")])
    parts = [
        f"{k} {s[k]}" + (" (finite)" if k == "type" and finite else "")
        for k in ("type", "minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum")
        if k in s
    ]
    return "expected " + ", ".join(parts) if parts else f"schema: {error.validator} {error.validator_value}"


_JSON_TYPES = jsonschema.Draft202012Validator.TYPE_CHECKER


def _is_any_number(checker, instance) -> bool:
    return _JSON_TYPES.is_type(instance, "number")


def _is_finite_number(checker, instance) -> bool:
    return _JSON_TYPES.is_type(instance, "number") and math.isfinite(instance)


def _is_written_integer(checker, instance) -> bool:
    """An integer written as one: JSON Schema counts 1e30 and 4.0 as integers, and a seed of 1e30 is the
    same seed as 1e30 + 1."""
    return isinstance(instance, int) and not isinstance(instance, bool)


#: JSON Schema 2020-12 with ``number`` a finite number, ``any_number`` any (NaN and infinities too) and
#: ``integer`` an integer written as one (not a float of integral value)
FiniteValidator = jsonschema.validators.extend(
    jsonschema.Draft202012Validator,
    type_checker=_JSON_TYPES.redefine_many({"number": _is_finite_number, "any_number": _is_any_number,
                                            "integer": _is_written_integer}),  # fmt: skip
)


def validate(cfg: dict, schema: dict, name: str) -> None:
    """Raise ConfigError listing every violation as ``name.key.path: message (allowed ...)``; a NaN or
    infinite value where the schema says ``number`` is one (``FiniteValidator``)."""
    validator = FiniteValidator(schema)
    errors = sorted(validator.iter_errors(cfg), key=lambda e: list(e.absolute_path))
    if errors:
        lines = []
        for e in errors:
            key = ".".join([name, *map(str, e.absolute_path)])
            lines.append(f"  {key}: {e.message} ({_allowed(e)})")
        raise ConfigError(f"invalid config for {name}:\n" + "\n".join(lines))


def load_paper_config(paper_dir: str | Path, overrides: dict | None = None) -> dict:
    """``paper_dir``/config.yaml merged with ``overrides`` and validated by ``config.schema.yaml``."""
    paper_dir = Path(paper_dir)
    cfg = deep_merge(load_yaml((paper_dir / "config.yaml").read_text()), overrides or {})
    schema = load_yaml((paper_dir / "config.schema.yaml").read_text())
    validate(cfg, schema, paper_dir.name)
    return cfg

"""A bad config stops before any rule runs, naming the key."""

import subprocess
import sys

import pytest

from common.config import ConfigError, load_paper_config, typed


def test_the_shipped_config_is_valid(repo):
    cfg = load_paper_config(repo / "papers" / "p3_dc_motor")
    assert cfg["mpc"]["controllers"]["matlab_default"]["horizon"] >= 1


@pytest.mark.parametrize(
    "override, key",
    [
        (
            {"mpc": {"controllers": {"matlab_default": {"horizon": -3}}}},
            "p3_dc_motor.mpc.controllers.matlab_default.horizon",
        ),
        (
            {"mpc": {"controllers": {"eq4_lifted": {"horizon": "ten"}}}},
            "p3_dc_motor.mpc.controllers.eq4_lifted.horizon",
        ),
        ({"mpc": {"horizn": 10}}, "p3_dc_motor.mpc"),
        ({"mpc": {"paper_controller": "simulink"}}, "p3_dc_motor.mpc.paper_controller"),
        ({"mpc": {"reference_rpm": 400}}, "p3_dc_motor.mpc.reference_rpm"),
        ({"stepinfo": {"yfinal": "peak"}}, "p3_dc_motor.stepinfo.yfinal"),
        ({"seed": 1e30}, "p3_dc_motor.seed"),  # a float: 1e30 and 1e30 + 1 would be the same seed
        ({"seed": 4.0}, "p3_dc_motor.seed"),  # an integer is written as one
        ({"seed": 2**32}, "p3_dc_motor.seed"),  # numpy's seeds are below 2^32
    ],
)
def test_bad_values_name_the_key(repo, override, key):
    with pytest.raises(ConfigError) as err:
        load_paper_config(repo / "papers" / "p3_dc_motor", override)
    assert key in str(err.value)


def dry_run(repo, *config):
    return subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "all", "--config", *config],
        cwd=repo, capture_output=True, text=True,
    )  # fmt: skip


def test_snakemake_refuses_a_bad_config_before_any_job(repo):
    out = dry_run(repo, "p3_dc_motor={mpc: {controllers: {matlab_default: {horizon: -1}}}}")
    assert out.returncode != 0
    text = out.stdout + out.stderr
    key = "p3_dc_motor.mpc.controllers.matlab_default.horizon"
    assert f"{key}: -1 is less than the minimum of 1" in text  # a number, not '-1'
    assert "Job stats" not in text


def test_snakemake_takes_the_readme_seed_override_with_its_type(repo):
    p3 = "p3_dc_motor={mpc: {controllers: {eq4_lifted: {Q: 2.5, horizon: 12}}}}"
    out = dry_run(repo, "p1_kmpc={seed: 4}", p3)
    assert out.returncode == 0, out.stdout + out.stderr


def test_command_line_scalars_get_their_yaml_types():
    from snakemake.cli import parse_config

    raw = parse_config(["p1_kmpc={seed: 4, mpc: {R: 0.5, polish: false}, tags: [a, 2]}"])["p1_kmpc"]
    assert raw["seed"] == "4"  # what snakemake hands over
    assert typed(raw) == {"seed": 4, "mpc": {"R": 0.5, "polish": False}, "tags": ["a", 2]}


def schema_keys(schema: dict, root: dict, path=()):
    """(key path, its schema) of every key of a schema, nested objects included (``$ref`` followed into
    ``$defs``)."""
    if "$ref" in schema:
        schema = root["$defs"][schema["$ref"].rsplit("/", 1)[1]]
    if path:
        yield path, schema
    for key, sub in schema.get("properties", {}).items():
        yield from schema_keys(sub, root, (*path, key))


PAPERS = ("p1_kmpc", "p2_narx_fuzzy", "p3_dc_motor", "p4_bcm_hybrid")


@pytest.mark.parametrize("paper", PAPERS)
@pytest.mark.parametrize("bad", [float("nan"), float("inf"), float("-inf")])
def test_every_number_key_refuses_nan_and_infinities_naming_the_key(repo, paper, bad):
    """NaN passes every minimum and maximum, so ``number`` means a finite number: each scalar number key
    of each paper's schema, set to NaN or an infinity, is refused with its dotted key in the message."""
    from common.config import load_yaml

    schema = load_yaml((repo / "papers" / paper / "config.schema.yaml").read_text())
    keys = [path for path, s in schema_keys(schema, schema) if s.get("type") == "number"]
    assert keys, f"{paper}'s schema has no number keys"
    for path in keys:
        override: dict = {}
        node = override
        for key in path[:-1]:
            node = node.setdefault(key, {})
        node[path[-1]] = bad
        with pytest.raises(ConfigError) as err:
            load_paper_config(repo / "papers" / paper, override)
        assert ".".join((paper, *path)) in str(err.value) and "finite" in str(err.value)


def test_a_key_declared_any_number_takes_nan():
    """``any_number`` is the one way a schema lets a value be NaN (p4's cited Table 2 leaves cells empty)."""
    from common.config import validate

    schema = {"type": "object", "properties": {"cited": {"type": "any_number"}, "gain": {"type": "number"}}}
    validate({"cited": float("nan"), "gain": 1.0}, schema, "demo")
    with pytest.raises(ConfigError, match="demo.gain"):
        validate({"cited": 1.0, "gain": float("nan")}, schema, "demo")


#: integer keys that set no amount of work, so they need no maximum
UNBOUNDED = {("seed",): "a seed picks which draws are made, not how many"}


@pytest.mark.parametrize("paper", PAPERS)
def test_every_amount_of_work_has_a_maximum(repo, paper):
    """A typo such as ``preposition_steps: 1e9`` must stop before it starts a run of days: every integer
    key and every run length has a maximum in its schema (each with its reason in a comment), unless it
    is a seed."""
    from common.config import load_yaml

    schema = load_yaml((repo / "papers" / paper / "config.schema.yaml").read_text())
    unbounded = [
        ".".join(path)
        for path, s in schema_keys(schema, schema)
        if (s.get("type") == "integer" or path[-1].endswith("duration_s"))  # an amount of work
        and path not in UNBOUNDED
        and not ({"maximum", "exclusiveMaximum", "const", "enum"} & set(s))
    ]
    assert not unbounded, f"{paper}: no maximum for {unbounded}"
    with pytest.raises(ConfigError, match="preposition_steps"):
        load_paper_config(repo / "papers" / "p4_bcm_hybrid", {"paths": {"preposition_steps": 10**9}})

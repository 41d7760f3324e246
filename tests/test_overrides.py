"""Command-line overrides (``common.overrides``): dotted keys nest, a text that is not YAML stops with one
line naming the paper and the position, in ``bash run.sh try`` and in ``snakemake --config`` alike."""

import subprocess
import sys
from pathlib import Path

import pytest

from common.config import ConfigError
from common.overrides import mapping_overrides, nested, parsed_overrides

ROOT = Path(__file__).resolve().parents[1]


def test_dotted_keys_nest_and_merge_with_nested_ones():
    assert nested({"plant.resistance_ohm": 20, "mpc": {"controllers.matlab_default.horizon": 12}}) == {
        "plant": {"resistance_ohm": 20}, "mpc": {"controllers": {"matlab_default": {"horizon": 12}}}}
    parsed = mapping_overrides("p3_dc_motor", "plant.resistance_ohm: 1e1")  # YAML 1.2: 1e1 is a number
    assert parsed == {"plant": {"resistance_ohm": 10.0}}


def test_a_yaml_error_is_one_line_with_its_position():
    with pytest.raises(ConfigError, match=r"^p3_dc_motor: the overrides are not YAML: line 1, column 20: "
                                          r"expected ',' or '\}'"):  # fmt: skip
        parsed_overrides("p3_dc_motor", "{mpc: {horizon: 20}")
    with pytest.raises(ConfigError, match="must be a YAML mapping"):
        mapping_overrides("p1_kmpc", "- 1")


def test_snakemake_config_with_a_missing_brace_names_the_paper_and_position():
    done = subprocess.run([sys.executable, "-m", "snakemake", "-n", "p3_all", "--config",
                           "p3_dc_motor={mpc: {horizon: 20}"], cwd=ROOT, capture_output=True, text=True,
                          timeout=300)  # fmt: skip
    out = done.stdout + done.stderr
    assert done.returncode != 0
    assert "p3_dc_motor: the overrides are not YAML: line 1, column 20" in out
    assert out.count('File "') <= 4  # the Snakefile's line and the parser's, not the YAML library's frames

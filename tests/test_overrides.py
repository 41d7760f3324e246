"""Command-line overrides (``common.overrides``): dotted keys nest, a text that is not YAML stops with one
line naming the paper and the position, in ``bash run.sh try`` and in ``snakemake --config`` alike."""

import pickle
import subprocess
import sys
from pathlib import Path

import pytest

from common.config import ConfigError
from common.overrides import ConfigSlice, config_params, mapping_overrides, nested, parsed_overrides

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


def test_a_rules_config_params_name_each_leaf_and_the_slice_unpickles_as_a_plain_dict():
    slice_ = {"seed": 3, "mpc": {"horizon": 10, "weights": [1.0, 0.1]}, "plant": {}}
    params = config_params(slice_)
    assert sorted(v for k, v in params.items() if k != "cfg") == [
        "mpc.horizon=10", "mpc.weights=[1.0, 0.1]", "plant={}", "seed=3"]  # fmt: skip
    assert isinstance(params["cfg"], ConfigSlice) and repr(params["cfg"]) == repr(ConfigSlice({"seed": 4}))
    unpickled = pickle.loads(pickle.dumps(params["cfg"]))
    assert type(unpickled) is dict and unpickled == slice_


def test_a_jobs_own_slice_leaves_the_leaves_it_does_not_read_empty():
    runs = {"a": {"mpc": {"a": {"horizon": 10}}}, "b": {"mpc": {"b": {"horizon": 5}}}}
    params = config_params({"mpc": {"a": {"horizon": 10}, "b": {"horizon": 5}}}, lambda wc: runs[wc["run"]])

    class Wildcards(dict):  # Snakemake's wildcards: items() and access by name
        pass

    texts = {run: sorted(p(Wildcards(run=run)) for k, p in params.items() if k != "cfg") for run in runs}
    assert texts == {"a": ["", "mpc.a.horizon=10"], "b": ["", "mpc.b.horizon=5"]}
    assert params["cfg"](Wildcards(run="b")) == runs["b"]

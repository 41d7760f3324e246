"""A bad config stops before any rule runs, naming the key."""

import subprocess
import sys

import pytest

from common.config import ConfigError, load_paper_config


def test_the_shipped_config_is_valid(repo):
    cfg = load_paper_config(repo / "papers" / "p3_dc_motor")
    assert cfg["mpc"]["horizon"] >= 1


@pytest.mark.parametrize(
    "override, key",
    [
        ({"mpc": {"horizon": -3}}, "p3_dc_motor.mpc.horizon"),
        ({"mpc": {"horizon": "ten"}}, "p3_dc_motor.mpc.horizon"),
        ({"mpc": {"horizn": 10}}, "p3_dc_motor.mpc"),
        ({"mpc": {"reference_rpm": 400}}, "p3_dc_motor.mpc.reference_rpm"),
        ({"stepinfo": {"yfinal": "peak"}}, "p3_dc_motor.stepinfo.yfinal"),
    ],
)
def test_bad_values_name_the_key(repo, override, key):
    with pytest.raises(ConfigError) as err:
        load_paper_config(repo / "papers" / "p3_dc_motor", override)
    assert key in str(err.value)


def test_snakemake_refuses_a_bad_config_before_any_job(repo):
    out = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "all", "--config", "p3_dc_motor={mpc: {horizon: -1}}"],
        cwd=repo, capture_output=True, text=True,
    )  # fmt: skip
    assert out.returncode != 0
    assert "p3_dc_motor.mpc.horizon" in out.stdout + out.stderr
    assert "Job stats" not in out.stdout + out.stderr

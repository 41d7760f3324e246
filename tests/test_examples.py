"""The examples (``examples/``): each runs as the README says, from the repository root, within its own
checks (each ends in an assertion on what it measured), and stays under 30 lines."""

import subprocess
import sys
from pathlib import Path

import pytest

from common.recording import read_scalars

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ("koopman_mpc", "relay_autotune", "recording")


def run_example(name: str, *args: str) -> str:
    done = subprocess.run([sys.executable, "-m", f"examples.{name}", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=600)  # fmt: skip
    assert done.returncode == 0, done.stderr
    return done.stdout


@pytest.mark.parametrize("name", [*EXAMPLES, "tank"])
def test_each_example_is_at_most_thirty_lines(name):
    assert len((ROOT / "examples" / f"{name}.py").read_text().splitlines()) <= 30


def test_the_koopman_mpc_tracks_the_tank_and_osqp_prints_nothing():
    out = run_example("koopman_mpc")
    assert out.startswith("model: 3 lifted states; settled level RMSE") and "Polishing" not in out


def test_the_relay_finds_a_cycle_and_its_pi_holds_the_level():
    out = run_example("relay_autotune")
    assert "(detected: True)" in out and "level after 600 s" in out


def test_the_recording_is_closed_and_reads_back(tmp_path):
    path = tmp_path / "tank.rrd"
    run_example("recording", str(path))
    scalars = read_scalars(path)
    names = ("level_m", "level_reference_m", "pump_V", "true_level_m")
    assert sorted(scalars) == [f"/tank/{n}" for n in names]
    assert len(scalars["/tank/level_m"]) == 301

"""``bash run.sh try`` (scripts/try_change.py): a bad override stops with one line naming the paper and the
position or key; a good one runs the seed row into results/try/<name>/ only, and lists what differs from
the default (and nothing where nothing does)."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "scripts" / "try_change.py"


def run_try(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(SCRIPT), *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=600)  # fmt: skip


@pytest.mark.parametrize(("overrides", "message"), [
    ("{plant: {resistance_ohm: 20}", "p3_dc_motor: the overrides are not YAML: line 1, column 29"),
    ("plant.resistance: 20", "p3_dc_motor: no such config key: plant.resistance"),
    ("plant.resistance_ohm: -3", "p3_dc_motor.plant.resistance_ohm: -3 is less than or equal to the minimum"),
    ("[1, 2]", "the overrides must be a YAML mapping"),
])  # fmt: skip
def test_a_bad_override_is_one_line_naming_the_paper(overrides, message):
    done = run_try("p3", overrides, "test_bad")
    assert done.returncode == 2 and message in done.stderr and len(done.stderr.strip().splitlines()) == 1


def test_a_change_lists_what_differs_and_leaves_the_committed_results_alone():
    committed = (ROOT / "results/p3_dc_motor/comparison.md").read_text()
    done = run_try("p3_dc_motor", "plant.resistance_ohm: 20", "test_resistance")
    assert done.returncode == 0, done.stderr
    table = (ROOT / "results/try/test_resistance/differences.md").read_text()
    assert "| check row | table2.koopman_1.rmse | 3.88 |" in table and "| claim |" in table
    assert (ROOT / "results/p3_dc_motor/comparison.md").read_text() == committed
    same = run_try("p3", "seed: 3", "test_same")  # the config seed is 3: the default itself
    assert same.returncode == 0 and "no check row or claim differs from the default" in same.stdout

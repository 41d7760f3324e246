"""A rule imports what it runs: the heavy libraries come in where a function needs them, so a job's start-up
is its own work (benchmarks/whole_run.py measures it per rule script)."""

from __future__ import annotations

import ast
import functools
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = sorted(ROOT.glob("papers/*/scripts/*.py")) + sorted((ROOT / "scripts").glob("*.py"))

#: what each script's top-level imports load, per script, in one fresh interpreter (modules accumulate, so
#: a library is charged to the first script that brings it in: the scripts that record come last)
PROBE = """
import importlib, json, sys
out = {}
for script, modules in json.loads(sys.argv[1]).items():
    before = set(sys.modules)
    for m in modules:
        importlib.import_module(m)
    out[script] = sorted({n.split(".")[0] for n in set(sys.modules) - before})
print(json.dumps(out))
"""


def top_level_modules(script: Path) -> list[str]:
    """The modules a script imports at its top (not inside its functions)."""
    names = []
    for node in ast.parse(script.read_text()).body:
        if isinstance(node, ast.Import):
            names += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.append(node.module)
    return names


def records(script: Path) -> bool:
    return "open_recording(" in script.read_text()


@functools.cache
def loaded_by_scripts() -> dict[str, list[str]]:
    ordered = sorted(SCRIPTS, key=records)  # a script that loads rerun without recording is charged with it
    wanted = {str(s.relative_to(ROOT)): top_level_modules(s) for s in ordered}
    out = subprocess.run([sys.executable, "-c", PROBE, json.dumps(wanted)], cwd=ROOT, check=True,
                         capture_output=True, text=True).stdout  # fmt: skip
    return json.loads(out)


def test_no_rule_script_imports_torch_or_cvxpy_before_it_needs_them():
    """torch (2.5 s) comes in with ``common.lm.train_lm``, inside the functions that train; cvxpy is the
    tests' cross-check only. Neither is loaded by importing any rule script."""
    loaded = loaded_by_scripts()
    assert len(loaded) == len(SCRIPTS)
    offenders = {s: sorted({"torch", "cvxpy"} & set(mods)) for s, mods in loaded.items()}
    assert not {s: m for s, m in offenders.items() if m}


def test_only_the_scripts_that_write_a_recording_load_rerun():
    """rerun (about 0.5 s) is loaded by the scripts that open a recording, and by no other."""
    loaded = loaded_by_scripts()
    recording = {str(s.relative_to(ROOT)) for s in SCRIPTS if records(s)}
    loads_rerun = {s for s, mods in loaded.items() if "rerun" in mods}
    assert loads_rerun and loads_rerun <= recording, loads_rerun - recording


def test_a_recording_converts_its_arrays_without_importing_pandas(tmp_path):
    """pyarrow looks for pandas (about 0.4 s to import) at its first conversion; ``open_recording`` has it
    look with pandas refused, so a recording job never imports pandas, and pandas stays importable."""
    probe = f"""
import sys
import numpy as np
import rerun as rr
from common.recording import log_series, open_recording
rec = open_recording({str(tmp_path / "probe.rrd")!r}, "probe")
log_series(rec, "/probe/signal", np.arange(5.0), np.linspace(0.0, 1.0, 5), "signal [1]", (31, 119, 180))
rec.flush()
assert "pandas" not in sys.modules, "pandas imported by a recording"
import pandas
print(pandas.__name__)
"""
    out = subprocess.run([sys.executable, "-c", probe], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "pandas"

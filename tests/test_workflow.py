"""The workflow reruns exactly what a change touches: a config key reruns the rules that read it, a
library module the rules that import it, and nothing else (run `snakemake all` first: the dry runs
start from a complete, up-to-date workflow)."""

import modulefinder
import os
import re
import subprocess
import sys
from contextlib import contextmanager

import pytest

from common.rule_inputs import code_inputs
from papers.cross import registry as cross
from papers.p1_kmpc import registry as p1
from papers.robustness_registry import SWEPT, module_path

PAPERS = ("p1_kmpc", "p2_narx_fuzzy", "p3_dc_motor", "p4_bcm_hybrid")


def rule_scripts(repo) -> dict[str, str]:
    """Every rule's script, read from the workflow files' text (rule name -> path from the repo root)."""
    scripts = {}
    for smk in [repo / "Snakefile", *sorted(repo.glob("papers/*/workflow.smk"))]:
        text = smk.read_text()
        for name, body in re.findall(r"^rule (\w+):\n((?:[ \t]+.*\n|\n)*)", text, re.M):
            m = re.search(r'script:\s*\n\s+"([^"]+)"', body)
            if m:
                scripts[name] = os.path.normpath(os.path.relpath(smk.parent / m.group(1), repo))
    return scripts


def variants_of(repo, paper: str) -> list[str]:
    """The robustness sweep's variant names of a paper (two per declared assumption)."""
    import yaml

    from common.robustness import variants

    return list(
        variants(yaml.safe_load((repo / "papers" / paper / "published.yaml").read_text())["assumptions"])
    )


def readings_of(repo, paper: str, over_seeds: bool = False) -> list[str]:
    """A paper's declared readings (published.yaml, ``readings:``); ``over_seeds``: those run at every
    seed of its sweep."""
    import yaml

    readings = yaml.safe_load((repo / "papers" / paper / "published.yaml").read_text())["readings"]
    return [r["id"] for r in readings if r.get("over_seeds", False) or not over_seeds]


def row_jobs(repo, paper: str, sensitivity: bool = True, consistency: bool = True) -> set[str]:
    """The names of the jobs computing a paper's sweep rows: every row (seed rows, the readings over seeds
    at every seed, variants, readings, consistency samples) in chunks of its ``rows_per_job``, then the
    Saltelli design's points in chunks of their own; where ``sensitivity`` is False without the latter,
    where ``consistency`` is False also without the chunks that hold consistency samples alone."""
    from papers.robustness_registry import consistency_samples, sensitivity_samples, sweep_seeds

    seeds, over = sweep_seeds(paper), readings_of(repo, paper, over_seeds=True)
    rows = len(seeds) * (1 + len(over)) + len(variants_of(repo, paper)) + len(readings_of(repo, paper))
    rows += len(consistency_samples(paper)) if consistency else 0
    per_job = SWEPT[paper]["rows_per_job"]
    chunks = -(-rows // per_job) + (-(-len(sensitivity_samples(paper)) // per_job) if sensitivity else 0)
    return {f"{paper}_rows_{k}" for k in range(chunks)}


def dry_run(repo, *args) -> list[dict]:
    """The jobs `snakemake -n all` would run: rule, wildcards and reason of each."""
    out = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "all", *args], cwd=repo, capture_output=True, text=True
    )
    assert out.returncode == 0, out.stdout + out.stderr
    jobs = []
    for block in re.split(r"\n(?=(?:local)?rule \w+:)", out.stdout):
        m = re.match(r"(?:local)?rule (\w+):", block)
        if not m:
            continue
        wc = re.search(r"^\s+wildcards: (.*)$", block, re.M)
        reason = re.search(r"^\s+reason: (.*)$", block, re.M)
        jobs.append({"rule": m.group(1), "wildcards": wc.group(1) if wc else "",
                     "reason": reason.group(1) if reason else ""})  # fmt: skip
    return jobs


@contextmanager
def edited(path):
    """``path`` edited (a comment appended) for the duration, then restored byte for byte with its mtime.
    Snakemake compares a newer input's checksum with the one it recorded, so touching is not enough."""
    text, st = path.read_bytes(), os.stat(path)
    path.write_bytes(text + b"\n# an edit\n")
    try:
        yield
    finally:
        path.write_bytes(text)
        os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))


def test_every_rule_script_is_found(repo):
    scripts = rule_scripts(repo)
    assert {"p1_run", "p2_control", "p3_mpc", "p4_path", "report"} <= set(scripts)
    assert all((repo / s).is_file() for s in scripts.values())


def test_code_inputs_are_the_project_modules_modulefinder_finds(repo):
    """An independent oracle: the standard library's modulefinder, restricted to the repository."""
    for script in set(rule_scripts(repo).values()):
        finder = modulefinder.ModuleFinder(path=[str(repo)])
        finder.run_script(str(repo / script))
        found = {m for m in finder.modules if m.split(".")[0] in ("common", "papers")}
        files = {m.replace(".", "/") + ".py" for m in found}
        expected = {f for f in files if (repo / f).exists()}
        ours = set(code_inputs(script, root=repo))
        assert expected <= ours, (script, expected - ours)
        assert {p for p in ours - expected if not p.endswith("__init__.py")} == {script}


def test_the_workflow_is_up_to_date(repo):
    assert dry_run(repo) == [], "run `snakemake all` before the tests"


def test_changing_p1s_horizon_reruns_exactly_what_reads_the_mpc(repo):
    only_all = dry_run(repo, "--config", "p1_kmpc={mpc: {horizon: 21}}")  # `all` builds no sweep
    main_rules = {"p1_run", "p1_analysis", "p1_ablation", "p1_tables", "p1_figures", "p1_compare", "report"}
    # the method-by-plant study reads p1's mpc section in every cell with p1's plant (its input range) or
    # one of p1's methods, and in no other (its seed sweep and variants, `cross_sweep`, are not in `all`)
    cross_rules = {"cross_cell", "cross_tables", "cross_figures"}
    assert {j["rule"] for j in only_all} == main_rules | cross_rules | {"all"}
    cross_cells = {j["wildcards"] for j in only_all if j["rule"] == "cross_cell"}
    reading_p1 = [c.split("@") for c in cross.CELLS if c.startswith("p1_") or c.endswith("@p1_slack_wire")]
    assert cross_cells == {f"method={m}, plant={p}" for m, p in reading_p1}
    jobs = dry_run(repo, "p1_kmpc_sweep", "--config", "p1_kmpc={mpc: {horizon: 21}}")
    direct = {(j["rule"], j["wildcards"]) for j in jobs if "params" in j["reason"].lower()}
    mpc_runs = {f"experiment={name}" for name, run in p1.RUNS.items() if "mpc" in run.sections}
    chunks = {(r, "") for r in row_jobs(repo, "p1_kmpc")}
    # the chunks of consistency samples alone and the Saltelli design's are not rebuilt by the test (their
    # tables are checked by the hash): they rerun for their params where they exist, and are built where
    # they do not (a clean clone, which has only the chunk of the first consistency sample)
    saltelli = chunks - {(r, "") for r in row_jobs(repo, "p1_kmpc", sensitivity=False, consistency=False)}
    # rules whose inputs did not change rerun for their params (every chunk of the sweep's rows: each reads
    # the mpc section); p1_ablation also reads the MPC, but Snakemake names only its first reason
    direct_cross = {(r, w) for r, w in direct if r.startswith("cross_")}
    assert {w for r, w in direct_cross if r == "cross_cell"} == cross_cells
    assert (direct - direct_cross) - saltelli == ({("p1_run", w) for w in mpc_runs} | {("p1_analysis", "")}
                                                  | (chunks - saltelli))  # fmt: skip
    assert saltelli <= {(j["rule"], j["wildcards"]) for j in jobs}
    assert {j["rule"] for j in jobs} == {"p1_run", "p1_analysis", "p1_ablation", "p1_tables", "p1_seeds",
                                         "p1_figures", "p1_compare", "p1_kmpc_robustness", "p1_kmpc_readings",
                                         "p1_kmpc_sweep", "p1_kmpc_consistency", "p1_kmpc_sensitivity",
                                         "report", "all"} \
        | {r for r, _ in chunks} | cross_rules  # fmt: skip
    assert "experiment=cosine_method1" not in {j["wildcards"] for j in jobs}


def test_editing_a_library_module_reruns_exactly_the_rules_that_import_it(repo):
    scripts = rule_scripts(repo)
    importers = {rule for rule, s in scripts.items() if "common/koopman.py" in code_inputs(s, root=repo)}
    assert {p for p in SWEPT if "common/koopman.py" in code_inputs(module_path(p), root=repo)} == {"p1_kmpc",
                                                                                                  "p3_dc_motor"}
    assert {"p1_identify", "p3_identify"} <= importers
    assert not any(r.startswith(("p2_", "p4_")) for r in importers)
    with edited(repo / "common" / "koopman.py"):
        jobs = dry_run(repo, "p1_kmpc_sweep", "p3_dc_motor_sweep", "cross_sweep")
    rules = {j["rule"] for j in jobs}
    importers |= row_jobs(repo, "p1_kmpc") | row_jobs(repo, "p3_dc_motor")  # every chunk of the sweeps' rows
    assert importers <= rules
    assert {j["wildcards"] for j in jobs if j["rule"] == "p1_run"} == {f"experiment={e}" for e in p1.RUNS}
    for j in jobs:  # Snakemake names one reason: the edit where nothing upstream reruns, else upstream
        if j["rule"] not in importers and not j["rule"].endswith(("all", "_sweep")):
            assert j["reason"].startswith("Input files updated by another job"), j
        if j["reason"].startswith("Updated input files"):
            assert "common/koopman.py" in j["reason"] and j["rule"] in importers, j
    assert not any(r.startswith(("p2_", "p4_")) for r in rules)


@pytest.mark.parametrize(
    "override",
    [
        "p2_narx_fuzzy={control: {near_target_mm: [1.0e6, 0, 0]}}",  # YAML 1.1 needs 1.0e+6
        "p1_kmpc={mpc: {solver_eps: 1e-9}}",  # YAML 1.2: no dot, no sign in the exponent
    ],
)
def test_yaml_1_2_numbers_are_numbers_on_the_command_line(repo, override):
    out = subprocess.run([sys.executable, "-m", "snakemake", "-n", "all", "--config", override], cwd=repo,
                         capture_output=True, text=True)  # fmt: skip
    assert "is not of type 'number'" not in out.stdout + out.stderr
    if "solver_eps" in override:
        assert out.returncode == 0, out.stdout + out.stderr


def test_changing_one_reading_of_p3s_mpc_block_reruns_only_its_runs(repo):
    """Each MPC run gets its own reading of the block (its params): the MATLAB-default block's horizon
    reruns its four runs and not the other readings' (eq. (4) as written); each run's reason names the key
    with its value before and now (``common.overrides.config_params``), not the config."""
    from papers.p3_dc_motor import registry as p3

    horizon = "p3_dc_motor={mpc: {controllers: {matlab_default: {horizon: 20}}}}"
    jobs = dry_run(repo, "p3_all", "--config", horizon)
    mpc_jobs = [j for j in jobs if j["rule"] == "p3_mpc"]
    runs = sorted(j["wildcards"] for j in mpc_jobs)
    assert len(runs) == len(p3.PREDICTORS) and all("controller=matlab_default" in w for w in runs), runs
    for j in mpc_jobs:
        assert j["reason"].startswith("Params have changed"), j
        assert "before: 'mpc.controllers.matlab_default.horizon=10'" in j["reason"], j
        assert "now: 'mpc.controllers.matlab_default.horizon=20'" in j["reason"], j
        assert len(j["reason"]) < 300, j

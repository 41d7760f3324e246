"""The papers the robustness sweep covers (docs/ARCHITECTURE.md, "Robustness"), named once: the Snakefile
builds their seed, variant and robustness rules from this, the tests and the staleness check read it. Per
paper: the module holding its ``seed_row(cfg, seed)``, the config sections that row reads, the headline
numbers of its tornado chart, whether the test command regenerates its sweep (``rebuilt_by_test``), and how
many rows one job computes (``rows_per_job``: about a minute of one core, so that the libraries a row
imports are loaded once per chunk, not once per row).

Every sweep is built by its own target (``pN_sweep``; ``robustness`` builds all four), not by ``snakemake
all``, and committed with the hash of its inputs (``sweep_hash``), which ``scripts/sweep_hash.py check``
compares with today's. The test command regenerates the sweeps whose rows take seconds (``rebuilt_by_test``)
and diffs them against the committed ones; the others are checked by their hash alone."""

from __future__ import annotations

import copy
import functools
from collections.abc import Callable
from importlib import import_module
from pathlib import Path

SWEPT = {
    "p1_kmpc": {
        "module": "papers.p1_kmpc.sweep",
        "sections": ("plant", "method1", "identification", "nn", "mpc", "verification", "cosine", "targets",
                     "validation_tight"),
        "headline": ["table2.slack_kmpc.mean", "table2.slack_nn.mean", "fig11.kmpc.max_angle_error"],
        "rebuilt_by_test": True,
        "rows_per_job": 24,  # rows of about 2 s
    },
    "p2_narx_fuzzy": {
        "module": "papers.p2_narx_fuzzy.experiments",
        "sections": ("plant", "excitation", "narx", "control"),
        "headline": ["narx.error_scale_x", "narx.error_scale_y", "narx.error_scale_z"],
        "rebuilt_by_test": False,
        "rows_per_job": 6,  # rows of about 8 s
    },
    "p3_dc_motor": {
        "module": "papers.p3_dc_motor.experiments",
        "sections": ("plant", "collect", "predictors", "validation", "mpc", "stepinfo"),
        "headline": ["open_loop.koopman_1.rmse", "table2.koopman_1.rmse", "table2.koopman_1.overshoot"],
        "rebuilt_by_test": True,
        "rows_per_job": 60,  # rows of about 0.5 s
    },
    "p4_bcm_hybrid": {  # a seed row trains 101 networks and runs ten paths: about 90 s of one core
        "module": "papers.p4_bcm_hybrid.sweep",
        "sections": ("plant", "data", "networks", "controller", "paths", "table2_cited"),
        "headline": ["table2.ik", "circle.0.33.e_mean", "lissajous.0.33.mean"],
        "rebuilt_by_test": False,
        "rows_per_job": 1,
    },
}  # fmt: skip

#: the shared scripts every paper's sweep runs through (pN_rows_<k>, pN_seeds, pN_robustness, pN_readings)
SWEEP_SCRIPTS = ("scripts/rows.py", "scripts/seeds.py", "scripts/robustness.py", "scripts/readings.py")
#: and, for a paper whose published.yaml declares a ``consistency:`` block, its consistency analysis, and
#: where that block sets ``sobol_base_samples``, its Sobol' indices
CONSISTENCY_SCRIPT = "scripts/consistency.py"
SENSITIVITY_SCRIPT = "scripts/sensitivity.py"
#: and where it declares a ``search:``, the sequential search for band plants
SEARCH_SCRIPT = "scripts/consistency_search.py"

#: the one command that regenerates the committed sweeps and the report that shows them
REFRESH_COMMAND = "bash run.sh robustness"


#: the seed sweep's tables in a paper's results/<paper>/tables/ (built with its sweep, not by pN_all)
SEED_TABLES = ("seed_sweep", "seed_summary")


def main_tables(tables) -> list[str]:
    """The names of a paper's result tables its main rules write (``pN_all``), its seed tables left out."""
    return [t for t in tables if t not in SEED_TABLES]


def module_path(paper: str) -> str:
    """The file of a swept paper's seed-row module, from the repository root."""
    return SWEPT[paper]["module"].replace(".", "/") + ".py"


def sweep_seeds(paper: str) -> tuple[int, ...]:
    """The seeds of a paper's seed sweep (its registry's ``SWEEP_SEEDS``)."""
    return tuple(import_module(f"papers.{paper}.registry").SWEEP_SEEDS)


def robustness_outputs(paper: str) -> list[str]:
    """The files rule pN_robustness writes: robustness.csv/.md, robustness_claims.csv/.md, the tornado
    chart's PNG and PDF, in that order."""
    r = f"results/{paper}"
    return ([f"{r}/robustness{t}.{e}" for t in ("", "_claims") for e in ("csv", "md")]
            + [f"{r}/figures/robustness_tornado.{e}" for e in ("png", "pdf")])  # fmt: skip


def readings_outputs(paper: str) -> list[str]:
    """The files rule pN_readings writes: the readings matrix readings.csv/.md, the sweep's long table
    sweep_cells.csv (every number and claim of every seed, variant and reading row) and the claims under
    the readings run over the seeds, readings_over_seeds.csv/.md, in that order."""
    r = f"results/{paper}"
    return ([f"{r}/readings.{e}" for e in ("csv", "md")] + [f"{r}/sweep_cells.csv"]
            + [f"{r}/readings_over_seeds.{e}" for e in ("csv", "md")])  # fmt: skip


def _published_file(paper: str) -> tuple[Path, int, int]:
    """The paper's published.yaml (relative to the working directory), its modification time and size: the
    key under which it and the designs drawn from it are kept for the process."""
    path = Path("papers", paper, "published.yaml").resolve()
    stat = path.stat()
    return path, stat.st_mtime_ns, stat.st_size


@functools.cache
def _parsed_published(path: Path, mtime_ns: int, size: int) -> dict:
    """``yaml.safe_load`` of ``path`` as it was at that modification time and size: a Snakefile's parse asks
    for the papers' published.yaml some seventy times, and pure-Python YAML took about 5 s of each
    snakemake call's 7 s reading it every time. Read-only: the public functions hand out copies."""
    import yaml

    with open(path) as f:
        return yaml.safe_load(f)


def consistency_spec(paper: str) -> dict | None:
    """The ``consistency:`` block of the paper's published.yaml, None where it declares none (a copy: the
    file is parsed once per version, ``_parsed_published``)."""
    return copy.deepcopy(_parsed_published(*_published_file(paper)).get("consistency"))


def consistency_samples(paper: str) -> list[dict]:
    """The paper's consistency samples (``common.consistency.design`` of its assumptions and block), none
    where it declares no block."""
    return copy.deepcopy(_consistency_design(*_published_file(paper)))


@functools.cache
def _consistency_design(path: Path, mtime_ns: int, size: int) -> list[dict]:
    """``consistency_samples`` of the published.yaml at ``path`` in that version, drawn once a process."""
    from common.consistency import design

    published = _parsed_published(path, mtime_ns, size)
    spec = published.get("consistency")
    if spec is None:
        return []
    return design(published["assumptions"], spec["samples"], spec["design_seed"])


def consistency_row_files(paper: str) -> list[str]:
    """The JSON file of each consistency sample's seed row (not committed), one per declared sample."""
    spec = consistency_spec(paper)
    return [f"results/consistency/{paper}/sample_{i}.json" for i in range(spec["samples"] if spec else 0)]


def consistency_outputs(paper: str) -> list[str]:
    """The files rule pN_consistency writes (committed): consistency.csv/.md and its figure's PNG and PDF;
    none where the paper declares no block."""
    if consistency_spec(paper) is None:
        return []
    r = f"results/{paper}"
    tables = [f"{r}/consistency.{e}" for e in ("csv", "md")]
    return tables + [f"{r}/figures/consistency.{e}" for e in ("png", "pdf")]


def sensitivity_samples(paper: str) -> list[dict]:
    """The points of the paper's Saltelli design (``common.sensitivity.design``: its assumptions and the
    seed, ``sobol_base_samples`` base points, the consistency block's design seed), none where its
    consistency block sets no ``sobol_base_samples``."""
    return copy.deepcopy(_sensitivity_design(*_published_file(paper)))


@functools.cache
def _sensitivity_design(path: Path, mtime_ns: int, size: int) -> list[dict]:
    """``sensitivity_samples`` of the published.yaml at ``path`` in that version, drawn once a process."""
    from common.sensitivity import design

    published = _parsed_published(path, mtime_ns, size)
    spec = published.get("consistency") or {}
    if "sobol_base_samples" not in spec:
        return []
    return design(published["assumptions"], spec["sobol_base_samples"], spec["design_seed"])


def sensitivity_row_files(paper: str) -> list[str]:
    """The JSON file of each Saltelli point's seed row (not committed), in the design's order."""
    return [f"results/sensitivity/{paper}/{p['matrix']}_{p['index']}.json"
            for p in sensitivity_samples(paper)]  # fmt: skip


def sensitivity_outputs(paper: str) -> list[str]:
    """The files rule pN_sensitivity writes (committed): sensitivity.csv/.md and its figure's PNG and PDF;
    none where the paper declares no Saltelli design."""
    if "sobol_base_samples" not in (consistency_spec(paper) or {}):
        return []
    r = f"results/{paper}"
    tables = [f"{r}/sensitivity.{e}" for e in ("csv", "md")]
    return tables + [f"{r}/figures/sensitivity.{e}" for e in ("png", "pdf")]


def search_outputs(paper: str) -> list[str]:
    """The files rule pN_consistency_search writes (committed): consistency_search.csv/.md; none where the
    consistency block declares no ``search:``."""
    if "search" not in (consistency_spec(paper) or {}):
        return []
    return [f"results/{paper}/consistency_search.{e}" for e in ("csv", "md")]


def sweep_rows(paper: str, variants: dict, readings: dict, seed_readings, seed: int) -> list[dict]:
    """Every row of a paper's sweep, in the order its jobs compute them: the seed row at each sweep seed,
    each variant (``common.robustness.variants``) and each reading (``common.readings.reading_variants``)
    at the config ``seed``, each reading of ``seed_readings`` at each sweep seed, then each consistency
    sample (``consistency_samples``) at its own seed. Per row: the JSON file
    the sweep's tables read (``output``), a label for the log, its seed, its overlay of dotted config keys
    (``changes``) and the fields its JSON carries beside the seed row's (``extra``: an overlay row's name as
    ``variant`` and its declaration)."""
    seeds = sweep_seeds(paper)

    def overlay(output, kind, name, decl, at):
        return {"output": output, "label": f"{kind} {name}", "seed": at, "changes": decl["changes"],
                "extra": {"variant": name, **decl}}  # fmt: skip

    rows = [{"output": f"results/{paper}/runs/seeds/seed_{s}.json", "label": f"seed {s}", "seed": s,
             "changes": {}, "extra": {}} for s in seeds]  # fmt: skip
    rows += [overlay(f"results/variants/{paper}/{n}.json", "variant", n, v, seed)
             for n, v in variants.items()]  # fmt: skip
    rows += [overlay(f"results/readings/{paper}/{n}.json", "reading", n, r, seed)
             for n, r in readings.items()]  # fmt: skip
    rows += [overlay(f"results/readings/{paper}/seeds/{n}/seed_{s}.json", "reading", n, readings[n], s)
             for n in seed_readings for s in seeds]  # fmt: skip
    rows += [{"output": out, "label": f"consistency sample {i}", "seed": s["seed"], "changes": s["changes"],
              "extra": {"sample": i}}
             for i, (s, out) in enumerate(zip(consistency_samples(paper), consistency_row_files(paper),
                                              strict=True))]  # fmt: skip
    return rows


def sensitivity_rows(paper: str) -> list[dict]:
    """The seed row of each point of the paper's Saltelli design (``sensitivity_samples``), in the fields
    ``sweep_rows`` gives."""
    return [{"output": out, "label": f"sensitivity {p['matrix']} {p['index']}", "seed": p["seed"],
             "changes": p["changes"], "extra": {"matrix": p["matrix"], "index": p["index"]}}
            for p, out in zip(sensitivity_samples(paper), sensitivity_row_files(paper),
                              strict=True)]  # fmt: skip


def row_chunks(paper: str, variants: dict, readings: dict, seed_readings, seed: int) -> list[list[dict]]:
    """``sweep_rows`` in consecutive chunks of the paper's ``rows_per_job``, then ``sensitivity_rows`` in
    chunks of their own (so that the sweep the test command rebuilds, ``rebuilt_outputs``, runs none of
    them): one job each."""
    k = SWEPT[paper]["rows_per_job"]

    def chunks(rows):
        return [rows[i : i + k] for i in range(0, len(rows), k)]

    main = chunks(sweep_rows(paper, variants, readings, seed_readings, seed))
    return main + chunks(sensitivity_rows(paper))


def sweep_outputs(paper: str) -> list[str]:
    """Every file a paper's sweep writes under results/ (committed): its seed, robustness and readings
    tables, its consistency analysis, Sobol' indices and sequential search where it declares them."""
    return (rebuilt_outputs(paper) + consistency_outputs(paper) + sensitivity_outputs(paper)
            + search_outputs(paper))


def rebuilt_outputs(paper: str) -> list[str]:
    """The files of a paper's sweep that the test command regenerates where the paper is ``rebuilt_by_test``:
    its seed, robustness and readings tables, the rows at the config's plant and its one-at-a-time and
    reading variants. The consistency analysis (``consistency_outputs``: hundreds of joint draws), the
    Sobol' indices (``sensitivity_outputs``: n (k + 2) rows) and the sequential search
    (``search_outputs``: generations of rows in one job) are checked by their hash alone: their rows are
    the same seed row at other plants, and one consistency chunk's row is checked against a direct call of
    the seed row in CI's cluster run (``scripts/slurm_test.py``)."""
    seed_tables = [f"results/{paper}/tables/{t}.{e}" for t in SEED_TABLES for e in ("csv", "md")]
    return seed_tables + robustness_outputs(paper) + readings_outputs(paper)


def sweep_hash(paper: str, cfg: dict) -> str:
    """The hash of everything a paper's sweep is computed from: the code its rules run (scripts and the
    project modules they import), its published.yaml (numbers, claims, assumptions), the locked library
    versions, the config sections its seed row reads, its config seed and its sweep seeds."""
    from common.robustness import inputs_hash
    from common.rule_inputs import code_inputs
    from common.workflow import sections

    scripts = SWEEP_SCRIPTS + ((CONSISTENCY_SCRIPT,) if consistency_spec(paper) is not None else ())
    scripts += (SENSITIVITY_SCRIPT,) if sensitivity_outputs(paper) else ()
    scripts += (SEARCH_SCRIPT,) if search_outputs(paper) else ()
    files = code_inputs(*scripts, module_path(paper))
    files += [f"papers/{paper}/published.yaml", "requirements.lock"]
    settings = {"sections": sections(cfg, *SWEPT[paper]["sections"]), "seed": cfg["seed"],
                "sweep_seeds": list(sweep_seeds(paper))}  # fmt: skip
    return inputs_hash(files, settings)


def sweep_hash_function(cfgs: dict[str, dict]) -> Callable[[str], str]:
    """``sweep_hash`` of each paper under its config in ``cfgs``, computed the first time it is asked for
    (the workflow asks only where a job that needs it is scheduled)."""
    return functools.cache(lambda paper: sweep_hash(paper, cfgs[paper]))

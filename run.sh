#!/usr/bin/env bash
# One entry point, on a fresh machine with Python 3.11 and nothing else:
#   bash run.sh reproduce   set up .venv from requirements.lock, then regenerate every figure, table,
#                           comparison, recording and results/REPORT.md (`snakemake all`; the seed,
#                           robustness and readings sweeps are read from their committed tables)
#   bash run.sh test        set up, check that every committed sweep is computed from today's code and
#                           config (its inputs' hash), regenerate everything else from a clean results/,
#                           rebuild p1's and p3's sweeps, check that the committed tables and
#                           comparisons are what the code produces, run pytest (unit tests, tests on
#                           the workflow's outputs, notebooks) and snakemake --lint; with CI=true also
#                           slurm-test and viewer-test
#   bash run.sh robustness  set up, run every paper's seed, robustness and readings sweep (p4's: about
#                           an hour on 2 cores; extra arguments go to snakemake, e.g. --profile
#                           profiles/slurm), then rebuild REPORT.md from them
#   bash run.sh sweep P     the same for one paper P (e.g. p2_narx_fuzzy: about 20 minutes on 2 cores)
#   bash run.sh try P 'YAML' [name]  paper P's seed row under config overrides (e.g. 'plant.resistance:
#                           20'), into results/try/<name>/: prints every check row and claim that differs
#                           from the default; the committed results are not touched
#   bash run.sh setup       only the environment
#   bash run.sh viewer-test open one recording per paper in the Rerun viewer on a virtual display, check
#                           its views are drawn, write docs/screenshots/ (needs xvfb, lavapipe, imagemagick)
#   bash run.sh slurm-test  start a one-node SLURM cluster here (needs slurm-wlm, munge), run p3's seed
#                           sweep and one consistency chunk through profiles/slurm in a clean clone,
#                           compare its tables and the chunk's first row, stop it all
# Extra arguments after `reproduce` go to snakemake (e.g. `bash run.sh reproduce p3_all --config ...`).
# slurm-test needs Debian's slurm-wlm and munge, viewer-test xvfb, mesa-vulkan-drivers and imagemagick;
# .ci/run installs them.
set -euo pipefail
cd "$(dirname "$0")"
PYTHON=${PYTHON:-python3.11}
VENV=.venv
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1 MPLBACKEND=Agg

setup() {
    [ -x "$VENV/bin/python" ] || "$PYTHON" -m venv "$VENV"
    "$VENV/bin/python" -m pip install --quiet --upgrade pip
    "$VENV/bin/python" -m pip install --quiet -r requirements.lock
    "$VENV/bin/python" -m pip install --quiet --no-deps -e .
}

clean_results() {
    # everything the workflow writes; committed files come back from the run and are then diffed. The
    # committed sweeps `all` does not build (scripts/sweep_hash.py kept) stay, checked by their hash.
    local keep
    keep=$(mktemp -d)
    for f in $("$VENV/bin/python" scripts/sweep_hash.py kept); do
        [ -e "$f" ] && mkdir -p "$keep/$(dirname "$f")" && cp -p "$f" "$keep/$f"
    done
    rm -rf results/*/ results/REPORT.md results/logs results/benchmarks
    [ -d "$keep/results" ] && cp -rp "$keep/results" .
    rm -rf "$keep"
}

notebooks() {
    for nb in papers/*/notebook.py; do
        paper=$(basename "$(dirname "$nb")")
        "$VENV/bin/jupytext" --quiet --to ipynb "$nb" -o "results/$paper/notebook.ipynb"
    done
}

case "${1:-}" in
    setup)
        setup
        ;;
    reproduce)
        shift
        setup
        "$VENV/bin/snakemake" "${@:-all}"
        ;;
    test)
        setup
        clean_results
        "$VENV/bin/python" scripts/sweep_hash.py check
        start=$(date +%s)
        "$VENV/bin/snakemake" all
        echo "workflow from a clean results/: $(( $(date +%s) - start )) s"
        # the cheap sweeps are rebuilt from their rows and diffed with the others below; the report,
        # built from the committed ones, stays as it is
        start=$(date +%s)
        rm -f $("$VENV/bin/python" scripts/sweep_hash.py rebuilt)
        "$VENV/bin/snakemake" rebuilt_sweeps
        echo "the sweeps the test rebuilds (rebuilt_by_test), rebuilt: $(( $(date +%s) - start )) s"
        # the committed tables, comparisons and report must be exactly what the code produced
        git diff --exit-code --stat -- 'results/*.csv' 'results/*.md' \
            || { echo "committed results differ from the regenerated ones (see git diff results/)"; exit 1; }
        # figures are reported, not gated: a one-ulp change upstream moves an anti-aliased pixel, and the
        # SIMD pins that make the tables agree across x86-64 machines are checked on the tables (README,
        # "Identical results on every machine")
        git diff --quiet -- 'results/*.png' \
            || { echo "note: these committed figures differ in pixels from the regenerated ones:"; \
                 git diff --stat -- 'results/*.png'; }
        notebooks
        "$VENV/bin/python" -m pytest tests --nbmake results/*/notebook.ipynb --durations=20
        "$VENV/bin/snakemake" --lint
        "$VENV/bin/ruff" check .
        if [ "${CI:-}" = true ]; then
            bash "$0" slurm-test
            bash "$0" viewer-test
        fi
        ;;
    robustness)
        shift
        setup
        "$VENV/bin/snakemake" robustness "$@"
        "$VENV/bin/snakemake" results/REPORT.md --forcerun report
        ;;
    sweep)
        [ -n "${2:-}" ] || { echo "usage: bash run.sh sweep <paper> [snakemake arguments]"; exit 2; }
        paper=$2
        shift 2
        setup
        "$VENV/bin/snakemake" "${paper}_sweep" "$@"
        "$VENV/bin/snakemake" results/REPORT.md --forcerun report
        ;;
    try)
        # a paper's seed row under config overrides into results/try/<name>/, beside the default's; the
        # committed results are not touched (scripts/try_change.py)
        shift
        setup
        "$VENV/bin/python" scripts/try_change.py "$@"
        ;;
    viewer-test)
        # one recording per paper in the real viewer on a virtual display (needs Debian's xvfb,
        # mesa-vulkan-drivers, imagemagick); writes docs/screenshots/, fails on blank views
        "$VENV/bin/python" scripts/viewer_test.py
        ;;
    slurm-test)
        # a real one-node SLURM cluster from Debian's slurm-wlm and munge; stops what it started
        "$VENV/bin/python" scripts/slurm_test.py
        ;;
    *)
        sed -n '2,26p' "$0"
        exit 2
        ;;
esac

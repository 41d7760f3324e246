# The replication workflow: `snakemake all` regenerates every paper's figures, tables, comparison,
# recordings and results/REPORT.md. Each paper's rules live in papers/<paper>/workflow.smk.
# Change a parameter: edit papers/<paper>/config.yaml, or `snakemake all --config p3_dc_motor='{seed: 4}'`.

from snakemake.utils import min_version

from common.config import ConfigError, load_paper_config, typed
from common.workflow import code_inputs, pin_numerics, sections

min_version("9.0")
pin_numerics()  # inherited by every job: one BLAS thread, one SIMD level (docs/ARCHITECTURE.md, "Determinism")

PAPERS = {
    "p1_kmpc": "Koopman MPC with Legendre lifting and a selective scheme for a slack-wire continuum manipulator",
    "p2_narx_fuzzy": "NARX identification and hybrid PID-fuzzy position control of a two-section tendon arm",
    "p3_dc_motor": "Koopman models and MPC for speed control of an encoder DC motor",
    "p4_bcm_hybrid": "Hybrid NN + PCC inverse kinematics and Jacobian-tuned cascaded PI of a pneumatic trunk",
}

_unknown = sorted(set(config) - set(PAPERS))
if _unknown:
    raise ConfigError(f"unknown top-level config key(s) {_unknown}; allowed: {sorted(PAPERS)}")
CFG = {name: load_paper_config(f"papers/{name}", typed(config.get(name))) for name in PAPERS}
FIGURES = {}  # paper -> its figure PNGs; each workflow.smk fills in its own, the report links them


include: "papers/p1_kmpc/workflow.smk"
include: "papers/p2_narx_fuzzy/workflow.smk"
include: "papers/p3_dc_motor/workflow.smk"
include: "papers/p4_bcm_hybrid/workflow.smk"


rule all:
    default_target: True
    input:
        rules.p1_all.input,
        rules.p2_all.input,
        rules.p3_all.input,
        rules.p4_all.input,
        "results/REPORT.md",


rule report:
    input:
        expand("results/{paper}/comparison.csv", paper=PAPERS),
        expand("results/{paper}/claims.csv", paper=PAPERS),
        [png for pngs in FIGURES.values() for png in pngs],
        code=code_inputs("scripts/report.py"),
    output:
        report="results/REPORT.md",
    params:
        papers=[
            {
                "name": p,
                "title": t,
                "results_dir": f"results/{p}",
                "readme": f"../papers/{p}/README.md",
                "figures": FIGURES[p],
            }
            for p, t in PAPERS.items()
        ],
    log:
        "results/logs/report.log",
    benchmark:
        "results/benchmarks/report.tsv"
    conda:
        "environment.yml"
    script:
        "scripts/report.py"

"""The README's first screen: its verdict table is the report's (generated, never typed), and every `bash
run.sh` command it shows is one run.sh has."""

import re
from pathlib import Path

from common.report import VERDICTS_BEGIN, VERDICTS_END

PAPERS = ("p1_kmpc", "p2_narx_fuzzy", "p3_dc_motor", "p4_bcm_hybrid")

ROOT = Path(__file__).resolve().parents[1]


def block(text: str) -> str:
    start, end = text.index(VERDICTS_BEGIN), text.index(VERDICTS_END)
    return text[start : end + len(VERDICTS_END)]


def test_the_readme_verdict_table_is_the_reports():
    report = (ROOT / "results" / "REPORT.md").read_text()
    readme = (ROOT / "README.md").read_text()
    assert block(readme) == block(report), "copy the verdict block of results/REPORT.md into README.md"
    assert [line.split(" |")[0] for line in block(report).splitlines()[3:-1]] == [f"| {p}" for p in PAPERS]


def test_every_run_sh_command_the_readme_shows_exists():
    commands = set(re.findall(r"bash run\.sh ([a-z-]+)", (ROOT / "README.md").read_text()))
    cases = set(re.findall(r"^    ([a-z-]+)\)$", (ROOT / "run.sh").read_text(), flags=re.M))
    assert commands and commands <= cases, commands - cases

"""Tests that read every paper's workflow outputs, driven by each paper's registry (run `snakemake all`
first). Paper-specific checks of the same outputs are in test_pN_outputs.py."""

import importlib
import math

import pytest
import yaml
from rerun.chunk import RrdReader

from common.compare import DEVIATES, REPRODUCED, SAME_ORDER
from common.tables import read_table
from papers.robustness_registry import SWEPT, consistency_outputs, sensitivity_outputs

PAPERS = ("p1_kmpc", "p2_narx_fuzzy", "p3_dc_motor", "p4_bcm_hybrid")


@pytest.fixture(params=PAPERS)
def paper(request, results_of):
    """(name, results folder, registry module) of one paper."""
    name = request.param
    return name, results_of(name), importlib.import_module(f"papers.{name}.registry")


def test_every_check_row_is_read_from_its_table_and_judged(repo, paper):
    name, results, _ = paper
    published = yaml.safe_load((repo / "papers" / name / "published.yaml").read_text())
    checks = {p["id"]: p for p in published["numbers"] if p["role"] == "check"}
    rows = {r["id"]: r for r in read_table(results / "comparison.csv")}
    assert checks and set(checks) <= set(rows)
    for pid, p in checks.items():
        where = p["reproduced"]
        table = {r[next(iter(r))]: r for r in read_table(results / where["table"])}
        ours = float(table[where["row"]][where["column"]])
        got = float(rows[pid]["reproduced"])
        assert (math.isnan(got) and math.isnan(ours)) or got == pytest.approx(ours, rel=1e-3), pid
        assert rows[pid]["verdict"] in (REPRODUCED, SAME_ORDER, DEVIATES), pid


def test_every_registered_figure_exists_as_png_and_pdf(paper):
    _, results, registry = paper
    for stem in registry.FIGURES:
        for ext in ("png", "pdf"):
            assert (results / "figures" / f"{stem}.{ext}").stat().st_size > 5000, (stem, ext)
    drawn = {p.stem for p in (results / "figures").glob("*.png")}
    swept = {"robustness_tornado"} if results.name in SWEPT else set()  # the robustness rule's chart
    if results.name in SWEPT and consistency_outputs(results.name):  # and the consistency analysis'
        swept.add("consistency")
    if results.name in SWEPT and sensitivity_outputs(results.name):  # and the Sobol' indices'
        swept.add("sensitivity")
    assert drawn == set(registry.FIGURES) | swept, "a figure on disk that no rule draws, or the reverse"


def test_every_registered_table_has_rows_in_csv_and_markdown(paper):
    _, results, registry = paper
    for stem in registry.TABLES:
        assert read_table(results / "tables" / f"{stem}.csv"), stem
        assert (results / "tables" / f"{stem}.md").read_text().count("\n|") >= 2, stem


def test_every_recording_is_named_on_the_two_timelines_only_with_a_blueprint(paper):
    paper_name, results, registry = paper
    for name in registry.RECORDINGS:
        reader = RrdReader(results / "recordings" / f"{name}.rrd")
        chunks = list(reader.stream())
        timelines = set().union(*(set(c.timeline_names) for c in chunks))
        assert timelines == {"step", "time"}, (name, timelines)  # no automatic log_time
        names = [n for c in chunks if c.entity_path == "/__properties"
                 for n in c.to_record_batch().to_pydict().get("RecordingInfo:name", [])]  # fmt: skip
        assert [paper_name + ": " + name] in names, (name, names)
        assert reader.blueprints(), name


def test_the_report_summarises_the_paper_and_links_its_figures(repo, paper):
    name, results, registry = paper
    report = (repo / "results" / "REPORT.md").read_text()
    verdicts = [r["verdict"] for r in read_table(results / "comparison.csv")]
    judged = [v for v in verdicts if v in (REPRODUCED, SAME_ORDER, DEVIATES)]
    section = report[report.index(f"## {name}:") :]
    assert f"{len(judged)} published numbers checked" in section.splitlines()[2]
    for stem in registry.FIGURES:
        assert f"[{stem}]({name}/figures/{stem}.png)" in report, stem


def series_colors(path) -> dict[str, tuple]:
    """{entity: its SeriesLines colour} of a recording's series that state one."""
    out = {}
    for chunk in RrdReader(path).stream():
        batch = chunk.to_record_batch().to_pydict()
        for value in batch.get("SeriesLines:colors", []):
            if value:
                out[chunk.entity_path] = value[0]
    return out


def test_no_two_signals_of_a_run_share_a_colour_and_roles_keep_theirs(paper):
    """Each series states its colour, from its role's palette, never the same as another series under the
    same run (the signals a view shows together)."""
    from common.recording import ROLE_COLORS

    _, results, registry = paper
    rgba = {role: {(r << 24) | (g << 16) | (b << 8) | 255 for r, g, b in shades}
            for role, shades in ROLE_COLORS.items()}  # fmt: skip
    for name in registry.RECORDINGS:
        colors = series_colors(results / "recordings" / f"{name}.rrd")
        assert colors, name
        by_run: dict[str, list] = {}
        for entity, color in colors.items():
            by_run.setdefault(entity.rsplit("/", 1)[0], []).append(color)
            assert any(color in shades for shades in rgba.values()), (name, entity)
            if "_reference_" in entity:
                assert color in rgba["reference"], (name, entity)
        for run, cs in by_run.items():
            assert len(cs) == len(set(cs)), (name, run)


ROBOT_PATHS = [("p2_narx_fuzzy", "target"), ("p4_bcm_hybrid", "desired_path")]


@pytest.mark.parametrize("paper_name, path_entity", ROBOT_PATHS)
def test_robot_recordings_draw_the_desired_path_beside_the_achieved_tip(results_of, paper_name, path_entity):
    registry = importlib.import_module(f"papers.{paper_name}.registry")
    for name in registry.RECORDINGS:
        reader = RrdReader(results_of(paper_name) / "recordings" / f"{name}.rrd")
        entities = {c.entity_path.rsplit("/", 1)[-1] for c in reader.stream()}
        assert {path_entity, "tip_trace", "backbone", "tip"} <= entities, (name, entities)


@pytest.mark.parametrize("paper_name", ["p1_kmpc", "p2_narx_fuzzy", "p4_bcm_hybrid"])
def test_robot_recordings_draw_the_robot_on_the_frame_they_open_on(results_of, paper_name):
    """A recording opens paused at its start (``send_blueprint``): the robot's backbone must be drawn at
    step 0 there, not first at the end of the first update step (the viewer test's blank 3-D view)."""
    registry = importlib.import_module(f"papers.{paper_name}.registry")
    drawn = 0
    for name in registry.RECORDINGS:
        chunks = RrdReader(results_of(paper_name) / "recordings" / f"{name}.rrd").stream()
        backbones = [c for c in chunks if c.entity_path.endswith("/backbone")]
        steps = [s for c in backbones for s in c.to_record_batch().to_pydict()["step"]]
        if steps:
            drawn += 1
            assert min(steps) == 0, (name, min(steps))
    assert drawn, f"no {paper_name} recording draws a robot"


def test_every_3d_view_opens_on_a_finite_eye(paper):
    """The eye a 3-D view opens with is framed on the robot and its path (``framed_view``); a NaN among
    the drawn points makes it NaN and the view black (a measured tip before the first measurement did)."""
    _, results, registry = paper
    for name in registry.RECORDINGS:
        reader = RrdReader(results / "recordings" / f"{name}.rrd")
        for chunk in reader.stream(store=reader.blueprints()[0]):
            if chunk.entity_path.endswith("/EyeControls3D"):
                eye = chunk.to_record_batch().to_pydict()
                for key in ("EyeControls3D:position", "EyeControls3D:look_target"):
                    assert all(math.isfinite(v) for v in eye[key][-1][0]), (name, key, eye[key])


def test_no_table_or_report_prints_nan_or_infinity(repo):
    """Every committed and regenerated table, comparison, sweep and REPORT.md says what a missing or
    unbounded number means (``common.tables.NON_FINITE``, ``common.seeds.cell``) instead of nan or inf."""
    import re

    printed = re.compile(r"(?<![\w.])[-+]?(?:nan|inf)\b", re.IGNORECASE)
    files = [*(repo / "results").rglob("*.csv"), *(repo / "results").rglob("*.md")]
    assert len(files) > 50
    for f in files:
        bad = printed.findall(f.read_text())
        assert not bad, (str(f.relative_to(repo)), bad[:3])

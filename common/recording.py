"""Rerun recordings of runs (docs/ARCHITECTURE.md, "Recordings"; rerun-sdk pinned to 0.41.0).

Entity paths are ``/<experiment>/<controller>/<signal>``; every series is on the timelines ``step``
(sample index) and ``time`` (seconds as a duration), and on no other (the SDK's automatic ``log_time``
is switched off). Each recording is named ``<paper>: <file stem>``, so the viewer's source list reads
like the results folder, and opens with the time panel on ``time``, paused. Open a file with
``rerun path/to/file.rrd``.
"""

from __future__ import annotations

import functools
import sys
import uuid
from pathlib import Path

import numpy as np
import pyarrow as pa
import rerun as rr
import rerun.blueprint as rrb


class _PandasHidden:
    """An import finder that refuses pandas (``_arrow_without_pandas``)."""

    @staticmethod
    def find_spec(name, path=None, target=None):
        if name.partition(".")[0] == "pandas":
            raise ImportError("pandas is not needed to convert the recordings' numpy arrays")


@functools.cache
def _arrow_without_pandas() -> None:
    """pyarrow looks for pandas once, at its first array conversion, to convert pandas objects; importing
    it costs a recording job about 0.4 s, and the recordings log numpy arrays only. So a process that
    writes a recording (``open_recording``) has pyarrow make that one look with pandas refused: pyarrow
    goes on without pandas' objects, and pandas stays importable for everything else. A process that
    only reads recordings keeps pyarrow's pandas (it converts the timelines' nanosecond times with it);
    where pandas is imported already, pyarrow uses it as it is."""
    if "pandas" in sys.modules:
        return
    sys.meta_path.insert(0, _PandasHidden)
    try:
        pa.array(np.zeros(1))
    finally:
        sys.meta_path.remove(_PandasHidden)


def recording_name(app_id: str, path: str | Path) -> str:
    """The name the viewer lists a recording under: ``p3_dc_motor: mpc_matlab_default_TF``."""
    return f"{app_id}: {Path(path).stem}"


def open_recording(path: str | Path, app_id: str) -> rr.RecordingStream:
    """A recording stream saving to ``path``, named after its paper and file; its id is derived from the
    path, so reruns match; only the ``step`` and ``time`` timelines (no automatic ``log_time``)."""
    _arrow_without_pandas()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    rec_id = str(uuid.uuid5(uuid.NAMESPACE_URL, f"{app_id}/{path.name}"))
    rec = rr.RecordingStream(app_id, recording_id=rec_id)
    rec.save(path)
    rec.set_log_time_enabled(False)
    rec.send_recording_name(recording_name(app_id, path))
    return rec


#: colours by a signal's role, the same in every paper: references in light greys, measured outputs in blues,
#: true (simulated, unmeasurable) states in greens, commands in oranges and reds, models' predictions in
#: purples and olives; a role's signals take its shades in turn, so no two signals of a run share a colour
ROLE_COLORS = {
    "reference": [(235, 235, 235), (190, 190, 190), (150, 150, 150), (215, 215, 215), (120, 120, 120),
                  (250, 250, 250), (170, 170, 170), (100, 100, 100)],  # light: the viewer's theme is dark
    "measured": [(31, 119, 180), (23, 190, 207), (57, 59, 121), (107, 174, 214), (0, 80, 160),
                 (65, 105, 225), (0, 150, 200), (100, 149, 237), (30, 60, 200), (0, 191, 255),
                 (70, 130, 180), (25, 25, 112)],
    "true": [(44, 160, 44), (140, 200, 60), (0, 100, 40), (150, 220, 150), (34, 139, 34), (107, 142, 35),
             (0, 180, 120), (60, 179, 113)],
    "command": [(255, 127, 14), (214, 39, 40), (188, 128, 34), (227, 119, 194), (140, 86, 75),
                (255, 187, 120), (255, 69, 0), (205, 92, 92), (255, 152, 150), (178, 34, 34),
                (210, 105, 30), (244, 164, 96)],
    "model": [(148, 103, 189), (188, 189, 34), (197, 176, 213), (99, 55, 140), (128, 128, 0),
              (186, 85, 211)],
}  # fmt: skip


def role_color(role: str, index: int) -> tuple[int, int, int]:
    """The colour of the ``index``-th signal of a role (``ROLE_COLORS``); a run with more signals of one
    role than its palette has shades is refused, so colours never repeat silently."""
    palette = ROLE_COLORS[role]
    if index >= len(palette):
        raise ValueError(f"{index + 1} {role} signals, but ROLE_COLORS has {len(palette)} shades: add some")
    return palette[index]


def log_series(rec: rr.RecordingStream, entity: str, t: np.ndarray, values: np.ndarray, label: str,
               color: tuple[int, int, int] | None = None) -> None:  # fmt: skip
    """One scalar signal over the run, sent as columns (one call, not one per sample)."""
    values = np.asarray(values, float).reshape(len(t), -1)
    style = {"colors": [color]} if color is not None and values.shape[1] == 1 else {}
    rec.log(entity, rr.SeriesLines(names=[label] if values.shape[1] == 1 else None, **style), static=True)
    rec.send_columns(
        entity,
        indexes=[rr.TimeColumn("step", sequence=np.arange(len(t))), rr.TimeColumn("time", duration=t)],
        columns=rr.Scalars.columns(scalars=values[:, 0] if values.shape[1] == 1 else values),
    )


UNIT_LABELS = {"rpm": "RPM", "v": "V", "a": "A", "n": "N"}


def label(name: str) -> str:
    """A signal's legend from its name with the unit last: ``motor_angle_rad`` -> ``motor angle [rad]``."""
    quantity, _, unit = name.rpartition("_")
    return f"{quantity.replace('_', ' ')} [{UNIT_LABELS.get(unit, unit)}]" if quantity else name


def log_trajectory(rec: rr.RecordingStream, base: str, traj, extras: dict[str, str] | None = None):
    """Log a run (``common.simulate.Trajectory``): every named column of its outputs, references and inputs
    as ``base``/<name>, and each of ``extras`` (an extra's name, units last, -> what it is) as
    ``base``/<name>, coloured by role (``ROLE_COLORS``: outputs measured, references, inputs commands,
    extras true states). Returns the entity paths by group: outputs, references, inputs, extras."""
    paths: dict[str, list[str]] = {}
    series = {"outputs": ("y", traj.t, traj.y, "measured"), "references": ("r", traj.t, traj.r, "reference"),
              "inputs": ("u", traj.t[:-1], traj.u[:-1], "command")}  # fmt: skip
    for group, (key, t, values, role) in series.items():
        for i, name in enumerate(traj.names.get(key, ())):
            log_series(rec, f"{base}/{name}", t, values[:, i], label(name), role_color(role, i))
            paths.setdefault(group, []).append(f"{base}/{name}")
    for i, (name, what) in enumerate((extras or {}).items()):
        unit = label(name).rpartition(" ")[2]
        log_series(rec, f"{base}/{name}", traj.t, traj.extras[name], f"{what} {unit}", role_color("true", i))
        paths.setdefault("extras", []).append(f"{base}/{name}")
    return paths


def read_scalars(path: str | Path) -> dict[str, np.ndarray]:
    """Read a recording back: {entity path: scalars ordered by step}, for tests and notebooks."""
    from rerun.chunk import RrdReader

    out: dict[str, list[tuple[int, float]]] = {}
    for chunk in RrdReader(path).stream():
        if "step" not in chunk.timeline_names:
            continue
        batch = chunk.to_record_batch().to_pydict()
        if "Scalars:scalars" not in batch:
            continue
        pairs = out.setdefault(chunk.entity_path, [])
        pairs += [(s, v[0]) for s, v in zip(batch["step"], batch["Scalars:scalars"], strict=True)]
    return {k: np.array([v for _, v in sorted(p)]) for k, p in out.items()}


Bounds = tuple[np.ndarray, np.ndarray]


def bounds_of(*point_sets) -> Bounds:
    """(lo, hi) corners of the box holding every given (..., 3) array of points."""
    pts = np.vstack([np.asarray(p, float).reshape(-1, 3) for p in point_sets])
    return pts.min(axis=0), pts.max(axis=0)


def marker_sizes(bounds: Bounds) -> tuple[float, float]:
    """(line radius, point radius) in mm for a robot of this extent: seen at the robot's scale."""
    extent = float(np.linalg.norm(bounds[1] - bounds[0]))
    return max(0.2, 0.006 * extent), max(0.6, 0.02 * extent)


def log_backbones(
    rec: rr.RecordingStream, entity: str, t: np.ndarray, backbones: np.ndarray, steps=None,
    bounds: Bounds | None = None,
) -> Bounds:  # fmt: skip
    """A robot's backbone per sample as a 3-D line strip (``entity``/backbone) and its tip as a point
    (``entity``/tip); ``backbones`` is (samples, points, 3) in mm, at times ``t`` and at the run's sample
    indices ``steps`` (default 0, 1, ...: one backbone per sample). Markers are sized to ``bounds`` (the
    whole scene's, default the backbones'); returns the backbones' bounds."""
    backbones = np.asarray(backbones, float)
    own = bounds_of(backbones)
    line, point = marker_sizes(bounds or own)
    steps = np.arange(len(t)) if steps is None else np.asarray(steps)
    for k, pts in enumerate(backbones):
        rec.set_time("step", sequence=int(steps[k]))
        rec.set_time("time", duration=float(t[k]))
        rec.log(f"{entity}/backbone", rr.LineStrips3D([pts], radii=line))
        rec.log(f"{entity}/tip", rr.Points3D([pts[-1]], radii=point, colors=[role_color("true", 0)]))
    return own


def log_desired_path(rec: rr.RecordingStream, entity: str, points: np.ndarray, bounds: Bounds,
                     as_points: bool = False) -> None:  # fmt: skip
    """The desired tip path (a line strip through ``points``, (n, 3) mm; one point, or ``as_points``:
    markers), static, in the reference colour, beside which the achieved tip is drawn."""
    points = np.asarray(points, float).reshape(-1, 3)
    line, point = marker_sizes(bounds)
    color = [role_color("reference", 0)]
    if len(points) == 1 or as_points:
        rec.log(entity, rr.Points3D(points, radii=1.5 * point, colors=color), static=True)
    else:
        rec.log(entity, rr.LineStrips3D([points], radii=0.7 * line, colors=color), static=True)


def log_tip_trace(rec: rr.RecordingStream, entity: str, t: np.ndarray, tips: np.ndarray, bounds: Bounds,
                  steps=None) -> None:  # fmt: skip
    """The achieved tip path so far, as a growing line strip in the measured colour."""
    tips = np.asarray(tips, float).reshape(-1, 3)
    line, _ = marker_sizes(bounds)
    steps = np.arange(len(t)) if steps is None else np.asarray(steps)
    for k in range(len(tips)):
        rec.set_time("step", sequence=int(steps[k]))
        rec.set_time("time", duration=float(t[k]))
        trace = rr.LineStrips3D([tips[: k + 1]], radii=0.5 * line, colors=[role_color("measured", 0)])
        rec.log(entity, trace)


def log_robot_scene(
    rec: rr.RecordingStream, base: str, robot: str, t: np.ndarray, backbones: np.ndarray, desired: np.ndarray,
    tips: np.ndarray, steps=None, desired_name: str = "desired_path", as_points: bool = False,
    also_shown: tuple = (),
) -> Bounds:  # fmt: skip
    """A robot run in 3-D: its backbones (``base``/``robot``), the desired path or target
    (``base``/``desired_name``; none if ``desired`` is empty) and the achieved tip's trace
    (``base``/tip_trace), all sized to the scene they make with ``also_shown`` (other drawn points).
    Returns that scene's bounds, for ``send_blueprint``'s framing."""
    desired = np.asarray(desired, float).reshape(-1, 3)
    scene = bounds_of(backbones, desired, tips, *also_shown)
    log_backbones(rec, f"{base}/{robot}", t, backbones, steps=steps, bounds=scene)
    if len(desired):
        log_desired_path(rec, f"{base}/{desired_name}", desired, scene, as_points=as_points)
    log_tip_trace(rec, f"{base}/tip_trace", t, tips, scene, steps=steps)
    return scene


def log_body(rec: rr.RecordingStream, entity: str, t: np.ndarray, centres: np.ndarray, half_size,
             steps=None) -> None:  # fmt: skip
    """A rigid body (a mobile base) as a box per sample, centred at ``centres`` (n, 3) mm."""
    steps = np.arange(len(t)) if steps is None else np.asarray(steps)
    for k, c in enumerate(np.asarray(centres, float).reshape(-1, 3)):
        rec.set_time("step", sequence=int(steps[k]))
        rec.set_time("time", duration=float(t[k]))
        rec.log(entity, rr.Boxes3D(centers=[c], half_sizes=[half_size], colors=[(120, 120, 120)]))


def framed_view(name: str, origin: str, bounds: Bounds) -> rrb.Spatial3DView:
    """A 3-D view whose eye, when opened, sees the whole box ``bounds`` (the robot and its path) from an
    oblique front-side position, z up."""
    lo, hi = (np.asarray(b, float) for b in bounds)
    centre, size = (lo + hi) / 2, max(float(np.linalg.norm(hi - lo)), 1.0)
    direction = np.array([1.0, -1.3, 0.7]) / np.linalg.norm([1.0, -1.3, 0.7])
    eye = rrb.EyeControls3D(position=centre + 1.6 * size * direction, look_target=centre, eye_up=[0, 0, 1])
    return rrb.Spatial3DView(name=name, origin=origin, eye_controls=eye)


def send_blueprint(
    rec: rr.RecordingStream,
    series: dict[str, list[str]],
    spatial: dict[str, tuple[str, Bounds]] | None = None,
) -> None:
    """Time-series views (name -> entity paths), each showing the whole run and as tall as its number of
    series asks, beside 3-D views (name -> (origin, bounds of the robot and its path)) framed on those
    bounds; the time panel on the ``time`` timeline, paused."""
    whole = rrb.TimeRange(start=rrb.TimeRangeBoundary.infinite(), end=rrb.TimeRangeBoundary.infinite())
    ts = [rrb.TimeSeriesView(name=name, contents=paths, axis_x=rrb.TimeAxis(view_range=whole),
                             time_ranges=[rrb.VisibleTimeRange("time", range=whole),
                                          rrb.VisibleTimeRange("step", range=whole)])
          for name, paths in series.items()]  # fmt: skip
    shares = [float(min(6, max(3, len(paths)))) for paths in series.values()]
    views = [framed_view(name, origin, b) for name, (origin, b) in (spatial or {}).items()]
    time_panel = rrb.TimePanel(timeline="time", play_state="paused")
    layout = rrb.Horizontal(rrb.Vertical(*ts, row_shares=shares), *views)
    rec.send_blueprint(rrb.Blueprint(layout, time_panel, collapse_panels=False))

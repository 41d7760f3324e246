"""Open one recording per paper in the real Rerun viewer on a virtual display, screenshot it as it opens,
and check that each view of its blueprint is drawn: the view's rectangle (from the blueprint's containers
and shares) is not mostly one colour, and some of its pixels are in colour (a 3-D view showing only its
grey grid, or a plot only its axes, fails); the screenshots go to docs/screenshots/ for the README.

    bash run.sh viewer-test            # after the workflow has written results/*/recordings/

Needs Debian's ``xvfb``, ``mesa-vulkan-drivers`` (lavapipe, a software Vulkan) and ``imagemagick``
(``import``, ``convert``). What makes the viewer draw on a virtual display: Xvfb with the Composite
extension *off* (with it on every screenshot is black), ``WGPU_BACKEND=vulkan`` with lavapipe's ICD
(OpenGL fails: "does not support drawing to texture format R32Float"), and time: the screen is captured
every few seconds from 10 s on, and the screenshot kept is the first whose views all pass and whose
viewport has not changed since the capture before it (drawn and settled), or the one at ``--wait``
(40 s). Every process this script starts is stopped by its id.
"""

from __future__ import annotations

import argparse
import functools
import os
import shutil
import subprocess
import sys
import time
import uuid
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
#: the recording shown per paper: a closed loop with its robot in 3-D where the paper has one
SHOWN = {
    "p1_kmpc": "cosine_kmpc",
    "p2_narx_fuzzy": "control_arm_near_fuzzy",
    "p3_dc_motor": "mpc_matlab_default_TF",
    "p4_bcm_hybrid": "circle_closed_0.33",
}
SCREEN = (1600, 1000)
LAVAPIPE = Path("/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")
#: a viewport whose pixels moved by less than this mean (of 255 levels) between two captures has settled
SETTLED_LEVELS = 0.5
#: the viewport between the viewer's side panels and above its time panel, in screen pixels
VIEWPORT = (slice(45, 740), slice(200, 1295))
#: Rerun's container kinds as the blueprint stores them
HORIZONTAL, VERTICAL = 2, 3
#: pixels of a view's rectangle left out of its check: the tab bar above it, a margin on the other sides
TAB_PX, MARGIN_PX = 30, 8
#: a pixel is drawn in colour (a series, the robot, its path) where its channels spread by this much;
#: the background, the grid and the axes are grey
CHROMA = 40


def require_tools() -> None:
    missing = [t for t in ("Xvfb", "import", "convert") if shutil.which(t) is None]
    if missing or not LAVAPIPE.exists():
        sys.exit(f"viewer test: missing {missing or [str(LAVAPIPE)]}; on Debian: "
                 "apt-get install xvfb mesa-vulkan-drivers imagemagick")  # fmt: skip


def viewport_image(png: Path) -> np.ndarray:
    """The screenshot's viewport (``VIEWPORT``) as an (h, w, 3) array of 8-bit RGB."""
    ppm = subprocess.run(["convert", str(png), "-depth", "8", "ppm:-"], capture_output=True, check=True)
    *header, pixels = ppm.stdout.split(b"\n", 3)
    w, h = (int(v) for v in header[1].split())
    return np.frombuffer(pixels, np.uint8).reshape(h, w, 3)[VIEWPORT]


def blank_tiles(img: np.ndarray, tile: int = 40) -> float:
    """The share of an image's tiles that hold a single colour (an undrawn view is one colour)."""
    tiles = [img[i : i + tile, j : j + tile] for i in range(0, img.shape[0] - tile + 1, tile)
             for j in range(0, img.shape[1] - tile + 1, tile)]  # fmt: skip
    return float(np.mean([t.reshape(-1, 3).std(axis=0).max() < 1.0 for t in tiles])) if tiles else 1.0


def blueprint_views(rrd: Path) -> list[tuple[str, str, tuple[float, float, float, float]]]:
    """The views of a recording's blueprint: (class, name, (top, bottom, left, right) as fractions of
    the viewport), by splitting the root container along its kind and shares, recursively."""
    from rerun.chunk import RrdReader

    reader = RrdReader(rrd)
    fields: dict[str, dict] = {}  # entity (view/<id>, container/<id>, viewport) -> field -> its last value
    for chunk in reader.stream(store=reader.blueprints()[0]):
        batch = chunk.to_record_batch().to_pydict()
        entry = fields.setdefault(chunk.entity_path.strip("/"), {})
        entry |= {k.split(":")[1]: v[-1] for k, v in batch.items() if ":" in k and v and v[-1] is not None}
    root = "container/" + str(uuid.UUID(bytes=bytes(fields["viewport"]["root_container"][0])))
    views = []

    def split(node: str, box: tuple[float, float, float, float]) -> None:
        f = fields[node]
        if node.startswith("view/"):
            views.append((f["class_identifier"][0], f["display_name"][0], box))
            return
        kind, kids = f["container_kind"][0], f["contents"]
        shares = f.get("row_shares" if kind == VERTICAL else "col_shares") or [1.0] * len(kids)
        top, bottom, left, right = box
        edges = np.concatenate([[0.0], np.cumsum(shares) / np.sum(shares)])
        for kid, a, b in zip(kids, edges[:-1], edges[1:], strict=True):
            if kind == VERTICAL:
                split(kid, (top + a * (bottom - top), top + b * (bottom - top), left, right))
            elif kind == HORIZONTAL:
                split(kid, (top, bottom, left + a * (right - left), left + b * (right - left)))
            else:
                raise SystemExit(f"viewer test: {rrd.name}: container kind {kind} not laid out")

    split(root, (0.0, 1.0, 0.0, 1.0))
    return views


def view_pixels(img: np.ndarray, box: tuple[float, float, float, float]) -> np.ndarray:
    """The pixels inside one view's rectangle of the viewport image, its tab bar and margins left out."""
    h, w = img.shape[:2]
    top, bottom, left, right = box
    return img[
        int(top * h) + TAB_PX : int(bottom * h) - MARGIN_PX,
        int(left * w) + MARGIN_PX : int(right * w) - MARGIN_PX,
    ]


def coloured_share(pixels: np.ndarray) -> float:
    """The share of a view's pixels drawn in colour: zero where only the background and grid show."""
    p = pixels.reshape(-1, 3).astype(int)
    return float(np.mean(p.max(axis=1) - p.min(axis=1) > CHROMA))


def view_checks(img: np.ndarray, views: list, max_blank: float, min_colour: float) -> list[tuple]:
    """Per blueprint view: its kind, name, share of blank tiles, share of coloured pixels, and whether it
    passes (drawn: few blank tiles, some colour)."""
    out = []
    for kind, view, box in views:
        pixels = view_pixels(img, box)
        blank, colour = blank_tiles(pixels), coloured_share(pixels)
        out.append((kind, view, blank, colour, blank <= max_blank and colour >= min_colour))
    return out


def settled(before: np.ndarray, now: np.ndarray, views: list, max_blank: float, min_colour: float) -> bool:
    """Every view drawn in ``now``, and the viewport unchanged since ``before``, the capture before it."""
    unchanged = np.abs(now.astype(int) - before.astype(int)).mean() < SETTLED_LEVELS
    return unchanged and all(check[-1] for check in view_checks(now, views, max_blank, min_colour))


def screenshot(rrd: Path, out: Path, env: dict, wait_s: float, settled) -> float:
    """Open ``rrd`` in the viewer and capture the screen to ``out`` every few seconds from 10 s on, until
    ``settled(previous_image, image)`` or ``wait_s``; returns the seconds it took."""
    viewer = subprocess.Popen([str(Path(sys.executable).parent / "rerun"), str(rrd)], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    start, previous = time.monotonic(), None
    try:
        time.sleep(min(10.0, wait_s))
        while True:
            subprocess.run(["import", "-window", "root", str(out)], env=env, check=True)
            image = viewport_image(out)
            elapsed = time.monotonic() - start
            if (previous is not None and settled(previous, image)) or elapsed >= wait_s:
                return elapsed
            previous = image
            time.sleep(4.0)
    finally:
        viewer.terminate()
        try:
            viewer.wait(timeout=10)
        except subprocess.TimeoutExpired:
            viewer.kill()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--wait", type=float, default=40.0, help="seconds from opening to the screenshot")
    ap.add_argument(
        "--max-blank", type=float, default=0.5, help="largest share of a view's single-colour tiles"
    )
    ap.add_argument(
        "--min-colour", type=float, default=0.002, help="least share of a view's pixels in colour"
    )
    args = ap.parse_args()
    require_tools()
    out_dir = ROOT / "docs" / "screenshots"
    out_dir.mkdir(parents=True, exist_ok=True)
    display = ":99"
    xvfb = subprocess.Popen(["Xvfb", display, "-screen", "0", f"{SCREEN[0]}x{SCREEN[1]}x24", "-extension",
                             "Composite", "-nolisten", "tcp"], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)  # fmt: skip
    env = os.environ | {"DISPLAY": display, "WGPU_BACKEND": "vulkan", "VK_ICD_FILENAMES": str(LAVAPIPE)}
    failures = []
    try:
        time.sleep(2)
        for paper, name in SHOWN.items():
            rrd = ROOT / "results" / paper / "recordings" / f"{name}.rrd"
            full = out_dir / f"{paper}_full.png"
            views = blueprint_views(rrd)
            limits = {"max_blank": args.max_blank, "min_colour": args.min_colour}
            done = functools.partial(settled, views=views, **limits)
            seconds = screenshot(rrd, full, env, args.wait, done)
            img = viewport_image(full)
            small = ["-resize", "50%", "-strip", "-colors", "96"]  # a small PNG for the README
            subprocess.run(["convert", str(full), *small, f"PNG8:{out_dir / f'{paper}.png'}"], check=True)
            full.unlink()
            print(f"{paper}: {name}.rrd captured after {seconds:.0f} s")
            for kind, view, blank, colour, ok in view_checks(img, views, args.max_blank, args.min_colour):
                print(f"{paper}: {name}.rrd, {kind} view '{view}': {100 * blank:.0f} % of its tiles blank, "
                      f"{100 * colour:.2f} % of its pixels in colour{'' if ok else ': FAILS'}")  # fmt: skip
                if not ok:
                    failures.append(f"{paper} '{view}'")
    finally:
        xvfb.terminate()
        xvfb.wait(timeout=10)
    if failures:
        sys.exit(f"viewer test: blank or colourless views: {failures}")


if __name__ == "__main__":
    main()

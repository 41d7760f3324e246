"""A run recorded for the Rerun viewer, as the workflow records every paper's runs: a PI level loop on a
plant of one's own (examples/tank.py), written to results/try/examples/tank.rrd. The ``with`` block closes
the recording (a file left open has no footer: the viewer reports "RRD file has no footer/manifest").
Open it with ``rerun results/try/examples/tank.rrd`` (or ``rerun --web-viewer ...`` on a headless machine)."""

import sys

import numpy as np

from common.recording import log_trajectory, open_recording, read_scalars
from common.simulate import run_closed_loop
from examples.tank import Tank


class PI:  # the Controller interface: reset(), step(y, r) -> u
    def reset(self):
        self.integral = 0.0

    def step(self, y, r):
        self.integral += float(r[0] - y[0])
        return np.clip([5.0 + 40.0 * float(r[0] - y[0]) + 0.5 * self.integral], 0.0, 10.0)


run = run_closed_loop(Tank(), PI(), np.full((301, 1), 0.3), 300, np.random.default_rng(1))
path = sys.argv[1] if len(sys.argv) > 1 else "results/try/examples/tank.rrd"
with open_recording(path, "examples") as rec:
    log_trajectory(rec, "tank", run, extras={"true_level_m": "true level"})
print(f"wrote {path}: {sorted(read_scalars(path))}")

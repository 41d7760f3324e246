"""The relay autotuner (Astrom-Hagglund, used by p2's gain ranges) on a plant of one's own
(examples/tank.py): find the level loop's ultimate gain and period, set a Ziegler-Nichols PI from them and
run it on a step of the level."""

import numpy as np

from common.relay import relay_experiment
from examples.tank import Tank

tank, bias = Tank(noise=0.0), 5.0  # about the operating point: 5 V holds the level near 0.2 m
tank.reset(np.random.default_rng(0))
cycle = relay_experiment(lambda u: tank.step([bias + u])[0], tank.h, reference=0.2, amplitude=2.0,
                         hysteresis=2e-3, samples=2000, dt=tank.dt)  # fmt: skip
print(f"Ku {cycle.ku:.1f} V/m, Tu {cycle.tu_s:.1f} s, {cycle.cycles} cycles (detected: {cycle.detected})")
kp, ti = 0.45 * cycle.ku, cycle.tu_s / 1.2  # Ziegler-Nichols' PI rule

tank = Tank()
y, integral = tank.reset(np.random.default_rng(1))[0], 0.0
for _ in range(600):  # ten minutes, a sample a second
    error = 0.3 - y
    integral += error * tank.dt
    y = tank.step([np.clip(bias + kp * (error + integral / ti), 0.0, 10.0)])[0]
print(f"level after 600 s: {tank.h:.4f} m (reference 0.3 m)")
assert cycle.detected and abs(tank.h - 0.3) < 5e-3, tank.h

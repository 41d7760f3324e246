"""A plant of one's own, for the examples: a gravity-drained tank fed through a pipe, area dh/dt = pump
u(t - delay) - outlet sqrt(2 g h), the level measured with 1 mm of noise (``common.interfaces.Plant``)."""

import numpy as np


class Tank:
    dt, inputs, outputs = 1.0, ("pump_V",), ("level_m",)  # sample time [s]; signal names, units last

    def __init__(self, area=0.05, outlet=1e-4, pump=4e-5, delay=3, noise=1e-3):
        self.area, self.outlet, self.pump, self.delay, self.noise = area, outlet, pump, delay, noise

    def reset(self, rng: np.random.Generator) -> np.ndarray:
        self.rng, self.h, self.pipe = rng, 0.1, [0.0] * self.delay  # the pipe: the inputs still on the way
        return self._measured()

    def step(self, u) -> np.ndarray:
        self.pipe.append(float(np.ravel(u)[0]))
        inflow = self.pump * self.pipe.pop(0)
        for _ in range(10):  # ten Euler substeps per sample
            outflow = self.outlet * np.sqrt(2 * 9.81 * self.h)
            self.h = max(self.h + self.dt / 10 * (inflow - outflow) / self.area, 0.0)
        return self._measured()

    def _measured(self) -> np.ndarray:
        return np.array([self.h + self.noise * self.rng.standard_normal()])

    @property
    def true_state(self) -> dict:
        return {"true_level_m": self.h}  # the level itself, without the sensor

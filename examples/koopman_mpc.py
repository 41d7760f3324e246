"""The Koopman MPC of p1 and p3 on a plant of one's own (examples/tank.py): identify a lifted linear model
from a random-input run (EDMD with input), then track a level staircase with the offset-free MPC on OSQP
(the tank fed with no pipe delay: the lift of the level alone has no state for one)."""

import numpy as np

from common.koopman import Dictionary, LiftedState, Monomial, edmd_with_input
from common.mpc import LinearMPC, MPCController
from common.simulate import run_closed_loop, run_open_loop
from examples.tank import Tank

rng = np.random.default_rng(1)
inputs = rng.uniform(0.0, 10.0, size=(600, 1)).repeat(5, axis=0)  # [V], 3000 samples, each held 5 s
data = run_open_loop(Tank(delay=0), inputs, rng)
model = edmd_with_input(data.y[:-1], data.y[1:], data.u[:-1], Dictionary([Monomial([2, 3])]))

mpc = LinearMPC(model.A, model.B, model.C, horizon=20, Q=1e4, R=1e-4, u_min=0.0, u_max=10.0)
controller = MPCController(mpc, LiftedState(model.lift))
staircase = np.repeat([0.2, 0.4, 0.3], 200)[:, None]  # [m]
run = run_closed_loop(Tank(delay=0), controller, staircase, len(staircase) - 1, rng)

settled = np.r_[150:200, 350:400, 550:600]  # the last 50 s of each step
error = np.sqrt(np.mean((run.y[settled] - staircase[settled]) ** 2))
print(f"model: {model.A.shape[0]} lifted states; settled level RMSE {1000 * error:.2f} mm")
assert error < 5e-3, error

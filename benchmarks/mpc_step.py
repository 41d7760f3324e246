"""MPC step time on p3's problem: the OSQP fast path beside cvxpy (parametrised, OSQP) in the same run.

    python benchmarks/mpc_step.py [--predictor TF] [--horizon 10]

Fits the predictor on fresh step data (as the workflow does), runs the closed loop on the simulated
motor with a reference schedule that makes the input bounds (0 and 12 V) and the output bound active
part of the time, and records every QP. At p3's own output bound of 260 RPM nothing binds (the motor
tops out near 256 RPM), so the benchmark lowers it to 240 RPM and steps the reference to 250 RPM.
It then replays the recorded QPs through a fresh fast path (5 repeats; the best median is reported,
as this machine's timing noise is of the order of the solve) and through cvxpy, and compares first inputs.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import cvxpy as cp  # noqa: E402
import numpy as np  # noqa: E402

from common.config import load_paper_config  # noqa: E402
from common.simulate import run_closed_loop  # noqa: E402
from common.workflow import rng_for  # noqa: E402
from papers.p3_dc_motor.experiments import build_controller, collect_step  # noqa: E402
from papers.p3_dc_motor.plant import make_plant  # noqa: E402
from papers.p3_dc_motor.predictors import fit_koopman, fit_tf  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
Y_MAX_RPM = 240.0
SCHEDULE_RPM = [50.0, 250.0, 0.0, 150.0, 250.0, 20.0]


class Recorder:
    """Wraps a controller's ``mpc.solve`` to time it in the loop and keep each QP's data."""

    def __init__(self, controller):
        self.c, self.times, self.problems = controller, [], []
        solve = controller.mpc.solve

        def timed(z0, r, d):
            t0 = time.perf_counter()
            u = solve(z0, r, d)
            self.times.append(time.perf_counter() - t0)
            self.problems.append((np.array(z0), np.array(r, float), np.array(d, float), float(u[0])))
            return u

        controller.mpc.solve = timed

    def reset(self):
        self.c.reset()

    def step(self, y, r):
        return self.c.step(y, r)


def cvxpy_problem(mpc, mcfg):
    """The same condensed, softened QP stated in cvxpy with parameters (DPP), solved by OSQP."""
    z0, r, d = cp.Parameter(mpc.A.shape[0]), cp.Parameter(), cp.Parameter()
    U, eps = cp.Variable(mpc.N), cp.Variable(nonneg=True)
    y = mpc.Phi @ z0 + mpc.Gamma @ U + d
    rho = mcfg["soft_penalty"]
    cost = (
        mcfg["Q"] * cp.sum_squares(y - r) + mcfg["R"] * cp.sum_squares(U) + rho * cp.square(eps) + rho * eps
    )
    cons = [
        U >= mcfg["u_min_v"],
        U <= mcfg["u_max_v"],
        y <= mcfg["x_max_rpm"] + eps,
        y >= mcfg["x_min_rpm"] - eps,
    ]
    return cp.Problem(cp.Minimize(cost), cons), (z0, r, d), U, y


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--predictor", default="TF", choices=["Koopman_1", "Koopman_2", "Koopman_3", "TF"])
    ap.add_argument("--horizon", type=int, default=None, help="override the config's horizon")
    args = ap.parse_args()
    override = {"mpc": {"x_max_rpm": Y_MAX_RPM, **({"horizon": args.horizon} if args.horizon else {})}}
    cfg = load_paper_config(ROOT / "papers" / "p3_dc_motor", override)
    mcfg = cfg["mpc"]
    data = collect_step(cfg)
    y, u = data.y[:, 0], data.u[:-1, 0]
    model = Path("/tmp") / f"p3_bench_{args.predictor}.json"
    if args.predictor == "TF":
        fit_tf(y, u, cfg["plant"]["sample_time_s"]).save(model)
    else:
        fit_koopman(y, u, cfg["predictors"][args.predictor]).save(model)

    rec = Recorder(build_controller(mcfg, model))
    schedule = np.repeat(SCHEDULE_RPM, 50)[:, None]
    run_closed_loop(make_plant(cfg["plant"]), rec, schedule, len(schedule) - 1, rng_for(cfg["seed"], "bench"))
    first = np.array([p[3] for p in rec.problems])
    u_active = np.isclose(first, mcfg["u_min_v"], atol=1e-6) | np.isclose(first, mcfg["u_max_v"], atol=1e-6)

    replay = []
    for _ in range(5):
        mpc = build_controller(mcfg, model).mpc
        times = []
        for z0, r, d, _ in rec.problems:
            t0 = time.perf_counter()
            mpc.solve(z0, r, d)
            times.append(time.perf_counter() - t0)
        replay.append(np.median(times))

    prob, (z0, r, d), U, y_expr = cvxpy_problem(rec.c.mpc, mcfg)
    cv_times, diffs, y_active = [], [], 0
    for z, rr, dd, u0 in rec.problems:
        z0.value, r.value, d.value = z, float(rr.reshape(-1)[0]), float(dd.reshape(-1)[0])
        t0 = time.perf_counter()
        prob.solve(solver=cp.OSQP, eps_abs=1e-8, eps_rel=1e-8, polish=True, warm_start=True, max_iter=20000)
        cv_times.append(time.perf_counter() - t0)
        diffs.append(abs(U.value[0] - u0))
        y_active += bool(y_expr.value.max() >= mcfg["x_max_rpm"] - 1e-3)
    n = len(rec.problems)
    fast = min(replay)
    slow = np.median(cv_times)
    mpc = rec.c.mpc
    print(f"p3 MPC with {args.predictor}: lifted dimension {mpc.A.shape[0]}, horizon {mpc.N}, {n} steps")
    print(f"input bound active at {100 * u_active.mean():.0f} % of steps; output bound ({Y_MAX_RPM:g} RPM) "
          f"reached in the prediction at {100 * y_active / n:.0f} %")  # fmt: skip
    print(f"OSQP fast path, in the loop:   median {1e6 * np.median(rec.times):6.1f} us per step")
    medians = np.round(np.array(replay) * 1e6, 1)
    print(f"OSQP fast path, replayed (x5): median {1e6 * fast:6.1f} us per step (medians {medians})")
    print(f"cvxpy + OSQP (parametrised):   median {1e6 * slow:6.1f} us per step")
    print(f"speed-up {slow / fast:.0f}x; largest first-input difference {max(diffs):.1e} V")


if __name__ == "__main__":
    main()

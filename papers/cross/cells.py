"""One cell of the method-by-plant table: a method identified on a plant by its own paper's recipe, then run
on that plant's own task and on the family's staircase, with each task's metrics.

How a method meets a plant it was not written for: the plant is built by its own paper's ``make_plant``
and named by ``siso.SisoPlant`` (its ranges, units, sample time and task); the method takes from it only
what its paper's method takes from its own rig: the identification data its recipe collects (scaled to
the plant's input range), the input bounds of its MPC (and p3's output bounds), and the measurement and
reference each step. Everything else is the method's own paper's config, unchanged (weights, horizons,
lifts, network sizes, ridge rule).
"""

from __future__ import annotations

import numpy as np

from common.finite import SolverFailure
from common.simulate import Trajectory
from papers.cross import budgets, p2_siso, simc, siso, task_cells
from papers.cross import tuning as tuning_rules
from papers.cross.controllers import DoNothing, NameplateInverse, OffsetFree, rest_input
from papers.cross.effort import effort_metrics
from papers.cross.registry import METHODS, Method, family_of
from papers.p1_kmpc import experiments as p1
from papers.p1_kmpc.methods import NNInverse, NoStableRidge
from papers.p3_dc_motor import experiments as p3
from papers.p3_dc_motor.predictors import fit_koopman, fit_tf, predictor_parts


def p1_controller(method: Method, plant: siso.SisoPlant, p1cfg: dict, hold_samples: int, tuning: str):
    """p1's Method 1 (eq. 6 on p1's wire, ``NameplateInverse`` on a plant without its geometry), NN inverse
    or K-MPC, identified from the sweep on ``plant`` (Secs. III, IV-C, IV-D); on another plant the K-MPC's
    weights by ``tuning`` (``tuning.TUNINGS``)."""
    if method.own_name == "method1":
        return (p1.method1(p1cfg) if plant.paper == method.paper else NameplateInverse(plant)), {}
    sweep = siso.sweep_record(plant, p1cfg, hold_samples)
    if method.own_name == "nn":
        return NNInverse(p1.fit_nn(p1cfg, sweep)), excitation_notes(sweep["u"])
    model = p1.fit_model(p1cfg, sweep)
    mpc = p1cfg["mpc"] if plant.paper == method.paper else tuning_rules.p1_mpc(p1cfg, plant, tuning)
    cfg = {**p1cfg, "mpc": mpc}
    probe = p1.kmpc(cfg, model)  # its own solver, so the run's warm starts are not touched
    notes = spectral(np.abs(model.eigenvalues).max()) | excitation_notes(sweep["u"]) | {
        "command_per_measured_output": measurement_sensitivity(probe, plant)}  # fmt: skip
    return p1.kmpc(cfg, model), notes


def spectral(radius: float) -> dict[str, float]:
    """The identified model's spectral radius, and its distance below 1 (``model_spectral_gap``, negative
    above): a radius of 1 - 1e-10 prints as 1 to the table's digits, and whether a model is stable, or
    how slowly its slowest mode decays, is in the gap."""
    return {"model_spectral_radius": float(radius), "model_spectral_gap": 1.0 - float(radius)}


def measurement_sensitivity(ctl, plant: siso.SisoPlant) -> float:
    """How much K-MPC's command moves with the measured output (input units per output unit): asked for
    the reference at 3/4 of the output range with the output measured 1/10 of the range above and below it.
    0 means a static inverse of the reference (p1's ``inverse_maps`` asks the same on p1's plant). Rounded
    to 1e-6 of the input range per output range: the solver's tolerance is 1e-8, so below that it is noise."""
    (lo, hi), (u_lo, u_hi) = plant.y_range, plant.u_range
    r, d = lo + 0.75 * (hi - lo), 0.1 * (hi - lo)
    above, below = (float(ctl.step([r + s], [r])[0]) for s in (d, -d))
    unit = (u_hi - u_lo) / (hi - lo)  # input range per output range
    return round(abs(above - below) / (2 * d) / unit, 6) * unit


def p3_controller(method: Method, plant: siso.SisoPlant, p3cfg: dict, cross: dict, p2cfg: dict):
    """p3's Koopman_1-3 or TF model, fitted on the step record of ``plant`` (or, with ``recipes
    .step_excitation: multisine``, on p2's eq. (1) multi-sine scaled to the plant, as many samples), in the
    MPC of eq. (4) with the controller p3's Table II uses (MATLAB's defaults) and the plant's input and
    output bounds; on another plant its weights by ``cross["tuning"]`` (``tuning.TUNINGS``)."""
    if cross["recipes"]["step_excitation"] == "multisine":
        y, u = p2_siso.excitation_record(plant, p2cfg, p3cfg, cross["p2"])
    else:
        record = siso.step_record(plant, p3cfg)
        y, u = record.y[:, 0], record.u[:-1, 0]
    name = method.own_name
    model = fit_tf(y, u, plant.dt) if name == "TF" else fit_koopman(y, u, p3cfg["predictors"][name])
    mpc = p3cfg["mpc"] if plant.paper == method.paper else tuning_rules.p3_mpc(p3cfg, plant, cross["tuning"])
    parts = predictor_parts(model)
    radius = np.abs(np.linalg.eigvals(parts[0])).max()
    notes = spectral(radius) | excitation_notes(u)
    if name != "TF":
        notes |= regressor_notes(model.lift(y[:-1, None]), u[:, None])
    return p3.build_controller(mpc, mpc["paper_controller"], parts), notes


def excitation_notes(u: np.ndarray) -> dict[str, float]:
    """How many distinct input levels the identification record holds: 1 for p3's step, whose fit then
    cannot tell the input's effect from a constant (the budget table flags it)."""
    return {"identification_input_levels": float(len(np.unique(np.asarray(u, float))))}


def regressor_notes(lifted: np.ndarray, u: np.ndarray) -> dict[str, float]:
    """The rank of a Koopman fit's regressors [Psi(x_k) u_k] (p3 eq. 5's G) beside their count, and their
    condition number with each column scaled to unit norm (units do not enter it): a rank below the count
    or a condition near 1/eps leaves [A B] undetermined along some direction."""
    regressors = np.hstack([lifted, u])
    scaled = regressors / np.maximum(np.linalg.norm(regressors, axis=0), np.finfo(float).tiny)
    return {"regressor_rank": float(np.linalg.matrix_rank(regressors)),
            "regressor_columns": float(regressors.shape[1]),
            "regressor_condition": float(np.linalg.cond(scaled))}  # fmt: skip


def simc_controller(plant: siso.SisoPlant, p3cfg: dict):
    """The study's textbook PI (``simc``): a first-order-plus-dead-time model fitted to p3's step record on
    ``plant`` (the budget p3's methods identify on), tuned by SIMC; with the model and the gains."""
    record = siso.step_record(plant, p3cfg)
    u_rest = float(rest_input(plant)[0])
    try:
        model = simc.fopdt_step_fit(record.t, record.y[:, 0], float(record.u[0, 0]) - u_rest)
    except simc.StepFitFailure as e:
        raise siso.IdentificationFailure(f"the step test gives no first-order model: {e}", {}) from e
    kc, tau_i = simc.simc_gains(model, plant.dt)
    notes = excitation_notes(record.u[:-1, 0])
    notes |= {"fopdt_gain": model.gain, "fopdt_tau_s": model.tau_s, "fopdt_theta_s": model.theta_s,
             "pi_kc": kc, "pi_tau_i_s": tau_i}  # fmt: skip
    return simc.SimcPI(kc, tau_i, plant.dt, u_rest, plant.u_range), notes


def controller_on(method_name: str, plant: siso.SisoPlant, paper_cfgs: dict, cross: dict):
    """The method's controller identified on ``plant``, and what the identification reports."""
    method = METHODS[method_name]
    if method.recipe == "none":
        return DoNothing(rest_input(plant)), {}
    if method_name == "simc_pi":
        return simc_controller(plant, {**paper_cfgs["p3_dc_motor"], "seed": plant.cfg["seed"]})
    cfg = {**paper_cfgs[method.paper], "seed": plant.cfg["seed"]}
    if method.paper == "p1_kmpc":
        hold = cross["recipes"]["sweep_hold_samples"]
        ctl, notes = p1_controller(method, plant, cfg, hold, cross["tuning"])
        if not method.offset_free:
            return ctl, notes
        # the probe measured the inner inverse; behind the correction the command moves with the
        # measurement by construction (one for one through the model's inverse), so it is not tabled
        notes.pop("command_per_measured_output", None)
        return OffsetFree(ctl), notes
    if method.paper == "p2_narx_fuzzy":
        return p2_siso.controller(plant, cfg, cross["p2"], cross["relay_acceptance"])
    p2cfg = {**paper_cfgs["p2_narx_fuzzy"], "seed": plant.cfg["seed"]}  # eq. (1), where it replaces the step
    return p3_controller(method, plant, cfg, cross, p2cfg)


def run_cell(method_name: str, plant_name: str, paper_cfgs: dict, cross: dict, seed: int,
             models=None) -> dict:  # fmt: skip
    """The cell at ``seed``: {"metrics": {...}, "runs": {task: Trajectory}, "failure": ''}. ``failure`` says
    why a method could not be identified on the plant (no runs then) or why its MPC found no input in a
    task (that task has no run and no metrics); each run's metrics and its commands' effort
    (``effort.effort_metrics``); a metric a cell lacks at a seed is NaN in the tables. A
    task-space plant's cell is ``task_cells.run_cell``'s (``models``: p4's own networks, there)."""
    if family_of(plant_name) == "task_space":
        return task_cells.run_cell(method_name, plant_name, paper_cfgs, cross, seed, models)
    plant = siso.build_plant(plant_name, paper_cfgs, seed)
    own = METHODS[method_name].own_name
    budget = budgets.budget_metric(method_name, plant_name, paper_cfgs, cross)
    try:
        ctl, notes = controller_on(method_name, plant, paper_cfgs, cross)
    except (NoStableRidge, siso.IdentificationFailure) as e:
        measured = e.measured if isinstance(e, siso.IdentificationFailure) else {}
        return {"metrics": budget | measured, "runs": {}, "failure": f"identification: {e}"}
    stairs = cross["staircase"]
    tasks = {plant.task: (siso.own_reference(plant), siso.task_stream(plant, own)),
             "staircase": (siso.staircase_reference(plant, stairs),
                           siso.staircase_stream(stairs, own))}  # fmt: skip
    runs: dict[str, Trajectory] = {}
    failures = []
    for task, (reference, stream) in tasks.items():
        try:
            runs[task] = siso.run_task(plant, ctl, reference, stream)
        except SolverFailure as e:  # the method's MPC has no input to send on this plant: the cell's result
            failures.append(f"{task}: {e}")
    metrics = budget | notes
    rest = rest_input(plant)
    if plant.task in runs:
        metrics |= siso.own_metrics(plant, runs[plant.task])
        metrics |= effort_metrics(runs[plant.task].u, plant.u_range, rest)
    if "staircase" in runs:
        metrics |= siso.staircase_metrics(plant, runs["staircase"], stairs)
        metrics |= effort_metrics(runs["staircase"].u, plant.u_range, rest, "stairs_")
    return {"metrics": metrics, "runs": runs, "failure": "; ".join(failures)}

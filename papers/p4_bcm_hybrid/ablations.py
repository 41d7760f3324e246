"""p4's ablation tables (README): each reading of the text beside the method's, measured on the circle of
Sec. VI-A (0.33 Hz, closed and open loop), on the Lissajous or on the held-out factorial samples. The
method's own row is read from the main path runs (``main``: the registry's run name -> the run rule p4_path
saved), not run again; the other rows run their configuration here."""

from __future__ import annotations

import numpy as np

from papers.p4_bcm_hybrid import campaign, measures, path_plans, tracking, training
from papers.p4_bcm_hybrid.control import GAIN_RULES, POSTURE_SELECTIONS
from papers.p4_bcm_hybrid.plant import make_plant
from papers.p4_bcm_hybrid.registry import NETWORKS, RUNS

CIRCLE_HZ = 0.33


def main_run_name(path: str, closed: bool, hz: float) -> str:
    """The registry's name of the main run of ``path`` at ``hz``, open or closed loop (``RUNS``)."""
    return next(name for name, run in RUNS.items() if run == (path, "closed" if closed else "open", hz))


def circle_row(cfg: dict, nets: dict, closed: bool, name: str, main: dict | None = None) -> dict:
    """e_n range and mean |e_n|, and the 3-D tip error, of the circle at 0.33 Hz: run here, or read from
    the ``main`` runs (the method's own configuration)."""
    if main is None:
        run, _ = tracking.run_path(cfg, nets, path_plans.circle_path(cfg), CIRCLE_HZ, closed, name)
    else:
        run = main[main_run_name("circle", closed, CIRCLE_HZ)]
    e = measures.path_errors(cfg, "circle", run)["circle"]
    tip = np.linalg.norm(run["tips"] - run["targets"], axis=1)
    row = {"e_min": float(e.min()), "e_max": float(e.max()), "abs_e_mean": float(np.abs(e).mean()),
           "tip_error_mean_mm": float(tip.mean()), "tip_error_max_mm": float(tip.max())}  # fmt: skip
    if closed:
        row |= {
            "K_P_moved_rel": float(run["K_P_moved_rel"][-1]),
            "K_I_rel": float(run["K_I_rel"][-1]),
            "cond43_max": float(run["cond43"].max()),
            "cond44_max": float(run["cond44"].max()),
        }
    return row


def first_samples(cfg: dict, data: dict) -> dict:
    """The first ``data.ik_check_samples`` samples of a set (the IK checks solve eq. 9's selection per
    target; a few hundred targets measure a mean error to a few per cent)."""
    n = cfg["data"]["ik_check_samples"]
    return {k: v[:n] for k, v in data.items()}


def held_out_ik_mm(cfg: dict, nets: dict, val: dict) -> float:
    """The hybrid IK's own error on held-out factorial samples: the tip the simulated trunk takes at the
    IK's lengths (``tip_of_lengths``: sag included, no controller, no hysteresis) against the target."""
    ik, trunk = training.hybrid_ik(cfg, nets), make_plant(cfg["plant"])
    tips = first_samples(cfg, val)["tip"]
    return float(np.mean([np.linalg.norm(trunk.tip_of_lengths(ik.lengths(t)[0]) - t) for t in tips]))


def training_poses(cfg: dict, nets: dict, factorial: dict, sizes: dict, main: dict) -> list[dict]:
    """Item 1: NN_1-NN_3 trained on the rigid bodies' postures (the method; the workflow's networks and
    main runs) or on the PCC postures of the measured lengths (retrained here at the same sizes)."""
    train, val = campaign.factorial_split(factorial)
    rows = []
    for poses in training.TRAINING_POSES:
        c = {**cfg, "networks": {**cfg["networks"], "training_poses": poses}}
        if poses == cfg["networks"]["training_poses"]:
            rows.append({"row": poses, **ik_row(c, nets, val, f"poses_{poses}", main)})
            continue
        n = nets | {name: training.fit_sl_network(c, train, val, name, sizes[name]) for name in NETWORKS}
        rows.append({"row": poses, **ik_row(c, n, val, f"poses_{poses}")})
    return rows


def ik_row(
    cfg: dict, nets: dict, val: dict, tag: str, main: dict | None = None, held_out: float | None = None
) -> dict:
    """The held-out IK error (``held_out`` where it is known already) and the circle at 0.33 Hz open and
    closed loop (read from ``main`` if given)."""
    row = {"held_out_ik_mm": held_out_ik_mm(cfg, nets, val) if held_out is None else held_out}
    for closed, loop in ((False, "open"), (True, "closed")):
        row |= {f"{loop}_{k}": v for k, v in circle_row(cfg, nets, closed, f"{tag}_{loop}", main).items()}
    return row


def posture(cfg: dict, nets: dict, factorial: dict, main: dict) -> list[dict]:
    """Item 2: eq. (9)'s posture selection, each reading (the configured one: the main runs)."""
    _, val = campaign.factorial_split(factorial)
    rows = []
    for select in POSTURE_SELECTIONS:
        c = {**cfg, "networks": {**cfg["networks"], "posture_selection": select}}
        own = main if select == cfg["networks"]["posture_selection"] else None
        held_out = None
        if select == "nearest_previous":  # a held-out target has no previous posture: nearest_network's IK
            held_out = next(r["held_out_ik_mm"] for r in rows if r["row"] == "nearest_network")
        rows.append({"row": select, **ik_row(c, nets, val, f"posture_{select}", own, held_out)})
    return rows


def gains(cfg: dict, nets: dict, main: dict) -> list[dict]:
    """Item 3: the gain rule (eq. 19 accumulating, or reset each step) with the block-diagonal or full J
    (the configured pair: the main closed-loop circle)."""
    rows = []
    for rule in GAIN_RULES:
        for block in (True, False):
            ctrl = cfg["controller"]
            c = {**cfg, "controller": {**ctrl, "gain_rule": rule, "block_diagonal_jacobian": block}}
            own = main if (rule, block) == (ctrl["gain_rule"], ctrl["block_diagonal_jacobian"]) else None
            jac = "block_diagonal" if block else "full"
            rows.append({"row": f"{rule}_{jac}", "gain_rule": rule, "jacobian": jac,
                         **circle_row(c, nets, True, f"gains_{rule}_{jac}", own)})  # fmt: skip
    return rows


def mlp_budget_training(cfg: dict, factorial: dict, name: str, size: int) -> dict:
    """Table 1's momentum MLP of network ``name`` at its chosen ``size`` trained for ``mlp_budget_epochs``
    (the paper gives its MLPs' times, 85-137 s, not epochs), from Table 1's own random stream for that
    size: its MSEs (no time: the rule's benchmark has it)."""
    train, val = campaign.factorial_split(factorial)
    epochs = int(cfg["networks"]["mlp_budget_epochs"])
    c = {**cfg, "networks": {**cfg["networks"], "mlp_epochs": epochs, "hidden_min": size, "hidden_max": size}}
    row = training.table1_trainings(c, train, val, name, "MLP")[0]
    return {"network": name, "hidden": size, "epochs": epochs, "train_mse": row["train_mse"],
            "val_mse": row["val_mse"]}  # fmt: skip


def mlp_budget(cfg: dict, table1: list[dict], trainings: dict[str, list[dict]], longer: dict[str, dict]):
    """Table 1's momentum MLPs at their chosen sizes with the workflow's epoch budget (``mlp_epochs``: Table
    1's own training at that size, ``trainings``: each network's Table 1 MLP rows) and with
    ``mlp_budget_epochs`` (``longer``: ``mlp_budget_training`` per network), beside the SL network Table 1
    chose (no times: the table is committed and compared, and times are the machine's)."""
    chosen = {(r["network"], r["algorithm"]): r for r in table1}
    rows = []
    for name in NETWORKS:
        size = int(chosen[(name, "MLP")]["hidden"])
        table1_run = next(r for r in trainings[name] if int(r["hidden"]) == size)
        sl = float(chosen[(name, "SL")]["train_mse_1e5"])
        runs = ((cfg["networks"]["mlp_epochs"], table1_run), (longer[name]["epochs"], longer[name]))
        for epochs, run in runs:
            rows.append({"row": f"{name}_MLP_{int(epochs)}", "network": name, "hidden": size,
                         "epochs": int(epochs), "train_mse_1e5": 1e5 * run["train_mse"],
                         "val_mse_1e5": 1e5 * run["val_mse"], "sl_train_mse_1e5": sl,
                         "sl_beats_mlp": bool(sl < 1e5 * run["train_mse"])})  # fmt: skip
    return rows


def error_measures(cfg: dict, nets: dict, validation: dict, table2_run: dict, path_rows: dict) -> list[dict]:
    """Item 7: each error measure on the quantity the text computes it on, beside the previous reading."""
    on_run = measures.run_accuracy(cfg, table2_run)
    on_random = measures.random_target_accuracy(cfg, nets, first_samples(cfg, validation))

    def row(name, reading, value, previous, previous_value):
        return {"row": name, "paper_reading": reading, "value": value, "previous_reading": previous,
                "previous_value": previous_value}  # fmt: skip

    c, o = path_rows["circle_circle_closed_0.33"], path_rows["circle_circle_open_0.33"]
    rows = [
        row("table2_fk_mm", "mean FK error on the closed-loop circle at 0.33 Hz", on_run["fk_mm"],
            "mean FK error on random validation samples", on_random["fk_mm"]),
        row("table2_ik_mm", "mean tip error on the closed-loop circle at 0.33 Hz", on_run["ik_mm"],
            "PCC tip of the IK's lengths on random validation samples", on_random["ik_mm"]),
        row("circle_closed_minus_open", "mean |e_n| closed - open (circle, 0.33 Hz)",
            c["abs_e_mean"] - o["abs_e_mean"], "mean 3-D tip error closed - open [mm]",
            c["tip_error_mean_mm"] - o["tip_error_mean_mm"]),
        row("within_1_5_percent_mm", "largest radial error of every path at 0.33 Hz [mm]",
            max(path_rows[k]["radial_error_max_mm"] for k in measures.WITHIN_ROWS),
            "largest 3-D tip error on the circle at 0.33 Hz [mm]", c["tip_error_max_mm"]),
    ]  # fmt: skip
    return rows


#: the sway mode as configured, and stiffened out of the way (a 50 Hz mode deflects by a / w^2: nothing)
SWAY_SETTINGS = {"configured": {}, "no_sway": {"sway_frequency_hz": 50.0}}


def base_commands(run: dict, dt: float) -> np.ndarray:
    """The base's (x, y) command of every control period of a path run (``run_path``: each point, the
    first repeated over the untimed preposition steps, held for one update step)."""
    n = tracking.steps_per_update(run, dt)
    base = np.asarray(run["base"], float)
    return np.repeat(np.vstack([np.repeat(base[:1], int(run["preposition_steps"]), axis=0), base]), n, axis=0)


def sway_under(plant_cfg: dict, commands: np.ndarray) -> np.ndarray:
    """The tip's sway (x, y) [mm] after each control period (the state before the first included) of the
    ``plant_cfg`` trunk's base and sway, from rest, under ``commands``: the plant's own update of them
    (``move_base`` and the one-period ``advance_base`` its ``step`` makes), without its bellows."""
    trunk = make_plant(plant_cfg)
    sway = [trunk.sway_xy]
    for c in commands:
        trunk.move_base(c)
        trunk.advance_base()
        sway.append(trunk.sway_xy)
    return np.array(sway)


def with_sway(run: dict, plant_cfg: dict) -> dict:
    """The path run ``run`` with the tip's sway of the ``plant_cfg`` model in place of its own: the sway
    does not enter the loop (the PI closes on the bellows' lengths and the IK on the target; the OptiTrack
    only measures the tip, whose rigid body the sway displaces in x, y), so the same run, the same sensor
    noise included, measures the tips moved by the difference of the two sways at each update step's end
    (tested against a run of the loop)."""
    dt = plant_cfg["sample_time_s"]
    sway, ends = sway_under(plant_cfg, base_commands(run, dt)), tracking.update_step_ends(run, dt)
    tips = np.array(run["tips"], float)
    tips[:, :2] += sway[ends] - np.asarray(run["sway_mm"])[ends]
    return {**run, "tips": tips, "sway_mm": sway}


def base_motion(cfg: dict, main: dict) -> list[dict]:
    """Item 6: the Lissajous, whose base moves most (Sec. VI-C blames its errors on the base's
    acceleration), closed loop at both update rates, with the tip's sway mode (the main runs, whose
    ``sway_mm`` rule p4_path keeps) and without it: the same runs, the sway of the stiffened mode in place
    of the configured one's (``with_sway``), so that the sway is the only thing that changes."""
    rows = []
    for name, change in SWAY_SETTINGS.items():
        c = {**cfg, "plant": {**cfg["plant"], **change}}
        for hz in (0.5, CIRCLE_HZ):
            run = main[main_run_name("lissajous", True, hz)]
            if change:
                run = with_sway(run, c["plant"])
            e = measures.path_errors(c, "lissajous", run)["lissajous"]
            sway = np.linalg.norm(run["sway_mm"], axis=1)
            n = tracking.steps_per_update(run, c["plant"]["sample_time_s"])
            rows.append({"row": f"{name}_{hz}", "update_hz": hz, "abs_e_mean": float(e.mean()),
                         "abs_e_max": float(e.max()), "sway_max_mm": float(sway.max()),
                         "sway_at_step_ends_max_mm": float(sway[n::n].max())})  # fmt: skip
    return rows

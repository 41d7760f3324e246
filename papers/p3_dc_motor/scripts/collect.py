"""Rule p3_collect: the step-response record of Sec. III-A (Fig. 7), saved and recorded."""

from common.recording import log_trajectory, open_recording, send_blueprint
from common.workflow import rule_logger, stage
from papers.p3_dc_motor.experiments import collect_step


def main(smk):
    log = rule_logger(smk)
    with stage(log, "step response, 10 s at full duty"):
        traj = collect_step(smk.params.cfg)
    traj.save(smk.output.data)
    log.info(
        "final measured speed %.2f RPM, true %.2f RPM", traj.y[-1, 0], traj.extras["output_speed_rpm"][-1]
    )
    rec = open_recording(smk.output.rrd, "p3_dc_motor")
    base = "/step_response/open_loop"
    true_state = {"output_speed_rpm": "true speed", "current_a": "armature current"}
    paths = log_trajectory(rec, base, traj, true_state)
    speed, current = paths["extras"]
    send_blueprint(
        rec,
        {"speed [RPM]": [*paths["outputs"], speed], "input [V]": paths["inputs"], "current [A]": [current]},
    )
    rec.flush()


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

"""Rule p3_collect: the step-response record of Sec. III-A (Fig. 7), saved and recorded."""

from common.recording import log_series, open_recording, send_blueprint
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
    log_series(rec, f"{base}/measured_speed_rpm", traj.t, traj.y, "measured speed [RPM]")
    log_series(rec, f"{base}/true_speed_rpm", traj.t, traj.extras["output_speed_rpm"], "true speed [RPM]")
    log_series(rec, f"{base}/input_v", traj.t[:-1], traj.u[:-1], "input [V]")
    log_series(rec, f"{base}/current_a", traj.t, traj.extras["current_a"], "armature current [A]")
    send_blueprint(
        rec,
        {
            "speed [RPM]": [f"{base}/measured_speed_rpm", f"{base}/true_speed_rpm"],
            "input [V]": [f"{base}/input_v"],
            "current [A]": [f"{base}/current_a"],
        },
    )
    rec.flush()


if "snakemake" in globals():
    main(snakemake)  # noqa: F821

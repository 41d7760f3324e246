"""A real SLURM cluster for the workflow: start a one-node cluster on this machine from Debian's packages
(munge, slurmctld and slurmd on localhost, no accounting storage), run p3's seed sweep and the first chunk
of its consistency samples (60 rows, one job) through `profiles/slurm` in a clean clone, check that the
sweep's tables equal the committed ones bit for bit and that the chunk's first row is p3's seed row called
directly at that sample (``tests/test_consistency.py``, run in the clone), and stop every process it
started, by its id (`bash run.sh slurm-test`; needs `apt-get install slurm-wlm munge`).

Without accounting storage `sacct` knows no jobs, so the executor's status check uses `squeue`
(`--slurm-status-command squeue`), and jobs are submitted without an account (`--slurm-no-account`).
"""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
TABLES = ["results/p3_dc_motor/tables/seed_sweep.csv", "results/p3_dc_motor/tables/seed_summary.csv"]
#: p3's seed sweep, and the chunk job that writes its first consistency sample (a file target: one chunk only)
TARGETS = ["p3_seeds", "results/consistency/p3_dc_motor/sample_0.json"]
#: the test, run in the clone, that compares that sample's row with the seed row called directly
CHUNK_TEST = (
    "tests/test_consistency.py::test_a_samples_row_in_the_sweep_is_the_seed_row_called_at_that_sample"
)
SYSTEM_CONF = Path("/etc/slurm/slurm.conf")


def slurm_conf(tmp: Path, host: str, node_line: str) -> str:
    """A one-node cluster: controller and node on this host, state and logs under ``tmp``."""
    return f"""ClusterName=replication
SlurmctldHost={host}
AuthType=auth/munge
AuthInfo=socket={tmp}/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation={tmp}/state
SlurmdSpoolDir={tmp}/spool
SlurmctldPidFile={tmp}/slurmctld.pid
SlurmdPidFile={tmp}/slurmd.pid
SlurmctldLogFile={tmp}/slurmctld.log
SlurmdLogFile={tmp}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
{node_line} State=UNKNOWN
PartitionName=debug Nodes={host} Default=YES MaxTime=INFINITE State=UP
"""


def need(*tools: str) -> None:
    missing = [t for t in tools if shutil.which(t) is None]
    if missing:
        raise SystemExit(f"missing {missing}: apt-get install slurm-wlm munge (Debian's packages)")


def wait_for(check, what: str, timeout_s: float = 60.0) -> None:
    end = time.time() + timeout_s
    while time.time() < end:
        if check():
            return
        time.sleep(1.0)
    raise SystemExit(f"timed out waiting for {what}")


def main() -> int:
    need("munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo")
    tmp = Path(tempfile.mkdtemp(prefix="slurm-test-"))
    for d in ("state", "spool", "log"):
        (tmp / d).mkdir()
    host = socket.gethostname()
    node_line = subprocess.run(
        ["slurmd", "-C"], capture_output=True, text=True, check=True
    ).stdout.splitlines()[0]
    (tmp / "slurm.conf").write_text(slurm_conf(tmp, host, node_line))
    env = {**os.environ, "SLURM_CONF": str(tmp / "slurm.conf")}
    # a batch job's own srun (the executor's job step) reads the default path, not SLURM_CONF: the config
    # goes there for the test's duration, never over a site's own
    if SYSTEM_CONF.exists():
        raise SystemExit(
            f"{SYSTEM_CONF} exists: this machine has a SLURM setup; run the sweep with profiles/slurm"
        )
    SYSTEM_CONF.parent.mkdir(parents=True, exist_ok=True)
    shutil.copy(tmp / "slurm.conf", SYSTEM_CONF)
    started: list[subprocess.Popen] = []
    try:
        key = Path("/etc/munge/munge.key")
        if not key.exists():
            raise SystemExit("no /etc/munge/munge.key: the munge package creates it on install")
        munged = ["munged", "--foreground", "--force", f"--socket={tmp}/munge.socket", f"--key-file={key}",
                  f"--pid-file={tmp}/munged.pid", f"--log-file={tmp}/log/munged.log",
                  f"--seed-file={tmp}/munge.seed"]  # fmt: skip
        started.append(subprocess.Popen(munged, env=env))
        wait_for(lambda: (tmp / "munge.socket").exists(), "munged's socket")
        started.append(subprocess.Popen(["slurmctld", "-D", "-f", str(tmp / "slurm.conf")], env=env))
        started.append(subprocess.Popen(["slurmd", "-D", "-f", str(tmp / "slurm.conf")], env=env))

        def node_idle() -> bool:
            out = subprocess.run(["sinfo", "-h", "-o", "%t"], env=env, capture_output=True, text=True)
            return out.returncode == 0 and out.stdout.strip().startswith("idle")

        wait_for(node_idle, "the node to come up idle")
        print(f"cluster up: {node_line}", flush=True)
        clone = tmp / "clone"
        subprocess.run(["git", "clone", "-q", str(REPO), str(clone)], check=True)
        cmd = [sys.executable, "-m", "snakemake", *TARGETS, "--workflow-profile", "profiles/slurm",
               "--slurm-no-account", "--slurm-status-command", "squeue",
               "--slurm-init-seconds-before-status-checks", "5",
               "--default-resources", "slurm_partition=debug", "mem_mb=1000", "runtime=30", "cpus_per_task=1",
               "--jobs", "2", "--latency-wait", "10", "--seconds-between-status-checks", "3"]  # fmt: skip
        start = time.time()
        if subprocess.run(cmd, cwd=clone, env=env).returncode != 0:
            for log in sorted((clone / ".snakemake" / "slurm_logs").rglob("*.log"))[:2]:
                print(f"--- {log.relative_to(clone)}:\n" + "\n".join(log.read_text().splitlines()[-25:]))
            print("--- slurmd.log:\n" + "\n".join((tmp / "slurmd.log").read_text().splitlines()[-15:]))
            return 1
        print(f"{' and '.join(TARGETS)} through SLURM: {time.time() - start:.0f} s", flush=True)
        differ = [t for t in TABLES if (clone / t).read_bytes() != (REPO / t).read_bytes()]
        if differ:
            print(f"the SLURM run's tables differ from the committed ones: {differ}")
            return 1
        print(f"the SLURM run's tables equal the committed ones bit for bit: {TABLES}")
        chunk = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", CHUNK_TEST],
                               cwd=clone, env=env)  # fmt: skip
        if chunk.returncode != 0:
            print("the SLURM chunk's first consistency row differs from p3's seed row called at that sample")
            return 1
        print("the SLURM chunk's first consistency row equals p3's seed row called at that sample")
        return 0
    finally:
        subprocess.run(["scancel", "--user", os.environ.get("USER", "root")], env=env, capture_output=True)
        for proc in reversed(started):
            proc.terminate()
            try:
                proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                proc.kill()
        SYSTEM_CONF.unlink(missing_ok=True)
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())

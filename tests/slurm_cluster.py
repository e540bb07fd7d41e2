"""A private one-node SLURM cluster on localhost, for the test of the SLURM profile.

``with local_slurm() as cluster:`` gives a running slurmctld and slurmd (and munged,
where none answers yet) configured for this machine alone, and stops every daemon it
started when the block ends, also when the block raises. Where SLURM cannot be had
(no ``slurmctld`` and no way to install it, not root, a SLURM configuration already on
the machine) it raises :class:`SlurmUnavailable`, which the test turns into a skip.

What it writes outside its temporary directory, and why:

- the Debian packages ``slurm-wlm`` and ``munge`` (``apt-get``), when ``slurmctld`` is
  missing;
- ``/etc/munge/munge.key`` when missing, and ``/run/munge`` for munged's socket;
- ``/etc/slurm/slurm.conf``, a symbolic link to the temporary configuration, removed
  again on exit. ``SLURM_CONF`` alone is not enough: inside a job, the executor
  plugin's job step (snakemake-executor-plugin-slurm-jobstep 0.6) drops every
  ``SLURM_*`` variable but the job's identity before it calls ``srun``, so that
  ``srun`` only finds the configuration at the compiled-in default path.

One cluster at a time per machine: a lock file serialises concurrent test runs.
"""

from __future__ import annotations

import fcntl
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time
from collections.abc import Iterator
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass
from pathlib import Path

#: where Debian's SLURM client commands look for their configuration by default
DEFAULT_CONF = Path("/etc/slurm/slurm.conf")
MUNGE_KEY = Path("/etc/munge/munge.key")
MUNGE_RUN = Path("/run/munge")
#: prefix of the temporary directories (also marks a default-path link as ours)
PREFIX = "fibrepro-slurm-"
LOCK = Path(tempfile.gettempdir()) / "fibrepro-slurm.lock"
PARTITION = "debug"


class SlurmUnavailable(RuntimeError):
    """SLURM cannot be run here; the message says why (the test is skipped with it)."""


@dataclass(frozen=True)
class Cluster:
    """A running localhost cluster: pass ``env`` to every SLURM client you start."""

    conf: Path
    directory: Path
    node: str
    partition: str
    env: dict[str, str]

    def run(self, *args: str, check: bool = True) -> subprocess.CompletedProcess:
        """Run a SLURM client command (``sinfo``, ``squeue``, ...) against this cluster."""
        return subprocess.run(list(args), capture_output=True, text=True, check=check,
                              timeout=30, env={**os.environ, **self.env})

    def logs(self, lines: int = 40) -> str:
        """The last lines of each daemon's log, for failure messages."""
        parts = []
        for log in sorted(self.directory.glob("*.log")):
            text = log.read_text(errors="replace").splitlines()[-lines:]
            parts.append(f"--- {log.name}\n" + "\n".join(text))
        return "\n".join(parts)


def _sh(*args: str, timeout: float = 30) -> subprocess.CompletedProcess:
    return subprocess.run(list(args), capture_output=True, text=True, timeout=timeout)


def ensure_installed() -> None:
    """Install Debian's slurm-wlm and munge if slurmctld is missing; else raise why not."""
    if os.environ.get("FIBREPRO_SKIP_SLURM"):
        raise SlurmUnavailable("FIBREPRO_SKIP_SLURM is set")
    if os.geteuid() != 0:
        raise SlurmUnavailable("a private SLURM cluster needs root (SlurmUser=root, munged)")
    if shutil.which("slurmctld") is None:
        if shutil.which("apt-get") is None:
            raise SlurmUnavailable("slurmctld is not installed and there is no apt-get")
        env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
        for cmd in (["apt-get", "update", "-qq"],
                    ["apt-get", "install", "-y", "-qq", "--no-install-recommends",
                     "slurm-wlm", "munge"]):
            done = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=900)
            if done.returncode != 0:
                raise SlurmUnavailable(f"{' '.join(cmd)} failed: {done.stderr[-800:]}")
    for tool in ("slurmctld", "slurmd", "munged", "munge", "unmunge", "sinfo", "sbatch",
                 "squeue", "srun"):
        if shutil.which(tool) is None:
            raise SlurmUnavailable(f"{tool} is not installed")


def _munge_answers() -> bool:
    try:
        cred = _sh("munge", "-n", timeout=10)
        if cred.returncode != 0:
            return False
        return subprocess.run(["unmunge"], input=cred.stdout, capture_output=True,
                              text=True, timeout=10).returncode == 0
    except (OSError, subprocess.SubprocessError):
        return False


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _real_memory_mb() -> int:
    """Memory to announce for the node: 90 % of MemTotal, so slurmd never finds less."""
    for line in Path("/proc/meminfo").read_text().splitlines():
        if line.startswith("MemTotal:"):
            return int(int(line.split()[1]) / 1024 * 0.9)
    raise SlurmUnavailable("no MemTotal in /proc/meminfo")


def slurm_conf(directory: Path, node: str, cpus: int, memory_mb: int) -> str:
    """A slurm.conf for one node on localhost, with no accounting at all."""
    return "\n".join([
        "# written by tests/slurm_cluster.py for one test run; removed afterwards",
        "ClusterName=fibrepro-test",
        f"SlurmctldHost={node}(127.0.0.1)",
        f"SlurmctldPort={_free_port()}",
        f"SlurmdPort={_free_port()}",
        "SlurmUser=root",
        "SlurmdUser=root",
        "AuthType=auth/munge",
        "CredType=cred/munge",
        "MpiDefault=none",
        "ProctrackType=proctrack/linuxproc",
        "TaskPlugin=task/none",
        "SelectType=select/cons_tres",
        "SelectTypeParameters=CR_Core_Memory",
        "SchedulerType=sched/backfill",
        # no slurmdbd: sacct can only answer "accounting storage is disabled"
        "AccountingStorageType=accounting_storage/none",
        "JobAcctGatherType=jobacct_gather/none",
        "JobCompType=jobcomp/none",
        # slurmctld keeps finished jobs this long, so `squeue --states=all` sees them end
        "MinJobAge=300",
        "ReturnToService=2",
        f"StateSaveLocation={directory / 'state'}",
        f"SlurmdSpoolDir={directory / 'spool'}",
        f"SlurmctldPidFile={directory / 'slurmctld.pid'}",
        f"SlurmdPidFile={directory / 'slurmd.pid'}",
        f"SlurmctldLogFile={directory / 'slurmctld.log'}",
        f"SlurmdLogFile={directory / 'slurmd.log'}",
        f"NodeName={node} NodeAddr=127.0.0.1 CPUs={cpus} RealMemory={memory_mb} State=UNKNOWN",
        f"PartitionName={PARTITION} Nodes={node} Default=YES MaxTime=INFINITE State=UP",
        "",
    ])


def _stop(proc: subprocess.Popen, name: str, grace: float = 20) -> None:
    """SIGTERM the daemon (and its process group), SIGKILL what is left after ``grace``."""
    for sig, wait in ((signal.SIGTERM, grace), (signal.SIGKILL, 10)):
        if proc.poll() is not None:
            break
        try:
            os.killpg(proc.pid, sig)  # each daemon leads its own session (start_new_session)
        except ProcessLookupError:
            break
        try:
            proc.wait(timeout=wait)
        except subprocess.TimeoutExpired:
            continue
    # children of the daemon (slurmscriptd, a slurmstepd) share its process group
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    if proc.poll() is None:
        raise RuntimeError(f"{name} (pid {proc.pid}) did not stop")


def _start(stack: ExitStack, name: str, cmd: list[str], log: Path, **kwargs) -> None:
    out = log.open("ab")
    stack.callback(out.close)
    proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL, start_new_session=True, **kwargs)
    stack.callback(_stop, proc, name)
    time.sleep(0.5)
    if proc.poll() is not None:
        raise RuntimeError(f"{name} exited at once ({proc.returncode}): "
                           f"{log.read_text(errors='replace')[-1500:]}")


def _start_munged(stack: ExitStack, directory: Path) -> None:
    if _munge_answers():
        return  # a munged already runs here: use it, and leave it running
    if not MUNGE_KEY.exists():
        MUNGE_KEY.parent.mkdir(parents=True, exist_ok=True)
        MUNGE_KEY.write_bytes(os.urandom(1024))
        shutil.chown(MUNGE_KEY, "munge", "munge")
        MUNGE_KEY.chmod(0o400)
    for folder in (MUNGE_RUN, Path("/var/lib/munge"), Path("/var/log/munge")):
        folder.mkdir(parents=True, exist_ok=True)
        shutil.chown(folder, "munge", "munge")
    MUNGE_RUN.chmod(0o755)
    # no systemd here: start munged in the foreground as the munge user
    _start(stack, "munged", [shutil.which("munged"), "--foreground"],
           directory / "munged.out", user="munge", group="munge")
    _wait(_munge_answers, 15, "munged does not answer")


def _wait(ready, seconds: float, message: str, details=lambda: "") -> None:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if ready():
            return
        time.sleep(0.5)
    raise RuntimeError(f"{message} after {seconds:.0f} s\n{details()}")


def _link_default_conf(stack: ExitStack, conf: Path) -> None:
    if DEFAULT_CONF.is_symlink() and PREFIX in os.readlink(DEFAULT_CONF):
        DEFAULT_CONF.unlink()  # left behind by an earlier run that was killed
    if DEFAULT_CONF.exists() or DEFAULT_CONF.is_symlink():
        raise SlurmUnavailable(f"{DEFAULT_CONF} exists: this machine has a SLURM "
                               "configuration of its own, so no private cluster is started")
    if not DEFAULT_CONF.parent.is_dir():
        DEFAULT_CONF.parent.mkdir(parents=True)
        stack.callback(DEFAULT_CONF.parent.rmdir)
    DEFAULT_CONF.symlink_to(conf)
    stack.callback(DEFAULT_CONF.unlink, missing_ok=True)


@contextmanager
def _machine_lock(seconds: float = 900) -> Iterator[None]:
    with LOCK.open("w") as handle:
        deadline = time.monotonic() + seconds
        while True:
            try:
                fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                if time.monotonic() > deadline:
                    raise SlurmUnavailable(f"{LOCK} stayed locked by another test run"
                                           ) from None
                time.sleep(2)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


@contextmanager
def local_slurm(startup_s: float = 60) -> Iterator[Cluster]:
    """Start munged (if needed), slurmctld and slurmd; stop them all on exit."""
    ensure_installed()
    with _machine_lock(), ExitStack() as stack:
        directory = Path(tempfile.mkdtemp(prefix=PREFIX))
        stack.callback(shutil.rmtree, directory, ignore_errors=True)
        for sub in ("state", "spool"):
            (directory / sub).mkdir()
        node = socket.gethostname().split(".")[0]
        cpus = len(os.sched_getaffinity(0))
        conf = directory / "slurm.conf"
        conf.write_text(slurm_conf(directory, node, cpus, _real_memory_mb()))
        _link_default_conf(stack, conf)
        env = {"SLURM_CONF": str(conf)}
        daemon_env = {**os.environ, **env}
        cluster = Cluster(conf=conf, directory=directory, node=node, partition=PARTITION,
                          env=env)

        # ExitStack unwinds in reverse: jobs cancelled, slurmd, slurmctld, munged stopped
        _start_munged(stack, directory)
        _start(stack, "slurmctld", ["slurmctld", "-D", "-f", str(conf)],
               directory / "slurmctld.out", env=daemon_env)
        _wait(lambda: cluster.run("scontrol", "ping", check=False).returncode == 0,
              startup_s, "slurmctld does not answer", cluster.logs)
        _start(stack, "slurmd", ["slurmd", "-D", "-f", str(conf), "-N", node],
               directory / "slurmd.out", env=daemon_env)
        stack.callback(_cancel_jobs, cluster)

        def idle() -> bool:
            state = cluster.run("sinfo", "-h", "-N", "-n", node, "-o", "%t", check=False)
            return state.stdout.strip() == "idle"

        _wait(idle, startup_s, f"node {node} is not idle", cluster.logs)
        yield cluster


def processes_using(directory: Path) -> list[str]:
    """Command lines of running processes that name ``directory`` (none after exit)."""
    found = []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            cmdline = (proc / "cmdline").read_bytes().replace(b"\0", b" ").decode()
        except OSError:
            continue
        if str(directory) in cmdline:
            found.append(f"{proc.name}: {cmdline.strip()}")
    return found


def _cancel_jobs(cluster: Cluster) -> None:
    """Cancel whatever is still queued or running, so slurmd stops with no job steps."""
    try:
        cluster.run("scancel", "--full", "--partition", cluster.partition, check=False)
        queued = cluster.run("squeue", "-h", "-t", "PD,R,CG", "-o", "%i", check=False)
        if queued.stdout.strip():
            time.sleep(3)
    except (OSError, subprocess.SubprocessError):
        pass

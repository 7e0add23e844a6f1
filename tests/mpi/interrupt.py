"""Issue 23, item 7: SIGINT to a run under mpirun -n 2. Usage: interrupt.py TVSOLVE MPIEXEC [FLAGS]

Signalled, mpirun aborts the job: SIGCONT, a second, SIGTERM to every rank, a second, SIGKILL.
The ranks stop at the same sample; they used to print their summary and then wait in
MPI_Finalize (PMIx_Finalize), which the aborting launcher no longer answers, until the SIGKILL.
Each rank now leaves with 130 before it. mpirun itself then exits 1: Open MPI's rule for a job it
aborted (it refuses to forward SIGINT, ess_base_forward_signals). A SIGINT to a rank instead
(a scheduler's, a user's kill) stops every rank at one sample, and mpirun exits 130.

A rank's exit status is read from /proc while it is a zombie, polled every millisecond. mpirun
reaps its ranks after the second before SIGKILL, which it sleeps, but a rank slower than that
second to leave (a loaded machine) may be reaped before a poll sees it: such a rank is 'not seen'.
At least one rank must be seen, and every rank seen must have exited 130 (a rank killed by the
SIGKILL reads as 'signal 9').

The second before SIGKILL is Open MPI's odls_base_sigkill_timeout; the test gives it 5 s: on a
machine loaded tenfold a rank's last sample, its trace and its summary took more than one second
(killed, 'signal 9'), and a rank that waits in MPI_Finalize is killed at 5 s as surely as at 1.
"""

import os
import signal
import subprocess
import sys
import tempfile
import time

TVSOLVE, MPIEXEC, FLAGS = os.path.abspath(sys.argv[1]), sys.argv[2], sys.argv[3:]
RUN = ["run", "--problem", "grid-linear", "--set", "n=10000", "--backend", "petsc", "--tf", "1000"]


def children(pid):
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                fields = open(f"/proc/{entry}/stat").read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                found.append(int(entry))
    return found


def start(folder):
    launcher = subprocess.Popen(
        [MPIEXEC, "-n", "2", *FLAGS, TVSOLVE, *RUN, "--trace", "t.csv"],
        cwd=folder,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        env={**os.environ, "OMPI_MCA_odls_base_sigkill_timeout": "5"},
    )
    ranks = []
    for _ in range(600):  # both ranks started and past their first samples
        ranks = [r for r in children(launcher.pid) if "tvsolve" in open(f"/proc/{r}/cmdline").read()]
        if len(ranks) == 2:
            break
        time.sleep(0.05)
    assert len(ranks) == 2, f"mpirun started {ranks}"
    time.sleep(3)
    return launcher, ranks


def exit_statuses(launcher, ranks):
    """Each rank's exit status (or 'signal N'), read while it is a zombie; mpirun's status."""
    seen = {}
    while launcher.poll() is None:
        for r in ranks:
            try:
                fields = open(f"/proc/{r}/stat").read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if fields[0] == "Z" and r not in seen:
                code = int(fields[49])
                seen[r] = code >> 8 if code & 0x7F == 0 else f"signal {code & 0x7F}"
        time.sleep(0.001)
    return [seen.get(r, "not seen") for r in ranks], launcher.wait(timeout=60)


def check(condition, what, out):
    if not condition:
        print(f"FAILED: {what}\n{out}")
        sys.exit(1)


with tempfile.TemporaryDirectory() as folder:
    launcher, ranks = start(folder)
    launcher.send_signal(signal.SIGINT)
    statuses, code = exit_statuses(launcher, ranks)
    out = launcher.stdout.read()
    seen = [s for s in statuses if s != "not seen"]
    check(seen and all(s == 130 for s in seen),
          f"SIGINT to mpirun: the ranks exited {statuses}, not 130", out)
    check(code == 1, f"SIGINT to mpirun: mpirun exited {code} (Open MPI's own is 1)", out)
    check(out.count("tvsolve: interrupted — interrupted before the sample at k = ") == 1,
          "one summary, from rank 0", out)
    check(os.path.exists(os.path.join(folder, "t.csv")), "the trace so far is written", out)
    print(f"SIGINT to mpirun: the ranks exit {statuses}, mpirun 1")

with tempfile.TemporaryDirectory() as folder:
    launcher, ranks = start(folder)
    os.kill(ranks[1], signal.SIGINT)  # one rank only: both stop at one sample
    statuses, code = exit_statuses(launcher, ranks)
    out = launcher.stdout.read()
    check(code == 130, f"SIGINT to a rank: mpirun exited {code}, not 130", out)
    check(out.count("tvsolve: interrupted — interrupted before the sample at k = ") == 1,
          "one summary, from rank 0", out)
    print("SIGINT to a rank: mpirun exits 130")

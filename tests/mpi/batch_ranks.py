#!/usr/bin/env python3
"""`tvsolve batch` under mpirun -n 3 (ctest, tests/mpi/CMakeLists.txt).

The ranks share the runs and rank 0 alone prints the summary and writes the CSV, which is the
one-process CSV byte for byte; a shard run under mpirun -n 3 is the same shard run in one
process; ranks given different batches (an MPMD launch), and a problem spread over the
ranks, end every rank with exit code 2 and one line, no CSV written.

Usage: batch_ranks.py TVSOLVE MPIEXEC [MPIEXEC FLAGS...]
"""
import os
import subprocess
import sys
import tempfile

tvsolve, mpiexec, flags = sys.argv[1], sys.argv[2], sys.argv[3:]
batch = ["batch", "--problem", "random-smooth", "--set", "m=3", "--set", "n=5", "--noise",
         "gaussian:0,1", "--tf", "1", "--runs", "7", "--grid", "theta=0.2,0.4", "--noise.seed", "3"]
failures = []


def call(command, cwd, code=0):
    done = subprocess.run(command, cwd=cwd, capture_output=True, text=True, timeout=240)
    if done.returncode != code:
        failures.append(f"{' '.join(command)} exited {done.returncode}, not {code}:\n"
                        f"{done.stdout}\n{done.stderr}")
    return done


def read(path):
    with open(path, "rb") as f:
        return f.read()


with tempfile.TemporaryDirectory() as work:
    call([tvsolve, *batch, "--threads", "2", "--out", "one.csv"], work)
    call([tvsolve, *batch, "--threads", "1", "--shard", "2/3", "--out", "shard-one.csv"], work)
    ranks = os.path.join(work, "ranks")
    os.mkdir(ranks)
    done = call([mpiexec, "-n", "3", *flags, tvsolve, *batch, "--threads", "1", "--out",
                 "ranks.csv"], ranks)
    if done.stdout.count("tvsolve batch:") != 1 or "14 runs on 3 ranks, 3 threads in all" not in done.stdout:
        failures.append(f"expected one summary from rank 0, of 14 runs on 3 ranks:\n{done.stdout}")
    if sorted(os.listdir(ranks)) != ["ranks.csv"]:
        failures.append(f"expected rank 0's ranks.csv alone, found {sorted(os.listdir(ranks))}")
    elif read(os.path.join(ranks, "ranks.csv")) != read(os.path.join(work, "one.csv")):
        failures.append("the CSV of 3 ranks differs from the one-process CSV")
    # A shard over the ranks: the slice of a slice.
    call([mpiexec, "-n", "3", *flags, tvsolve, *batch, "--shard", "2/3", "--out", "shard.csv"],
         work)
    if not os.path.exists(os.path.join(work, "shard.csv")):
        failures.append("shard 2/3 on 3 ranks wrote no shard.csv")
    elif read(os.path.join(work, "shard.csv")) != read(os.path.join(work, "shard-one.csv")):
        failures.append("shard 2/3 on 3 ranks differs from shard 2/3 in one process")

    # Ranks that run different batches stop before any run, every one of them.
    mixed = os.path.join(work, "mixed")
    os.mkdir(mixed)
    command = [mpiexec, *flags]
    for i, seed in enumerate(["3", "3", "4"]):  # rank 2's noise seed differs
        command += ([":"] if i else []) + ["-n", "1", tvsolve, *batch[:-1], seed, "--out",
                                           "m.csv"]
    done = call(command, mixed, code=2)
    errors = [line for line in done.stderr.splitlines() if "tvsolve: error:" in line]
    if len(errors) != 1 or "the MPI ranks run different batches: rank 2's differs" not in errors[0]:
        failures.append(f"mixed batches: expected one line naming rank 2:\n{done.stderr}")
    if os.listdir(mixed):
        failures.append(f"mixed batches left {os.listdir(mixed)}")
    # A problem that mpirun spreads over the ranks is not a batch's.
    done = call([mpiexec, "-n", "3", *flags, tvsolve, "batch", "--problem", "grid-linear", "--set",
                 "n=100", "--tf", "0.1", "--out", "g.csv"], mixed, code=2)
    errors = [line for line in done.stderr.splitlines() if "tvsolve: error:" in line]
    # (refused where the run is made, by its backend, or after, by the batch)
    if len(errors) != 1 or "spread over" not in errors[0]:
        failures.append(f"grid-linear on 3 ranks: expected one line:\n{done.stderr}")

if failures:
    sys.exit("\n".join(failures))
print("ok")

#!/usr/bin/env python3
"""`tvsolve run` under mpirun -n 2 (ctest, tests/mpi/CMakeLists.txt).

The 2-rank run of grid-linear with the petsc backend prints one summary and writes
one trace and one JSON summary (rank 0's; the other rank writes nothing), and its
trace is the 1-rank trace of the petsc backend and the cholmod trace, to relative
1e-8; what a distributed run cannot do, or an output rank 0 cannot write, ends every rank
with exit code 2 before the run; so do ranks that run different descriptions (an MPMD launch
with other flags per rank) and a stepper or backend that solves in one process, each with one
line and no trace, never a deadlock; a command line every rank refuses alike (a bad flag,
PETSc's options or its start refused) is one line, from rank 0; rank 0 failing alone mid-run (its trace write refused)
ends every rank through MPI_Abort with exit code 1, none left waiting.

Usage: cli_traces.py TVSOLVE MPIEXEC [MPIEXEC FLAGS...]
"""
import csv
import os
import subprocess
import sys
import tempfile

tvsolve, mpiexec, flags = sys.argv[1], sys.argv[2], sys.argv[3:]
# "options on: …": whether the ceres stepper is built in.
built = next(line for line in subprocess.run([tvsolve, "--version"], capture_output=True,
                                             text=True).stdout.lower().splitlines()
             if line.startswith("options on:"))
run = [tvsolve, "run", "--problem", "grid-linear", "--set", "n=2500", "--set", "kind=laplacian",
       "--stepper", "mni", "--noise", "uniform:0,2", "--tf", "0.5", "--dt", "0.01"]
petsc = ["--backend", "petsc", "--set", "tolerance=1e-12"]


def residuals(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    header = rows[0]
    at = header.index("residual")
    return [float(r[at]) for r in rows[1:]]


def call(command, cwd):
    done = subprocess.run(command, cwd=cwd, capture_output=True, text=True, timeout=240)
    if done.returncode != 0:
        sys.exit(f"{' '.join(command)} exited {done.returncode}:\n{done.stdout}\n{done.stderr}")
    return done.stdout


failures = []

# Runs tvsolve and writes its exit code to DIR/RANK (each rank's, which mpirun's own hides).
RECORD = ("import os, subprocess, sys; code = subprocess.call(sys.argv[2:]); "
          "rank = os.environ.get('OMPI_COMM_WORLD_RANK') or os.environ.get('PMIX_RANK') or "
          "os.environ['PMI_RANK']; open(os.path.join(sys.argv[1], rank), 'w').write(str(code)); "
          "sys.exit(code)")


def refused_on_every_rank(work, name, per_rank, expected):
    """An MPMD launch, one rank per flag list: every rank exits 2 before any sample, and stderr
    holds one error line, with `expected` in it; no trace is written."""
    where, codes = os.path.join(work, name), os.path.join(work, name + "-codes")
    os.mkdir(where)
    os.mkdir(codes)
    command = [mpiexec, *flags]
    for i, args in enumerate(per_rank):
        command += ([":"] if i else []) + ["-n", "1", sys.executable, "-c", RECORD, codes,
                                           tvsolve, "run", *args, "--trace", "t.csv"]
    try:
        done = subprocess.run(command, cwd=where, capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        failures.append(f"{name}: the ranks did not stop within 120 s (a deadlock)")
        return
    errors = [line for line in done.stderr.splitlines() if line.startswith("tvsolve: error:")]
    exits = {rank: open(os.path.join(codes, rank)).read() for rank in os.listdir(codes)}
    print(f"{name}: exit {done.returncode}, ranks {sorted(exits.items())}, {errors}")
    if done.returncode != 2 or exits != {str(r): "2" for r in range(len(per_rank))}:
        failures.append(f"{name}: exit {done.returncode}, ranks' exits {exits}:\n{done.stderr}")
    if len(errors) != 1 or expected not in errors[0]:
        failures.append(f"{name}: expected one error line with '{expected}':\n{done.stderr}")
    if os.listdir(where):
        failures.append(f"{name}: left {os.listdir(where)}")


with tempfile.TemporaryDirectory() as work:
    spread_dir = os.path.join(work, "ranks")
    os.mkdir(spread_dir)
    out = call([mpiexec, "-n", "2", *flags, *run, *petsc, "--trace", "trace.csv",
                "--json", "summary.json"], spread_dir)
    if out.count("tvsolve: completed") != 1:
        failures.append(f"expected one summary from rank 0, got:\n{out}")
    if "on 2 ranks" not in out:
        failures.append(f"the problem was not spread over the 2 ranks:\n{out}")
    written = sorted(os.listdir(spread_dir))
    if written != ["summary.json", "trace.csv"]:
        failures.append(f"expected rank 0's trace.csv and summary.json only, found {written}")
    call([*run, *petsc, "--trace", "one.csv"], work)
    call([*run, "--backend", "cholmod", "--trace", "cholmod.csv"], work)
    ranks = residuals(os.path.join(spread_dir, "trace.csv"))
    for name in ("one.csv", "cholmod.csv"):
        other = residuals(os.path.join(work, name))
        if len(other) != len(ranks):
            failures.append(f"{name}: {len(other)} samples, the 2-rank trace has {len(ranks)}")
            continue
        worst = max(abs(a - b) / max(abs(b), 1e-300) for a, b in zip(ranks, other))
        print(f"2 ranks vs {name}: largest relative difference {worst:.3g}")
        if worst > 1e-8:
            failures.append(f"2 ranks vs {name}: relative difference {worst:.3g} > 1e-8")
    # What a distributed run cannot do is refused on every rank, before any work.
    refused = subprocess.run([mpiexec, "-n", "2", *flags, tvsolve, "run", "--problem",
                              "paper-linear"], cwd=work, capture_output=True, text=True,
                             timeout=120)
    if refused.returncode != 2 or "runs in one process" not in refused.stderr:
        failures.append(f"paper-linear on 2 ranks: exit {refused.returncode}, {refused.stderr}")

    # The ranks compare their descriptions before anything is built: a mixed run would be
    # silently wrong (the stepper), or wait forever in a collective sized by n or by tf.
    grid = ["--problem", "grid-linear", "--set", "n=10000", "--tf", "0.1"]
    grid_at = ["--problem", "grid-linear", "--set", "n=10000", "--stepper", "nri", "--tf"]
    differ = "the MPI ranks run different descriptions: rank 1's differs from rank 0's "
    refused_on_every_rank(work, "stepper", [[*grid, "--stepper", "nri"], [*grid, "--stepper", "znn"]],
                          differ + "(stepper 'znn' vs 'nri')")
    sized = ["--problem", "grid-linear", "--stepper", "nri", "--tf", "0.1", "--set"]
    refused_on_every_rank(work, "n", [[*sized, "n=10000"], [*sized, "n=20000"]],
                          differ + "(problem setting n '20000' vs '10000')")
    refused_on_every_rank(work, "tf", [[*grid_at, "0.1"], [*grid_at, "0.2"]],
                          differ + "(tf '0.2' vs '0.1')")
    # What solves in one process is refused on a distributed problem, by what it declares.
    ceres = [*grid, "--stepper", "ceres"]
    refused_on_every_rank(work, "ceres", [ceres, ceres],
                          "stepper 'ceres' cannot run problem" if "ceres" in built else
                          "stepper 'ceres' is not compiled in")
    for backend in ["cod", "cholmod", "cg"]:
        alone = [*grid, "--stepper", "nri", "--backend", backend]
        refused_on_every_rank(work, backend, [alone, alone],
                              f"spread over 2 processes: its backend {backend} solves in one "
                              "process")

    # One command line refused alike by every rank is printed once, by rank 0: a flag CLI11
    # refuses (before MPI starts), PETSc's options refused (before the run), and PETSc's own
    # start refused (an options file that does not exist), each one line, not PETSc's traceback.
    def one_line_from_rank_0(name, args, expected, env=None):
        where = os.path.join(work, name)
        os.mkdir(where)
        try:
            done = subprocess.run([mpiexec, "-n", "2", *flags, tvsolve, "run", *args], cwd=where,
                                  capture_output=True, text=True, timeout=120,
                                  env={**os.environ, **(env or {})})
        except subprocess.TimeoutExpired:
            failures.append(f"{name}: the ranks did not stop within 120 s (a deadlock)")
            return
        errors = [line for line in done.stderr.splitlines() if "tvsolve: error:" in line]
        print(f"{name}: exit {done.returncode}, {errors}")
        if done.returncode != 2 or len(errors) != 1 or expected not in errors[0]:
            failures.append(f"{name}: expected exit 2 and one line with '{expected}', got exit "
                            f"{done.returncode}:\n{done.stderr}")
        if errors and errors[0].count("tvsolve: error:") != 1:
            failures.append(f"{name}: the ranks' lines are interleaved: {errors[0]}")
        if "PETSC ERROR" in done.stderr:
            failures.append(f"{name}: PETSc's traceback reached stderr:\n{done.stderr}")

    one_line_from_rank_0("bogus", [*grid, "--bogus"], "--bogus")
    one_line_from_rank_0("ksp-type", [*grid, "--backend", "petsc"],
                         "Unable to find requested KSP type nonsense",
                         {"PETSC_OPTIONS": "-ksp_type nonsense"})
    one_line_from_rank_0("options-file", [*grid, "--backend", "petsc"],
                         "Unable to open options file",
                         {"PETSC_OPTIONS": "-options_file /nonexistent/petsc-options"})

    # x0 lists the whole problem's unknowns; each rank holds only its block.
    start = [*grid, "--stepper", "nri", "--backend", "petsc", "--x0", "1,2,3"]
    refused_on_every_rank(work, "x0", [start, start], "x0: problem 'grid-linear")

    # An output rank 0 cannot write stops every rank before the run (none waits alone).
    bad = subprocess.run([mpiexec, "-n", "2", *flags, *run, *petsc, "--trace",
                          os.path.join(work, "missing", "t.csv")], cwd=work, capture_output=True,
                         text=True, timeout=120)
    if bad.returncode != 2 or "does not exist" not in bad.stderr:
        failures.append(f"an unwritable trace on 2 ranks: exit {bad.returncode}, {bad.stderr}")

    # A rank that fails alone mid-run stops every rank (MPI_Abort), instead of leaving the
    # others waiting in a collective call: rank 0's trace can take only 32 KB (RLIMIT_FSIZE,
    # SIGXFSZ ignored, so the write fails with EFBIG), rank 1 writes nothing and runs on.
    # Over TCP: the limit also forbids Open MPI's shared-memory segment.
    limited = [sys.executable, "-c",
               "import os, resource, signal, sys; signal.signal(signal.SIGXFSZ, signal.SIG_IGN);"
               " resource.setrlimit(resource.RLIMIT_FSIZE, (32768, 32768));"
               " os.execv(sys.argv[1], sys.argv[1:])"]
    long_run = [tvsolve, "run", "--problem", "grid-linear", "--set", "n=400", "--set",
                "kind=laplacian", "--noise", "uniform:0,2", "--tf", "3", "--dt", "0.001", *petsc,
                "--trace", "t.csv"]  # 3000 rows: the first 64 KB write already fails
    alone_dir = os.path.join(work, "alone")
    os.mkdir(alone_dir)
    try:
        alone = subprocess.run([mpiexec, *flags, "-n", "1", *limited, *long_run, ":", "-n", "1",
                                *long_run], cwd=alone_dir, capture_output=True, text=True,
                               timeout=120, env={**os.environ, "OMPI_MCA_btl": "self,tcp"})
        if (alone.returncode != 1 or "File too large" not in alone.stderr
                or "stopping every rank" not in alone.stderr):
            failures.append(f"rank 0 failing alone: exit {alone.returncode}, {alone.stderr}")
        if os.listdir(alone_dir):
            failures.append(f"rank 0 failing alone left {os.listdir(alone_dir)}")
    except subprocess.TimeoutExpired:
        failures.append("rank 0 failing alone: the ranks did not stop within 120 s")

if failures:
    sys.exit("\n".join(failures))
print("ok")

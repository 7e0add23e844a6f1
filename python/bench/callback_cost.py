"""The per-sample cost of a problem defined in Python against the same problem in C++.

    PYTHONPATH=build/python python3 python/bench/callback_cost.py [--samples N] [--repeats R]

Each pair runs the same stepper on the same equation, once as a built-in C++ problem and once
as a tvsolve.FunctionProblem whose f, J and f_t are numpy code; it prints the median wall time
per sample and ACTPU (the update alone, callbacks included) over the repeats, and their ratio.
The numbers in docs/python.md come from this script (--csv docs/results/python-callback-cost.csv).
"""
import argparse
import platform
import statistics

import numpy as np

import tvsolve
from tvsolve.numpy_problems import paper_linear, rotation2x2


def measure(problem, stepper, samples, repeats):
    per_sample, actpu = [], []
    for _ in range(repeats):
        s = tvsolve.run(problem=problem, stepper=stepper, dt=0.01, tf=samples * 0.01).summary
        assert s.status == "completed", s.message
        per_sample.append(s.wall_seconds / s.samples)
        actpu.append(s.actpu)
    return statistics.median(per_sample), statistics.median(actpu)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=5000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--csv", help="also write the table to this file (docs/results/python-callback-cost.csv)")
    args = parser.parse_args()
    rows = []
    cpu = next(
        (
            line.split(":", 1)[1].strip()
            for line in open("/proc/cpuinfo")
            if line.startswith("model name")
        ),
        platform.processor(),
    )
    machine = (
        f"machine: {cpu}; Python {platform.python_version()}, numpy {np.__version__}, "
        f"tvsolve {tvsolve.__version__}; {args.samples} samples, median of {args.repeats}"
    )
    print(machine)
    print(
        "| problem | stepper | C++ s/sample | Python s/sample | ratio | C++ ACTPU | Python ACTPU |"
    )
    print("|---|---|---|---|---|---|---|")
    cases = [
        ("rotation2x2", "rotation2x2", rotation2x2()),
        ("paper-linear", "paper-linear 10x11", paper_linear(10, 11)),
    ]
    for name, shown, python_problem in cases:
        for stepper in ("nri", "mni", "znn"):
            cpp_sample, cpp_actpu = measure(name, stepper, args.samples, args.repeats)
            py_sample, py_actpu = measure(python_problem, stepper, args.samples, args.repeats)
            print(
                f"| {shown} | {stepper} | {cpp_sample:.2e} | {py_sample:.2e} | "
                f"{py_sample / cpp_sample:.0f}x | {cpp_actpu:.2e} | {py_actpu:.2e} |"
            )
            rows.append([name, stepper, f"{cpp_sample:.3e}", f"{py_sample:.3e}",
                         f"{py_sample / cpp_sample:.1f}", f"{cpp_actpu:.3e}", f"{py_actpu:.3e}"])
    if args.csv:
        import csv
        import os
        with open(os.path.splitext(args.csv)[0] + "-machine.txt", "w") as f:
            f.write(machine + "\n" + "load average: " + " ".join(open("/proc/loadavg").read().split()[:3]) + "\n")
        with open(args.csv, "w", newline="") as f:
            out = csv.writer(f, lineterminator="\n")
            out.writerow(["problem", "stepper", "cpp_s_per_sample", "python_s_per_sample", "ratio",
                          "cpp_actpu", "python_actpu"])
            out.writerows(rows)


if __name__ == "__main__":
    main()

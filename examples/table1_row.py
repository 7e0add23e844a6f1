"""Seed 000 Table I, one row: a stepper at one sampling period under the four noises of the
paper, our MSSRE beside the paper's, and the residuals plotted with matplotlib.

    python3 examples/table1_row.py [--stepper mni|znn|nri] [--dt 0.01|0.001] [--out FILE.png]

The window is t in [1, 4), before P(t) nears singularity; docs/results/table1.md explains the
window and where our numbers differ from the paper's, and why.
"""
import argparse

import matplotlib
import matplotlib.pyplot as plt

import tvsolve

NOISES = {  # the paper's columns, as `tvsolve run --noise` specs
    "zero": [],
    "constant 200": ["constant:200"],
    "linear 200(t+1)": ["linear:200,200"],
    "random 200 ± 2": ["uniform:200,2"],
}
PAPER = {  # Table I of seed 000: MSSRE for each column
    ("mni", 0.01): [1.054e-03, 1.046e-03, 2.536e-01, 5.716e-02],
    ("znn", 0.01): [1.676e-04, 6.324e00, 6.944e01, 6.352e00],
    ("nri", 0.01): [2.487e-02, 6.337e00, 6.957e01, 6.356e00],
    ("mni", 0.001): [1.159e-05, 1.472e-05, 2.536e-02, 5.212e-03],
    ("znn", 0.001): [1.648e-06, 6.324e-01, 6.955e00, 6.361e-01],
    ("nri", 0.001): [2.490e-03, 6.346e-01, 6.957e00, 6.381e-01],
}
GAINS = {"mni": {"theta": 0.25}, "znn": {"eta": 0.25}, "nri": {}}

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--stepper", choices=sorted(GAINS), default="mni")
parser.add_argument("--dt", type=float, choices=[0.01, 0.001], default=0.01)
parser.add_argument("--out", default="table1-row.png")
args = parser.parse_args()

print(f"Table I, {args.stepper.upper()}, dt = {args.dt}, MSSRE over t in [1, 4)")
print(f"{'noise':18} {'ours':>10} {'paper':>10}")
figure, axes = plt.subplots(figsize=(8, 5))
for (label, noise), paper in zip(NOISES.items(), PAPER[(args.stepper, args.dt)]):
    r = tvsolve.run(
        problem="paper-linear",
        settings={"m": 10, "n": 11},
        stepper=args.stepper,
        gains=GAINS[args.stepper],
        dt=args.dt,
        tf=10.0,
        noise=noise,
        seed=1,
        window=(1.0, 4.0),
    )
    if r.summary.status != "completed":
        raise SystemExit(f"{label}: {r.summary.message}")
    print(f"{label:18} {r.summary.mssre:10.3e} {paper:10.3e}")
    axes.semilogy(r.trace.t, r.trace.residual, label=f"{label} (MSSRE {r.summary.mssre:.2e})")
axes.axvspan(1.0, 4.0, color="0.9", zorder=0, label="MSSRE window")
axes.set(
    xlabel="t (s)",
    ylabel="||f(x_k, t_k)||_2",
    title=f"seed 000 Table I: {args.stepper.upper()}, dt = {args.dt}, paper-linear 10x11",
)
axes.grid(True, which="both", alpha=0.3)
axes.legend(fontsize=8)
figure.tight_layout()
figure.savefig(args.out, dpi=110)
print(f"wrote {args.out} (matplotlib {matplotlib.__version__}, tvsolve {tvsolve.__version__})")

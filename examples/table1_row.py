"""Seed 000 Table I, one row: a stepper at one sampling period under the four noises of the
paper, our MSSRE beside the paper's, and the residuals plotted with matplotlib.

    python3 examples/table1_row.py [--stepper mni|znn|nri|ceres] [--dt 0.01|0.001] [--out FILE.png]

The reproduction itself runs (tvsolve.reproduce_table1, what `tvsolve reproduce table1` computes:
every cell, its trace, the paper's number, the claims with their verdicts); this script prints one
row of it. The window is t in [1, 4), before P(t) nears singularity; docs/results/table1.md
explains the window and where our numbers differ from the paper's, and why.
"""
import argparse

import matplotlib
import matplotlib.pyplot as plt

import tvsolve

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--stepper", choices=["mni", "znn", "nri", "ceres"], default="mni")
parser.add_argument("--dt", type=float, choices=[0.01, 0.001], default=0.01)
parser.add_argument("--out", default="table1-row.png")
args = parser.parse_args()

table = tvsolve.reproduce_table1()
row = [c for c in table["cells"] if c["stepper"] == args.stepper and c["dt"] == args.dt]
if not row:
    raise SystemExit(f"no row {args.stepper} in this build's Table I (built without Ceres?)")

print(f"Table I, {row[0]['label']}, dt = {args.dt}, MSSRE over t in [1, 4)")
print(f"{'noise':10} {'ours':>10} {'paper':>10}")
figure, axes = plt.subplots(figsize=(8, 5))
for cell in row:
    s = cell["summary"]
    if s.status != "completed":
        raise SystemExit(f"{cell['noise']}: {s.message}")
    ours, paper = cell["mssre_well_conditioned"], cell["paper_mssre"]
    print(f"{cell['noise']:10} {ours:10.3e} {paper:10.3e}")  # nan: not in the paper
    trace = cell["trace"]
    axes.semilogy(trace["t"], trace["residual"], label=f"{cell['noise']} (MSSRE {ours:.2e})")
axes.axvspan(1.0, 4.0, color="0.9", zorder=0, label="MSSRE window")
axes.set(
    xlabel="t (s)",
    ylabel="||f(x_k, t_k)||_2",
    title=f"seed 000 Table I: {row[0]['label']}, dt = {args.dt}, paper-linear 10x11",
)
axes.grid(True, which="both", alpha=0.3)
axes.legend(fontsize=8)
figure.tight_layout()
figure.savefig(args.out, dpi=110)
for claim in table["claims"]:
    print(f"{claim['verdict']}: {claim['said']}")
print(f"wrote {args.out} (matplotlib {matplotlib.__version__}, tvsolve {tvsolve.__version__})")

#!/usr/bin/env bash
# Counts instructions with callgrind on bench_dense's cases (bench/instruction_counts.cpp: the
# 10 × 11 MNI update, the PUMA 560 sample, the PUMA run through simulate() and through a bare
# step loop, all with `cholesky`) and writes docs/results/instruction-counts.csv and .md (or
# into the folder given as $1), which docs/backends.md and docs/benchmarks.md quote. Counts are
# repeatable where timings on a shared machine are not; they depend on the compiler and flags.
# Needs valgrind (scripts/install-deps.sh). About a minute.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/machine-info.sh
out="${1:-docs/results}"
for tool in valgrind callgrind_annotate nm; do
  command -v "$tool" >/dev/null ||
    { echo "count-instructions: $tool not found (bash scripts/install-deps.sh installs it)" >&2; exit 2; }
done
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTVSOLVE_WERROR=ON -DTVSOLVE_BUILD_BENCHMARKS=ON >/dev/null
cmake --build build -j "$(nproc)" --target instruction_counts
program=build/bench/instruction_counts
mkdir -p "$out"
csv="$out/instruction-counts.csv"
md="$out/instruction-counts.md"
work="$(mktemp -d)"
trap 'rm -rf "$work"; rm -f "$csv.tmp" "$md.tmp"' EXIT
for case in $("$program" --list); do
  # Strings uncompressed: every fn=/cfn= line names its function in full.
  valgrind --tool=callgrind --instr-atstart=no --compress-strings=no --compress-pos=no \
    --callgrind-out-file="$work/$case.out" "$program" "$case" >"$work/$case.txt" 2>"$work/$case.log" ||
    { cat "$work/$case.log" >&2; echo "count-instructions: $case failed under valgrind" >&2; exit 1; }
  callgrind_annotate --inclusive=yes --threshold=100 "$work/$case.out" >"$work/$case.inclusive"
done
nm -C --defined-only "$program" >"$work/symbols"
machine_info >"$work/machine"
valgrind --version >"$work/valgrind"
python3 - "$work" "$csv.tmp" "$md.tmp" <<'PY'
import collections, csv, os, re, sys

work, csv_path, md_path = sys.argv[1:]

# Per case, the functions counted: (label, the demangled name's start, the label it is compared
# with). "(iteration)" is the whole loop per iteration (an update, a sample); "(outside step)" is
# the iteration less the step() calls in it. Each function is called across translation units
# (no LTO), so none of them is inlined away: a count of 0 calls is a function that did not run.
STEP = ("CommonFormStepper::step", "tvsolve::CommonFormStepper::step(", "(iteration)")
FACTORIZE = ("DenseBackend::factorize", "tvsolve::detail::DenseBackend::factorize(Eigen::Matrix<",
             "CommonFormStepper::step")
SOLVE = ("DenseBackend::solve", "tvsolve::detail::DenseBackend::solve(", "CommonFormStepper::step")
FUNCTIONS = {
    "update_10x11_cholesky": [
        STEP,
        ("LinearProblem::evaluate", "tvsolve::LinearProblem::evaluate(", "CommonFormStepper::step"),
        FACTORIZE,
        ("NormalEquations::form", "tvsolve::detail::NormalEquations::form(", "DenseBackend::factorize"),
        ("NormalEquations::factor_in_place", "tvsolve::detail::NormalEquations::factor_in_place(",
         "DenseBackend::factorize"),
        # The staged check: stage 1 always, stages 2 and 3 when the stage before did not certify J.
        ("NormalEquations::condition_bound", "tvsolve::detail::NormalEquations::condition_bound(",
         "NormalEquations::factor_in_place"),
        ("NormalEquations::condition_bound", "tvsolve::detail::NormalEquations::condition_bound(",
         "DenseBackend::factorize"),
        ("NormalEquations::sharper_condition_bound",
         "tvsolve::detail::NormalEquations::sharper_condition_bound(", "NormalEquations::factor_in_place"),
        ("NormalEquations::condition_estimate", "tvsolve::detail::NormalEquations::condition_estimate(",
         "NormalEquations::factor_in_place"),
        SOLVE,
    ],
    "puma_sample_cholesky": [
        STEP,
        ("PositionTrackingProblem::evaluate", "tvsolve::PositionTrackingProblem::evaluate(",
         "CommonFormStepper::step"),
        ("forward_kinematics", "tvsolve::forward_kinematics(", "PositionTrackingProblem::evaluate"),
        ("position_jacobian", "tvsolve::position_jacobian(", "PositionTrackingProblem::evaluate"),
        # Eigen's 4 × 4 isometry products (inside forward_kinematics) and the desired path.
        ("Transform * Transform", "Eigen::internal::transform_transform_product_impl<",
         "CommonFormStepper::step"),
        ("CurvePath::position", "tvsolve::CurvePath::position(", "CommonFormStepper::step"),
        FACTORIZE,
        SOLVE,
    ],
    "puma_run_simulate_cholesky": [
        ("simulate", "tvsolve::simulate(tvsolve::Problem const&", "(iteration)"), STEP,
        ("(outside step)", None, "CommonFormStepper::step"),
        # The driver's own work: this iteration less the bare loop's (the next case).
        ("(less the step loop)", "puma_run_step_loop_cholesky", "CommonFormStepper::step"),
    ],
    "puma_run_step_loop_cholesky": [STEP, ("(outside step)", None, "CommonFormStepper::step")],
}

LINE = re.compile(r"^\s*([\d,]+)\s+\(\s*[\d.]+%\)\s+(?:[^:\s]*:)?(.+?)(?:\s+\[[^\]]*\])?\s*$")


def inclusive(path):
    """Function → inclusive Ir, from callgrind_annotate --inclusive=yes."""
    out = {}
    for line in open(path, encoding="utf-8", errors="replace"):
        m = LINE.match(line)
        if m and m.group(2) != "PROGRAM TOTALS":
            out[m.group(2)] = out.get(m.group(2), 0) + int(m.group(1).replace(",", ""))
    return out


def total(path):
    for line in open(path, encoding="utf-8", errors="replace"):
        m = LINE.match(line)
        if m and m.group(2) == "PROGRAM TOTALS":
            return int(m.group(1).replace(",", ""))
    raise SystemExit(f"count-instructions: no PROGRAM TOTALS in {path}")


def calls(path):
    """Function → calls, summed over the call sites of callgrind's own file (cfn=, calls=)."""
    out, callee = collections.Counter(), None
    for line in open(path, encoding="utf-8", errors="replace"):
        if line.startswith("cfn="):
            callee = re.sub(r"^\(\d+\)\s*", "", line[4:].strip())
        elif line.startswith("calls=") and callee is not None:
            out[callee] += int(line[6:].split()[0])
    return out


def one(names, prefix, what):
    found = [n for n in names if n.startswith(prefix)]
    if len(found) > 1:
        raise SystemExit(f"count-instructions: {what}: {len(found)} functions start with {prefix}")
    return found[0] if found else None


symbols = open(os.path.join(work, "symbols"), encoding="utf-8", errors="replace").read()
rows, cases = [], {}
for case, functions in FUNCTIONS.items():
    info = dict(l.split(": ", 1) for l in open(os.path.join(work, case + ".txt")).read().splitlines())
    iterations = int(info["iterations"])
    incl = inclusive(os.path.join(work, case + ".inclusive"))
    called = calls(os.path.join(work, case + ".out"))
    loop = total(os.path.join(work, case + ".inclusive"))
    per_iteration = {"(iteration)": loop / iterations}
    cases[case] = per_iteration
    case_rows = [[case, "(iteration)", iterations, loop / iterations, loop / iterations, "", ""]]
    for label, prefix, relative in functions:
        if label.startswith("(less"):  # filled in below, once the other case is counted
            case_rows.append([case, label, "", "", prefix, relative, ""])
            continue
        if prefix is None:  # the iteration less the step() calls
            value = per_iteration["(iteration)"] - per_iteration["CommonFormStepper::step"]
            per_iteration[label] = value
            case_rows.append([case, label, "", "", value, relative, value / per_iteration[relative]])
            continue
        name = one(incl, prefix, case)
        if name is None:
            # Not run in the loop: say 0, but only for a function the binary has.
            if not any(l.split(" ", 2)[-1].startswith(prefix) for l in symbols.splitlines()):
                raise SystemExit(f"count-instructions: {case}: no function {prefix}… in the program")
            n, ir = 0, 0
        else:
            n, ir = called.get(name, 0), incl[name]
            if n == 0:
                raise SystemExit(f"count-instructions: {case}: {name} has instructions but no calls")
        per_iteration[label] = ir / iterations
        ratio = ir / iterations / per_iteration[relative] if per_iteration[relative] else ""
        case_rows.append([case, label, n, ir / n if n else 0, ir / iterations, relative, ratio])
    rows += case_rows
for r in rows:
    if r[1].startswith("(less"):  # this case's iteration less the other case's
        r[4] = cases[r[0]]["(iteration)"] - cases[r[4]]["(iteration)"]
        r[6] = r[4] / cases[r[0]][r[5]]

with open(csv_path, "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(["case", "function", "calls", "instructions_per_call", "instructions_per_iteration",
                "relative_to", "ratio"])
    for r in rows:
        w.writerow([r[0], r[1], r[2], f"{r[3]:.1f}" if r[3] != "" else "", f"{r[4]:.1f}", r[5],
                    f"{r[6]:.4f}" if r[6] != "" else ""])

machine = open(os.path.join(work, "machine")).read().splitlines()
valgrind = open(os.path.join(work, "valgrind")).read().strip()
what = {c: dict(l.split(": ", 1) for l in open(os.path.join(work, c + ".txt")).read().splitlines())
        for c in FUNCTIONS}
md = ["<!-- generated by `bash scripts/count-instructions.sh` (bench/instruction_counts.cpp); "
      "edit those, not this file -->",
      "# Instruction counts of the dense hot path (callgrind)", "",
      "Instructions (callgrind's Ir) of bench_dense's cases, counted by "
      f"`valgrind --tool=callgrind --instr-atstart=no` ({valgrind}) with the instrumentation on "
      "around each case's loop alone (bench/instruction_counts.cpp): the set-up is left out. "
      "Inclusive counts (a function with all it calls), per iteration of the loop (an update, a "
      "sample) and per call; `ratio` is the per-iteration count over that of `relative to`. "
      "\"(outside step)\" is the iteration less its `step()` calls; \"(less the step loop)\" "
      "the iteration of `simulate` less that of the bare loop of the same `step()` calls (the "
      "driver's work per sample). The counts do not depend on "
      "the load; they move with the compiler, the flags and the code.", ""]
md += [f"- {l}" for l in machine] + [f"- valgrind: {valgrind}", ""]
for case in FUNCTIONS:
    md += [f"## {case}", "",
           f"{what[case]['what']}: {what[case]['calls']} calls, {what[case]['iterations']} "
           "iterations.", "",
           "| function | calls | instructions per call | per iteration | relative to | ratio |",
           "|---|---|---|---|---|---|"]
    for r in rows:
        if r[0] != case:
            continue
        md.append("| " + " | ".join([f"`{r[1]}`" if not r[1].startswith("(") else r[1], str(r[2]),
                                     f"{r[3]:.0f}" if r[3] != "" else "", f"{r[4]:.0f}",
                                     f"`{r[5]}`" if r[5] and not r[5].startswith("(") else r[5],
                                     f"{r[6]:.3f}" if r[6] != "" else ""]) + " |")
    md.append("")
open(md_path, "w").write("\n".join(md))
PY
mv "$csv.tmp" "$csv"
mv "$md.tmp" "$md"
echo "wrote $csv and $md"

#!/usr/bin/env bash
# Builds the libFuzzer targets (clang++-15, ASan + UBSan) into build-fuzz/ and
# runs each for a bounded time from its seed corpus in tests/fuzz/<target>/.
# Any crash, sanitizer report, leak, timeout or broken property fails; the
# input that caused it is left in build-fuzz/findings/ (make it a regression
# test in the normal suite).
#
#   bash scripts/fuzz.sh                 every target, FUZZ_SECONDS (default 60) each,
#                                        JOBS (default: nproc) of them at once
#   bash scripts/fuzz.sh fuzz_backends   one target
#
# It writes what it ran to build-fuzz/fuzz.{md,csv} (each target's seconds, seed corpus, runs,
# executions a second, corpus after, result; the machine and the stage's times beside them), and
# with FUZZ_REPORT_DIR=DIR (.ci/run sets docs/results) the same two files into DIR.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/generator.sh
source scripts/machine-info.sh
stage_start=$SECONDS
load_start="$(cut -d' ' -f1-3 /proc/loadavg)"
seconds="${FUZZ_SECONDS:-60}"
jobs="${JOBS:-$(nproc)}"
targets=(fuzz_disturbance_spec fuzz_config fuzz_experiment_file fuzz_backends fuzz_stepper
         fuzz_checkpoint fuzz_gnuplot_string)
[ $# -gt 0 ] && targets=("$@")

# With every layer, PETSc's included: PETSc (and MPI with it) is started once per fuzz process,
# before the first input (tests/fuzz/fuzz_support.hpp's LLVMFuzzerInitialize), and finalized at
# exit. Leaks are checked input by input (libFuzzer's -detect_leaks, on by default): what PETSc
# and MPI allocate inside an input and keep for the process's life is suppressed by
# scripts/lsan-suppressions.txt, which names their libraries only, so that a leak of tvsolve's
# own code is still reported. Not at exit (leak_check_at_exit=0): MPI_Finalize unloads Open
# MPI's components, after which LeakSanitizer cannot say which library allocated what it keeps
# ("<unknown module>"), and no suppression could match it.
CXX=clang++-15 cmake -S . -B build-fuzz -DTVSOLVE_FUZZ=ON -DTVSOLVE_BUILD_TESTS=OFF \
    -DTVSOLVE_BUILD_BENCHMARKS=OFF -DTVSOLVE_BUILD_EXAMPLES=OFF -DTVSOLVE_PYTHON=OFF \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" > /dev/null
cmake --build build-fuzz -j "$jobs" --target "${targets[@]}"
build_seconds=$((SECONDS - stage_start))

export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:leak_check_at_exit=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan-suppressions.txt:print_suppressions=0"
# A fuzz process runs the petsc backend alone, outside any launcher (no mpirun): MPI's
# shared-memory and loopback transports only.
export OMPI_MCA_btl=self,vader OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export GLOG_minloglevel=3  # Ceres logs every failed step of fuzz_stepper's hostile problems
mkdir -p build-fuzz/findings
# One target: new inputs go to a scratch corpus, the committed seeds are only read.
fuzz_one() {
  local target=$1 work="build-fuzz/corpus/$1"
  mkdir -p "$work"
  if "build-fuzz/tests/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -max_len=4096 -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$target-" \
       "$work" "tests/fuzz/$target" > "build-fuzz/$target.log" 2>&1; then
    echo ok > "build-fuzz/$target.result"
  else
    echo FAILED > "build-fuzz/$target.result"
  fi
}
# What the scratch corpora hold before the runs (nothing in a clean clone).
declare -A before
for target in "${targets[@]}"; do
  before[$target]=0
  [ -d "build-fuzz/corpus/$target" ] && before[$target]=$(ls "build-fuzz/corpus/$target" | wc -l)
done
# As many targets at once as there are jobs: each fuzzer is one process on one core.
running=()
for target in "${targets[@]}"; do
  fuzz_one "$target" &
  running+=($!)
  if [ ${#running[@]} -ge "$jobs" ]; then
    wait "${running[0]}"
    running=("${running[@]:1}")
  fi
done
wait

status=0
rows=()
printf "%-24s %8s %10s %12s %8s\n" target seeds runs "execs/s" corpus
for target in "${targets[@]}"; do
  log="build-fuzz/$target.log"
  result=$(cat "build-fuzz/$target.result")
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo ?)
  speed=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo ?)
  seeds=$(ls "tests/fuzz/$target" | wc -l)
  corpus=$(ls "build-fuzz/corpus/$target" | wc -l)
  printf "%-24s %8s %10s %12s %8s %s\n" "$target" "$seeds" "$runs" "$speed" "$corpus" "$result"
  rows+=("$target,$seconds,$seeds,${before[$target]},$runs,$speed,$corpus,$([ "$result" = ok ] && echo "no finding" || echo FAILED)")
  if [ "$result" != ok ]; then
    status=1
    tail -n 40 "$log"
  fi
done

# The report: written whole into a temporary file, then moved, so that no half is left.
trap 'rm -f build-fuzz/fuzz.csv.tmp build-fuzz/fuzz.md.tmp
      [ -z "${FUZZ_REPORT_DIR:-}" ] || rm -f "$FUZZ_REPORT_DIR/fuzz.csv.tmp" "$FUZZ_REPORT_DIR/fuzz.md.tmp"' EXIT
write_report() {
  local dir=$1
  mkdir -p "$dir"
  {
    echo "target,seconds,seed_corpus,corpus_before,runs,executions_per_second,corpus_after,result"
    printf "%s\n" "${rows[@]}"
  } > "$dir/fuzz.csv.tmp"
  {
    echo "<!-- generated by \`bash scripts/fuzz.sh\` (FUZZ_REPORT_DIR=$dir); edit the script, not this file -->"
    echo "# Fuzzing: the last recorded run"
    echo
    echo "Each target from its seed corpus in tests/fuzz/ and what earlier runs left in build-fuzz/corpus/"
    echo "(*before*: none in a clean clone), \`JOBS\` = $jobs at once (one core each),"
    echo "built with $(clang++-15 --version | head -1) at \`-O1 -g1\` with ASan and UBSan."
    echo
    machine_info | grep -v '^flags:\|^compiler:' | sed 's/^load average:/load average at the end:/; s/^/- /'
    echo "- load average at the start: $load_start"
    echo "- the stage: ${build_seconds} s building the targets, $((SECONDS - stage_start)) s in all"
    echo
    echo "| target | seconds | seed corpus | before | runs | executions/s | corpus after | result |"
    echo "|---|---|---|---|---|---|---|---|"
    local row
    for row in "${rows[@]}"; do
      IFS=, read -r t s n b r e c res <<< "$row"
      echo "| \`$t\` | $s | $n | $b | $r | $e | $c | $res |"
    done
  } > "$dir/fuzz.md.tmp"
  mv "$dir/fuzz.csv.tmp" "$dir/fuzz.csv"
  mv "$dir/fuzz.md.tmp" "$dir/fuzz.md"
}
write_report build-fuzz
[ -n "${FUZZ_REPORT_DIR:-}" ] && write_report "$FUZZ_REPORT_DIR" && echo "wrote $FUZZ_REPORT_DIR/fuzz.md, fuzz.csv"
exit $status

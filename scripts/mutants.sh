#!/usr/bin/env bash
# Mutation testing: applies each one-line mutant of scripts/mutants.txt to the source, one at
# a time, rebuilds incrementally in build-mutants/, runs the tests of the mutant's area, and
# restores the file. A mutant is killed when a test fails (or the build does); it survives
# when every test passes. Prints the kill rate and the survivors; every survivor wants a test
# or a reason why it is equivalent (docs/reliability.md). Slow, and not run in CI.
#
#   bash scripts/mutants.sh               every mutant, each against its TESTS subset
#   bash scripts/mutants.sh NAME...       the named mutants only
#   MUTANTS_FULL=1 bash scripts/mutants.sh  each mutant against the whole suite
#   MUTANTS_BUILD=DIR, MUTANTS_JOBS=N     the build folder (build-mutants; one that exists is used
#                                         as configured), parallel jobs (nproc)
#   MUTANTS_MINUTES=N                     start no mutant after N minutes (the rest: "not run")
#
# The files are mutated in place: commit or stash first (a mutated file with uncommitted
# changes is refused). Each is restored after its mutant, on Ctrl-C and on any error (trap).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/generator.sh
list=scripts/mutants.txt
build="${MUTANTS_BUILD:-build-mutants}"
jobs="${MUTANTS_JOBS:-$(nproc)}"
full="${MUTANTS_FULL:-0}"
minutes="${MUTANTS_MINUTES:-0}"  # 0: no limit
started=$(date +%s)
timeout=600
# What the tests need: the test programs and the tool they run; no Python, examples or benches.
targets=(tvsolve_tests tvsolve_core_tests tvsolve_cli)

# The mutants: NAME @@ FILE @@ SEARCH @@ REPLACEMENT @@ TESTS (comments and blank lines skipped).
names=() files=() searches=() replacements=() tests=()
while IFS= read -r line; do
  [[ -z "${line// }" || "$line" == \#* ]] && continue
  rest="$line" fields=()
  while [[ "$rest" == *" @@ "* ]]; do fields+=("${rest%% @@ *}"); rest="${rest#* @@ }"; done
  fields+=("$rest")
  if [ "${#fields[@]}" -ne 5 ]; then
    echo "mutants.sh: $list: a line without 5 fields: $line" >&2
    exit 2
  fi
  if [ $# -gt 0 ]; then
    wanted=0
    for n in "$@"; do [ "$n" = "${fields[0]}" ] && wanted=1; done
    [ "$wanted" = 1 ] || continue
  fi
  names+=("${fields[0]}") files+=("${fields[1]}") searches+=("${fields[2]}")
  replacements+=("${fields[3]}") tests+=("${fields[4]}")
done < "$list"
if [ "${#names[@]}" -eq 0 ]; then
  echo "mutants.sh: no mutant of $list matches: $*" >&2
  exit 2
fi

# A file with uncommitted changes could not be told apart from its mutant: refuse it.
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  for f in $(printf '%s\n' "${files[@]}" | sort -u); do
    if ! git diff --quiet HEAD -- "$f"; then
      echo "mutants.sh: $f has uncommitted changes: commit or stash them first" >&2
      exit 2
    fi
  done
fi

# The file being mutated, restored from its copy on any exit (Ctrl-C included).
saved="$build/original"
current=""
restore() {
  if [ -n "$current" ]; then
    cp "$saved/$(basename "$current")" "$current"  # a new mtime: the next build recompiles it
    current=""
  fi
}
trap restore EXIT
trap 'restore; echo "mutants.sh: interrupted; the source is restored" >&2; exit 130' INT TERM

log="$build/mutants.log"
mkdir -p "$build" "$saved"
: > "$log"
# A build folder that exists is used as it is configured: MUTANTS_BUILD=build reuses the
# development build (no first build; build nothing else in it while this runs).
echo "building $build (the first time takes as long as a full build) ..."
launcher=()  # ccache, where installed, makes the first build and each restored file cheap
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DTVSOLVE_WERROR=ON -DTVSOLVE_PYTHON=OFF \
    -DTVSOLVE_BUILD_EXAMPLES=OFF -DTVSOLVE_BUILD_BENCHMARKS=OFF "${launcher[@]}" >> "$log" 2>&1
fi
build_all() { cmake --build "$build" -j "$jobs" --target "${targets[@]}" >> "$log" 2>&1; }
build_all || { echo "mutants.sh: the unmutated tree does not build (see $log)" >&2; exit 1; }

# The ctest arguments of mutant i: its subset, or the whole suite.
selection() {
  if [ "$full" = 1 ]; then echo ""; else echo "${tests[$1]}"; fi
}
run_tests() {  # $1: the regex ("" = all); returns ctest's status
  local args=(--test-dir "$build" -j "$jobs" --timeout "$timeout")
  [ -n "$1" ] && args+=(-R "$1")
  ctest "${args[@]}" >> "$log" 2>&1
}
count_tests() {
  local args=(--test-dir "$build" -N)
  [ -n "$1" ] && args+=(-R "$1")
  ctest "${args[@]}" | sed -n 's/^Total Tests: //p'
}

# The unmutated tree must pass every subset it will be judged by.
all_subsets=""
if [ "$full" != 1 ]; then
  all_subsets="$(printf '%s\n' "${tests[@]}" | sort -u | paste -sd '|')"
fi
echo "the unmutated tree against the tests used ($(count_tests "$all_subsets") tests) ..."
if ! run_tests "$all_subsets"; then
  echo "mutants.sh: the unmutated tree fails its tests (see $log): nothing to measure" >&2
  exit 1
fi

killed=() survived=() stale=() unbuilt=() unrun=()
summary() {
  local measured=$(( ${#killed[@]} + ${#survived[@]} ))
  echo
  echo "mutants: $total, killed ${#killed[@]} of $measured measured" \
       "($(( measured > 0 ? 100 * ${#killed[@]} / measured : 0 ))%), survived ${#survived[@]}," \
       "stale ${#stale[@]}, not building ${#unbuilt[@]}, not run ${#unrun[@]}; tests:" \
       "$([ "$full" = 1 ] && echo 'the whole suite' || echo 'each mutant'\''s subset')"
  local s
  for s in "${survived[@]}"; do echo "survived: $s"; done
  for s in "${stale[@]}"; do echo "stale: $s"; done
  for s in "${unbuilt[@]}"; do echo "does not build: $s"; done
  for s in "${unrun[@]}"; do echo "not run: $s"; done
}
total=${#names[@]}
# Ctrl-C from here on: the source restored, and what was measured so far reported.
trap 'restore; for j in "${!names[@]}"; do [ "$j" -ge "${i:-0}" ] && unrun+=("${names[$j]}"); done;
      summary; echo "mutants.sh: interrupted; the source is restored" >&2; exit 130' INT TERM
for i in "${!names[@]}"; do
  name="${names[$i]}" file="${files[$i]}"
  if [ "$minutes" -gt 0 ] && [ $(( $(date +%s) - started )) -ge $(( 60 * minutes )) ]; then
    unrun+=("$name")
    continue
  fi
  found=$(python3 -c 'import sys; print(open(sys.argv[1]).read().count(sys.argv[2]))' \
    "$file" "${searches[$i]}" 2> /dev/null || echo 0)
  if [ "$found" != 1 ]; then
    stale+=("$name ($file: the search text is found $found times)")
    echo "[$((i + 1))/$total] $name: STALE (found $found times in $file)"
    continue
  fi
  mutant_start=$(date +%s)
  cp "$file" "$saved/$(basename "$file")"
  current="$file"
  python3 - "$file" "${searches[$i]}" "${replacements[$i]}" << 'EOF'
import sys
path, search, replacement = sys.argv[1:]
text = open(path).read()
open(path, "w").write(text.replace(search, replacement, 1))
EOF
  echo "== $name: $file: '${searches[$i]}' -> '${replacements[$i]}'" >> "$log"
  subset="$(selection "$i")"
  if [ "$(count_tests "$subset")" = 0 ]; then
    restore
    stale+=("$name (no test matches '$subset')")
    echo "[$((i + 1))/$total] $name: STALE (no test matches its TESTS)"
    continue
  fi
  if ! build_all; then
    # Not a kill: a mutant that does not compile measures nothing (mend its line).
    verdict="DOES NOT BUILD"
    unbuilt+=("$name")
  elif run_tests "$subset"; then
    verdict="SURVIVED"
    survived+=("$name: $file: '${searches[$i]}' -> '${replacements[$i]}'")
  else
    verdict="killed"
    killed+=("$name")
  fi
  restore
  echo "[$((i + 1))/$total] $name: $verdict ($(count_tests "$subset") tests," \
       "$(( $(date +%s) - mutant_start )) s)"
done
build_all || true  # leave the build of the restored tree

summary
[ ${#survived[@]} -eq 0 ] && [ ${#stale[@]} -eq 0 ] && [ ${#unbuilt[@]} -eq 0 ] &&
  [ ${#unrun[@]} -eq 0 ]

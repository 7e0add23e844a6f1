#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the paper reproductions and the
# theorem studies into out/results/ (or the folder given as $1).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/results}"
bash scripts/install-deps.sh
bash scripts/build.sh
./build/tvsolve reproduce table1 --out "$out"
./build/tvsolve reproduce puma560 --out "$out"
./build/tvsolve reproduce panda-clover --out "$out"
./build/tvsolve reproduce serial-butterfly --out "$out"
./build/tvsolve reproduce stewart --out "$out"
./build/tvsolve reproduce zoo --out "$out"
bash scripts/studies.sh "$out"
echo "reproductions written to $out/"

#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the paper reproductions into
# out/results/ (or the folder given as $1).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/results}"
bash scripts/install-deps.sh
bash scripts/build.sh
./build/tvsolve reproduce table1 --out "$out"
echo "reproductions written to $out/"

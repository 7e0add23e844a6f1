#!/usr/bin/env bash
# Regenerates docs/architecture-layers.dot and docs/architecture-layers.svg, the
# dependency graph of the library's layers and the tool, from CMake's
# --graphviz output (tests, benchmarks, examples and system libraries left out).
# Needs cmake and graphviz's `dot` (scripts/install-deps.sh installs both).
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/CMakeGraphVizOptions.cmake" <<'OPTIONS'
set(GRAPHVIZ_GRAPH_NAME "tvsolve")
set(GRAPHVIZ_EXTERNAL_LIBS FALSE)
set(GRAPHVIZ_IGNORE_TARGETS "tvsolve_warnings")
set(GRAPHVIZ_GENERATE_PER_TARGET FALSE)
set(GRAPHVIZ_GENERATE_DEPENDERS FALSE)
OPTIONS
cmake -S . -B "$tmp" -DTVSOLVE_BUILD_TESTS=OFF -DTVSOLVE_BUILD_BENCHMARKS=OFF \
  -DTVSOLVE_BUILD_EXAMPLES=OFF --graphviz="$tmp/layers.dot" > /dev/null

# CMake's legend of shapes is left out: docs/architecture.md says what the arrows are.
awk '/^subgraph clusterLegend/ {skip = 1} !skip {print} skip && /^}$/ {skip = 0}' \
  "$tmp/layers.dot" > docs/architecture-layers.dot
dot -Tsvg docs/architecture-layers.dot -o docs/architecture-layers.svg
echo "wrote docs/architecture-layers.dot and docs/architecture-layers.svg"

#!/usr/bin/env bash
# Installs tvsolve twice into one prefix — the static build in build/ (made by scripts/build.sh)
# and a shared build in build-shared/ — then configures, builds and runs examples/consumer
# against each, as a project outside the tree would, builds the plugin of examples/plugin
# against each and loads it into the installed CLI and Python module, and runs them.
# Usage: bash scripts/consumer.sh [PREFIX]   (default out/install)
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
prefix="$(realpath -m "${1:-out/install}")"
jobs="$(nproc)"
rm -rf "$prefix" out/consumer-static out/consumer-shared out/plugin-static out/plugin-shared

[ -f build/CMakeCache.txt ] || bash scripts/build.sh
cmake --build build -j "$jobs"
cmake --install build --prefix "$prefix" > /dev/null
# The shared build checks the packaging (exported targets, sonames, RPATH), not speed or
# warnings (the Release build in build/ is both): it is not optimized (-O0: 0.72x the compile
# CPU time of -O3 over this build, measured; -O1 saved only 5 %) and builds only what is installed.
cmake -S . -B build-shared -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O0 -DNDEBUG" \
      -DBUILD_SHARED_LIBS=ON -DTVSOLVE_BUILD_TESTS=OFF -DTVSOLVE_BUILD_BENCHMARKS=OFF \
      -DTVSOLVE_BUILD_EXAMPLES=OFF -DTVSOLVE_PYTHON=OFF > /dev/null
cmake --build build-shared -j "$jobs"
cmake --install build-shared --prefix "$prefix" > /dev/null

for kind in static shared; do
  shared=OFF
  [ "$kind" = shared ] && shared=ON
  echo "consumer: building examples/consumer against the $kind install in $prefix"
  cmake -S examples/consumer -B "out/consumer-$kind" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_PREFIX_PATH="$prefix" -Dtvsolve_SHARED_LIBS="$shared" > /dev/null
  cmake --build "out/consumer-$kind" -j "$jobs" > /dev/null
  "out/consumer-$kind/first_run"
  "out/consumer-$kind/own_problem"
  echo "consumer: building examples/plugin against the $kind install"
  cmake -S examples/plugin -B "out/plugin-$kind" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_PREFIX_PATH="$prefix" -Dtvsolve_SHARED_LIBS="$shared" > /dev/null
  cmake --build "out/plugin-$kind" -j "$jobs" > /dev/null
  "out/plugin-$kind/breathing_sphere_fd_check"
done
# The shared consumer loads the installed libraries; the static one none of them.
# ldd's output is kept first: with pipefail, `ldd | grep -q` fails when grep quits early (SIGPIPE).
shared_libs="$(ldd out/consumer-shared/first_run)"
static_libs="$(ldd out/consumer-static/first_run)"
grep -qF "$prefix/lib/libtvsolve_core.so" <<< "$shared_libs" \
  || { echo "consumer: the shared consumer does not load $prefix/lib/libtvsolve_core.so" >&2; exit 1; }
if grep -q libtvsolve <<< "$static_libs"; then
  echo "consumer: the static consumer loads a shared tvsolve library" >&2; exit 1
fi

# The installed CLI (the shared build's, last installed) finds its libraries from the prefix.
cd "$(mktemp -d)"
"$prefix/bin/tvsolve" --version
"$prefix/bin/tvsolve" run "$root/examples/table1-mni-constant.toml" --trace trace.csv --json s.json
# The installed CLI loads the example plugin built against either install, by each route.
for kind in static shared; do
  plugin="$root/out/plugin-$kind/libtvsolve_example_plugin.so"
  listed="$(TVSOLVE_PLUGIN_PATH="$plugin" "$prefix/bin/tvsolve" list)"
  grep -q breathing-sphere <<< "$listed" \
    || { echo "consumer: TVSOLVE_PLUGIN_PATH=$plugin tvsolve list lacks breathing-sphere" >&2; exit 1; }
  "$prefix/bin/tvsolve" --plugin "$plugin" run --problem breathing-sphere --tf 1
  "$prefix/bin/tvsolve" run "$root/out/plugin-$kind/breathing-sphere.toml"
done
# The installed Python module, when the static build made one, and the plugin in it.
site="$(find "$prefix" -type d -name tvsolve -path '*-packages/*' -print -quit)"
if [ -n "$site" ]; then
  python="$(grep -m1 '^Python3_EXECUTABLE:' "$root/build/CMakeCache.txt" | cut -d= -f2)"
  PYTHONPATH="$(dirname "$site")" "$python" \
    -c 'import tvsolve, sys; print("python: tvsolve", tvsolve.__version__, "from", tvsolve.__file__)'
  PYTHONPATH="$(dirname "$site")" "$python" "$root/examples/plugin/run_plugin.py" \
    "$root/out/plugin-static/libtvsolve_example_plugin.so"
fi
echo "consumer: passed (static and shared installs in $prefix)"

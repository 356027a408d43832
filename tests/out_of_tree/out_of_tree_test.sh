#!/usr/bin/env bash
# Installs TerrainPlanner into a temporary prefix, builds examples/minimal_cost_term against
# the installed package (find_package(TerrainPlanner)), and checks that the installed tplan
# loads both its own plugins and the example.
set -euo pipefail
build=$1 src=$2 sanitize=${3:-OFF} compiler=${4:-c++}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/prefix" >/dev/null
# The tree's own compiler: a plugin built by another one would bring a second sanitizer runtime.
flags=(-DCMAKE_CXX_COMPILER="$compiler")
case "$sanitize" in ON|on|TRUE|true|1) flags+=(-DCMAKE_CXX_FLAGS="-fsanitize=address,undefined") ;; esac
cmake -S "$src/examples/minimal_cost_term" -B "$work/build" -G Ninja \
      -DCMAKE_PREFIX_PATH="$work/prefix" "${flags[@]}" >/dev/null
cmake --build "$work/build" >/dev/null

json=$("$work/prefix/bin/tplan" plugins --json --plugin-dir "$work/build/plugins")
grep -q '"type": "roughness"' <<<"$json" || { echo "FAIL: example plugin not listed"; echo "$json"; exit 1; }
grep -q '"type": "slope"' <<<"$json" || { echo "FAIL: installed tplan lost its own plugins"; exit 1; }
grep -q "$work/build/plugins/tp_roughness.so" <<<"$json" || { echo "FAIL: wrong file"; exit 1; }
echo "out-of-tree plugin built against the installed package and loaded"

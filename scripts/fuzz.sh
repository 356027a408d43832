#!/usr/bin/env bash
# scripts/fuzz.sh [BUDGET] [BUILD_DIR]: configures BUILD_DIR (default build-fuzz) with clang 14
# and TP_FUZZ=ON unless it is configured already, builds the fuzzers, makes their seed corpora
# and runs each fuzzer, one after the other, for BUDGET:
#   N    (default 25000) N inputs each from -seed=1 and the seed corpus alone: the same inputs
#        on every machine, so that a CI failure reproduces with the same command (what CI runs);
#   Ns   N seconds each from a random seed, continuing from what earlier runs found in
#        BUILD_DIR/fuzz-work (exploration).
# Fails when any fuzzer finds a crash, a leak, a hang (-timeout) or a sanitizer report; the
# input is in BUILD_DIR/fuzz-artifacts/<fuzzer>/.
set -euo pipefail
budget=${1:-25000}
if [[ $budget =~ ^[0-9]+s$ ]]; then
  limit=(-max_total_time="${budget%s}")
  fixed=0
elif [[ $budget =~ ^[0-9]+$ ]]; then
  limit=(-runs="$budget" -seed=1)
  fixed=1
else
  echo "fuzz.sh: BUDGET is a number of inputs (25000) or of seconds (30s), not '$budget'" >&2
  exit 2
fi
root=$(cd "$(dirname "$0")/.." && pwd)
build=${2:-$root/build-fuzz}
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DTP_FUZZ=ON -DTP_BUILD_TESTS=OFF \
    -DTP_BUILD_BENCH=OFF
fi
cmake --build "$build" --target tp_fuzzers -j2
corpus=$build/fuzz-corpus
bash "$root/tests/fuzz/make_corpus.sh" "$build" "$corpus"
failed=()
names=(config vehicle soil_table dem map_server native_map lattice sensor_log pcd las)
# The rosbag reader's fuzzer exists when the ROS 1 component is built (cmake/Ros1.cmake).
[ -x "$build/bin/rosbag_fuzzer" ] && names+=(rosbag)
for name in "${names[@]}"; do
  artifacts=$build/fuzz-artifacts/$name
  work=$build/fuzz-work/$name  # what the fuzzer finds new; the seeds stay as made
  [ "$fixed" = 0 ] || rm -rf "$work"  # a fixed run starts from the seeds alone
  mkdir -p "$artifacts" "$work" "$corpus/$name"
  echo "== $name: $budget"
  if ! "$build/bin/${name}_fuzzer" "${limit[@]}" -timeout=20 -rss_limit_mb=2560 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts/" \
    "$work" "$corpus/$name" >"$build/fuzz-$name.log" 2>&1; then
    failed+=("$name")
    tail -n 40 "$build/fuzz-$name.log"
  else
    grep -E "stat::number_of_executed_units|cov:" "$build/fuzz-$name.log" | tail -n 2
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzzers with findings: ${failed[*]} (inputs in $build/fuzz-artifacts/)"
  exit 1
fi
echo "every fuzzer ran $budget without a finding"

#!/usr/bin/env bash
# README command 2: set up, build and run the whole test suite twice, a Release build and one
# with -fsanitize=address,undefined, then every libFuzzer target on 25000 seeded inputs
# (TP_FUZZ_RUNS) in a clang 14 build of the readers.
#   scripts/test.sh [--no-sanitize]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)

"$root/scripts/setup.sh" "$root/build" -DCMAKE_BUILD_TYPE=Release
ctest --test-dir "$root/build" -j "$jobs" --output-on-failure

if [ "${1:-}" != "--no-sanitize" ]; then
  # -g1 (line tables) is enough for sanitizer reports and compiles ~30 % faster than -g.
  # Bench programs are not run by the tests; skip them in the sanitizer build. A unity build
  # (8 sources a compiler run) halves the sanitizer tree's build: the instrumented code of the
  # shared templates (JSON, CLI11, Eigen) is generated once per batch instead of once per
  # source. The Release tree stays one source a run, so a missing #include still fails there.
  "$root/scripts/setup.sh" "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTP_SANITIZE=ON \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DTP_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON
  # The 100 m default-scenario trial runs in the Release pass only: under the sanitizers it
  # takes ~7 minutes, and every part it drives is tested under them on its own. So do the ROS
  # tests that first drive the simulator over the boulder world (~45 s a test process under
  # ASan): the node, the bag reader and the export run under the sanitizers in
  # RosNode.SensorFaults..., RosbagLog.* and the rosbag fuzzer. The three slowest tests under
  # the sanitizers (~5 minutes between them) run in the Release pass only too: their code runs
  # under them in ReplayCli.*, the other OmplPlanner.* tests and the other EveryPlanner cases.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:fast_unwind_on_malloc=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    LSAN_OPTIONS=suppressions="$root/scripts/lsan.supp" \
    ctest --test-dir "$root/build-asan" -j "$jobs" --output-on-failure \
    -E '^(DefaultScenario\.|ExportedBag\.|RosNode\.ABagPlayedOverALiveMaster|ReplayOfASimulatorLog\.|OmplPlanner\.RrtxStaticOnDubinsNeverReports|OmplPlanners/EveryPlanner\..*/SORRTstar_dubins)'
  # Every fuzzer for a fixed, seeded number of inputs in a clang 14 tree of its own
  # (tests/fuzz/README.md): the same inputs on every run, so a finding reproduces by hand.
  "$root/scripts/fuzz.sh" "${TP_FUZZ_RUNS:-25000}"
fi

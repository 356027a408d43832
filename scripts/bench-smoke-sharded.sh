#!/usr/bin/env bash
# CI check of issue 8: the smoke benchmark as 2 shards run side by side under GNU parallel,
# merged with `tplan bench-merge`, must equal the unsharded run (measured times, machine and
# date left out).
#   scripts/bench-smoke-sharded.sh [TPLAN [BENCH_CONFIG [WORK_DIR]]]
# Defaults: build/bin/tplan, configs/bench/smoke.yaml, a fresh temporary directory.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tplan=${1:-$root/build/bin/tplan}
config=${2:-$root/configs/bench/smoke.yaml}
work=${3:-$(mktemp -d)}
mkdir -p "$work"
command -v parallel >/dev/null || { echo "GNU parallel is not installed (apt-get install parallel)" >&2; exit 2; }

"$tplan" bench "$config" --out "$work/unsharded" --jobs 2 --quiet > "$work/unsharded.log"
# One worker per shard, both shards at once: the same two cores as --jobs 2.
parallel --will-cite --halt now,fail=1 \
  "$tplan" bench "$config" --shard {}/2 --out "$work/shard{}" --jobs 1 --quiet '>' "$work/shard{}.log" \
  ::: 0 1
"$tplan" bench-merge "$work/shard0" "$work/shard1" --out "$work/merged"
"$tplan" bench-merge --compare "$work/unsharded" "$work/merged"

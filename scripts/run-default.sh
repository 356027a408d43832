#!/usr/bin/env bash
# README command 1: set up, build, and run the main job on the embedded default scenario.
#   scripts/run-default.sh [extra tplan run args, e.g. --seed 3]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh" "$root/build"
exec "$root/build/bin/tplan" run "$root/configs/default.yaml" --out "$root/out/default" "$@"

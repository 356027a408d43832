#!/usr/bin/env bash
# The web viewer's browser test (docs/viewer.md), run by ctest as `viewer_e2e`:
#   scripts/viewer-e2e.sh TPLAN ARTIFACTS_DIR
# Records a small run (tests/hosts/viewer/viewer_scenario.yaml) with `tplan run --out`, a smoke
# benchmark with `tplan bench` (a shard of configs/bench/smoke.yaml; when the build has no bench
# command, a bench directory is assembled from the run), exports both with `tplan export-html`,
# and has Debian's Chromium, driven by playwright-core, check them through `tplan view` and
# offline.
# Screenshots go to ARTIFACTS_DIR. Exits 77 (ctest: skipped) when node or chromium is missing.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tplan=${1:?usage: viewer-e2e.sh TPLAN ARTIFACTS_DIR}
artifacts=${2:?usage: viewer-e2e.sh TPLAN ARTIFACTS_DIR}
chromium=${CHROMIUM:-/usr/bin/chromium}
web=$root/hosts/viewer/web

if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "viewer-e2e: SKIPPED: node and npm are not installed (Node.js >= 18 is needed)"
  exit 77
fi
if [ ! -x "$chromium" ]; then
  echo "viewer-e2e: SKIPPED: $chromium is missing (Debian package chromium: scripts/setup.sh installs it)"
  exit 77
fi
# playwright-core only: it brings no browser and downloads none.
if [ ! -d "$web/node_modules/playwright-core" ]; then
  echo "viewer-e2e: npm ci in $web"
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A trial that ends in a failure is a result (exit 1): the viewer shows it all the same.
run_ok() { "$@" || [ $? -eq 1 ]; }

echo "viewer-e2e: tplan run"
run_ok "$tplan" run "$root/tests/hosts/viewer/viewer_scenario.yaml" --out "$work/run" --quiet >/dev/null
# A third of the smoke benchmark's trials (every planner, every map) by default, to keep CI
# short; VIEWER_E2E_SHARD=0/1 runs all of it.
shard=${VIEWER_E2E_SHARD:-0/3}
if "$tplan" --help | grep -qE '^ +bench +' && [ -f "$root/configs/bench/smoke.yaml" ]; then
  echo "viewer-e2e: tplan bench configs/bench/smoke.yaml --shard $shard"
  run_ok "$tplan" bench "$root/configs/bench/smoke.yaml" --shard "$shard" --jobs 2 --quiet \
    --out "$work/bench" >/dev/null
else
  echo "viewer-e2e: this build has no \`tplan bench\`: the benchmark is assembled from the run"
  node "$web/e2e/make-bench.mjs" "$work/run" "$work/bench"
fi
"$tplan" export-html "$work/run" --out "$work/run.html"
"$tplan" export-html "$work/bench" --out "$work/bench.html"

mkdir -p "$artifacts"
rm -f "$artifacts"/*.png
node "$web/e2e/viewer.e2e.mjs" --tplan "$tplan" --run "$work/run" --bench "$work/bench" \
  --run-html "$work/run.html" --bench-html "$work/bench.html" --artifacts "$artifacts" \
  --chromium "$chromium"
echo "viewer-e2e: screenshots in $artifacts"

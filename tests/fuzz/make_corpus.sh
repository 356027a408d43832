#!/usr/bin/env bash
# tests/fuzz/make_corpus.sh BUILD_DIR OUT_DIR: the seed corpora of the fuzzers, one folder each
# in OUT_DIR, from the project's configs/, small cuts of the real files in ../shared/data
# (nothing big is copied into git) and files the project's own writers make (each fuzzer
# writes those when TP_FUZZ_SEED_OUT is set).
set -euo pipefail
build=$1
out=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
data=${TP_SHARED_DATA:-$root/../shared/data}
mkdir -p "$out"
seed() { mkdir -p "$out/$1"; cp "$2" "$out/$1/$(basename "$2")"; }
# A seed with a leading mode byte (the fuzzers that take one: dem, sensor_log).
moded() {
  mkdir -p "$out/$1"
  { printf "\\x$(printf %02x "$2")"; cat "$3"; } >"$out/$1/$(basename "$3").m$2"
}

for f in "$root"/configs/*.yaml "$root"/configs/bench/*.yaml "$root"/configs/planners/*.yaml \
  "$root"/configs/primitives/*.yaml; do seed config "$f"; done
for f in "$root"/configs/vehicles/*.yaml; do seed vehicle "$f"; done
for f in "$root"/configs/soils/*.yaml; do seed soil_table "$f"; done

# Lattice files: Smac's as shipped is 200 kB; three of its primitives keep every field.
python3 - "$root/configs/primitives/jackal_16_smac.json" "$out/lattice" <<'PY'
import json, os, sys
j = json.load(open(sys.argv[1]))
os.makedirs(sys.argv[2], exist_ok=True)
j["primitives"] = j["primitives"][:3]
json.dump(j, open(os.path.join(sys.argv[2], "smac_3.json"), "w"), indent=1)
PY

if [ -d "$data" ]; then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  # DEMs: 16 x 16 cuts keep each file's type, nodata and georeference.
  export GDAL_PAM_ENABLED=NO
  gdal_translate -q -srcwin 100 100 16 16 "$data/dem/bigtujunga.tif" "$tmp/bigtujunga_16.tif"
  gdal_translate -q -srcwin 200 60 16 16 "$data/dem/small_dem_3m_merged.tif" "$tmp/small_dem_16.tif"
  gdal_translate -q -of AAIGrid -srcwin 10 10 12 12 "$data/dem/west_bijou_gully.asc" \
    "$tmp/west_bijou_12.asc"
  for m in 0 4 20; do moded dem $m "$tmp/bigtujunga_16.tif"; moded dem $m "$tmp/small_dem_16.tif"; done
  for m in 1 5; do moded dem $m "$tmp/west_bijou_12.asc"; done
  # PCD: the binary Autzen subset as is (55 kB, float64 fields) and 40 points of the ASCII one.
  seed pcd "$data/lidar/autzen-utm.pcd"
  python3 - "$data/lidar/Topography_local.pcd" "$out/pcd/topography_40.pcd" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
data = lines.index(next(l for l in lines if l.startswith("DATA")))
head = [("WIDTH 40" if l.startswith("WIDTH") else "POINTS 40" if l.startswith("POINTS") else l)
        for l in lines[:data + 1]]
open(sys.argv[2], "w").write("\n".join(head + lines[data + 1:data + 41]) + "\n")
PY
  # LAS: the header, the CRS records and the first 40 points of each real file (its count
  # patched), and the LAZ header alone.
  python3 - "$data/lidar" "$out/las" <<'PY'
import os, struct, sys
src, dst = sys.argv[1], sys.argv[2]
os.makedirs(dst, exist_ok=True)
for name in ("Topography.las", "autzen_trim.las", "Topography.laz"):
    b = bytearray(open(os.path.join(src, name), "rb").read())
    start, length = struct.unpack_from("<I", b, 96)[0], struct.unpack_from("<H", b, 105)[0]
    keep = 0 if name.endswith(".laz") else 40
    struct.pack_into("<I", b, 107, keep)
    open(os.path.join(dst, name + ".40"), "wb").write(b[:start + keep * length])
PY
fi

for f in map_server native_map sensor_log pcd rosbag; do
  if [ -x "$build/bin/${f}_fuzzer" ]; then
    TP_FUZZ_SEED_OUT="$out/$f" "$build/bin/${f}_fuzzer" >/dev/null 2>&1
  fi
done

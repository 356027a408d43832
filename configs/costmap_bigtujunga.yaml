# Demo for `tplan costmap` (docs/costmap.md): the paper's cost maps (Fig. 5) on a real DEM, the
# Big Tujunga catchment (San Gabriel Mountains, SRTM 30 m, 1197 x 643 cells, median slope 22 deg).
# NEEDS ../shared/data (not part of the project; see its PROVENANCE.md): the DEM path below is
# relative to this file. The DEM carries no soil, so run it with synthetic soil labels:
#   build/bin/tplan costmap configs/costmap_bigtujunga.yaml --soil-from-synthetic 7 --out out/costmap
seed: 1
vehicle:
  include: vehicles/rgator.yaml   # the paper's field vehicle; 30 m cells are a vehicle-scale prior for it
map:
  type: files
  elevation: ../../shared/data/dem/bigtujunga.tif
  resolution_m: 0                 # keep the native 30 m: 1197 x 643 cells, drawn at 1024 x 550
cost_model:
  c_high: 1.0                     # the paper's default: c_total >= 1 is lethal
cost_terms:
  - type: soil_bekker
    table: soils/paper.yaml       # the paper's Table I
    model: bekker
    estimate: ucb
  - type: slope
    tau_slope: 1.0                # c_slope = min(|grad h|, 1), fused with alpha_fuse = 1.5

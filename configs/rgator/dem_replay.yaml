# `tplan replay MANIFEST.yaml --config configs/rgator/dem_replay.yaml`: the R-Gator on a real
# DEM prior (a GeoTIFF through GDAL) with clouds, poses and label rasters from a manifest
# (hosts/rgator/README.md). NEEDS ../shared/data (see its PROVENANCE.md): the DEM path is
# relative to this file. A 3 m survey DEM in centimetres, resampled to 1.5 m cells: the
# mapping's octree voxel (at most 2 m) is one cell.
seed: 1
vehicle:
  include: ../vehicles/rgator.yaml
map:
  type: files
  elevation: ../../../shared/data/dem/small_dem_3m_merged.tif
  z_scale: 0.01               # the DEM's values are centimetres (PROVENANCE.md)
  resolution_m: 1.5
cost_model:
  c_high: 1.0
cost_terms:
  - type: slope
    tau_slope: 1.0
primitives:
  type: dubins
  lattice_resolution_m: 1.5   # the map's cell
  heading_bins: 16
global_planner:
  type: vd_rrt_star
  max_iterations: 20000
local_repairer:
  type: vd_dstar_lite
  horizon_m: 30
hybrid:
  lookahead_m: 20
  repair_slice_iterations: 384
  repair_time_s: 5.0
mapping:                      # on 1.5 m cells: the octree's voxel is a whole cell
  octree_resolution_m: 1.5
  ground_radius_m: 1.5
  residual_spacing_m: 1.5
  obstacle_max_height_m: 2.0
  max_range_m: 30
replay:
  rate_hz: 100                # the paper's tick
  map_update_hz: 2
  stale_cloud_timeout_s: 0.5  # five revolutions of a 10 Hz LiDAR
  pose_jump_m: 2.0
  pose_jump_rad: 0.5
  prior: map

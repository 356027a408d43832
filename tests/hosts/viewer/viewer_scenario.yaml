# A small closed-loop scenario for the viewer's tests (scripts/viewer-e2e.sh): the default
# scenario's world (relief, soils, obstacles, coarse prior, LiDAR) on 40 m x 30 m, so that a
# run with repairs takes seconds. Budgets are iteration caps: the run is the same everywhere.
seed: 7
vehicle:
  include: ../../../configs/vehicles/jackal.yaml
map:
  type: synthetic
  cells_x: 400
  cells_y: 300
  resolution_m: 0.1
  seed: -1
  amplitude_m: 0.8
  persistence: 0.4
  soil_fractions: [0.1, 0.15, 0.1, 0.275, 0.275, 0.1]
  obstacle_density: 0.03
  obstacle_mix: [0.3, 0.3, 0.25, 0.15]
cost_model:
  c_high: 1.0
cost_terms:
  - type: soil_bekker
    table: ../../../configs/soils/paper.yaml
    estimate: ucb
  - type: slope
  - type: attitude
start: [4.0, 5.0, 0.6]
goal: [34.0, 24.0, 0.6]
primitives:
  type: dubins
  lattice_resolution_m: 0.5
  heading_bins: 16
global_planner:
  type: vd_rrt_star
  max_iterations: 6000
local_repairer:
  type: vd_dstar_lite
  horizon_m: 15
hybrid:
  lookahead_m: 10.0
  repair_time_s: 30.0
  repair_slice_iterations: 384
  repair_slice_s: 30.0
  reseed_iterations: 4000
  reseed_time_s: 60.0
prior:
  resolution_m: 2.0
  obstacle_fraction: 0.5
simulation:
  rate_hz: 100

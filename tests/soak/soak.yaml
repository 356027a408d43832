# The soak's world (tests/soak/README.md): a 20 m x 20 m synthetic loam world at 0.1 m with
# gentle relief and no obstacles (the soak adds and removes its own), the shipped Jackal, the
# paper's three cost terms and its hybrid pipeline (VD-RRT* seeds, VD-D* Lite repairs) on the
# Dubins lattice. Every budget that ends a search is an iteration count and the clocks are
# generous fail-safes, so that a run repeats bit for bit on a loaded machine and under ASan.
seed: 11
vehicle:
  include: ../../configs/vehicles/jackal.yaml
map:
  type: synthetic
  cells_x: 200
  cells_y: 200
  resolution_m: 0.1
  amplitude_m: 0.2
  obstacle_density: 0.0
  soil_labels: [loam, sand]   # sand (lethal for the Jackal on UCB) only where the soak puts it
  soil_fractions: [1, 0]
cost_model:
  # A margin for the follower's tracking error (a few cm on Dubins arcs): with the default 0 a
  # repaired path may graze a post, and the follower's 1.7 cm off it put the body onto one
  # (t = 2132 s of the first 10^6-tick soak; README.md).
  clearance_m: 0.05
cost_terms:
  - {type: soil_bekker, table: ../../configs/soils/paper.yaml}
  - {type: slope}
  - {type: attitude}
primitives: {type: dubins, lattice_resolution_m: 0.5, heading_bins: 16}
global_planner: {type: vd_rrt_star, max_iterations: 3000}
local_repairer: {type: vd_dstar_lite, horizon_m: 15}
hybrid:
  repair_time_s: 30
  reseed_time_s: 60
  repair_slice_s: 30
  repair_slice_iterations: 384
  reseed_iterations: 3000

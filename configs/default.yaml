# The embedded default scenario (SPEC §6): a Jackal drives a generated 1024 x 1024 world at
# 0.1 m with the paper's hybrid pipeline (VD-RRT* seeds, VD-D* Lite repairs), starting from a
# coarse prior and mapping the world with an emulated 16-channel LiDAR; an independent judge
# decides the outcome. Needs no external file. `tplan run configs/default.yaml` runs it.
seed: 1
vehicle:
  include: vehicles/jackal.yaml
map:
  type: synthetic
  cells_x: 1024
  cells_y: 1024
  resolution_m: 0.1
  seed: -1                  # -1: the run's seed
  amplitude_m: 1.5          # Perlin relief: mean slope ~0.12 (7 deg), the steepest spots lethal
  persistence: 0.4
  soil_fractions: [0.1, 0.15, 0.1, 0.275, 0.275, 0.1]   # pavement ... sand (lethal for the Jackal)
  obstacle_density: 0.03    # SPEC §6: 2-6 %
  obstacle_mix: [0.3, 0.3, 0.25, 0.15]   # posts, boulders, fences, depressions
cost_model:
  c_high: 1.0               # c_total >= c_high is lethal
cost_terms:                 # J(e) = integral of 1 + sum(weight * term) ds (SPEC §3)
  - type: soil_bekker
    weight: 1.0
    table: soils/paper.yaml   # the paper's Table I
    model: bekker
    estimate: ucb             # plan on the fail-safe upper bound
  - type: slope
    weight: 1.0
    tau_slope: 1.0            # fused into c_total with alpha_fuse = 1.5
    fit_window_cells: 2       # slope of the plane over 0.5 m (the Jackal's length): the mosaic's
                              # centimetre noise made 1 in 2 false lethal cells near the path
  - type: attitude
    weight: 1.0
    penalty_start: 0.6        # alpha_max = 0.6 pitch_limit, beta_max = 0.6 roll_limit
start: [37.0, 5.0, 1.2220]
goal: [69.0, 93.0, 1.2220]  # 93.6 m from the start: the paper's 75-100 m query
primitives:                 # exact steering and the 0.5 m x 16-heading lattice (SPEC §4)
  type: dubins
  lattice_resolution_m: 0.5
  heading_bins: 16
global_planner:             # the paper's Algorithm 1; `tplan plan configs/default.yaml` runs it
  type: vd_rrt_star
  max_iterations: 40000     # an iteration budget keeps the result bit-for-bit repeatable
  tree_heading_fraction: 1.0  # samples head away from their nearest node: 5x the nodes per
                              # iteration, J 134.9 vs 139.6 for 40k (docs/performance.md)
local_repairer:             # the paper's Algorithm 2 on the same lattice
  type: vd_dstar_lite
  horizon_m: 20             # the repair window around the vehicle (> hybrid.lookahead_m)
hybrid:
  epsilon: 0.02             # repair when the remaining path's J rises by 2% (SPEC §3 default)
  splice_ahead_m: 1.0       # detours leave the committed path at the first lattice state 1 m ahead
  lookahead_m: 15.0         # blockages and cost rises farther along the path wait till they come closer
  repair_time_s: 5.0        # a repair may go on over ticks for this long in all (a fail-safe), then re-seed
  repair_slice_iterations: 384   # each tick's share of a repair (~4 ms); iterations keep runs repeatable
  repair_slice_s: 0.05      # ... and the clock only as a fail-safe, so that a loaded machine gives the same run
  reseed_iterations: 15000  # a re-seed while driving: VD-RRT* for ~1 s instead of the seed's 40k
  reseed_time_s: 30.0       # generous: VD-RRT*'s iteration budget ends a re-seed, not the clock
  fusion_cells_per_tick: 0  # a delivery (~1.7e5 cells) in its tick; 20000 spreads it over ~9 ticks
                            # (tick p99 4.5 ms) but drove 166 m in one trial: see docs/performance.md
prior:                      # what the planner knows at the start
  resolution_m: 2.0         # a 2 m survey DEM and soil map
  obstacle_fraction: 0.5    # half the obstacles are known; the rest are discovered
simulation:
  rate_hz: 100              # the control loop and the planner's tick
  progress_every_s: 10
# world:, lidar:, mapping:, follower:, judge: take their defaults (docs/simulation.md).

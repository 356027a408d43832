# The embedded default scenario: a Jackal on a generated 1024 x 1024 world at 0.1 m.
# Needs no external file. `tplan run configs/default.yaml` runs it.
seed: 1
vehicle:
  include: vehicles/jackal.yaml
map:
  type: synthetic
  cells_x: 1024
  cells_y: 1024
  resolution_m: 0.1
  seed: -1                  # -1: the run's seed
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

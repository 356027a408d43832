# The paper's system (SPEC §5): VD-RRT* seeds the backbone on the default world, VD-D* Lite
# repairs it on the same Dubins lattice. Swapping in a baseline is one line: another
# global_planner (configs/planners/) or local_repairer type.
include: default.yaml
local_repairer:
  type: vd_dstar_lite
  horizon_m: 30             # the repair window around the vehicle
hybrid:
  epsilon: 0.02             # repair when the remaining path's J rises by 2% (SPEC §3 default)
  splice_ahead_m: 1.0       # detours leave the committed path at the first lattice state 1 m ahead
  repair_time_s: 0.05
  reseed_time_s: 2.0

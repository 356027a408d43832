# Baseline (iii) of the paper's Table II, labelled honestly: OMPL 1.5 ships only RRTXstatic
# (no dynamic RRTX), so this is "RRTXstatic (OMPL)", replanned from scratch on a map change.
# The same geometric metric as rrt_star_geometric.yaml: Dubins steering, path length, obstacles
# only. The default scenario comes from ../default.yaml.
include: ../default.yaml
primitives:
  type: dubins
global_planner:
  type: ompl_planner
  name: RRTXstatic (OMPL)       # the label hosts print for this planner
  planner: RRTXstatic
  objective: path_length
  validity: obstacles_only
  # RRTXstatic assumes symmetric motions: it marks the reverse of each edge it inserts as
  # checked, which on Dubins is a different, unchecked motion. Allowed here because the
  # baseline is defined on Dubins; the plugin re-checks every returned path and reports an
  # invalid one as no_path (counted as a failure of the baseline, not hidden).
  allow_asymmetric: true
  max_iterations: 20000
  planner_params:
    range: 5.0

# Baseline (i) of the paper's Table II: geometric RRT*. OMPL's RRTstar with Dubins steering,
# optimising path length and checking obstacles only — soil, slope and attitude are ignored
# while planning (the judge still sees them). The reported cost is always the terrain J of the
# path (+inf where it crosses terrain the terrain evaluator calls lethal), so baselines compare.
# The default scenario (map, vehicle, cost terms, start, goal) comes from ../default.yaml.
include: ../default.yaml
primitives:
  type: dubins                  # R_min from the vehicle (Jackal: 0.5 m), forward only
global_planner:
  type: ompl_planner
  name: RRTstar geometric (OMPL)  # the label hosts print for this planner
  planner: RRTstar
  objective: path_length
  validity: obstacles_only
  # OMPL's RRTstar does not declare itself `directed` in its specs, so on a forward-only space
  # it is refused unless allowed. With delayed collision checking (its default) it checks every
  # edge in the direction it is driven; every returned path is re-checked regardless.
  allow_asymmetric: true
  max_iterations: 20000
  planner_params:
    range: 5.0                  # m; OMPL's default is 20% of the space's extent (29 m here)

# Kinematic bicycle primitives for the R-Gator: L = 1.87 m, phi_max = 0.55 rad, so
# R_min = L / tan(phi_max) = 3.06 m; arcs timed at the vehicle's 2 m/s; reverse allowed.
vehicle:
  include: ../vehicles/rgator.yaml
map:
  type: synthetic
  cells_x: 16
  cells_y: 16
  resolution_m: 0.5
primitives:
  type: bicycle
  reverse: true
  heading_bins: 16

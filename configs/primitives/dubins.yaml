# Dubins primitives for the Jackal (R_min from its vehicle file). `tplan steer` and
# `tplan primitives` read only the vehicle and the primitives: section; the map is a small
# placeholder because every pipeline config needs one.
vehicle:
  include: ../vehicles/jackal.yaml
map:
  type: synthetic
  cells_x: 16
  cells_y: 16
  resolution_m: 0.5
primitives:
  type: dubins
  turning_radius_m: 0         # 0 = the vehicle's min_turning_radius_m (0.5 m)
  lattice_resolution_m: 0.5
  heading_bins: 16

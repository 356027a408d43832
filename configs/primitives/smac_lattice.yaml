# Dubins steering with the lattice read from a Nav2 Smac Planner primitive file instead of
# generated. jackal_16_smac.json was written by
#   tplan primitives configs/primitives/dubins.yaml --format smac --out configs/primitives/jackal_16_smac.json
# and any Smac file works the same way (its grid and headings are used; its arcs must not be
# tighter than the vehicle's R_min; in-place rotations are skipped and reported).
vehicle:
  include: ../vehicles/jackal.yaml
map:
  type: synthetic
  cells_x: 16
  cells_y: 16
  resolution_m: 0.5
primitives:
  type: dubins
  lattice_file: jackal_16_smac.json   # relative to this file

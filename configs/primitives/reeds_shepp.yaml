# Reeds-Shepp primitives (forward and reverse) for the Jackal, 32 lattice headings.
vehicle:
  include: ../vehicles/jackal.yaml
map:
  type: synthetic
  cells_x: 16
  cells_y: 16
  resolution_m: 0.5
primitives:
  type: reeds_shepp
  lattice_resolution_m: 0.5
  heading_bins: 32

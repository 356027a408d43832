# Dubins steering with the lattice read from a Nav2 Smac Planner primitive file instead of
# generated (write one with: tplan primitives configs/primitives/dubins.yaml --format smac
# --out /tmp/smac.json). The file's grid and headings are used; its arcs must not be tighter
# than the Jackal's 0.5 m.
vehicle:
  include: ../vehicles/jackal.yaml
map:
  type: synthetic
  cells_x: 16
  cells_y: 16
  resolution_m: 0.5
primitives:
  type: dubins
  lattice_file: /tmp/smac.json

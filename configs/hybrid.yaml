# The paper's system (SPEC §5): VD-RRT* seeds the backbone, VD-D* Lite repairs it on the same
# Dubins lattice. configs/default.yaml is that system on the default world; this file names it.
# Swapping in a baseline is one line: another global_planner (configs/planners/) or
# local_repairer type.
include: default.yaml

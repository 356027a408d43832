#pragma once

#include <vector>

#include "tp/geometry/pose.hpp"
#include "tp/map/grid_geometry.hpp"

namespace tp {

// Distances t in (0, |length|) along a constant-curvature segment (see advanceAlongArc) at which
// it crosses a cell boundary of `grid`, appended to `out` unsorted. Closed form: lines x = X
// and y = Y meet an arc where sin or cos of the heading takes one value.
void appendGridCrossings(const Pose2& start, double kappa, double length, const GridGeometry& grid,
                         std::vector<double>& out);

}  // namespace tp

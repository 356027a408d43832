#pragma once

#include <vector>

#include "tp/geometry/arc_motion.hpp"
#include "tp/map/grid_geometry.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp {

// One piece of a constant-curvature motion that J(e) prices with one cell and whose poses the
// footprint check of that cell covers: arc length [a, b] from the segment's start.
struct CellSpan {
  double a, b;
  CellIndex cell;
};

// A piece of arc shorter than this (m) is a rounding artefact of a path along or tangent to a
// grid line (an apex within ~1e-11 m of it, a corner passed within rounding): it joins the span
// that follows it (the last one: the span before). The body moves less than this meanwhile.
inline constexpr double kGrazeLength = 1e-5;
// A point this close (in cells) to a grid line is on it, and belongs to the cell above or to the
// right (the half-open convention of GridGeometry::cellAt), whatever the rounding of its
// absolute position (which is ~1e-11 cells at 1e5 cells from the origin).
inline constexpr double kOnGridLine = 1e-9;

// The spans of `seg` driven from `start`, in order of s; they tile [0, |length|] (none when the
// length is <= 1e-12 m). A span is a maximal run of the pieces between grid-line crossings that
// lie in one cell, plus the pieces shorter than kGrazeLength around it: so the partition of a
// path lying on a grid line, or touching one, does not depend on which side of the line the
// rounding of its absolute position puts it. This is what makes a lattice edge's J the same
// function of the map wherever the edge starts (LatticeEdgeCosts relies on it).
// `cuts` is scratch; afterwards it holds the sorted crossings, 0 and |length|.
void cellSpans(const Pose2& start, const PrimitiveSegment& seg, const GridGeometry& grid,
               std::vector<double>& cuts, std::vector<CellSpan>& out);

// The cell of world point p, with points within kOnGridLine of a grid line put on it.
CellIndex cellOnGrid(const GridGeometry& grid, const Eigen::Vector2d& p);

}  // namespace tp

#include "tp/cost/cell_spans.hpp"

#include <algorithm>
#include <cmath>

#include "tp/geometry/grid_crossings.hpp"

namespace tp {

namespace {

int onGridFloor(double d) {
  const double r = std::round(d);
  return int(std::abs(d - r) < kOnGridLine ? r : std::floor(d));
}

}  // namespace

CellIndex cellOnGrid(const GridGeometry& grid, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = (p - grid.origin()) * grid.inverseResolution();
  return {onGridFloor(d.x()), onGridFloor(d.y())};
}

void cellSpans(const Pose2& start, const PrimitiveSegment& seg, const GridGeometry& grid,
               std::vector<double>& cuts, std::vector<CellSpan>& out) {
  out.clear();
  const double len = std::abs(seg.length), sign = seg.length < 0 ? -1.0 : 1.0;
  cuts.assign({0.0, len});
  if (len <= 1e-12) return;
  appendGridCrossings(start, seg.curvature, seg.length, grid, cuts);
  std::sort(cuts.begin(), cuts.end());
  const ArcMotion arc(start, seg.curvature);
  double from = 0.0;  // where the next span starts: the short pieces before it join it
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    if (b - a < kGrazeLength) continue;
    const CellIndex c = cellOnGrid(grid, arc.at(sign * 0.5 * (a + b)).position());
    if (!out.empty() && out.back().cell == c) {
      out.back().b = b;  // a crossing that leaves the cell unchanged: a line the path lies on
      continue;
    }
    if (!out.empty()) from = out.back().b;
    out.push_back({from, b, c});
  }
  if (out.empty())  // shorter than kGrazeLength x its pieces: one span
    out.push_back({0.0, len, cellOnGrid(grid, arc.at(sign * 0.5 * len).position())});
  out.back().b = len;
}

}  // namespace tp

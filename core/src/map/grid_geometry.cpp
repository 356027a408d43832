#include "tp/map/grid_geometry.hpp"

#include <cmath>
#include <string>

#include "tp/diagnostics.hpp"

namespace tp {

GridGeometry::GridGeometry(Eigen::Vector2d origin, double resolution, int nx, int ny)
    : origin_(origin),
      resolution_(resolution),
      inv_resolution_(1.0 / resolution),
      nx_(nx),
      ny_(ny) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw InputError("grid resolution must be a positive number of metres, got " +
                     std::to_string(resolution));
  if (nx <= 0 || ny <= 0)
    throw InputError("grid size must be positive, got " + std::to_string(nx) + " x " +
                     std::to_string(ny) + " cells");
  if (!origin.allFinite()) throw InputError("grid origin must be finite");
}

Eigen::Vector2d GridGeometry::cellCenter(CellIndex c) const {
  return origin_ + Eigen::Vector2d(c.ix + 0.5, c.iy + 0.5) * resolution_;
}

CellRegion GridGeometry::regionOf(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const {
  const CellIndex a = cellAtUnchecked(lo);
  const CellIndex b = cellAtUnchecked(hi);
  return clip({a.ix, a.iy, b.ix + 1, b.iy + 1});
}

bool GridGeometry::operator==(const GridGeometry& o) const {
  return origin_ == o.origin_ && resolution_ == o.resolution_ && nx_ == o.nx_ && ny_ == o.ny_;
}

}  // namespace tp

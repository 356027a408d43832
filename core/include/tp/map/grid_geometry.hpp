#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>

#include "tp/map/cell_region.hpp"

namespace tp {

// The one geometry all layers of a TerrainMap share (SPEC §2): origin = world (x, y) of the
// lower-left corner, square cells of size `resolution`, nx columns (east) by ny rows (north).
// Cell (ix, iy) has its centre at origin + ((ix + 1/2), (iy + 1/2)) * resolution.
class GridGeometry {
 public:
  GridGeometry() = default;
  // Throws InputError on a non-positive size or resolution, or a non-finite origin.
  GridGeometry(Eigen::Vector2d origin, double resolution, int nx, int ny);

  const Eigen::Vector2d& origin() const { return origin_; }
  double resolution() const { return resolution_; }
  double inverseResolution() const { return inv_resolution_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  std::size_t cellCount() const { return std::size_t(nx_) * std::size_t(ny_); }
  Eigen::Vector2d size() const { return {nx_ * resolution_, ny_ * resolution_}; }
  CellRegion full() const { return {0, 0, nx_, ny_}; }

  bool contains(CellIndex c) const { return c.ix >= 0 && c.iy >= 0 && c.ix < nx_ && c.iy < ny_; }
  // These three are inline: the mapper and the LiDAR call them for every return of a scan.
  // Inside the map's rectangle [origin, origin + size).
  bool containsWorld(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - origin_;
    return d.x() >= 0.0 && d.y() >= 0.0 && d.x() < nx_ * resolution_ && d.y() < ny_ * resolution_;
  }
  // The cell whose square holds p, or nullopt off the map.
  std::optional<CellIndex> cellAt(const Eigen::Vector2d& p) const {
    if (!p.allFinite() || !containsWorld(p)) return std::nullopt;
    const CellIndex c = cellAtUnchecked(p);
    // Guards the last cell against rounding of (p - origin) / resolution up to nx.
    if (!contains(c)) return std::nullopt;
    return c;
  }
  // Unchecked: may return indices outside the map.
  CellIndex cellAtUnchecked(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = (p - origin_) * inv_resolution_;
    return {int(std::floor(d.x())), int(std::floor(d.y()))};
  }
  Eigen::Vector2d cellCenter(CellIndex c) const;
  std::size_t linearIndex(CellIndex c) const { return std::size_t(c.iy) * nx_ + c.ix; }
  CellRegion clip(const CellRegion& r) const { return r.intersected(full()); }
  // Cells touched by the world rectangle [lo, hi], clipped to the map.
  CellRegion regionOf(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const;

  bool operator==(const GridGeometry& o) const;
  bool operator!=(const GridGeometry& o) const { return !(*this == o); }

 private:
  Eigen::Vector2d origin_{0.0, 0.0};
  double resolution_ = 1.0;
  double inv_resolution_ = 1.0;  // multiplied, not divided, in the per-sample hot paths
  int nx_ = 0;
  int ny_ = 0;
};

}  // namespace tp

#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "tp/map/grid_geometry.hpp"
#include "tp/map/layer.hpp"

namespace tp::test {

// The flat-topped-column intersection found without any traversal logic: every time at which
// the ray crosses a grid line is listed and sorted, and each piece between two crossings is
// tested against the column under its midpoint. Slow and independent of castRay's DDA.
inline std::optional<double> referenceCast(const GridGeometry& g, const FloatLayer& surface,
                                           const Eigen::Vector3d& origin,
                                           const Eigen::Vector3d& direction, double max_range) {
  const Eigen::Vector3d d = direction.normalized();
  std::vector<double> ts{0.0, max_range};
  auto crossings = [&](int axis, int lines) {
    if (d[axis] == 0) return;
    for (int m = 0; m <= lines; ++m) {
      const double t = (g.origin()[axis] + m * g.resolution() - origin[axis]) / d[axis];
      if (t > 0 && t < max_range) ts.push_back(t);
    }
  };
  crossings(0, g.nx());
  crossings(1, g.ny());
  std::sort(ts.begin(), ts.end());
  for (std::size_t n = 0; n + 1 < ts.size(); ++n) {
    const double a = ts[n], b = ts[n + 1];
    if (!(b > a)) continue;
    const Eigen::Vector3d mid = origin + 0.5 * (a + b) * d;
    const int ix = int(std::floor((mid.x() - g.origin().x()) / g.resolution()));
    const int iy = int(std::floor((mid.y() - g.origin().y()) / g.resolution()));
    if (ix < 0 || iy < 0 || ix >= g.nx() || iy >= g.ny()) continue;
    const double h = surface(ix, iy);
    if (std::isnan(h)) continue;
    const double za = origin.z() + a * d.z(), zb = origin.z() + b * d.z();
    if (std::min(za, zb) <= h) return za <= h ? a : a + (za - h) / -d.z();
  }
  return std::nullopt;
}

}  // namespace tp::test

#include "tp/cost/vehicle_footprint.hpp"

#include <algorithm>
#include <cmath>

#include "tp/geometry/pose.hpp"

namespace tp {

bool rectangleOverlapsSquare(double cx, double cy, double yaw, double length, double width,
                             double sx, double sy, double half_side) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double hl = 0.5 * length, hw = 0.5 * width;
  const double dx = sx - cx, dy = sy - cy;
  // World axes: the rectangle's half extents projected on x and y.
  if (std::abs(dx) > hl * std::abs(c) + hw * std::abs(s) + half_side) return false;
  if (std::abs(dy) > hl * std::abs(s) + hw * std::abs(c) + half_side) return false;
  // Body axes: the square's half extent projected on the body axes is half_side (|c| + |s|).
  const double along = dx * c + dy * s, across = -dx * s + dy * c;
  const double r = half_side * (std::abs(c) + std::abs(s));
  return std::abs(along) <= hl + r && std::abs(across) <= hw + r;
}

FootprintTable::FootprintTable(double length, double width, double res, int heading_bins) {
  const double bin = 2.0 * M_PI / heading_bins;
  // Sweeping the heading over half a bin moves a corner by at most its radius times the angle.
  const double sweep = 0.5 * std::hypot(length, width) * 0.5 * bin;
  const double grown_l = length + 2.0 * sweep, grown_w = width + 2.0 * sweep;
  // The centre may sit anywhere in its cell: test each cell square grown by half a cell.
  const double half_side = res;
  const int reach = int(std::ceil((0.5 * std::hypot(grown_l, grown_w) + res) / res)) + 1;
  bins_.resize(heading_bins);
  for (int b = 0; b < heading_bins; ++b) {
    const double yaw = b * bin;
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx)
        if (rectangleOverlapsSquare(0, 0, yaw, grown_l, grown_w, dx * res, dy * res, half_side)) {
          bins_[b].push_back({dx, dy});
          reach_ = std::max({reach_, std::abs(dx), std::abs(dy)});
        }
  }
}

int FootprintTable::binOf(double yaw) const {
  const int n = int(bins_.size());
  int b = int(std::lround(wrapAngle(yaw) / binWidth())) % n;
  return b < 0 ? b + n : b;
}

const std::vector<CellIndex>& FootprintTable::at(double yaw) const { return bins_[binOf(yaw)]; }

}  // namespace tp

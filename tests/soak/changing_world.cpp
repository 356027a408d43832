#include "changing_world.hpp"

#include <algorithm>
#include <cmath>

#include "tp/cost/vehicle_footprint.hpp"
#include "tp/diagnostics.hpp"

namespace tp::soak {

ChangingWorld::ChangingWorld(TerrainMap& map) : map_(&map) {
  const LabelLayer& labels = map.labelLayer(layers::kSoilLabel);
  original_labels_ = labels.data();
  const auto it = std::find(labels.legend.begin(), labels.legend.end(), "sand");
  if (it == labels.legend.end())
    throw InputError("the soak's map needs 'sand' in its soil legend (soil_labels)");
  sand_ = std::int32_t(it - labels.legend.begin());
  original_occupancy_ = map.floatLayer(layers::kOccupancy).data();
}

CellRegion ChangingWorld::cellsOf(const Blocker& b) const {
  const Eigen::Vector2d r(b.radius_m, b.radius_m);
  return map_->geometry().regionOf(b.centre - r, b.centre + r);
}

// A cell is covered when its centre lies in the disc, and the cell under the centre always
// is, so that a post thinner than a cell is still seen.
bool ChangingWorld::covers(const Blocker& b, CellIndex c) const {
  const GridGeometry& g = map_->geometry();
  return (g.cellCenter(c) - b.centre).norm() <= b.radius_m || g.cellAt(b.centre) == c;
}

void ChangingWorld::redraw(Blocker::Kind kind, const CellRegion& region) {
  FloatLayer& occupancy = map_->floatLayer(layers::kOccupancy);
  LabelLayer& labels = map_->labelLayer(layers::kSoilLabel);
  const int nx = map_->geometry().nx();
  for (int iy = region.iy0; iy < region.iy1; ++iy)
    for (int ix = region.ix0; ix < region.ix1; ++ix) {
      const bool covered = std::any_of(blockers_.begin(), blockers_.end(), [&](const Blocker& b) {
        return b.kind == kind && covers(b, {ix, iy});
      });
      if (kind == Blocker::Kind::post)
        occupancy(ix, iy) = covered ? 1.0f : original_occupancy_[std::size_t(iy) * nx + ix];
      else
        labels(ix, iy) = covered ? sand_ : original_labels_[std::size_t(iy) * nx + ix];
    }
}

namespace {
const char* layerOf(Blocker::Kind kind) {
  return kind == Blocker::Kind::post ? layers::kOccupancy : layers::kSoilLabel;
}
}  // namespace

MapChange ChangingWorld::add(const Blocker& b) {
  blockers_.push_back(b);
  const CellRegion region = cellsOf(b);
  redraw(b.kind, region);
  return {layerOf(b.kind), region};
}

MapChange ChangingWorld::remove(std::size_t i) {
  const Blocker b = blockers_.at(i);
  blockers_.erase(blockers_.begin() + std::ptrdiff_t(i));
  const CellRegion region = cellsOf(b);
  redraw(b.kind, region);
  return {layerOf(b.kind), region};
}

bool ChangingWorld::collides(const Pose2& pose, double length, double width) const {
  const GridGeometry& g = map_->geometry();
  const FloatLayer& occupancy = map_->floatLayer(layers::kOccupancy);
  const double reach = 0.5 * std::hypot(length, width);
  const CellRegion near = g.regionOf(pose.position() - Eigen::Vector2d(reach, reach),
                                     pose.position() + Eigen::Vector2d(reach, reach));
  const double half = 0.5 * g.resolution();
  for (int iy = near.iy0; iy < near.iy1; ++iy)
    for (int ix = near.ix0; ix < near.ix1; ++ix) {
      if (!(occupancy(ix, iy) > 0.5f)) continue;
      const Eigen::Vector2d c = g.cellCenter({ix, iy});
      if (rectangleOverlapsSquare(pose.x, pose.y, pose.yaw, length, width, c.x(), c.y(), half))
        return true;
    }
  return false;
}

double ChangingWorld::clearance(const Pose2& pose, double length, double width,
                                double max_m) const {
  if (collides(pose, length, width)) return 0.0;
  double lo = 0.0, hi = max_m;  // the body grown by lo clears, by hi may not
  if (!collides(pose, length + 2.0 * hi, width + 2.0 * hi)) return max_m;
  while (hi - lo > 1e-3) {
    const double mid = 0.5 * (lo + hi);
    (collides(pose, length + 2.0 * mid, width + 2.0 * mid) ? hi : lo) = mid;
  }
  return lo;
}

}  // namespace tp::soak

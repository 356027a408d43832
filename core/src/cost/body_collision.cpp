#include "tp/cost/body_collision.hpp"

#include <fcl/fcl.h>
#include <octomap/OcTree.h>

namespace tp {

struct BodyCollisionChecker::Impl {
  GridGeometry geometry;
  std::shared_ptr<octomap::OcTree> tree;
  std::shared_ptr<fcl::OcTreed> fcl_tree;
  std::shared_ptr<fcl::Boxd> body;
  // Which cells the tree holds as occupied, so that an update touches the tree only where the
  // occupancy crossed 0.5: a map delivery re-reads a box of ~1e5 cells of which a handful change,
  // and an octree search per cell cost ~10 ms.
  std::vector<std::uint8_t> occupied;

  // Voxel centres sit at (k + 1/2) * resolution in octomap's frame, exactly as our cell
  // centres do relative to the map origin, so cell (ix, iy) is voxel (ix, iy, 0).
  octomap::point3d cellPoint(int ix, int iy) const {
    const double r = geometry.resolution();
    return octomap::point3d(float((ix + 0.5) * r), float((iy + 0.5) * r), float(0.5 * r));
  }
  void rewrap() { fcl_tree = std::make_shared<fcl::OcTreed>(tree); }
};

BodyCollisionChecker::BodyCollisionChecker() = default;
BodyCollisionChecker::~BodyCollisionChecker() = default;
BodyCollisionChecker::BodyCollisionChecker(BodyCollisionChecker&&) noexcept = default;
BodyCollisionChecker& BodyCollisionChecker::operator=(BodyCollisionChecker&&) noexcept = default;

BodyCollisionChecker::BodyCollisionChecker(double length, double width, const GridGeometry& g)
    : impl_(std::make_unique<Impl>()) {
  impl_->geometry = g;
  impl_->tree = std::make_shared<octomap::OcTree>(g.resolution());
  // Half a cell high, centred in the voxel layer: the 2-D test embedded in 3-D.
  impl_->body = std::make_shared<fcl::Boxd>(length, width, 0.5 * g.resolution());
  impl_->occupied.assign(std::size_t(g.nx()) * std::size_t(g.ny()), 0);
  impl_->rewrap();
}

void BodyCollisionChecker::updateObstacles(const FloatLayer& occupancy, const CellRegion& region) {
  std::vector<std::pair<CellIndex, bool>> flips;  // cells whose occupancy crossed 0.5
  const int nx = impl_->geometry.nx();
  for (int iy = region.iy0; iy < region.iy1; ++iy)
    for (int ix = region.ix0; ix < region.ix1; ++ix) {
      const bool occupied = occupancy(ix, iy) > 0.5f;
      std::uint8_t& held = impl_->occupied[std::size_t(iy) * nx + ix];
      if (occupied != bool(held)) held = occupied, flips.push_back({{ix, iy}, occupied});
    }
  if (flips.empty()) return;
  octomap::OcTree& t = *impl_->tree;
  // A few flips update their paths to the root; many (the first load) are set lazily and the
  // inner nodes fixed in one pass over the whole tree, which costs ~1 ms per 1e4 leaves.
  const bool lazy = flips.size() > 1024;
  for (const auto& [c, occupied] : flips)
    // Freed cells are set to the clamped free value, not deleted: FCL treats both as free, and
    // octomap's deleteNode leaves inner nodes inconsistent under lazy evaluation.
    t.setNodeValue(t.coordToKey(impl_->cellPoint(c.ix, c.iy)),
                   occupied ? t.getClampingThresMaxLog() : t.getClampingThresMinLog(), lazy);
  if (lazy) t.updateInnerOccupancy();
  impl_->rewrap();  // FCL caches the tree's bounds
}

bool BodyCollisionChecker::collides(const Pose2& pose) const {
  if (impl_->tree->size() == 0) return false;
  const Eigen::Vector2d local = pose.position() - impl_->geometry.origin();
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = fcl::Vector3d(local.x(), local.y(), 0.5 * impl_->geometry.resolution());
  tf.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  fcl::CollisionObjectd body(impl_->body, tf);
  fcl::CollisionObjectd obstacles(impl_->fcl_tree, fcl::Transform3d::Identity());
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&body, &obstacles, request, result);
  return result.isCollision();
}

std::size_t BodyCollisionChecker::occupiedVoxels() const {
  std::size_t n = 0;
  for (auto it = impl_->tree->begin_leafs(); it != impl_->tree->end_leafs(); ++it)
    n += impl_->tree->isNodeOccupied(*it) ? 1 : 0;
  return n;
}

}  // namespace tp

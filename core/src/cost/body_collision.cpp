#include "tp/cost/body_collision.hpp"

#include <fcl/fcl.h>
#include <octomap/OcTree.h>

namespace tp {

struct BodyCollisionChecker::Impl {
  GridGeometry geometry;
  std::shared_ptr<octomap::OcTree> tree;
  std::shared_ptr<fcl::OcTreed> fcl_tree;
  std::shared_ptr<fcl::Boxd> body;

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
  impl_->rewrap();
}

void BodyCollisionChecker::updateObstacles(const FloatLayer& occupancy, const CellRegion& region) {
  octomap::OcTree& t = *impl_->tree;
  for (int iy = region.iy0; iy < region.iy1; ++iy)
    for (int ix = region.ix0; ix < region.ix1; ++ix) {
      const octomap::OcTreeKey key = t.coordToKey(impl_->cellPoint(ix, iy));
      // Free cells are set to the clamped free value, not deleted: FCL treats both as free, and
      // octomap's deleteNode leaves inner nodes inconsistent under lazy evaluation.
      const bool occupied = occupancy(ix, iy) > 0.5f;
      if (occupied || t.search(key))
        t.setNodeValue(key, occupied ? t.getClampingThresMaxLog() : t.getClampingThresMinLog(),
                       true);
    }
  t.updateInnerOccupancy();  // lazy updates above leave the inner nodes for one pass here
  impl_->rewrap();           // FCL caches the tree's bounds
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

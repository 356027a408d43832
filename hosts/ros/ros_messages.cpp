#include "ros_messages.hpp"

#include <cmath>

#include "tp/cost/cost_model.hpp"
#include "tp/diagnostics.hpp"

namespace tp::ros1 {

namespace {

void requireFinite(std::initializer_list<double> values, const std::string& where,
                   const char* what) {
  for (double v : values)
    if (!std::isfinite(v)) throw InputError(where + ": " + what + " is not finite");
}

Eigen::Quaterniond quaternionOf(const geometry_msgs::Quaternion& q, const std::string& where) {
  requireFinite({q.x, q.y, q.z, q.w}, where, "the orientation");
  const Eigen::Quaterniond e(q.w, q.x, q.y, q.z);
  if (e.norm() < 1e-6)
    throw InputError(where + ": the orientation quaternion is zero (|q| < 1e-6)");
  return e.normalized();
}

// What the node publishes is stamped with log time, which comes from header stamps (never
// negative); ros::Time refuses a negative one with an exception rather than bending it.
ros::Time timeOf(double stamp_s) {
  ros::Time t;
  t.fromSec(stamp_s);
  return t;
}

}  // namespace

perception::LoggedPose poseFromOdometry(const nav_msgs::Odometry& msg, const std::string& where) {
  const geometry_msgs::Point& p = msg.pose.pose.position;
  requireFinite({p.x, p.y, p.z}, where, "the position");
  requireFinite({msg.twist.twist.linear.x}, where, "twist.linear.x");
  const Eigen::Matrix3d r = quaternionOf(msg.pose.pose.orientation, where).toRotationMatrix();
  perception::LoggedPose out;
  out.stamp_s = msg.header.stamp.toSec();
  out.x = p.x, out.y = p.y, out.z = p.z;
  // Rz(yaw) Ry(pitch) Rx(roll): the angles of the rotation matrix's last row and first column.
  out.yaw = std::atan2(r(1, 0), r(0, 0));
  out.pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  out.roll = std::atan2(r(2, 1), r(2, 2));
  out.speed_mps = msg.twist.twist.linear.x;
  return out;
}

Pose2 planarPose(const geometry_msgs::Pose& msg, const std::string& where) {
  requireFinite({msg.position.x, msg.position.y}, where, "the position");
  const Eigen::Matrix3d r = quaternionOf(msg.orientation, where).toRotationMatrix();
  return {msg.position.x, msg.position.y, std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Isometry3d isometryOf(const geometry_msgs::Pose& msg, const std::string& where) {
  requireFinite({msg.position.x, msg.position.y, msg.position.z}, where, "the position");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = quaternionOf(msg.orientation, where).toRotationMatrix();
  t.translation() = Eigen::Vector3d(msg.position.x, msg.position.y, msg.position.z);
  return t;
}

geometry_msgs::Pose poseMsg(const Eigen::Isometry3d& pose) {
  geometry_msgs::Pose m;
  m.position.x = pose.translation().x();
  m.position.y = pose.translation().y();
  m.position.z = pose.translation().z();
  const Eigen::Quaterniond q(pose.linear());
  m.orientation.x = q.x(), m.orientation.y = q.y(), m.orientation.z = q.z();
  m.orientation.w = q.w();
  return m;
}

geometry_msgs::Pose poseMsg(const Pose2& pose, double z) {
  geometry_msgs::Pose m;
  m.position.x = pose.x, m.position.y = pose.y, m.position.z = z;
  m.orientation.z = std::sin(pose.yaw / 2);
  m.orientation.w = std::cos(pose.yaw / 2);
  return m;
}

nav_msgs::Path pathMsg(const Path& path, const std::string& frame_id, double stamp_s) {
  nav_msgs::Path m;
  m.header.frame_id = frame_id;
  m.header.stamp = timeOf(stamp_s);
  m.poses.reserve(path.size());
  for (const PathSample& s : path) {
    geometry_msgs::PoseStamped p;
    p.header = m.header;
    p.pose = poseMsg(s.pose);
    m.poses.push_back(p);
  }
  return m;
}

nav_msgs::OccupancyGrid costGridMsg(const TerrainMap& belief, double c_high,
                                    const std::string& frame_id, double stamp_s) {
  const GridGeometry& g = belief.geometry();
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = frame_id;
  m.header.stamp = timeOf(stamp_s);
  m.info.map_load_time = m.header.stamp;
  m.info.resolution = float(g.resolution());
  m.info.width = std::uint32_t(g.nx());
  m.info.height = std::uint32_t(g.ny());
  m.info.origin.position.x = g.origin().x();
  m.info.origin.position.y = g.origin().y();
  m.info.origin.orientation.w = 1.0;
  m.data.assign(g.cellCount(), -1);
  if (!belief.hasFloatLayer(layers::kCTotal)) return m;
  const FloatLayer& cost = belief.floatLayer(layers::kCTotal);
  const FloatLayer* lethal =
      belief.hasFloatLayer(kLethalLayer) ? &belief.floatLayer(kLethalLayer) : nullptr;
  for (int iy = 0; iy < g.ny(); ++iy)
    for (int ix = 0; ix < g.nx(); ++ix) {
      const double c = cost(ix, iy);
      std::int8_t& out = m.data[g.linearIndex({ix, iy})];
      if ((lethal && (*lethal)(ix, iy) > 0) || c >= c_high)
        out = 100;
      else if (std::isfinite(c))
        out = std::int8_t(std::clamp(std::floor(99.0 * std::max(c, 0.0) / c_high), 0.0, 99.0));
    }
  return m;
}

}  // namespace tp::ros1

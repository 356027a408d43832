#include "ros_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "point_cloud2_scan.hpp"
#include "pose_interpolation.hpp"
#include "ros_messages.hpp"
#include "tp/diagnostics.hpp"

namespace tp::ros1 {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// What is refused, as a message; "" is taken.
template <typename F>
std::string refusedBy(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

RosInputs::RosInputs(const RosParams& params, std::string source) : params_(params) {
  const auto& e = params_.sensor_extrinsic;
  extrinsic_ = rgator::isometryFromXyzRpy(e[0], e[1], e[2], e[3], e[4], e[5]);
  log_.format = "ros";
  log_.path = std::move(source);
  log_.poses_name = params_.odom_topic;
  log_.load_cloud = [this](std::size_t i) { return loadCloud(i); };
}

std::string RosInputs::name(const char* topic, std::size_t index, double stamp_s) const {
  return std::string(topic) + " #" + std::to_string(index) + " (stamp " + num(stamp_s) + " s)";
}

std::string RosInputs::addOdometry(const nav_msgs::Odometry& msg) {
  const std::string where =
      name(params_.odom_topic.c_str(), odometry_count_++, msg.header.stamp.toSec());
  return refusedBy([&] {
    const perception::LoggedPose p = poseFromOdometry(msg, where);
    if (!log_.poses.empty() && !(p.stamp_s > log_.poses.back().stamp_s))
      throw InputError(where + ": the stamp does not increase (last " +
                       num(log_.poses.back().stamp_s) + " s): dropped");
    log_.poses.push_back(p);
  });
}

std::string RosInputs::addCloud(const sensor_msgs::PointCloud2ConstPtr& msg) {
  const double stamp = msg->header.stamp.toSec();
  const std::string where =
      name(params_.cloud_topic.c_str(), log_.clouds_forgotten + log_.clouds.size(), stamp);
  return refusedBy([&] {
    if (!log_.clouds.empty() && stamp < log_.clouds.back().stamp_s)
      throw InputError(where + ": older than the last cloud (" + num(log_.clouds.back().stamp_s) +
                       " s): dropped");
    log_.clouds.push_back({stamp, where});
    clouds_.push_back(msg);
  });
}

std::string RosInputs::addSensorPose(const geometry_msgs::PoseStamped& msg) {
  const std::string where =
      params_.sensor_pose_topic + " (stamp " + num(msg.header.stamp.toSec()) + " s)";
  return refusedBy([&] {
    sensor_poses_[std::int64_t(msg.header.stamp.toNSec())].push_back(isometryOf(msg.pose, where));
    last_sensor_pose_s_ = msg.header.stamp.toSec();
  });
}

std::string RosInputs::addGoal(const geometry_msgs::PoseStamped& msg) {
  const std::string where = name(params_.goal_topic.c_str(), goal_count_, msg.header.stamp.toSec());
  return refusedBy([&] {
    const Pose2 goal = planarPose(msg.pose, where);
    double stamp = msg.header.stamp.toSec();
    ++goal_count_;
    if (!log_.goal) {
      log_.goal = goal;
      if (!log_.poses.empty()) stamp = std::max(stamp, log_.poses.front().stamp_s);
      log_.start_s = stamp;
      return;
    }
    if (!log_.later_goals.empty()) stamp = std::max(stamp, log_.later_goals.back().stamp_s);
    log_.later_goals.push_back({stamp, goal});
  });
}

void RosInputs::settleStart() {
  if (log_.start_s && !log_.poses.empty())
    log_.start_s = std::max(*log_.start_s, log_.poses.front().stamp_s);
}

std::optional<double> RosInputs::lastOdometryStamp() const {
  if (log_.poses.empty()) return std::nullopt;
  return log_.poses.back().stamp_s;
}

std::optional<double> RosInputs::lastCloudStamp() const {
  if (log_.clouds.empty()) return std::nullopt;
  return log_.clouds.back().stamp_s;
}

void RosInputs::forget(double before_s, std::size_t next_pose, std::size_t next_cloud) {
  const std::size_t clouds =
      std::min(next_cloud - std::min(next_cloud, log_.clouds_forgotten), log_.clouds.size());
  log_.clouds.erase(log_.clouds.begin(), log_.clouds.begin() + std::ptrdiff_t(clouds));
  clouds_.erase(clouds_.begin(), clouds_.begin() + std::ptrdiff_t(clouds));
  log_.clouds_forgotten += clouds;
  sensor_poses_.erase(sensor_poses_.begin(),
                      sensor_poses_.lower_bound(std::int64_t(std::llround(before_s * 1e9))));
  // Poses stamped up to `need` go but the last of them (what comes after interpolates from
  // it), and none from the one before the next pose a tick takes (its jump check).
  double need = before_s;
  if (!log_.clouds.empty()) need = std::min(need, log_.clouds.front().stamp_s);
  const std::size_t tick_needs = next_pose > 0 ? next_pose - 1 : 0;
  const std::size_t limit =
      std::min(tick_needs - std::min(tick_needs, log_.poses_forgotten), log_.poses.size());
  std::size_t poses = 0;
  while (poses < limit && poses + 1 < log_.poses.size() && log_.poses[poses + 1].stamp_s <= need)
    ++poses;
  log_.poses.erase(log_.poses.begin(), log_.poses.begin() + std::ptrdiff_t(poses));
  log_.poses_forgotten += poses;
}

rgator::CloudLoad RosInputs::loadCloud(std::size_t i) {
  if (i < log_.clouds_forgotten) throw InputError("cloud #" + std::to_string(i) + ": forgotten");
  sensor_msgs::PointCloud2ConstPtr msg = std::move(clouds_.at(i - log_.clouds_forgotten));
  const ReplayLog::Stamped& at = log_.clouds.at(i - log_.clouds_forgotten);
  if (!msg) throw InputError(at.name + ": loaded twice");
  rgator::CloudLoad c = cloudFromPointCloud2(*msg, at.name);
  c.scan.stamp_s = at.stamp_s;
  const auto own = sensor_poses_.find(std::int64_t(msg->header.stamp.toNSec()));
  if (own != sensor_poses_.end()) {
    c.scan.sensor_to_world = own->second.front();
    own->second.pop_front();
    // Poses of earlier stamps have no cloud left to take them.
    sensor_poses_.erase(sensor_poses_.begin(), own->second.empty() ? std::next(own) : own);
  } else if (const auto v = rgator::vehicleAt(log_.poses, at.stamp_s)) {
    c.scan.sensor_to_world = *v * extrinsic_;
  } else {
    throw InputError(
        at.name + ": no pose: no " +
        (params_.sensor_pose_topic.empty() ? std::string() : params_.sensor_pose_topic + " or ") +
        params_.odom_topic + " message covers its stamp");
  }
  return c;
}

}  // namespace tp::ros1

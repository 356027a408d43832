#pragma once

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/PointCloud2.h>

#include "replay_log.hpp"
#include "ros_params.hpp"

namespace tp::ros1 {

using rgator::RosParams;

using rgator::ReplayLog;

// Turns ROS messages into the stamped inputs of a ReplayLog (hosts/rgator/README.md, "ROS"):
// the rosbag reader and the live node both feed the replay through it, so that the same
// messages make the same log. Stamps are the messages' header stamps.
//
// The log's load_cloud is bound to this object, which must therefore stay where it is while
// the log is used (the node owns it; the bag reader keeps it alive in the loader).
class RosInputs {
 public:
  RosInputs(const RosParams& params, std::string source);
  RosInputs(const RosInputs&) = delete;
  RosInputs& operator=(const RosInputs&) = delete;

  // Each add returns why the message was refused (then it is not added), or "" when taken.
  // Refused: non-finite numbers, a zero quaternion, odometry or clouds whose stamp does not
  // increase (a replay reads inputs in stamp order).
  std::string addOdometry(const nav_msgs::Odometry& msg);
  std::string addCloud(const sensor_msgs::PointCloud2ConstPtr& msg);
  std::string addSensorPose(const geometry_msgs::PoseStamped& msg);
  // The first goal becomes the log's goal and fixes its start: its stamp, or the first pose's
  // when later (settleStart). Later ones become later_goals, each at its stamp or the one
  // before's when earlier: an unstamped goal (stamp 0) counts from the next tick.
  std::string addGoal(const geometry_msgs::PoseStamped& msg);

  // A start before the first pose is moved to it (a goal that came before any odometry).
  void settleStart();

  // Forgets what a run whose cursors are `next_pose` and `next_cloud` (ReplayRun) needs no
  // more: the clouds before next_cloud (loaded), sensor poses stamped before `before_s`, and
  // the poses before `before_s` but those a tick or a cloud to come interpolates from. A cloud
  // stamped before what is kept then has no pose (a bad_cloud event).
  void forget(double before_s, std::size_t next_pose, std::size_t next_cloud);

  ReplayLog& log() { return log_; }
  const ReplayLog& log() const { return log_; }
  std::optional<double> lastOdometryStamp() const;
  std::optional<double> lastCloudStamp() const;
  std::optional<double> lastSensorPoseStamp() const { return last_sensor_pose_s_; }

 private:
  rgator::CloudLoad loadCloud(std::size_t i);
  std::string name(const char* topic_kind, std::size_t index, double stamp_s) const;

  RosParams params_;
  Eigen::Isometry3d extrinsic_;
  ReplayLog log_;
  std::vector<sensor_msgs::PointCloud2ConstPtr> clouds_;  // released once loaded
  // Sensor poses by stamp (ns), in arrival order: the k-th cloud at a stamp takes the k-th pose
  // at it (a sensor head turned on the spot sends several clouds with one stamp).
  std::map<std::int64_t, std::deque<Eigen::Isometry3d>> sensor_poses_;
  std::optional<double> last_sensor_pose_s_;
  std::size_t odometry_count_ = 0, goal_count_ = 0;
};

}  // namespace tp::ros1

#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include <ros/ros.h>

#include "history_window.hpp"
#include "replay.hpp"
#include "replay_run.hpp"
#include "ros_inputs.hpp"
#include "ros_params.hpp"

namespace tp::ros1 {

using rgator::RosParams;

// The vehicle's pipeline as a ROS 1 node (hosts/rgator/README.md, "ROS"): it subscribes the
// clouds, odometry, goals (and sensor poses) of the `ros:` section, feeds them to a ReplayRun
// on a log that grows as messages arrive, and publishes the committed path, the fused cost
// grid and each tick's profile. Ticks are at rate_hz in the messages' time: tick t runs once
// an odometry message stamped t or later has arrived (so the pose before t is known) and,
// with ros.cloud_wait_s > 0, the clouds stamped up to t have (or the wait ran out). A stop
// (stale clouds, no path, no message at all for replay.stale_cloud_timeout_s of wall time)
// publishes an empty path: the follower's sign to stop.
class RosNode {
 public:
  // ros::init must have been called. Throws InputError for a config the replay refuses.
  RosNode(const PipelineConfig& config, const PluginRegistry& registry);
  ~RosNode();

  // Runs until `stop` is set, ROS shuts down, or (idle_exit_s > 0) no message came for
  // idle_exit_s of wall time and no tick waits for clouds; then ends the run. The result is that
  // of a replay (outcome "completed" unless the planner stopped); none when no goal and pose
  // ever came.
  std::optional<rgator::ReplayResult> spin(const std::atomic<bool>& stop, double idle_exit_s = 0);
  const rgator::ReplayLog& log() const { return inputs_.log(); }

 private:
  void onCloud(const sensor_msgs::PointCloud2ConstPtr& msg);
  void onOdometry(const nav_msgs::OdometryConstPtr& msg);
  void onGoal(const geometry_msgs::PoseStampedConstPtr& msg);
  void onSensorPose(const geometry_msgs::PoseStampedConstPtr& msg);
  void refused(const std::string& why);
  void heard() { last_message_ = ros::WallTime::now(); }
  bool covered(double t);
  void tryStart();
  void tickCovered();
  void publishAfterTick(double t);
  void watchInputs();
  void reportEvents();

  const PipelineConfig& config_;
  const PluginRegistry& registry_;
  rgator::ReplaySettings settings_;
  RosParams params_;
  RosInputs inputs_;
  HistoryWindow history_;
  ros::NodeHandle nh_;
  ros::Subscriber clouds_sub_, odom_sub_, goal_sub_, sensor_sub_;
  ros::Publisher path_pub_, costmap_pub_, profile_pub_;
  std::unique_ptr<rgator::ReplayRun> run_;
  long next_k_ = 1;
  std::size_t plans_published_ = 0, events_reported_ = 0;
  bool stop_published_ = false;
  double next_costmap_s_ = 0;
  // The wait for clouds: since when (wall) the next tick has waited; whether clouds stalled
  // (a wait ran out; no more waiting until a cloud arrives).
  std::optional<ros::WallTime> waiting_since_;
  bool clouds_stalled_ = false;
  std::vector<rgator::ReplayEvent> events_;  // the node's own: refused messages, stalls
  ros::WallTime last_message_;
};

}  // namespace tp::ros1

#include "ros_node.hpp"

#include <ros/callback_queue.h>
#include <std_msgs/String.h>
#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>

#include "ros_messages.hpp"
#include "tp/plan/stopwatch.hpp"

namespace tp::ros1 {

namespace {
// Inputs stamped up to a tick belong to it (as in ReplayRun).
constexpr double kStampSlack_s = 1e-9;
}  // namespace

RosNode::RosNode(const PipelineConfig& config, const PluginRegistry& registry)
    : config_(config),
      registry_(registry),
      settings_(rgator::ReplaySettings::fromConfig(config)),
      params_(RosParams::fromParams(config.hostSection("ros"))),
      inputs_(params_, "ros:" + ros::this_node::getName()),
      history_(params_.keep_s, settings_.rate_hz) {
  const auto hints = ros::TransportHints().tcpNoDelay();
  clouds_sub_ =
      nh_.subscribe(params_.cloud_topic, params_.cloud_queue, &RosNode::onCloud, this, hints);
  odom_sub_ =
      nh_.subscribe(params_.odom_topic, params_.odom_queue, &RosNode::onOdometry, this, hints);
  goal_sub_ = nh_.subscribe(params_.goal_topic, 10, &RosNode::onGoal, this, hints);
  if (!params_.sensor_pose_topic.empty())
    sensor_sub_ = nh_.subscribe(params_.sensor_pose_topic, params_.cloud_queue,
                                &RosNode::onSensorPose, this, hints);
  path_pub_ = nh_.advertise<nav_msgs::Path>(params_.path_topic, 10, true);
  costmap_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>(params_.costmap_topic, 1, true);
  profile_pub_ = nh_.advertise<std_msgs::String>(params_.profile_topic, 100);
}

RosNode::~RosNode() = default;

void RosNode::refused(const std::string& why) {
  if (why.empty()) return;
  const double t = inputs_.lastOdometryStamp().value_or(0.0);
  events_.push_back({t, "refused_message", why});
  std::cerr << "t = " << t << " s: refused_message: " << why << "\n";
}

void RosNode::onCloud(const sensor_msgs::PointCloud2ConstPtr& msg) {
  heard();
  refused(inputs_.addCloud(msg));
  clouds_stalled_ = false;
}

void RosNode::onOdometry(const nav_msgs::OdometryConstPtr& msg) {
  heard();
  refused(inputs_.addOdometry(*msg));
}

void RosNode::onGoal(const geometry_msgs::PoseStampedConstPtr& msg) {
  heard();
  refused(inputs_.addGoal(*msg));
}

void RosNode::onSensorPose(const geometry_msgs::PoseStampedConstPtr& msg) {
  heard();
  refused(inputs_.addSensorPose(*msg));
}

// Tick t may run: the pose before it is known and the clouds stamped up to it are in (or the
// node does not wait for them).
bool RosNode::covered(double t) {
  const std::optional<double> odom = inputs_.lastOdometryStamp();
  if (!odom || *odom < t - kStampSlack_s) return false;
  if (params_.cloud_wait_s <= 0 || clouds_stalled_) return true;
  std::optional<double> clouds = inputs_.lastCloudStamp();
  if (!params_.sensor_pose_topic.empty()) {
    const std::optional<double> poses = inputs_.lastSensorPoseStamp();
    clouds = clouds && poses ? std::optional<double>(std::min(*clouds, *poses)) : std::nullopt;
  }
  if (clouds && *clouds > t + kStampSlack_s) {
    waiting_since_.reset();
    return true;
  }
  const ros::WallTime now = ros::WallTime::now();
  if (!waiting_since_) waiting_since_ = now;
  if ((now - *waiting_since_).toSec() < params_.cloud_wait_s) return false;
  waiting_since_.reset();
  clouds_stalled_ = true;
  return true;
}

void RosNode::tryStart() {
  rgator::ReplayLog& log = inputs_.log();
  if (log.poses.empty() || (!log.goal && !config_.goal)) return;
  if (!log.start_s) log.start_s = log.poses.front().stamp_s;  // the config's goal
  inputs_.settleStart();
  // The start pose is the last pose at or before the start: wait for one after it.
  if (!covered(*log.start_s + 1e-6)) return;
  run_ = std::make_unique<rgator::ReplayRun>(config_, registry_, settings_, log);
  const bool seeded = run_->begin();
  next_costmap_s_ = run_->startTime();
  publishAfterTick(run_->startTime());
  if (!seeded) std::cerr << run_->failure() << "\n";
}

void RosNode::tickCovered() {
  while (covered(run_->tickTime(next_k_))) {
    const double t = run_->tickTime(next_k_++);
    if (!run_->tick(next_k_ - 1) && !stop_published_) std::cerr << run_->failure() << "\n";
    publishAfterTick(t);
    if (const auto before = history_.after(t, *run_, inputs_))
      events_.erase(std::remove_if(events_.begin(), events_.end(),
                                   [&](const rgator::ReplayEvent& e) { return e.t < *before; }),
                    events_.end());
  }
}

void RosNode::publishAfterTick(double t) {
  reportEvents();
  const onboard::OnboardRecord& rec = run_->stack().record();
  const rgator::ReplayResult& p = run_->progress();
  const bool stop = !p.ticks.empty() ? p.ticks.back().stop : run_->stack().hybrid().stopped();
  if (rec.planCount() != plans_published_ && !stop) {
    plans_published_ = rec.planCount();
    path_pub_.publish(pathMsg(rec.plans.back().path, params_.frame_id, t));
  }
  if (stop != stop_published_) {
    // An empty path stops a follower; the committed path again when the stop ends.
    path_pub_.publish(
        pathMsg(stop ? Path{} : run_->stack().hybrid().committed(), params_.frame_id, t));
    stop_published_ = stop;
  }
  nlohmann::json profile{{"t", t}, {"action", p.ticks.empty() ? "seeded" : p.ticks.back().action}};
  for (const auto& [module, ms] : rec.tick_ms)
    if (!ms.empty()) profile["ms"][module] = ms.back();
  std_msgs::String s;
  s.data = profile.dump();
  profile_pub_.publish(s);
  if (params_.costmap_hz > 0 && t >= next_costmap_s_ - kStampSlack_s) {
    costmap_pub_.publish(costGridMsg(run_->stack().belief(), config_.cost_model.number("c_high"),
                                     params_.frame_id, t));
    next_costmap_s_ += 1.0 / params_.costmap_hz;
  }
}

// With no message at all (odometry included) the log's time stands still and no tick runs, so
// no tick can see the clouds go stale: past the same timeout in wall time the node stops the
// vehicle itself; the next tick's path lifts the stop.
void RosNode::watchInputs() {
  const double silent_s = (ros::WallTime::now() - last_message_).toSec();
  if (stop_published_ || silent_s <= settings_.replay.stale_cloud_timeout_s) return;
  path_pub_.publish(pathMsg(Path{}, params_.frame_id, inputs_.lastOdometryStamp().value_or(0)));
  stop_published_ = true;
  const std::string why =
      "no message for " + std::to_string(silent_s) +
      " s of wall time (replay.stale_cloud_timeout_s): vehicle commanded to stop";
  events_.push_back({inputs_.lastOdometryStamp().value_or(0.0), "inputs_stalled", why});
  std::cerr << "inputs_stalled: " << why << "\n";
}

void RosNode::reportEvents() {
  const rgator::ReplayResult& p = run_->progress();
  // Events are reported before they can be forgotten; the index counts from the first ever.
  events_reported_ = std::max(events_reported_, p.events_forgotten);
  for (; events_reported_ < p.events_forgotten + p.events.size(); ++events_reported_) {
    const rgator::ReplayEvent& e = p.events[events_reported_ - p.events_forgotten];
    std::cerr << "t = " << e.t << " s: " << e.kind << ": " << e.detail << "\n";
  }
}

std::optional<rgator::ReplayResult> RosNode::spin(const std::atomic<bool>& stop,
                                                  double idle_exit_s) {
  const auto wall0 = SteadyClock::now();
  ros::CallbackQueue* queue = ros::getGlobalCallbackQueue();
  heard();
  while (!stop && ros::ok()) {
    queue->callAvailable(ros::WallDuration(0.002));
    // Silence is judged right after the callbacks, never after a long tick: what came during
    // the tick is heard first.
    if (idle_exit_s > 0 && !waiting_since_ &&
        (ros::WallTime::now() - last_message_).toSec() > idle_exit_s)
      break;
    if (run_) watchInputs();
    if (!run_) tryStart();
    if (run_) tickCovered();
  }
  if (!run_) return std::nullopt;
  rgator::ReplayResult r = run_->finish(msSince(wall0) / 1e3);
  r.events.insert(r.events.end(), events_.begin(), events_.end());
  std::stable_sort(
      r.events.begin(), r.events.end(),
      [](const rgator::ReplayEvent& a, const rgator::ReplayEvent& b) { return a.t < b.t; });
  return r;
}

}  // namespace tp::ros1

#include "rosbag_log.hpp"

#include <unistd.h>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <boost/make_shared.hpp>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

#include "point_cloud2_gate.hpp"
#include "point_cloud2_scan.hpp"
#include "pose_interpolation.hpp"
#include "ros_inputs.hpp"
#include "ros_messages.hpp"
#include "rosbag_gate.hpp"
#include "tp/diagnostics.hpp"

namespace tp::ros1 {

namespace fs = std::filesystem;

namespace {

std::string messageAt(const rosbag::MessageInstance& m, const fs::path& bag) {
  return bag.string() + ": " + m.getTopic() + " at bag time " +
         std::to_string(m.getTime().toSec()) + " s";
}

// roscpp sizes a message's vectors from their count prefixes before reading them: a cloud's
// bytes are vetted first, then deserialized from the same buffer (Odometry and PoseStamped hold
// no vector).
boost::shared_ptr<sensor_msgs::PointCloud2> vettedCloud(const rosbag::MessageInstance& m,
                                                        const fs::path& bag) {
  std::vector<std::uint8_t> raw(m.size());
  ros::serialization::OStream out(raw.data(), std::uint32_t(raw.size()));
  m.write(out);
  checkSerializedPointCloud2(raw.data(), raw.size(), messageAt(m, bag));
  auto cloud = boost::make_shared<sensor_msgs::PointCloud2>();
  ros::serialization::IStream in(raw.data(), std::uint32_t(raw.size()));
  ros::serialization::deserialize(in, *cloud);
  return cloud;
}

template <typename M>
boost::shared_ptr<M> instance(const rosbag::MessageInstance& m, const fs::path& bag) {
  if (!m.isType<M>())
    throw InputError(bag.string() + ": topic " + m.getTopic() + " holds " + m.getDataType() +
                     ", not " + ros::message_traits::datatype<M>());
  try {
    if constexpr (std::is_same_v<M, sensor_msgs::PointCloud2>)
      return vettedCloud(m, bag);
    else
      return m.instantiate<M>();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(messageAt(m, bag) + " cannot be read: " + e.what());
  }
}

void take(const std::string& refused, const fs::path& bag) {
  if (!refused.empty()) throw InputError(bag.string() + ": " + refused);
}

void readMessages(rosbag::Bag& b, const fs::path& bag, const RosParams& p, RosInputs& in) {
  std::vector<std::string> topics{p.cloud_topic, p.odom_topic, p.goal_topic};
  if (!p.sensor_pose_topic.empty()) topics.push_back(p.sensor_pose_topic);
  rosbag::View view(b, rosbag::TopicQuery(topics));
  for (const rosbag::MessageInstance& m : view) {
    const std::string& topic = m.getTopic();
    if (topic == p.odom_topic)
      take(in.addOdometry(*instance<nav_msgs::Odometry>(m, bag)), bag);
    else if (topic == p.cloud_topic)
      take(in.addCloud(instance<sensor_msgs::PointCloud2>(m, bag)), bag);
    else if (topic == p.goal_topic)
      take(in.addGoal(*instance<geometry_msgs::PoseStamped>(m, bag)), bag);
    else
      take(in.addSensorPose(*instance<geometry_msgs::PoseStamped>(m, bag)), bag);
  }
}

// The bag's record time (the header stamps stay exact): rosbag refuses times below TIME_MIN
// (1 ns), which a run starting at t = 0 has.
ros::Time bagTime(double stamp_s) {
  ros::Time t;
  t.fromSec(stamp_s);
  return std::max(t, ros::TIME_MIN);
}

}  // namespace

rgator::ReplayLog readRosbag(const fs::path& bag, const RosParams& params) {
  auto inputs = std::make_shared<RosInputs>(params, bag.string());
  checkBagStructure(bag);  // librosbag trusts every length it reads
  try {
    rosbag::Bag b;
    b.open(bag.string(), rosbag::bagmode::Read);
    readMessages(b, bag, params, *inputs);
  } catch (const rosbag::BagException& e) {
    throw InputError(bag.string() + ": not a readable ROS bag: " + e.what());
  } catch (const ros::Exception& e) {
    throw InputError(bag.string() + ": " + e.what());
  }
  inputs->settleStart();
  rgator::ReplayLog log = inputs->log();
  log.format = "rosbag";
  log.load_cloud = [inputs](std::size_t i) { return inputs->log().load_cloud(i); };
  return log;
}

void writeBagFromLog(const fs::path& log_dir, const fs::path& bag, const RosParams& params) {
  const rgator::ReplayLog log = rgator::readNativeLog(log_dir);
  const std::string pose_topic =
      params.sensor_pose_topic.empty() ? "/tplan/sensor_pose" : params.sensor_pose_topic;
  const fs::path partial = bag.string() + ".partial-" + std::to_string(::getpid());
  try {
    rosbag::Bag b;
    b.open(partial.string(), rosbag::bagmode::Write);
    std::size_t ci = 0;
    // The clouds stamped before `limit` (each with its sensor pose), in stamp order.
    const auto cloudsBefore = [&](double limit) {
      for (; ci < log.clouds.size() && log.clouds[ci].stamp_s < limit; ++ci) {
        const rgator::CloudLoad c = log.load_cloud(ci);
        sensor_msgs::PointCloud2 cloud = pointCloud2From(c.scan.cloud);
        cloud.header.stamp.fromSec(c.scan.stamp_s);
        cloud.header.frame_id = "sensor";
        geometry_msgs::PoseStamped sensor;
        sensor.header = cloud.header;
        sensor.header.frame_id = params.frame_id;
        sensor.pose = poseMsg(c.scan.sensor_to_world);
        b.write(pose_topic, bagTime(c.scan.stamp_s), sensor);
        b.write(params.cloud_topic, bagTime(c.scan.stamp_s), cloud);
      }
    };
    bool goal_written = !log.goal;
    for (const perception::LoggedPose& p : log.poses) {
      cloudsBefore(p.stamp_s);
      nav_msgs::Odometry o;
      o.header.stamp.fromSec(p.stamp_s);
      o.header.frame_id = params.frame_id;
      o.child_frame_id = "base_link";
      o.pose.pose = poseMsg(rgator::isometryFromXyzRpy(p.x, p.y, p.z, p.roll, p.pitch, p.yaw));
      o.twist.twist.linear.x = p.speed_mps;
      b.write(params.odom_topic, bagTime(p.stamp_s), o);
      if (!goal_written) {  // after the first pose: a goal stamped at the log's start
        geometry_msgs::PoseStamped g;
        g.header.stamp.fromSec(log.start_s.value_or(p.stamp_s));
        g.header.frame_id = params.frame_id;
        g.pose = poseMsg(*log.goal);
        b.write(params.goal_topic, bagTime(p.stamp_s), g);
        goal_written = true;
      }
    }
    cloudsBefore(std::numeric_limits<double>::infinity());
    b.close();
    fs::rename(partial, bag);
  } catch (const InputError&) {
    fs::remove(partial);
    throw;
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(partial, ec);
    throw InputError(bag.string() + ": cannot write the bag: " + e.what());
  }
}

}  // namespace tp::ros1

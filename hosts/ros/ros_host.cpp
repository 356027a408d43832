#include "ros_host.hpp"

#include <iostream>

#include "ros_node.hpp"
#include "tp/diagnostics.hpp"

namespace tp::ros1 {

namespace {

void requireMaster() {
  ros::master::setRetryTimeout(ros::WallDuration(2.0));
  if (!ros::master::check())
    throw InputError("no ROS master at " + ros::master::getURI() +
                     " (ROS_MASTER_URI): start roscore, or point ROS_MASTER_URI at one");
}

}  // namespace

bool runRosNode(const PipelineConfig& config, const PluginRegistry& registry,
                const std::string& node_name, const std::atomic<bool>& stop, double idle_exit_s,
                const RosRunDone& done) {
  ros::init(ros::M_string{}, node_name, ros::init_options::NoSigintHandler);
  requireMaster();
  bool ran = false;
  {
    RosNode node(config, registry);
    std::cerr << "tplan ros: node " << ros::this_node::getName() << " on " << ros::master::getURI()
              << "\n";
    if (const std::optional<rgator::ReplayResult> r = node.spin(stop, idle_exit_s)) {
      done(*r, node.log());
      ran = true;
    }
  }
  ros::shutdown();
  return ran;
}

}  // namespace tp::ros1

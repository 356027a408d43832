#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "replay.hpp"

namespace tp::ros1 {

// `tplan ros` without a ROS header (hosts/tplan is C++20, ROS 1's messages are not): joins the
// ROS graph as `node_name` at ROS_MASTER_URI, runs RosNode until `stop` is set, ROS shuts
// down or it idled for idle_exit_s (RosNode::spin), and hands `done` the result and the log while
// the node still exists. Returns false when no goal and pose ever came (nothing ran). Throws
// InputError when no master answers within 2 s, or for a config the replay refuses.
using RosRunDone = std::function<void(const rgator::ReplayResult&, const rgator::ReplayLog&)>;
bool runRosNode(const PipelineConfig& config, const PluginRegistry& registry,
                const std::string& node_name, const std::atomic<bool>& stop, double idle_exit_s,
                const RosRunDone& done);

}  // namespace tp::ros1

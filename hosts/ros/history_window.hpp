#pragma once

#include <cstddef>
#include <limits>
#include <optional>

#include "replay_run.hpp"
#include "ros_inputs.hpp"

namespace tp::ros1 {

// What a node that runs for a whole shift keeps (ros.keep_s): the inputs, ticks, timings and
// plans of the last keep_s of log time. Forgetting runs every quarter of keep_s, so its cost
// spreads to nothing a tick and memory stays within 1.25 keep_s of history.
class HistoryWindow {
 public:
  HistoryWindow(double keep_s, double rate_hz);
  // After the tick at `t`; returns the time before which it forgot, if it did now.
  std::optional<double> after(double t, rgator::ReplayRun& run, RosInputs& inputs);

 private:
  double keep_s_;
  std::size_t max_samples_;  // per module: one timing a tick
  double next_s_ = -std::numeric_limits<double>::infinity();
};

}  // namespace tp::ros1

#include "history_window.hpp"

#include <cmath>

namespace tp::ros1 {

HistoryWindow::HistoryWindow(double keep_s, double rate_hz)
    : keep_s_(keep_s), max_samples_(std::size_t(std::ceil(keep_s * rate_hz))) {}

std::optional<double> HistoryWindow::after(double t, rgator::ReplayRun& run, RosInputs& inputs) {
  if (t < next_s_) return std::nullopt;
  next_s_ = t + 0.25 * keep_s_;
  const double before = t - keep_s_;
  if (before <= run.startTime()) return std::nullopt;
  run.forgetBefore(before, max_samples_);
  inputs.forget(before, run.nextPose(), run.nextCloud());
  return before;
}

}  // namespace tp::ros1

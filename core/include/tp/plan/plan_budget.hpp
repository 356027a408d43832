#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>

namespace tp {

// Cooperative cancellation, shared between a host and a running planner.
class CancelToken {
 public:
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

// How long a planning call may run: wall time, iterations, and an optional cancel token.
// A planner polls `exhausted()` in its loop.
class PlanBudget {
 public:
  using Clock = std::chrono::steady_clock;

  PlanBudget() = default;
  PlanBudget(double seconds,
             std::uint64_t max_iterations = std::numeric_limits<std::uint64_t>::max(),
             const CancelToken* cancel = nullptr);

  void start() { start_ = Clock::now(); }
  double elapsedSeconds() const;
  bool timeUp() const { return elapsedSeconds() >= seconds_; }
  bool iterationsUp(std::uint64_t done) const { return done >= max_iterations_; }
  bool cancelled() const { return cancel_ != nullptr && cancel_->cancelled(); }
  double seconds() const { return seconds_; }
  std::uint64_t maxIterations() const { return max_iterations_; }

 private:
  double seconds_ = std::numeric_limits<double>::infinity();
  std::uint64_t max_iterations_ = std::numeric_limits<std::uint64_t>::max();
  const CancelToken* cancel_ = nullptr;
  Clock::time_point start_ = Clock::now();
};

}  // namespace tp

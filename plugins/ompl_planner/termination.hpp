#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

#include <atomic>
#include <cstdint>
#include <string>

#include "tp/plan/plan_budget.hpp"

namespace tp::plugins {

// The termination condition an OMPL planner polls: the request's time budget, cancellation, an
// iteration budget, and "stop now" once a first solution exists when only that was asked for.
// Iterations are counted as the planner's polls of this condition — once per loop for RRT*,
// RRTXstatic and BIT* — so a run bounded by iterations does the same work whatever the machine's
// speed, which time-bounded OMPL runs do not. Polls are atomic (PRM* polls from two threads).
class PlanTermination {
 public:
  PlanTermination(const PlanBudget& budget, std::uint64_t max_iterations);

  ompl::base::PlannerTerminationCondition condition();
  void stopOnFirstSolution() { stop_.store(true); }
  std::uint64_t polls() const { return polls_.load(); }
  bool outOfTime() const { return budget_->timeUp(); }
  bool cancelled() const { return budget_->cancelled(); }
  // "within the budget of N iterations" when that is what stopped the planner, else how many
  // polls it made before it stopped by itself.
  std::string spent() const;

 private:
  bool done();

  const PlanBudget* budget_;
  std::uint64_t max_iterations_;
  std::atomic<std::uint64_t> polls_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace tp::plugins

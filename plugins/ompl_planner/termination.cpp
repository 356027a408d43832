#include "termination.hpp"

#include <algorithm>

namespace tp::plugins {

PlanTermination::PlanTermination(const PlanBudget& budget, std::uint64_t max_iterations)
    : budget_(&budget), max_iterations_(std::min(max_iterations, budget.maxIterations())) {}

bool PlanTermination::done() {
  const std::uint64_t n = polls_.fetch_add(1) + 1;
  return stop_.load() || n > max_iterations_ || budget_->cancelled() || budget_->timeUp();
}

std::string PlanTermination::spent() const {
  const std::uint64_t n = polls_.load();
  if (n > max_iterations_)
    return "within the budget of " + std::to_string(max_iterations_) + " iterations";
  return "after " + std::to_string(n) + " iterations (the planner gave up)";
}

ompl::base::PlannerTerminationCondition PlanTermination::condition() {
  return ompl::base::PlannerTerminationCondition([this] { return done(); });
}

}  // namespace tp::plugins

#include "tp/plan/plan_budget.hpp"

namespace tp {

PlanBudget::PlanBudget(double seconds, std::uint64_t max_iterations, const CancelToken* cancel)
    : seconds_(seconds), max_iterations_(max_iterations), cancel_(cancel) {}

double PlanBudget::elapsedSeconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

}  // namespace tp

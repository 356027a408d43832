#include "tp/plan/plan_outcome.hpp"

#include <array>
#include <utility>

namespace tp {
namespace {
constexpr std::array<std::pair<PlanOutcome, const char*>, 10> kNames{{
    {PlanOutcome::success, "success"},
    {PlanOutcome::start_off_map, "start_off_map"},
    {PlanOutcome::goal_off_map, "goal_off_map"},
    {PlanOutcome::start_lethal, "start_lethal"},
    {PlanOutcome::goal_lethal, "goal_lethal"},
    {PlanOutcome::no_path, "no_path"},
    {PlanOutcome::timed_out, "timed_out"},
    {PlanOutcome::cancelled, "cancelled"},
    {PlanOutcome::invalid_input, "invalid_input"},
    {PlanOutcome::plugin_failed, "plugin_failed"},
}};
}  // namespace

const char* toString(PlanOutcome o) {
  for (const auto& [v, n] : kNames)
    if (v == o) return n;
  return "?";
}

std::optional<PlanOutcome> planOutcomeFromString(const std::string& s) {
  for (const auto& [v, n] : kNames)
    if (s == n) return v;
  return std::nullopt;
}

}  // namespace tp

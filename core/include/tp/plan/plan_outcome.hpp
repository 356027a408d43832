#pragma once

#include <optional>
#include <string>

namespace tp {

// Every way a planning call can end. Failure is part of the interface: a planner never returns
// a bare `false`. The string forms are the JSON values of `tplan plan --json` (`outcome`).
enum class PlanOutcome {
  success,
  start_off_map,
  goal_off_map,
  start_lethal,
  goal_lethal,
  no_path,
  timed_out,
  cancelled,
  invalid_input,
  plugin_failed,  // a plugin threw: the pipeline stops or falls back (docs/reliability.md)
};

const char* toString(PlanOutcome o);
std::optional<PlanOutcome> planOutcomeFromString(const std::string& s);

struct PlanStatus {
  PlanOutcome outcome = PlanOutcome::invalid_input;
  std::string message;  // human-readable: which check failed and where

  bool ok() const { return outcome == PlanOutcome::success; }
  static PlanStatus success() { return {PlanOutcome::success, {}}; }
};

}  // namespace tp

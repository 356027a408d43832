#pragma once

#include <optional>
#include <string>

#include "tp/geometry/pose.hpp"

namespace tp::onboard {

// The committed path after the seed and after every repair or re-seed (Figs. 7, 9, 11).
struct PlanSnapshot {
  double t = 0;
  std::string action;  // "seeded", "repaired", "reseeded"
  std::string trigger;
  Path path;
  // A repair's own figures, summed over the ticks it was sliced across (none for a seed):
  // wall time of the repairer, and the vertices it expanded.
  std::optional<double> repair_ms, expansions;
};

}  // namespace tp::onboard

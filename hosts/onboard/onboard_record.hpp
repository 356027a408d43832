#pragma once

#include <map>
#include <string>
#include <vector>

#include "plan_snapshot.hpp"
#include "tp/pipeline/hybrid_pipeline.hpp"

namespace tp::onboard {

// What the vehicle's side did over a run, tick by tick: the figures of summary.json that the
// planner and the mapping make (the simulator and the replay write them alike).
struct OnboardRecord {
  double planning_cpu_ms = 0;  // seed + repairs + re-seeds + triggers + planner updates
  int repairs = 0, reseeds = 0;
  std::map<std::string, int> repair_failures;  // why a triggered repair was not used, how often
  // Per tick, ms: the planner's modules (TickResult timing_ms keys, "total" = the planner's own
  // tick) and "mapping" (clouds and soil sightings into the belief since the last tick).
  std::map<std::string, std::vector<double>> tick_ms;
  std::vector<PlanSnapshot> plans;
  std::size_t plans_forgotten = 0;  // dropped from the front of plans (forgetBefore)
  std::size_t planCount() const { return plans_forgotten + plans.size(); }
};

// Bounds a record that grows for hours (a vehicle's node): drops the plans made before `t`
// but the last one, and keeps each module's newest `max_samples` tick timings.
void forgetBefore(OnboardRecord& record, double t, std::size_t max_samples);

// Books one tick's result into an OnboardRecord. A repair sliced over several ticks is
// summed until a tick ends it, so its snapshot carries the repair's whole time.
class TickBookkeeper {
 public:
  explicit TickBookkeeper(OnboardRecord& record) : r_(&record) {}

  // `committed`: the path after the tick; `mapping_ms`: the mapping's time since the last tick.
  void record(double t, const TickResult& res, const Path& committed, double mapping_ms);
  // A re-seed the host asked for (start() again, e.g. after a pose jump), booked as one.
  void recordReseed(double t, const TickResult& res, const Path& committed, double mapping_ms,
                    const std::string& trigger);

 private:
  OnboardRecord* r_;
  double repair_ms_ = 0, expansions_ = 0;  // of the repair going on, over its ticks
};

}  // namespace tp::onboard

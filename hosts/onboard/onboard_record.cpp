#include "onboard_record.hpp"

#include <algorithm>

namespace tp::onboard {

namespace {

// The planning share of a tick: everything but the fusion of map changes into costs.
double planningMs(const std::map<std::string, double>& timing) {
  double sum = 0;
  for (const char* k : {"planner_update", "trigger", "repair", "reseed", "seed", "prime"})
    if (auto it = timing.find(k); it != timing.end()) sum += it->second;
  return sum;
}

}  // namespace

void forgetBefore(OnboardRecord& record, double t, std::size_t max_samples) {
  auto& plans = record.plans;
  const auto keep =
      std::find_if(plans.begin(), plans.end(), [t](const PlanSnapshot& p) { return p.t >= t; });
  const auto first_kept = plans.empty() ? plans.begin() : std::min(keep, plans.end() - 1);
  record.plans_forgotten += std::size_t(first_kept - plans.begin());
  plans.erase(plans.begin(), first_kept);
  for (auto& [module, ms] : record.tick_ms)
    if (ms.size() > max_samples) ms.erase(ms.begin(), ms.end() - std::ptrdiff_t(max_samples));
}

void TickBookkeeper::record(double t, const TickResult& res, const Path& committed,
                            double mapping_ms) {
  for (const auto& [k, ms] : res.timing_ms) r_->tick_ms[k].push_back(ms);
  r_->tick_ms["mapping"].push_back(mapping_ms);
  r_->planning_cpu_ms += planningMs(res.timing_ms);
  if (res.action == HybridAction::repaired) ++r_->repairs;
  if (res.action == HybridAction::reseeded) ++r_->reseeds;
  if (!res.repair_failure.empty()) ++r_->repair_failures[res.repair_failure];
  if (auto ms = res.timing_ms.find("repair"); ms != res.timing_ms.end()) {
    repair_ms_ += ms->second;
    if (auto e = res.stats.find("expansions"); e != res.stats.end()) expansions_ += e->second;
  }
  if (res.path_changed || res.action == HybridAction::seeded) {
    PlanSnapshot snap{t, toString(res.action), res.trigger, committed, {}, {}};
    if (res.action == HybridAction::repaired)
      snap.repair_ms = repair_ms_, snap.expansions = expansions_;
    r_->plans.push_back(std::move(snap));
  }
  // A repair goes on while the tick says `repairing`; anything else ends it.
  if (res.action != HybridAction::repairing) repair_ms_ = expansions_ = 0.0;
}

void TickBookkeeper::recordReseed(double t, const TickResult& res, const Path& committed,
                                  double mapping_ms, const std::string& trigger) {
  TickResult as_reseed = res;
  if (res.action == HybridAction::seeded) as_reseed.action = HybridAction::reseeded;
  as_reseed.trigger = trigger;
  record(t, as_reseed, committed, mapping_ms);
}

}  // namespace tp::onboard

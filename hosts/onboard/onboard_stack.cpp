#include "onboard_stack.hpp"

#include "tp/plan/stopwatch.hpp"

namespace tp::onboard {

namespace {
const std::vector<MapChange> kNoChanges;
}  // namespace

OnboardStack::OnboardStack(const PipelineConfig& config, const PluginRegistry& registry,
                           TerrainMap prior,
                           const std::optional<perception::MappingParams>& mapping)
    : pipeline_(assemblePipeline(config, registry, std::move(prior))),
      hybrid_(pipeline_, HybridParams::from(config.hybrid)) {
  if (mapping) mapper_ = std::make_unique<perception::TerrainMapper>(*pipeline_.map, *mapping);
}

void OnboardStack::integrate(const perception::LidarScan& scan) {
  if (!mapper_) return;
  const auto t0 = SteadyClock::now();
  for (const MapChange& c : mapper_->integrate(scan)) pending_[c.layer].add(c.region);
  mapping_ms_ += msSince(t0);
}

void OnboardStack::observeSoil(const std::vector<std::pair<CellIndex, std::int32_t>>& labels) {
  if (!mapper_) return;
  const auto t0 = SteadyClock::now();
  for (const MapChange& c : mapper_->observeSoil(labels)) pending_[c.layer].add(c.region);
  mapping_ms_ += msSince(t0);
}

std::vector<MapChange> OnboardStack::takePending() {
  std::vector<MapChange> out;
  for (const auto& [layer, regions] : pending_)
    for (const CellRegion& region : regions.regions()) out.push_back({layer, region});
  pending_.clear();
  return out;
}

double OnboardStack::takeMappingMs() { return std::exchange(mapping_ms_, 0.0); }

TickResult OnboardStack::start(const Pose2& start, const Pose2& goal, double t) {
  goal_ = goal;
  if (!pending_.empty()) {
    for (const MapChange& c : takePending()) pipeline_.map->markDirty(c.layer, c.region);
    applyMapChanges(pipeline_);
  }
  const TickResult res = hybrid_.start(start, goal);
  book_.record(t, res, hybrid_.committed(), takeMappingMs());
  return res;
}

TickResult OnboardStack::tick(double t, const Pose2& vehicle, bool deliver) {
  const TickResult res = hybrid_.tick(t, vehicle, deliver ? takePending() : kNoChanges);
  book_.record(t, res, hybrid_.committed(), takeMappingMs());
  return res;
}

TickResult OnboardStack::reseedFrom(double t, const Pose2& vehicle, const std::string& trigger) {
  const TickResult res = hybrid_.start(vehicle, goal_);
  book_.recordReseed(t, res, hybrid_.committed(), takeMappingMs(), trigger);
  return res;
}

}  // namespace tp::onboard

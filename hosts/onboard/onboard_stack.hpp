#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "lidar_scan.hpp"
#include "mapping_params.hpp"
#include "onboard_record.hpp"
#include "terrain_mapper.hpp"
#include "tp/config/pipeline_config.hpp"
#include "tp/map/region_set.hpp"
#include "tp/pipeline/hybrid_pipeline.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp::onboard {

// The vehicle's side of the loop (SPEC §6): what runs on the vehicle whether its sensors are
// emulated (the simulator) or real (the RGator host's replay). Clouds and soil sightings are
// mapped into the belief at once; the changes they make wait until a tick delivers them to the
// planner's costs (at the host's map-update rate), as on the vehicle, where mapping runs
// beside the planner. Every tick's figures go into record().
//
// The host decides when to sense, tick and deliver: fed the same calls with the same data in
// the same order, two hosts get the same plans, bit for bit.
class OnboardStack {
 public:
  // `mapping`: none plans on the prior alone (integrate() and observeSoil() then do nothing).
  // Throws InputError on a config or mapping the pipeline cannot be assembled from.
  OnboardStack(const PipelineConfig& config, const PluginRegistry& registry, TerrainMap prior,
               const std::optional<perception::MappingParams>& mapping);
  OnboardStack(const OnboardStack&) = delete;
  OnboardStack& operator=(const OnboardStack&) = delete;

  bool perceives() const { return mapper_ != nullptr; }

  void integrate(const perception::LidarScan& scan);
  void observeSoil(const std::vector<std::pair<CellIndex, std::int32_t>>& labels);

  // Brings what was mapped before the start into the costs, then seeds from `start`; the seed
  // is booked at time `t`.
  TickResult start(const Pose2& start, const Pose2& goal, double t = 0.0);
  // One control cycle at `vehicle`; `deliver`: hand the changes mapped since the last delivery
  // to the planner.
  TickResult tick(double t, const Pose2& vehicle, bool deliver);
  // Seeds again from `vehicle` (start() on the goal it has), booked as a re-seed with
  // `trigger`: for a vehicle that is not where the committed path thought (a pose jump), where
  // a splice from the old pose would be wrong. The pending changes stay for the next delivery.
  TickResult reseedFrom(double t, const Pose2& vehicle, const std::string& trigger);

  const HybridPipeline& hybrid() const { return hybrid_; }
  const TerrainMap& belief() const { return *pipeline_.map; }
  const perception::TerrainMapper* mapper() const { return mapper_.get(); }
  const OnboardRecord& record() const { return record_; }
  OnboardRecord takeRecord() { return std::move(record_); }
  // See onboard::forgetBefore (onboard_record.hpp).
  void forgetRecordBefore(double t, std::size_t max_samples) {
    forgetBefore(record_, t, max_samples);
  }
  // The belief, moved out at the end of a run: the plugins point at it, so the stack must not
  // be used afterwards (only destroyed).
  std::unique_ptr<TerrainMap> releaseBelief() { return std::move(pipeline_.map); }

 private:
  std::vector<MapChange> takePending();
  double takeMappingMs();

  AssembledPipeline pipeline_;
  HybridPipeline hybrid_;
  std::unique_ptr<perception::TerrainMapper> mapper_;
  Pose2 goal_;
  // What the mapping changed since the last delivery, per layer. The mapping writes the belief
  // at once; the costs catch up at the delivery.
  RegionChanges pending_;
  double mapping_ms_ = 0;  // since the last tick
  OnboardRecord record_;
  TickBookkeeper book_{record_};
};

}  // namespace tp::onboard

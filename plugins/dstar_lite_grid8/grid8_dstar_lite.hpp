#pragma once

#include <memory>
#include <unordered_map>

#include "grid8_graph.hpp"
#include "tp/plugins/local_repairer.hpp"
#include "tp/search/dstar_lite.hpp"

namespace tp::plugins {

// The paper's baseline repairer (§IV): D* Lite (the same optimised engine as VD-D* Lite,
// tp/search/dstar_lite.hpp) on the 8-connected grid of the map's cells with geometric cost,
// obstacles only and no corner cutting. The goals are the cells of the backbone ahead of the
// vehicle, each with the backbone's remaining length as terminal cost (+inf once an obstacle
// lies on the backbone beyond it). Same lifecycle and window as vd_dstar_lite.
class DStarLiteGrid8 final : public LocalRepairer {
 public:
  static ParamSchema schema();

  void configure(const PlannerContext& context) override;
  void setBackbone(const Path& backbone, const Pose2& goal) override;
  void onMapUpdate(const std::vector<CellRegion>& changed) override;
  RepairResult repair(const RepairRequest& request) override;

  // Whether a map cell blocks the grid (obstacle or lethal, inflated): what the tests' oracle uses.
  bool blocked(CellIndex c) const;

 private:
  using Engine = search::DStarLite<grid8::Grid8Graph>;
  struct Search {
    std::unique_ptr<grid8::Grid8Graph> graph;
    std::unique_ptr<Engine> engine;
  };
  std::optional<PlanStatus> checkVehicle(const Pose2& vehicle) const;
  void startSearch(CellIndex start);
  void updateGoals();
  std::size_t nearestSample(const Pose2& pose) const;
  Path cellPath(const std::vector<std::uint32_t>& vertices) const;

  PlannerContext context_;
  double horizon_ = 30.0;
  bool use_lethal_ = true;
  std::vector<CellIndex> inflation_;  // offsets within the inflation radius
  Path backbone_;
  bool has_backbone_ = false;
  std::vector<CellIndex> backbone_cells_;
  std::vector<double> terminal_;  // per backbone sample; +inf when blocked beyond it
  std::size_t first_sample_ = 0;  // samples before it are behind the vehicle
  std::unordered_map<std::uint32_t, std::size_t> goal_sample_;  // goal vertex -> sample
  Search search_;
  std::size_t pending_cells_ = 0;
  double pending_update_ms_ = 0.0;
};

}  // namespace tp::plugins

#pragma once

#include <memory>
#include <unordered_map>

#include "backbone_goals.hpp"
#include "lattice_dstar_lite.hpp"
#include "lattice_sweep_index.hpp"
#include "tp/cost/lattice_edge_costs.hpp"
#include "tp/map/region_set.hpp"
#include "tp/plugins/local_repairer.hpp"

namespace tp::plugins {

// VD-D* Lite (paper Algorithm 2, SPEC §5): repairs the backbone on the state lattice of the
// configured primitive set with the optimised D* Lite, edge weights J(e) from the shared edge
// evaluator. The goals are the backbone's lattice states ahead of the vehicle, each with the
// backbone's cost-to-go as terminal cost, so the detour rejoins the backbone where it is
// drivable again at the least total cost. The search lives in a window of horizon_m around
// the vehicle and is reused by every repair until the vehicle leaves the inner half of the
// window or a new backbone arrives. Map changes are folded in when the next repair asks (a
// sensor that rewrites the map at 2 Hz would otherwise have every cached edge in view
// re-priced each time), and when they meet more than restart_fraction of the searched
// vertices the repair searches afresh, which then costs less than re-pricing them.
class VdDStarLite final : public LocalRepairer {
 public:
  static ParamSchema schema();

  void configure(const PlannerContext& context) override;
  void setBackbone(const Path& backbone, const Pose2& goal) override;
  void onMapUpdate(const std::vector<CellRegion>& changed) override;
  RepairResult repair(const RepairRequest& request) override;

 private:
  std::optional<PlanStatus> checkVehicle(const Pose2& vehicle) const;
  bool needsNewSearch(const LatticeState& start) const;
  void startSearch(const LatticeState& start, std::size_t first_goal);
  void retireGoals(std::size_t first_goal);
  Path detourPath(const dstar::LatticeRoute& route) const;
  std::vector<CellRegion> clipToWindow(const std::vector<CellRegion>& changed) const;
  double touchedFraction(const std::vector<CellRegion>& changed) const;
  bool foldChanges();  // false: the search must start afresh
  double terminalOf(std::size_t node) const;

  PlannerContext context_;
  const StateLattice* lattice_ = nullptr;
  double horizon_ = 30.0;
  double sample_step_ = 0.05;
  std::uint64_t max_expansions_ = 0;
  double restart_fraction_ = 0.5;
  int footprint_reach_ = 0;
  RegionSet pending_;  // changed since the search last saw the map
  dstar::LatticeSweepIndex sweep_;
  std::unique_ptr<LatticeEdgeCosts> costs_;  // J(e) of lattice edges (the evaluator's, faster)
  std::optional<dstar::BackboneGoals> backbone_;
  std::unordered_map<LatticeState, std::size_t, LatticeStateHash> node_of_;  // goal -> node
  std::unique_ptr<dstar::LatticeDStarLite> search_;
  std::size_t first_goal_ = 0;  // nodes before it are behind the vehicle
  // Work done by onMapUpdate since the last repair, reported with it.
  std::size_t pending_edges_ = 0, pending_stale_ = 0;
  double pending_update_ms_ = 0.0;
};

}  // namespace tp::plugins

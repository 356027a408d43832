#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "tp/params/param_schema.hpp"
#include "tp/params/param_values.hpp"
#include "tp/pipeline/driven_trail.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"

namespace tp {

// The `hybrid:` section of a pipeline config (hybridSchema(); SPEC §5, defaults SPEC §3).
struct HybridParams {
  double epsilon = 0.02;          // repair when the remaining path's J rises by this fraction
  double splice_ahead_m = 1.0;    // a detour starts at the first lattice state this far ahead
  double repair_time_s = 1.0;     // wall time a repair may take over all its ticks, then re-seed
  double reseed_time_s = 2.0;     // budget of a global re-seed
  double lookahead_m = 15.0;      // triggers look this far along the path (keep it < the horizon)
  double repair_slice_s = 0.004;  // one tick's share of a repair (wall time)
  std::uint64_t repair_slice_iterations = 0;  // ... and in the repairer's iterations (0: none)
  double brake_distance_m = 3.0;        // a blockage closer than this is repaired within the tick
  std::uint64_t reseed_iterations = 0;  // iteration budget of a re-seed (0: the planner's own)
  std::uint64_t fusion_cells_per_tick = 0;  // cells of map changes fused per tick (0: all)
  double backtrack_m = 3.0;  // no re-seed from the vehicle: back up this far along its trail
  int max_backtracks = 3;    // ... at most this often in a run
  static HybridParams from(const ParamValues& values);
};

// A layer the host has rewritten, and where (the simulator's mapping, a LiDAR update).
struct MapChange {
  std::string layer;
  CellRegion region;
};

// `repairing`: a repair ran out of its tick's share and goes on next tick (the vehicle keeps
// driving the committed path meanwhile).
enum class HybridAction { none, seeded, repairing, repaired, reseeded, stopped };
const char* toString(HybridAction a);

struct TickResult {
  HybridAction action = HybridAction::none;
  PlanStatus status = PlanStatus::success();  // why, when stopped
  std::string trigger;                        // what fired a repair: "lethal", "cost", ...
  std::string repair_failure;                 // why the repair was not used, when re-seeded
  bool path_changed = false;
  // Wall time per module in ms (the paper's Table III): "fusion" (cost terms incl. Bekker and
  // the fused raster), "trigger" (re-checking the committed path: collision checks and
  // primitive integration), "repair" (D* Lite), "reseed" (the global planner), "seed" (the
  // first global plan, from start()), "prime" (the repairer's first search), "total".
  std::map<std::string, double> timing_ms;
  std::map<std::string, double> stats;  // the repairer's counters (expansions, updated_edges)
};

// The paper's hybrid (SPEC §5): the global planner seeds a backbone, which becomes the
// committed path; each tick folds the map changes into the cost model, and when a committed
// cell ahead becomes lethal (which includes c_total >= C_high) or the remaining path's J rises
// by more than epsilon, the local repairer finds a lattice detour from a state just ahead of
// the vehicle back onto the backbone, and it is spliced in. No rejoin: re-seed globally. No
// global path from the vehicle (it has driven into a pocket): back up along the trail it
// drove and re-seed from there. No path at all: stop, with the reason. Which planner and
// repairer run is the config's choice.
class HybridPipeline {
 public:
  HybridPipeline(AssembledPipeline& pipeline, HybridParams params);

  // Seeds the backbone from `vehicle` to `goal` with the global planner.
  TickResult start(const Pose2& vehicle, const Pose2& goal);
  // Takes `backbone` (a path planned elsewhere, or an earlier seed) as the backbone instead,
  // with the vehicle anywhere along it. It is re-checked by the edge evaluator first; an
  // undrivable one stops the pipeline.
  TickResult startWith(const Path& backbone, const Pose2& goal, const Pose2& vehicle);
  // One control cycle: `changes` are layers the host has already written.
  TickResult tick(double time_s, const Pose2& vehicle, const std::vector<MapChange>& changes);

  const Path& committed() const { return committed_; }
  std::size_t progress() const { return progress_; }  // the committed sample nearest the vehicle
  bool stopped() const { return stopped_; }

 private:
  struct Piece {  // a stretch of the committed path with one curvature, priced
    std::size_t from, to;
    Primitive motion;
    double cost;            // J on the current map (+inf: blocked)
    double committed_cost;  // J when it was committed: the baseline of the epsilon trigger
    CellRegion cells;       // what it and its footprint may touch
    std::string blocked;    // why it is not admissible now; empty when it is
  };
  std::vector<CellRegion> fuse(const std::vector<MapChange>& changes, TickResult& r);
  // `trail_until`: samples [0, trail_until] retrace the driven trail (a backtrack's lead-in).
  void commit(Path path, std::size_t trail_until = 0);
  EdgeEvaluation evaluatePiece(const Piece& piece, const Primitive& motion) const;
  void reprice(std::size_t first, std::size_t last);
  void recheck(const std::vector<CellRegion>& changed);
  std::string triggerAhead() const;
  bool withinLookahead(const Piece& piece) const;
  void advance(const Pose2& vehicle);
  void repairOrReseed(const Pose2& vehicle, TickResult& r);
  std::string tryRepair(const PlanBudget& budget, TickResult& r, bool& unfinished);
  bool blockedWithin(double distance_m) const;
  std::string recheckLatticePath(const Path& path) const;
  bool reseed(const Pose2& from, TickResult& r, bool first);
  PlanResult planFrom(const Pose2& from, bool first);
  PlanResult callPlanner(const PlanRequest& request);  // a throw becomes plugin_failed
  bool backtrack(const Pose2& vehicle, TickResult& r);
  bool adopt(Path backbone, const Pose2& vehicle, TickResult& r, Path lead_in = {});
  void stop(PlanStatus why, TickResult& r);
  std::size_t spliceIndex() const;

  AssembledPipeline* p_;
  HybridParams params_;
  Pose2 goal_;
  Path backbone_, committed_;
  std::vector<Piece> pieces_;
  std::size_t progress_ = 0;
  std::size_t trail_until_ = 0;  // committed samples [0, trail_until_] retrace the trail
  Pose2 last_vehicle_;           // where advance() last saw the vehicle
  bool stopped_ = false;
  double repair_spent_ms_ = -1.0;  // >= 0 while a repair goes on over several ticks
  DrivenTrail trail_;
  std::deque<MapChange> unfused_;  // map changes waiting for their tick's share of fusion
  int backtracks_ = 0;
};

}  // namespace tp

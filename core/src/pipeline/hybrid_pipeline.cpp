#include "tp/pipeline/hybrid_pipeline.hpp"
#include "tp/motion/path_on_lattice.hpp"
#include "tp/plan/stopwatch.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "tp/motion/path_primitive.hpp"
#include "tp/motion/primitive_sampler.hpp"
#include "tp/motion/state_lattice.hpp"

namespace tp {

namespace {

using Clock = SteadyClock;

// Pieces of the committed path are at most this long, so that a map change re-prices little.
constexpr double kPieceLength = 2.0;
constexpr double kProgressSlack = 0.5;  // m the progress may run ahead of the vehicle's travel
constexpr double kMinBacktrack = 0.5;   // m: a shorter trail is not worth backing up along
// Sample spacing of a backtrack motion put in front of a re-seed.
constexpr double kLeadInStep = 0.05;

// `tail` appended to `head`, whose last sample is `tail`'s first; arc length continues.
void append(Path& head, const Path& tail, std::size_t from) {
  const double offset = head.empty() ? 0.0 : head.back().s - tail[from].s;
  if (!head.empty()) head.pop_back();  // the shared state keeps the curvature that follows it
  for (std::size_t i = from; i < tail.size(); ++i) {
    PathSample q = tail[i];
    q.s += offset;
    head.push_back(q);
  }
}

// What a plugin threw, for the stop message.
std::string thrown() {
  try {
    throw;
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "a non-standard exception";
  }
}

}  // namespace

HybridParams HybridParams::from(const ParamValues& v) {
  HybridParams p;
  p.epsilon = v.number("epsilon");
  p.splice_ahead_m = v.number("splice_ahead_m");
  p.repair_time_s = v.number("repair_time_s");
  p.reseed_time_s = v.number("reseed_time_s");
  p.lookahead_m = v.number("lookahead_m");
  p.repair_slice_s = v.number("repair_slice_s");
  p.repair_slice_iterations = std::uint64_t(v.integer("repair_slice_iterations"));
  p.brake_distance_m = v.number("brake_distance_m");
  p.reseed_iterations = std::uint64_t(v.integer("reseed_iterations"));
  p.fusion_cells_per_tick = std::uint64_t(v.integer("fusion_cells_per_tick"));
  p.backtrack_m = v.number("backtrack_m");
  p.max_backtracks = int(v.integer("max_backtracks"));
  return p;
}

const char* toString(HybridAction a) {
  switch (a) {
    case HybridAction::none:
      return "none";
    case HybridAction::seeded:
      return "seeded";
    case HybridAction::repairing:
      return "repairing";
    case HybridAction::repaired:
      return "repaired";
    case HybridAction::reseeded:
      return "reseeded";
    case HybridAction::stopped:
      return "stopped";
  }
  return "?";
}

HybridPipeline::HybridPipeline(AssembledPipeline& p, HybridParams params)
    : p_(&p), params_(params), trail_(2.0 * params.backtrack_m) {
  if (!p.global_planner || !p.local_repairer || !p.primitives)
    throw InputError("the hybrid pipeline needs a global_planner, a local_repairer and primitives");
}

TickResult HybridPipeline::start(const Pose2& vehicle, const Pose2& goal) {
  const auto t0 = Clock::now();
  TickResult r;
  goal_ = goal;
  stopped_ = false;
  trail_.clear();
  backtracks_ = 0;
  if (reseed(vehicle, r, /*first=*/true)) r.action = HybridAction::seeded;
  const auto prime = r.timing_ms.find("prime");
  r.timing_ms["seed"] = msSince(t0) - (prime == r.timing_ms.end() ? 0.0 : prime->second);
  r.timing_ms["total"] = msSince(t0);
  return r;
}

TickResult HybridPipeline::startWith(const Path& backbone, const Pose2& goal,
                                     const Pose2& vehicle) {
  const auto t0 = Clock::now();
  TickResult r;
  goal_ = goal;
  stopped_ = false;
  trail_.clear();
  backtracks_ = 0;
  if (adopt(backbone, vehicle, r)) r.action = HybridAction::seeded;
  r.timing_ms["total"] = msSince(t0);
  return r;
}

TickResult HybridPipeline::tick(double, const Pose2& vehicle,
                                const std::vector<MapChange>& changes) {
  const auto t0 = Clock::now();
  TickResult r;
  std::vector<CellRegion> changed;
  try {
    changed = fuse(changes, r);
  } catch (...) {
    // A cost term or a planner failed on the change: the costs or the plugin's state no
    // longer match the map, so nothing ahead can be trusted. The vehicle stops.
    stop({PlanOutcome::plugin_failed, "the map update failed: " + thrown()}, r);
  }
  if (!stopped_) {
    trail_.observe(vehicle);
    advance(vehicle);
    const auto t1 = Clock::now();
    if (!changed.empty()) recheck(changed);
    // Every tick, not only on a change: a piece blocked beyond the lookahead comes into it as
    // the vehicle drives on.
    r.trigger = triggerAhead();
    if (!changed.empty()) r.timing_ms["trigger"] = msSince(t1);
    if (!r.trigger.empty()) {
      repairOrReseed(vehicle, r);
    } else {
      repair_spent_ms_ = -1.0;  // what a repair was going on for has gone
    }
  }
  r.timing_ms["total"] = msSince(t0);
  return r;
}

// A map delivery is fused into the costs in shares of fusion_cells_per_tick cells (bands of
// rows), one share a tick, so that no tick carries a whole delivery (a LiDAR sweep changes
// ~10^5 cells); the costs lag the map by a few ticks, which at 1 m/s is centimetres.
std::vector<CellRegion> HybridPipeline::fuse(const std::vector<MapChange>& changes, TickResult& r) {
  const std::uint64_t share = params_.fusion_cells_per_tick;
  for (const MapChange& c : changes) {
    if (c.region.empty()) continue;
    const int rows =
        share ? int(std::min<std::uint64_t>(std::max<std::uint64_t>(1, share / c.region.width()),
                                            std::uint64_t(c.region.height())))
              : c.region.height();
    for (int y = c.region.iy0; y < c.region.iy1; y += rows)
      unfused_.push_back(
          {c.layer, {c.region.ix0, y, c.region.ix1, std::min(c.region.iy1, y + rows)}});
  }
  if (unfused_.empty()) return {};
  std::uint64_t taken = 0;
  while (!unfused_.empty()) {
    const auto cells = std::uint64_t(unfused_.front().region.cellCount());
    if (share && taken > 0 && taken + cells > share) break;
    p_->map->markDirty(unfused_.front().layer, unfused_.front().region);
    taken += cells;
    unfused_.pop_front();
  }
  return distinctRegions(applyMapChanges(*p_, &r.timing_ms));
}

void HybridPipeline::commit(Path path, std::size_t trail_until) {
  committed_ = std::move(path);
  progress_ = 0;
  trail_until_ = trail_until;
  pieces_.clear();
  for (std::size_t from = 0; from + 1 < committed_.size();) {
    std::size_t to = from + 1;
    while (to + 1 < committed_.size() && committed_[to].curvature == committed_[from].curvature &&
           committed_[to].reverse == committed_[from].reverse &&
           committed_[to + 1].s - committed_[from].s <= kPieceLength)
      ++to;
    pieces_.push_back({from, to, primitiveAlong(committed_, from, to), 0.0, 0.0, {}, {}});
    from = to;
  }
  reprice(0, pieces_.size());
  for (Piece& piece : pieces_) piece.committed_cost = piece.cost;
}

// The trail being retraced was driven moments ago: only obstacles can block it now.
EdgeEvaluation HybridPipeline::evaluatePiece(const Piece& piece, const Primitive& motion) const {
  return piece.to <= trail_until_ ? p_->evaluator->evaluateObstaclesOnly(motion)
                                  : p_->evaluator->evaluate(motion);
}

void HybridPipeline::reprice(std::size_t first, std::size_t last) {
  const GridGeometry& g = p_->map->geometry();
  // The body reaches this far from the path (half its diagonal), plus a cell for rounding.
  const EdgeEvaluator& ev = *p_->evaluator;
  const int reach =
      int(std::ceil(0.5 * std::hypot(ev.bodyLength(), ev.bodyWidth()) * g.inverseResolution())) + 1;
  for (std::size_t i = first; i < last; ++i) {
    Piece& piece = pieces_[i];
    const EdgeEvaluation e = evaluatePiece(piece, piece.motion);
    piece.cost = e.admissible ? e.cost : INFINITY;
    piece.blocked = e.admissible ? "" : e.reason;
    CellRegion box;
    for (std::size_t k = piece.from; k <= piece.to; ++k)
      if (auto c = g.cellAt(committed_[k].pose.position())) box = box.united(CellRegion::cell(*c));
    piece.cells = box.grown(reach);
  }
}

// A path can come back near itself (a detour's loop, a backtrack that the new path retraces),
// and the nearest sample a few metres on can then lie on the later pass. So the match moves on
// by what the vehicle drove since the last call (plus slack for the follower's lag and a
// skipped tick), never past a cusp the vehicle has not reached.
void HybridPipeline::advance(const Pose2& vehicle) {
  const double moved = std::hypot(vehicle.x - last_vehicle_.x, vehicle.y - last_vehicle_.y);
  last_vehicle_ = vehicle;
  progress_ = nearestSampleBeforeCusp(committed_, vehicle, progress_, moved + kProgressSlack);
}

void HybridPipeline::recheck(const std::vector<CellRegion>& changed) {
  for (Piece& piece : pieces_) {
    if (piece.to <= progress_) continue;
    const bool touched = std::any_of(changed.begin(), changed.end(), [&](const CellRegion& c) {
      return !c.intersected(piece.cells).empty();
    });
    if (!touched) continue;
    // The piece the vehicle is on is checked from the vehicle on.
    const std::size_t from = std::max(piece.from, progress_);
    const EdgeEvaluation e = evaluatePiece(piece, primitiveAlong(committed_, from, piece.to));
    piece.blocked = e.admissible ? "" : e.reason;
    if (!e.admissible)
      piece.cost = INFINITY;
    else if (from == piece.from)
      piece.cost = e.cost;
    else if (!(piece.cost < INFINITY))  // cleared under the vehicle: the rest is what is known
      piece.cost = piece.committed_cost < INFINITY ? piece.committed_cost : e.cost;
  }
}

bool HybridPipeline::withinLookahead(const Piece& piece) const {
  return committed_[piece.from].s - committed_[progress_].s <= params_.lookahead_m;
}

// Beyond the lookahead the map is the sparse far field of the sensor, and a detour could not
// rejoin behind a blockage there inside the repairer's horizon: those pieces wait until the
// vehicle comes closer. The cost trigger compares the pieces ahead with their J at commit time;
// a blocked piece is the lethal trigger's.
std::string HybridPipeline::triggerAhead() const {
  double now = 0.0, then = 0.0;
  for (const Piece& piece : pieces_) {
    if (piece.to <= progress_) continue;
    if (!withinLookahead(piece)) break;
    if (!piece.blocked.empty()) return "lethal: " + piece.blocked;
    if (!(piece.committed_cost < INFINITY)) continue;
    now += piece.cost;
    then += piece.committed_cost;
  }
  if (now > (1.0 + params_.epsilon) * then) return "cost";
  return "";
}

std::size_t HybridPipeline::spliceIndex() const {
  return firstLatticeSample(p_->primitives->lattice(), committed_, progress_,
                            params_.splice_ahead_m);
}

// A path through lattice states (a detour, a VD-RRT* backbone) is checked piece by piece
// between them, each from its own state: chained as one primitive, the arc lengths summed over
// samples put the later pieces ~1e-13 m off their states, and a piece that grazes a lethal
// cell's corner (lattice states are cell corners) then flips.
std::string HybridPipeline::recheckLatticePath(const Path& path) const {
  const StateLattice& lattice = p_->primitives->lattice();
  for (std::size_t a = 0; a + 1 < path.size();) {
    std::size_t b = a + 1;
    while (b + 1 < path.size() && !onLatticeState(lattice, path[b].pose)) ++b;
    const EdgeEvaluation e = p_->evaluator->evaluate(primitiveAlong(path, a, b));
    if (!e.admissible) return e.reason + " at s = " + std::to_string(path[a].s + e.at_s) + " m";
    a = b;
  }
  return "";
}

bool HybridPipeline::blockedWithin(double distance_m) const {
  for (const Piece& piece : pieces_) {
    if (piece.to <= progress_) continue;
    if (committed_[piece.from].s - committed_[progress_].s > distance_m) break;
    if (!piece.blocked.empty()) return true;
  }
  return false;
}

// A repair gets one tick's share of time (and iterations) and goes on over the next ticks,
// while the vehicle drives the committed path, until it finishes or has used repair_time_s;
// a blockage within the brake distance gets all the time that is left at once.
void HybridPipeline::repairOrReseed(const Pose2& vehicle, TickResult& r) {
  const auto t0 = Clock::now();
  const double spent_s = std::max(0.0, repair_spent_ms_) * 1e-3;
  const double left_s = std::max(0.0, params_.repair_time_s - spent_s);
  const bool urgent = blockedWithin(params_.brake_distance_m);
  const PlanBudget budget =
      urgent ? PlanBudget(left_s)
             : PlanBudget(std::min(params_.repair_slice_s, left_s),
                          params_.repair_slice_iterations ? params_.repair_slice_iterations
                                                          : PlanBudget().maxIterations());
  bool unfinished = false;
  r.repair_failure = tryRepair(budget, r, unfinished);
  r.timing_ms["repair"] = msSince(t0);
  if (r.repair_failure.empty()) {
    repair_spent_ms_ = -1.0;
    r.action = HybridAction::repaired;
    r.path_changed = true;
    return;
  }
  if (unfinished) {
    repair_spent_ms_ = std::max(0.0, repair_spent_ms_) + r.timing_ms["repair"];
    if (!urgent && repair_spent_ms_ < 1e3 * params_.repair_time_s) {
      r.repair_failure.clear();
      r.action = HybridAction::repairing;
      return;
    }
  }
  repair_spent_ms_ = -1.0;
  const auto t1 = Clock::now();
  if (reseed(vehicle, r, /*first=*/false)) r.action = HybridAction::reseeded;
  r.timing_ms["reseed"] = msSince(t1);
}

// Splices a detour in, or says why not (`unfinished`: the repair ran out of its budget).
std::string HybridPipeline::tryRepair(const PlanBudget& budget, TickResult& r, bool& unfinished) {
  const std::size_t k = spliceIndex();
  if (k >= committed_.size()) return "no lattice state to leave the committed path from";
  if (!p_->evaluator->evaluate(primitiveAlong(committed_, progress_, k)).admissible)
    return "the committed path is blocked before the detour could leave it";
  RepairResult repair;
  try {
    repair = p_->local_repairer->repair({committed_[k].pose, budget});
  } catch (...) {
    // A failed repair: the global planner re-seeds (its path is re-checked like any other).
    return std::string(toString(PlanOutcome::plugin_failed)) +
           ": the local repairer threw in repair(): " + thrown();
  }
  for (const auto& [key, value] : repair.stats) r.stats[key] = value;
  unfinished = repair.status.outcome == PlanOutcome::timed_out;
  if (!repair.status.ok())
    return std::string(toString(repair.status.outcome)) + ": " + repair.status.message;
  if (repair.detour.empty() || repair.rejoin_index >= backbone_.size() ||
      !posesMeet(repair.detour.front().pose, committed_[k].pose) ||
      !posesMeet(repair.detour.back().pose, backbone_[repair.rejoin_index].pose))
    return "the detour does not join the committed path and the backbone";
  if (const std::string why = recheckLatticePath(repair.detour); !why.empty())
    return "the edge evaluator rejects the detour: " + why;
  Path spliced(committed_.begin() + std::ptrdiff_t(progress_),
               committed_.begin() + std::ptrdiff_t(k) + 1);
  append(spliced, repair.detour, 0);
  append(spliced, backbone_, repair.rejoin_index);
  // What is left of a trail being retraced stays one, up to the splice.
  commit(std::move(spliced), trail_until_ > progress_ ? std::min(trail_until_, k) - progress_ : 0);
  // A repairer may rejoin before a blockage it cannot get around inside its horizon; that is
  // no repair when the blockage lies within the lookahead.
  const std::string still = triggerAhead();
  if (still.rfind("lethal", 0) == 0) return "the repaired path is still blocked ahead: " + still;
  return "";
}

bool HybridPipeline::reseed(const Pose2& from, TickResult& r, bool first) {
  const PlanResult plan = planFrom(from, first);
  if (plan.status.ok()) return adopt(plan.path, from, r);
  if (!first && backtrack(from, r)) return true;
  stop({plan.status.outcome, "no repair and no global path: " + plan.status.message}, r);
  return false;
}

PlanResult HybridPipeline::planFrom(const Pose2& from, bool first) {
  PlanRequest request;
  request.start = from;
  request.goal = goal_;
  // The first seed gets the planner's own budget; a re-seed while driving may get less, and
  // the planner's own when that finds nothing, before the vehicle stops.
  const bool short_budget = params_.reseed_iterations && !first;
  request.budget = short_budget ? PlanBudget(params_.reseed_time_s, params_.reseed_iterations)
                                : PlanBudget(params_.reseed_time_s);
  PlanResult plan = callPlanner(request);
  if (!plan.status.ok() && short_budget && plan.status.outcome == PlanOutcome::no_path) {
    request.budget = PlanBudget(params_.reseed_time_s);
    plan = callPlanner(request);
  }
  return plan;
}

PlanResult HybridPipeline::callPlanner(const PlanRequest& request) {
  try {
    return p_->global_planner->plan(request);
  } catch (...) {
    PlanResult failed;
    failed.status = {PlanOutcome::plugin_failed, "the global planner threw in plan(): " + thrown()};
    return failed;
  }
}

// The vehicle has driven where no global path leads out (a pocket a forward-only vehicle
// cannot turn in): it backs up along its own trail, which it drove a moment ago, and the
// planner starts from there. The committed path is the reverse motion, a cusp, the new seed.
bool HybridPipeline::backtrack(const Pose2& vehicle, TickResult& r) {
  if (backtracks_ >= params_.max_backtracks || !(params_.backtrack_m > 0)) return false;
  // Soon after a seed the trail is shorter than backtrack_m: the whole of it will do (the new
  // belief often blocks the first metres of a seed planned on the prior).
  const double distance = std::min(params_.backtrack_m, trail_.length());
  if (distance < kMinBacktrack) return false;
  const std::optional<Primitive> back = trail_.backtrack(vehicle, distance);
  if (!back || !p_->evaluator->evaluateObstaclesOnly(*back).admissible) return false;
  const PlanResult plan = planFrom(primitiveEnd(*back), /*first=*/false);
  if (!plan.status.ok()) return false;
  ++backtracks_;
  trail_.cutBackTo(*back);
  r.trigger += r.trigger.empty() ? "backtrack" : "; backtrack";
  return adopt(plan.path, vehicle, r, samplePrimitive(*back, kLeadInStep));
}

// Every path is re-checked before it is driven (SPEC §5). The repairer then runs its first
// search from just ahead of the vehicle, so that the first repair is already incremental.
bool HybridPipeline::adopt(Path backbone, const Pose2& vehicle, TickResult& r, Path lead_in) {
  repair_spent_ms_ = -1.0;
  const std::string why =
      backbone.size() < 2 ? "fewer than 2 samples" : recheckLatticePath(backbone);
  if (!why.empty()) {
    stop({PlanOutcome::no_path,
          "the backbone is not drivable (the edge evaluator rejects it: " + why + ")"},
         r);
    return false;
  }
  backbone_ = backbone;
  try {
    p_->local_repairer->setBackbone(backbone_, goal_);
  } catch (...) {
    stop({PlanOutcome::plugin_failed, "the local repairer threw in setBackbone(): " + thrown()}, r);
    return false;
  }
  const std::size_t trail_until = lead_in.empty() ? 0 : lead_in.size() - 1;
  if (!lead_in.empty()) {
    append(lead_in, backbone, 0);
    backbone = std::move(lead_in);
  }
  commit(std::move(backbone), trail_until);
  progress_ = nearestSample(committed_, vehicle);  // anywhere along a path adopted whole
  last_vehicle_ = vehicle;
  r.path_changed = true;
  const auto t0 = Clock::now();
  const std::size_t k = spliceIndex();
  // The priming search only warms the repairer up: if it throws, the next repair does too and
  // falls back to a re-seed there.
  if (k < committed_.size()) try {
      p_->local_repairer->repair({committed_[k].pose, PlanBudget(params_.repair_time_s)});
    } catch (...) {
    }
  r.timing_ms["prime"] = msSince(t0);
  return true;
}

void HybridPipeline::stop(PlanStatus why, TickResult& r) {
  stopped_ = true;
  if (!committed_.empty()) committed_ = {committed_[progress_]};
  pieces_.clear();
  progress_ = 0;
  r.action = HybridAction::stopped;
  r.status = std::move(why);
  r.path_changed = true;
}

}  // namespace tp

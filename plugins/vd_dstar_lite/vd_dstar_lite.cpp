#include "vd_dstar_lite.hpp"

#include <chrono>
#include <cmath>

#include "tp/cost/vehicle_footprint.hpp"
#include "tp/motion/primitive_sampler.hpp"
#include "tp/plan/stopwatch.hpp"
#include "tp/plugins/plugin_export.hpp"

namespace tp::plugins {

using Clock = SteadyClock;

ParamSchema VdDStarLite::schema() {
  return {
      numberParam("horizon_m", 30.0, "m", 1.0, 1000.0,
                  "radius of the search window around the vehicle; rejoins lie inside it"),
      numberParam("sample_step_m", 0.05, "m", 0.005, 0.1, "spacing of the detour's samples"),
      integerParam("max_expansions", 0, 0, 1e12, "expansions per repair; 0 = unlimited"),
      numberParam("restart_fraction", 0.5, "1", 0.0, 1.0,
                  "search afresh when the map changes met more than this fraction of the "
                  "searched vertices (0: always afresh, 1: always incremental)"),
  };
}

void VdDStarLite::configure(const PlannerContext& c) {
  if (!c.map || !c.primitives || !c.evaluator)
    throw InputError("vd_dstar_lite needs a map, a primitive set and the edge evaluator");
  context_ = c;
  lattice_ = &c.primitives->lattice();
  horizon_ = c.params.number("horizon_m");
  sample_step_ = c.params.number("sample_step_m");
  max_expansions_ = std::uint64_t(c.params.integer("max_expansions"));
  restart_fraction_ = c.params.number("restart_fraction");
  // The evaluator's own footprint table (same vehicle, map resolution and 32 bins).
  const FootprintTable footprint(c.evaluator->bodyLength(), c.evaluator->bodyWidth(),
                                 c.map->geometry().resolution());
  footprint_reach_ = footprint.reach();
  sweep_ = dstar::LatticeSweepIndex(*lattice_, c.map->geometry(), footprint);
  costs_ = std::make_unique<LatticeEdgeCosts>(*lattice_, *c.evaluator);
}

void VdDStarLite::setBackbone(const Path& backbone, const Pose2&) {
  if (!lattice_) throw std::logic_error("vd_dstar_lite: setBackbone() before configure()");
  search_.reset();
  pending_ = RegionSet();
  node_of_.clear();
  first_goal_ = 0;
  backbone_.emplace(backbone, *lattice_, *context_.evaluator, footprint_reach_);
}

std::vector<CellRegion> VdDStarLite::clipToWindow(const std::vector<CellRegion>& changed) const {
  // Edges of the window reach at most one primitive plus a footprint beyond it.
  const GridGeometry& g = context_.map->geometry();
  double longest = 0.0;
  for (const auto& p : lattice_->primitives()) longest = std::max(longest, p.length());
  const dstar::SearchWindow& w = search_->graph().window();
  const Eigen::Vector2d pad = Eigen::Vector2d::Constant(w.radius + longest);
  const CellRegion box =
      g.regionOf(Eigen::Vector2d(w.x, w.y) - pad, Eigen::Vector2d(w.x, w.y) + pad)
          .grown(footprint_reach_ + 3);
  std::vector<CellRegion> out;
  for (const CellRegion& r : changed)
    if (auto c = r.intersected(box); !c.empty()) out.push_back(c);
  return out;
}

void VdDStarLite::onMapUpdate(const std::vector<CellRegion>& changed) {
  const auto t0 = Clock::now();
  if (!backbone_) return;
  costs_->refreshLayers();  // the evaluator has seen the change: layers may have been added
  const std::vector<std::size_t> moved = backbone_->update(changed);
  if (search_) {
    for (const CellRegion& r : changed) pending_.add(r);
    for (std::size_t k : moved) {
      const auto& node = backbone_->nodes()[k];
      if (k >= first_goal_ && node_of_.count(node.state) && node_of_.at(node.state) == k)
        search_->setGoal(node.state, terminalOf(k));
    }
  }
  pending_update_ms_ += msSince(t0);
}

double VdDStarLite::touchedFraction(const std::vector<CellRegion>& changed) const {
  // A vertex is touched when an edge leaving it may sweep a changed cell: its start cell lies
  // within the sweeps' reach of a changed region.
  const dstar::LatticeSearchGraph& graph = search_->graph();
  if (graph.vertexCount() == 0) return 0.0;
  const GridGeometry& g = context_.map->geometry();
  const double r = lattice_->resolution();
  std::vector<CellRegion> near;
  for (const CellRegion& region : changed) near.push_back(region.grown(sweep_.reach()));
  std::size_t touched = 0;
  for (std::size_t v = 0; v < graph.vertexCount(); ++v) {
    const LatticeState& s = graph.state(dstar::LatticeSearchGraph::Vertex(v));
    const CellIndex c = g.cellAtUnchecked(Eigen::Vector2d(s.ix * r, s.iy * r));
    touched += std::any_of(near.begin(), near.end(),
                           [&](const CellRegion& region) { return region.contains(c); });
  }
  return double(touched) / double(graph.vertexCount());
}

bool VdDStarLite::foldChanges() {
  const std::vector<CellRegion> changed = clipToWindow(pending_.regions());
  pending_ = RegionSet();
  if (changed.empty()) return true;
  if (touchedFraction(changed) > restart_fraction_) return false;
  const std::size_t repriced = search_->repricedEdges(), stale = search_->staleEdges();
  search_->onCellsChanged(changed, sweep_);
  pending_edges_ += search_->repricedEdges() - repriced;
  pending_stale_ += search_->staleEdges() - stale;
  return true;
}

std::optional<PlanStatus> VdDStarLite::checkVehicle(const Pose2& vehicle) const {
  if (!backbone_)
    return PlanStatus{PlanOutcome::invalid_input, "vd_dstar_lite: repair() before setBackbone()"};
  if (backbone_->nodes().empty())
    return PlanStatus{PlanOutcome::invalid_input,
                      "the backbone has no sample on a lattice state to rejoin"};
  if (!context_.map->geometry().containsWorld(vehicle.position()))
    return PlanStatus{PlanOutcome::start_off_map, "the vehicle is off the map"};
  const auto e = context_.evaluator->checkPose(vehicle);
  if (!e.admissible)
    return PlanStatus{PlanOutcome::start_lethal, "the vehicle's pose is not drivable: " + e.reason};
  return std::nullopt;
}

bool VdDStarLite::needsNewSearch(const LatticeState& start) const {
  if (!search_ || !search_->contains(start)) return true;
  const dstar::SearchWindow& w = search_->graph().window();
  const double r = lattice_->resolution();
  return std::hypot(start.ix * r - w.x, start.iy * r - w.y) > 0.5 * w.radius;
}

void VdDStarLite::startSearch(const LatticeState& start, std::size_t first_goal) {
  const Pose2 p = lattice_->pose(start);
  costs_->refreshLayers();
  pending_ = RegionSet();  // a fresh search reads the map as it is
  const LatticeEdgeCosts* costs = costs_.get();
  search_ = std::make_unique<dstar::LatticeDStarLite>(
      *lattice_,
      [costs](const LatticeState& s, const LatticePrimitive& prim) { return costs->cost(s, prim); },
      dstar::SearchWindow{p.x, p.y, horizon_}, start);
  node_of_.clear();
  first_goal_ = first_goal;
  const auto& nodes = backbone_->nodes();
  // A state the backbone visits twice keeps its later (cheaper) node.
  for (std::size_t k = first_goal; k < nodes.size(); ++k) {
    auto [it, added] = node_of_.emplace(nodes[k].state, k);
    if (!added && nodes[k].cost_to_go <= nodes[it->second].cost_to_go) it->second = k;
  }
  for (const auto& [state, k] : node_of_) search_->setGoal(state, terminalOf(k));
}

void VdDStarLite::retireGoals(std::size_t first_goal) {
  // Nodes the vehicle has passed stop being goals (terminal +inf): a detour never rejoins behind.
  const auto& nodes = backbone_->nodes();
  for (std::size_t k = first_goal_; k < first_goal && k < nodes.size(); ++k)
    if (auto it = node_of_.find(nodes[k].state); it != node_of_.end() && it->second == k) {
      search_->setGoal(nodes[k].state, INFINITY);
      node_of_.erase(it);
    }
  first_goal_ = std::max(first_goal_, first_goal);
}

// A node before a blockage inside the window is no goal: the detour has to pass the blockage.
// Before one beyond the window it is (its cost-to-go carries kBlockedPiece, the same for all
// nodes before it, so they rank by J).
double VdDStarLite::terminalOf(std::size_t k) const {
  const dstar::BackboneGoals::Node& n = backbone_->nodes()[k];
  if (n.blocked_at != dstar::BackboneGoals::kNone) {
    const Pose2& p = backbone_->path()[n.blocked_at].pose;
    if (search_->graph().window().contains(p.x, p.y)) return INFINITY;
  }
  return n.cost_to_go;
}

Path VdDStarLite::detourPath(const dstar::LatticeRoute& route) const {
  Path path;
  double s = 0.0;
  for (std::size_t i = 0; i < route.primitives.size(); ++i) {
    const Primitive motion = lattice_->motion(route.states[i], *route.primitives[i]);
    Path piece = samplePrimitive(motion, sample_step_);
    if (!path.empty()) path.pop_back();  // the shared state belongs to the edge that leaves it
    for (PathSample& q : piece) q.s += s, path.push_back(q);
    s += motion.length();
  }
  if (path.empty()) path.push_back({lattice_->pose(route.states.front()), 0.0, 0.0, false});
  return path;
}

RepairResult VdDStarLite::repair(const RepairRequest& request) {
  const auto t0 = Clock::now();
  RepairResult result;
  if (auto bad = checkVehicle(request.vehicle)) {
    result.status = *bad;
    return result;
  }
  const LatticeState start = lattice_->nearestState(request.vehicle);
  const std::size_t first_goal = backbone_->nodeAhead(request.vehicle);
  const auto t_fold = Clock::now();
  const bool restart = needsNewSearch(start) || !foldChanges();
  const double fold_ms = msSince(t_fold);
  if (restart) {
    startSearch(start, first_goal);
  } else {
    search_->moveStart(start);
    retireGoals(first_goal);
  }
  PlanBudget budget = request.budget;
  budget.start();
  const std::uint64_t e0 = search_->engine().expansions();
  const std::uint64_t v0 = search_->graph().evaluations();
  const std::uint64_t f0 = costs_->fallbackEvaluations();
  const bool done = search_->compute([&] {
    return budget.cancelled() || budget.timeUp() ||
           (max_expansions_ && search_->engine().expansions() - e0 >= max_expansions_) ||
           budget.iterationsUp(search_->engine().expansions() - e0);
  });
  result.stats["expansions"] = double(search_->engine().expansions() - e0);
  result.stats["updated_edges"] = double(pending_edges_);
  result.stats["stale_edges"] = double(pending_stale_);
  result.stats["update_ms"] = pending_update_ms_;
  result.stats["fold_ms"] = fold_ms;  // part of "ms": the changes folded in by this repair
  result.stats["edge_evaluations"] = double(search_->graph().evaluations() - v0);
  // Of those, priced by the evaluator itself (no stencil, near obstacles or the border).
  result.stats["evaluator_evaluations"] = double(costs_->fallbackEvaluations() - f0);
  result.stats["vertices"] = double(search_->graph().vertexCount());
  result.stats["restarted"] = restart ? 1.0 : 0.0;
  pending_edges_ = pending_stale_ = 0;
  pending_update_ms_ = 0.0;
  if (!done) {
    result.status = budget.cancelled()
                        ? PlanStatus{PlanOutcome::cancelled, "cancelled"}
                        : PlanStatus{PlanOutcome::timed_out, "the repair ran out of its budget"};
  } else if (!(search_->cost() < INFINITY)) {
    result.status = {PlanOutcome::no_path,
                     "no rejoin with the backbone inside the repair horizon (" +
                         std::to_string(horizon_) + " m)"};
  } else {
    const dstar::LatticeRoute route = search_->route();
    const std::size_t node = node_of_.at(route.states.back());
    const double to_go = backbone_->nodes()[node].cost_to_go;
    result.status = PlanStatus::success();
    result.detour = detourPath(route);
    result.cost = route.cost - to_go;
    result.rejoin_index = backbone_->nodes()[node].sample;
    result.stats["total_cost"] = route.cost;
    result.stats["rejoin_cost_to_go"] = to_go;
  }
  result.stats["ms"] = msSince(t0);
  return result;
}

}  // namespace tp::plugins

TP_PLUGIN(tp::LocalRepairer, tp::plugins::VdDStarLite, "vd_dstar_lite", "0.1.0",
          "incremental lattice repair with the optimised D* Lite on J(e) (paper Algorithm 2)")

#include "grid8_dstar_lite.hpp"

#include <chrono>
#include <cmath>

#include "tp/cost/cost_model.hpp"
#include "tp/map/terrain_map.hpp"
#include "tp/motion/path_on_lattice.hpp"
#include "tp/plan/stopwatch.hpp"
#include "tp/plugins/plugin_export.hpp"

namespace tp::plugins {

using Clock = SteadyClock;

ParamSchema DStarLiteGrid8::schema() {
  return {
      numberParam("horizon_m", 30.0, "m", 1.0, 1000.0,
                  "radius of the search window around the vehicle; rejoins lie inside it"),
      numberParam("inflation_m", 0.0, "m", 0.0, 10.0,
                  "obstacles grow by this radius (0: the raw obstacle cells, as in the paper)"),
      boolParam("use_lethal_layer", true,
                "lethal terrain blocks like an obstacle (false: the occupancy layer only)"),
  };
}

void DStarLiteGrid8::configure(const PlannerContext& c) {
  if (!c.map) throw InputError("dstar_lite_grid8 needs a map");
  if (!c.map->hasFloatLayer(layers::kOccupancy) && !c.map->hasFloatLayer(kLethalLayer))
    throw InputError("dstar_lite_grid8 needs an occupancy or a lethal layer");
  context_ = c;
  horizon_ = c.params.number("horizon_m");
  use_lethal_ = c.params.boolean("use_lethal_layer");
  const double res = c.map->geometry().resolution();
  const int r = int(std::floor(c.params.number("inflation_m") / res + 1e-9));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (dx * dx + dy * dy <= r * r) inflation_.push_back({dx, dy});
}

bool DStarLiteGrid8::blocked(CellIndex c) const {
  const TerrainMap& m = *context_.map;
  const GridGeometry& g = m.geometry();
  const FloatLayer* occ =
      m.hasFloatLayer(layers::kOccupancy) ? &m.floatLayer(layers::kOccupancy) : nullptr;
  const FloatLayer* lethal =
      use_lethal_ && m.hasFloatLayer(kLethalLayer) ? &m.floatLayer(kLethalLayer) : nullptr;
  for (const CellIndex& o : inflation_) {
    const CellIndex q{c.ix + o.ix, c.iy + o.iy};
    if (!g.contains(q)) continue;
    if ((occ && (*occ)[q] >= 0.5f) || (lethal && (*lethal)[q] >= 0.5f)) return true;
  }
  return false;
}

void DStarLiteGrid8::setBackbone(const Path& backbone, const Pose2&) {
  if (!context_.map) throw std::logic_error("dstar_lite_grid8: setBackbone() before configure()");
  backbone_ = backbone;
  has_backbone_ = true;
  backbone_cells_.clear();
  for (const PathSample& q : backbone_)
    backbone_cells_.push_back(context_.map->geometry().cellAtUnchecked(q.pose.position()));
  terminal_.assign(backbone_.size(), INFINITY);
  first_sample_ = 0;
  search_ = {};
  goal_sample_.clear();
}

std::size_t DStarLiteGrid8::nearestSample(const Pose2& pose) const {
  return tp::nearestSample(backbone_, pose);
}

// Terminal cost of each backbone cell ahead of the vehicle: the backbone's remaining length
// from the farthest sample in it, +inf when a blocked cell lies on the backbone beyond it.
void DStarLiteGrid8::updateGoals() {
  const double end = backbone_.empty() ? 0.0 : backbone_.back().s;
  bool clear = true;
  for (std::size_t i = backbone_.size(); i-- > 0;) {
    clear = clear && !blocked(backbone_cells_[i]);
    terminal_[i] = clear ? end - backbone_[i].s : INFINITY;
  }
  std::unordered_map<std::uint32_t, std::size_t> goals;
  for (std::size_t i = first_sample_; i < backbone_.size(); ++i)
    if (auto v = search_.graph->vertex(backbone_cells_[i])) {
      auto [it, added] = goals.emplace(*v, i);
      if (!added && terminal_[i] <= terminal_[it->second]) it->second = i;
    }
  for (const auto& [v, i] : goal_sample_)
    if (!goals.count(v)) search_.engine->setTerminal(v, INFINITY);
  for (const auto& [v, i] : goals)
    if (search_.engine->terminal(v) != terminal_[i]) search_.engine->setTerminal(v, terminal_[i]);
  goal_sample_ = std::move(goals);
}

void DStarLiteGrid8::startSearch(CellIndex start) {
  const double res = context_.map->geometry().resolution();
  search_.graph = std::make_unique<grid8::Grid8Graph>(
      context_.map->geometry().nx(), context_.map->geometry().ny(), res,
      [this](CellIndex c) { return blocked(c); }, start, horizon_ / res);
  search_.engine = std::make_unique<Engine>(*search_.graph);
  search_.engine->reset(*search_.graph->vertex(start));
  goal_sample_.clear();
}

void DStarLiteGrid8::onMapUpdate(const std::vector<CellRegion>& changed) {
  const auto t0 = Clock::now();
  if (search_.graph) {
    // A cell's blocked state depends on the cells within the inflation radius.
    int grow = 0;
    for (const CellIndex& o : inflation_) grow = std::max(grow, std::abs(o.ix));
    std::vector<CellRegion> regions;
    for (const CellRegion& r : changed)
      regions.push_back(context_.map->geometry().clip(r.grown(grow)));
    pending_cells_ += search_.graph->refresh(regions, [&](auto u, auto v, double a, double b) {
      search_.engine->edgeCostChanged(u, v, a, b);
    });
    updateGoals();
  }
  pending_update_ms_ += msSince(t0);
}

std::optional<PlanStatus> DStarLiteGrid8::checkVehicle(const Pose2& vehicle) const {
  if (!has_backbone_ || backbone_.empty())
    return PlanStatus{PlanOutcome::invalid_input,
                      "dstar_lite_grid8: repair() before setBackbone()"};
  const auto c = context_.map->geometry().cellAt(vehicle.position());
  if (!c) return PlanStatus{PlanOutcome::start_off_map, "the vehicle is off the map"};
  if (blocked(*c)) return PlanStatus{PlanOutcome::start_lethal, "the vehicle's cell is blocked"};
  return std::nullopt;
}

Path DStarLiteGrid8::cellPath(const std::vector<std::uint32_t>& vertices) const {
  Path path;
  double s = 0.0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector2d p = context_.map->geometry().cellCenter(search_.graph->cell(vertices[i]));
    if (i > 0) s += (p - path.back().pose.position()).norm();
    path.push_back({{p.x(), p.y(), 0.0}, s, 0.0, false});
  }
  // Heading along each segment; the last pose keeps the heading of the segment that reaches it.
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    path[i].pose.yaw =
        std::atan2(path[i + 1].pose.y - path[i].pose.y, path[i + 1].pose.x - path[i].pose.x);
  if (path.size() > 1) path.back().pose.yaw = path[path.size() - 2].pose.yaw;
  return path;
}

RepairResult DStarLiteGrid8::repair(const RepairRequest& request) {
  const auto t0 = Clock::now();
  RepairResult result;
  if (auto bad = checkVehicle(request.vehicle)) {
    result.status = *bad;
    return result;
  }
  const CellIndex start = *context_.map->geometry().cellAt(request.vehicle.position());
  first_sample_ = std::max(first_sample_, nearestSample(request.vehicle));
  const double res = context_.map->geometry().resolution();
  const bool restart = !search_.graph || !search_.graph->contains(start) ||
                       std::hypot(start.ix - search_.graph->centre().ix,
                                  start.iy - search_.graph->centre().iy) > 0.5 * horizon_ / res;
  if (restart) startSearch(start);
  search_.engine->moveStart(*search_.graph->vertex(start));
  updateGoals();
  PlanBudget budget = request.budget;
  budget.start();
  const std::uint64_t e0 = search_.engine->expansions();
  const bool done = search_.engine->computeShortestPath([&] {
    return budget.cancelled() || budget.timeUp() ||
           budget.iterationsUp(search_.engine->expansions() - e0);
  });
  result.stats["expansions"] = double(search_.engine->expansions() - e0);
  result.stats["updated_cells"] = double(pending_cells_);
  result.stats["update_ms"] = pending_update_ms_;
  result.stats["vertices"] = double(search_.graph->vertexCount());
  result.stats["restarted"] = restart ? 1.0 : 0.0;
  pending_cells_ = 0;
  pending_update_ms_ = 0.0;
  if (!done) {
    result.status = budget.cancelled()
                        ? PlanStatus{PlanOutcome::cancelled, "cancelled"}
                        : PlanStatus{PlanOutcome::timed_out, "the repair ran out of its budget"};
  } else if (!(search_.engine->startCost() < INFINITY)) {
    result.status = {PlanOutcome::no_path,
                     "no rejoin with the backbone inside the repair horizon (" +
                         std::to_string(horizon_) + " m)"};
  } else {
    const std::vector<std::uint32_t> vertices = search_.engine->extractPath();
    const std::size_t sample = goal_sample_.at(vertices.back());
    result.status = PlanStatus::success();
    result.detour = cellPath(vertices);
    result.rejoin_index = sample;
    result.cost = search_.engine->startCost() - terminal_[sample];
    result.stats["total_cost"] = search_.engine->startCost();
    result.stats["rejoin_cost_to_go"] = terminal_[sample];
  }
  result.stats["ms"] = msSince(t0);
  return result;
}

}  // namespace tp::plugins

TP_PLUGIN(tp::LocalRepairer, tp::plugins::DStarLiteGrid8, "dstar_lite_grid8", "0.1.0",
          "8-connected grid D* Lite with geometric cost, no corner cutting (paper baseline)")

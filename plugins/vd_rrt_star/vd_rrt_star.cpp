#include "vd_rrt_star.hpp"

#include <algorithm>
#include <cmath>

#include "tp/motion/primitive_sampler.hpp"
#include "tp/motion/state_lattice.hpp"
#include "tp/plan/plan_endpoints.hpp"
#include "tp/plugins/plugin_export.hpp"
#include "tp/random/portable_draws.hpp"

namespace tp::plugins {

using rrt::TreeNode;

ParamSchema VdRrtStar::schema() {
  return {
      numberParam("goal_bias", 0.05, "1", 0.0, 1.0, "probability of sampling the goal"),
      numberParam("gamma_m", 0.0, "m", 0.0, 1e6,
                  "rewiring constant gamma of r(n) = gamma sqrt(log n / n); 0 = from the map area"),
      numberParam("max_edge_m", 5.0, "m", 0.1, 1e4,
                  "longest edge: samples farther than this from the tree are pulled closer, and "
                  "the goal connects only from nodes this close"),
      integerParam("max_neighbours", 100, 1, 1000, "near nodes considered per sample"),
      boolParam("snap_to_lattice", true, "nodes are lattice states of the primitive set"),
      integerParam("max_iterations", 0, 0, 1e12, "iteration budget; 0 = only the time budget"),
      boolParam("informed", true,
                "after the first solution, sample only where a better path can pass (the "
                "ellipse |s x| + |x g| <= best J, since J >= length)"),
      numberParam("tree_heading_fraction", 0.5, "1", 0.0, 1.0,
                  "share of samples whose heading points away from their nearest node (the "
                  "rest are uniform)"),
  };
}

void VdRrtStar::configure(const PlannerContext& c) {
  if (!c.map || !c.primitives || !c.evaluator)
    throw InputError("vd_rrt_star needs a map, a primitive set and the edge evaluator");
  context_ = c;
  goal_bias_ = c.params.number("goal_bias");
  max_edge_ = c.params.number("max_edge_m");
  max_neighbours_ = std::size_t(c.params.integer("max_neighbours"));
  snap_ = c.params.boolean("snap_to_lattice");
  max_iterations_ = std::uint64_t(c.params.integer("max_iterations"));
  informed_ = c.params.boolean("informed");
  tree_heading_ = c.params.number("tree_heading_fraction");
  const Eigen::Vector2d size = c.map->geometry().size();
  // RRT*'s bound for d = 2: gamma > 2 (1 + 1/d)^(1/d) (area / zeta_d)^(1/d), zeta_2 = pi.
  gamma_ = c.params.number("gamma_m");
  if (gamma_ == 0.0) gamma_ = 2.0 * std::sqrt(1.5) * std::sqrt(size.x() * size.y() / M_PI);
  rng_.seed(c.seed);
  sampler_ =
      rrt::TerrainSampler(c.map->floatLayer(layers::kCTotal), c.map->floatLayer(kLethalLayer));
}

// Only noted: the sampler is rebuilt when the next plan draws from it, so that a map delivery
// costs the vehicle's tick nothing here (the planner runs only at seeds and re-seeds).
void VdRrtStar::onMapUpdate(const std::vector<CellRegion>& changed) {
  for (const CellRegion& r : changed) sampler_.markChanged(r);
}

double VdRrtStar::uniform() { return unitDraw(rng_); }

double VdRrtStar::radius(std::size_t n) const {
  const double nn = double(std::max<std::size_t>(n, 2));
  return std::min(max_edge_, gamma_ * std::sqrt(std::log(nn) / nn));
}

struct VdRrtStar::Search {
  rrt::RrtTree tree;
  std::size_t goal_node = TreeNode::kNoParent;
  double best = INFINITY;
};

Pose2 VdRrtStar::sample(const Pose2& start, const Pose2& goal, double best) {
  if (uniform() < goal_bias_) return goal;
  const GridGeometry& g = context_.map->geometry();
  if (informed_ && std::isfinite(best))
    if (auto p = sampleInformed(start, goal, best)) return {p->x(), p->y(), 0.0};
  const CellIndex c = sampler_.draw(uniform(), uniform(), uniform(), uniform());
  const Eigen::Vector2d p =
      g.origin() + Eigen::Vector2d(c.ix + uniform(), c.iy + uniform()) * g.resolution();
  return {p.x(), p.y(), 0.0};
}

// Uniform in the ellipse with foci start and goal and major axis `best`, then kept with
// probability 1 / (1 + c_total) (<= 1): the roulette distribution restricted to where a path
// shorter than `best` can pass. Gives up (nullopt) if the ellipse is mostly off the map or
// lethal, and the caller falls back to the whole map.
std::optional<Eigen::Vector2d> VdRrtStar::sampleInformed(const Pose2& start, const Pose2& goal,
                                                         double best) {
  const double d = std::hypot(goal.x - start.x, goal.y - start.y);
  if (best <= d) return std::nullopt;
  const double a = 0.5 * best, b = 0.5 * std::sqrt(best * best - d * d);
  const double cx = 0.5 * (start.x + goal.x), cy = 0.5 * (start.y + goal.y);
  const double ux = d > 0 ? (goal.x - start.x) / d : 1.0, uy = d > 0 ? (goal.y - start.y) / d : 0.0;
  const GridGeometry& g = context_.map->geometry();
  const FloatLayer& cost = context_.map->floatLayer(layers::kCTotal);
  const FloatLayer& lethal = context_.map->floatLayer(kLethalLayer);
  for (int attempt = 0; attempt < 64; ++attempt) {
    const double r = std::sqrt(uniform()), phi = 2.0 * M_PI * uniform();
    const double ex = a * r * std::cos(phi), ey = b * r * std::sin(phi);
    const Eigen::Vector2d p(cx + ux * ex - uy * ey, cy + uy * ex + ux * ey);
    const auto cell = g.cellAt(p);
    const double keep = uniform();
    if (!cell || !(lethal[*cell] < 0.5f)) continue;
    const float c = cost[*cell];
    if (std::isfinite(c) && keep < 1.0 / (1.0 + std::max(0.0f, c))) return p;
  }
  return std::nullopt;
}

// The sample's heading: uniform, or (with probability tree_heading_fraction) the direction
// from its nearest node, which makes forward-only steering from that node short.
double VdRrtStar::sampleHeading(const Pose2& from, const Pose2& q) {
  if (uniform() < tree_heading_ && (q.x != from.x || q.y != from.y))
    return std::atan2(q.y - from.y, q.x - from.x);
  return -M_PI + 2.0 * M_PI * uniform();
}

std::optional<PlanStatus> VdRrtStar::checkEndpoints(const PlanRequest& r) const {
  return checkPlanEndpoints(*context_.evaluator, r.start, r.goal);
}

namespace {

double euclid(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The edge from `from` to `to`, priced; nullopt when it cannot be driven or (the parent and
// rewiring tests, which want only edges cheaper than `cost_limit`) costs at least the limit.
std::optional<std::pair<Primitive, double>> connect(const PlannerContext& c, const Pose2& from,
                                                    const Pose2& to, double cost_limit = INFINITY) {
  auto p = c.primitives->steer(from, to);
  if (!p) return std::nullopt;
  const EdgeEvaluation e = c.evaluator->evaluate(*p, cost_limit);
  if (!e.admissible) return std::nullopt;
  return std::make_pair(std::move(*p), e.cost);
}

Path extractPath(const rrt::RrtTree& tree, std::size_t goal) {
  std::vector<std::size_t> chain;
  for (std::size_t i = goal; tree[i].parent != TreeNode::kNoParent; i = tree[i].parent)
    chain.push_back(i);
  Path path;
  double s = 0.0;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    Path piece = samplePrimitive(tree[*it].edge, 0.05);
    // The shared node is kept from the edge that leaves it: a sample carries the curvature of
    // the motion that follows it.
    if (!path.empty() && !piece.empty()) path.pop_back();
    for (auto& q : piece) q.s += s, path.push_back(q);
    s += tree[*it].edge.length();
  }
  return path;
}

}  // namespace

PlanResult VdRrtStar::plan(const PlanRequest& request) {
  PlanResult result;
  if (auto bad = checkEndpoints(request)) {
    result.status = *bad;
    return result;
  }
  sampler_.refresh(context_.map->floatLayer(layers::kCTotal),
                   context_.map->floatLayer(kLethalLayer));
  PlanBudget budget = request.budget;
  budget.start();
  Search s;
  s.tree.add({request.start, TreeNode::kNoParent, 0.0, {}, 0.0, {}});
  std::uint64_t it = 0;
  double first_s = NAN;
  for (; !budget.cancelled() && !budget.timeUp() && !(max_iterations_ && it >= max_iterations_) &&
         !budget.iterationsUp(it);
       ++it) {
    Pose2 q = sample(request.start, request.goal, s.best);
    const bool to_goal =
        q.x == request.goal.x && q.y == request.goal.y && q.yaw == request.goal.yaw;
    const std::size_t near = s.tree.nearest(q, 1).front();
    if (!to_goal) q.yaw = sampleHeading(s.tree[near].pose, q);
    const double d = euclid(s.tree[near].pose, q);
    // No edge is longer than max_edge, the goal's included: a repairer rejoins the path at its
    // nodes (lattice states), so they must come at least that often.
    if (to_goal && d > max_edge_) continue;
    if (!to_goal && d > max_edge_) {
      const double f = max_edge_ / d;
      q.x = s.tree[near].pose.x + f * (q.x - s.tree[near].pose.x);
      q.y = s.tree[near].pose.y + f * (q.y - s.tree[near].pose.y);
    }
    if (!to_goal && snap_) {
      const StateLattice& lattice = context_.primitives->lattice();
      q = lattice.pose(lattice.nearestState(q));
    }
    // Karaman & Frazzoli's gate: a sample the nearest node cannot reach is dropped before the
    // neighbourhood is searched. Without it, every sample behind an obstacle costs an edge
    // check per neighbour (up to max_neighbours), which dominates in clutter.
    std::optional<std::pair<Primitive, double>> from_nearest;
    if (near != s.goal_node) {
      from_nearest = connect(context_, s.tree[near].pose, q);
      if (!from_nearest) continue;
    }
    std::vector<std::size_t> cand = s.tree.within(q, radius(s.tree.size()));
    if (cand.empty()) cand.push_back(near);
    if (cand.size() > max_neighbours_) cand.resize(max_neighbours_);
    // Choose the parent: cheapest cost-to-come plus J of the edge. The steering length bounds J
    // from below (J >= length) and costs no collision check, so candidates are tried in order of
    // that bound and the search stops once the bound exceeds the best found.
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t c : cand)
      if (c != s.goal_node)
        order.push_back({s.tree[c].cost + context_.primitives->distance(s.tree[c].pose, q), c});
    std::sort(order.begin(), order.end());
    std::size_t parent = TreeNode::kNoParent;
    std::optional<std::pair<Primitive, double>> best_edge;
    double best_cost = to_goal ? s.best : INFINITY;
    for (const auto& [bound, c] : order) {
      if (bound >= best_cost) break;
      auto e = c == near && from_nearest
                   ? std::move(from_nearest)
                   : connect(context_, s.tree[c].pose, q, best_cost - s.tree[c].cost);
      if (e && s.tree[c].cost + e->second < best_cost)
        best_cost = s.tree[c].cost + e->second, parent = c, best_edge = std::move(e);
    }
    if (parent == TreeNode::kNoParent) continue;
    std::size_t added;
    if (to_goal && s.goal_node != TreeNode::kNoParent) {
      s.tree.reparent(s.goal_node, parent, std::move(best_edge->first), best_edge->second);
      added = s.goal_node;
    } else {
      added =
          s.tree.add({q, parent, best_cost, std::move(best_edge->first), best_edge->second, {}});
      if (to_goal) s.goal_node = added;
    }
    // Rewire the neighbourhood through the new node (never through the goal).
    if (added != s.goal_node)
      for (std::size_t c : cand) {
        if (c == parent || c == added) continue;
        if (s.tree[added].cost + euclid(s.tree[added].pose, s.tree[c].pose) >= s.tree[c].cost ||
            s.tree[added].cost +
                    context_.primitives->distance(s.tree[added].pose, s.tree[c].pose) >=
                s.tree[c].cost)
          continue;
        auto e = connect(context_, s.tree[added].pose, s.tree[c].pose,
                         s.tree[c].cost - s.tree[added].cost);
        if (e && s.tree[added].cost + e->second < s.tree[c].cost)
          s.tree.reparent(c, added, std::move(e->first), e->second);
      }
    if (s.goal_node != TreeNode::kNoParent && s.tree[s.goal_node].cost < s.best - 1e-12) {
      s.best = s.tree[s.goal_node].cost;
      if (std::isnan(first_s))
        first_s = budget.elapsedSeconds(), result.stats["first_solution_cost"] = s.best;
      if (request.on_improvement) request.on_improvement(budget.elapsedSeconds(), s.best);
      if (request.stop_at_first_solution) {
        ++it;
        break;
      }
    }
  }
  result.stats["iterations"] = double(it);
  result.stats["nodes"] = double(s.tree.size());
  if (request.record_tree)
    for (std::size_t i = 0; i < s.tree.size(); ++i)
      if (s.tree[i].parent != TreeNode::kNoParent) result.tree.push_back(s.tree[i].edge);
  if (s.goal_node == TreeNode::kNoParent) {
    const bool out_of_time = budget.timeUp();
    result.status =
        budget.cancelled() ? PlanStatus{PlanOutcome::cancelled, "cancelled"}
        : out_of_time
            ? PlanStatus{PlanOutcome::timed_out,
                         "no path found within " + std::to_string(budget.seconds()) + " s"}
            : PlanStatus{PlanOutcome::no_path,
                         "no path found in " + std::to_string(it) + " iterations"};
    return result;
  }
  result.status = PlanStatus::success();
  result.stats["first_solution_s"] = first_s;
  result.cost = s.tree[s.goal_node].cost;
  result.path = extractPath(s.tree, s.goal_node);
  result.length_m = result.path.empty() ? 0.0 : result.path.back().s;
  return result;
}

}  // namespace tp::plugins

TP_PLUGIN(tp::GlobalPlanner, tp::plugins::VdRrtStar, "vd_rrt_star", "0.1.0",
          "terrain-aware RRT* on lattice states with exact steering (paper Algorithm 1)")

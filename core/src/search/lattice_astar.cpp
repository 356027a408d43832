#include "tp/search/lattice_astar.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

namespace tp::search {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

struct Node {
  LatticeState state;
  double g = INFINITY;
  std::size_t parent = kNone;
  const LatticePrimitive* via = nullptr;  // the edge parent -> this
  bool closed = false;
};

struct Entry {
  double f;
  std::size_t seq;  // insertion order: FIFO among equal f, so ties break the same every run
  std::size_t node;
  double g;  // the node's g when pushed: a larger g than the node's now is a stale entry
  bool operator>(const Entry& o) const { return f > o.f || (f == o.f && seq > o.seq); }
};

class LazyAStar {
 public:
  LazyAStar(const StateLattice& lattice, const std::vector<LatticeGoal>& goals, double scale)
      : lattice_(lattice), scale_(scale) {
    for (std::size_t i = 0; i < goals.size(); ++i) {
      auto [it, added] = goal_of_.emplace(goals[i].state, i);
      if (!added && goals[i].terminal < goals[it->second].terminal) it->second = i;
    }
    for (const auto& [state, i] : goal_of_)
      goal_points_.push_back({lattice.pose(state).position(), goals[i].terminal});
  }

  // `cost(s, p, limit)` may answer +inf for an edge that costs at least `limit`.
  using BoundedCost =
      std::function<double(const LatticeState&, const LatticePrimitive&, double limit)>;

  LatticeOracleResult run(const BoundedCost& cost, const LatticeState& start,
                          const std::vector<LatticeGoal>& goals, const LatticeRegion& region) {
    LatticeOracleResult result;
    if (!region(start) || goal_of_.empty()) return result;
    relax(start, 0.0, kNone, nullptr);
    // The sink behind every goal: reaching it through goal u costs g(u) + terminal(u).
    double sink_g = INFINITY;
    std::size_t sink_parent = kNone;
    std::vector<LatticeTransition> next;
    while (!open_.empty()) {
      const Entry top = open_.top();
      open_.pop();
      if (top.node == kNone) break;  // the sink: settled
      Node& u = nodes_[top.node];
      if (u.closed || top.g > u.g) continue;
      u.closed = true;
      if (auto it = goal_of_.find(u.state); it != goal_of_.end()) {
        if (const double g = u.g + goals[it->second].terminal; g < sink_g) {
          sink_g = g, sink_parent = top.node;
          open_.push({g, seq_++, kNone, g});
        }
        continue;  // goals absorb
      }
      const LatticeState su = u.state;
      const double gu = u.g;
      lattice_.successors(su, next);
      for (const LatticeTransition& t : next) {
        // A closed state's g is final (the heuristic is consistent): no edge into it can help,
        // and one into an open state helps only below the gap to its g.
        const auto known = index_.find(t.state);
        if (known != index_.end() && nodes_[known->second].closed) continue;
        if (!region(t.state)) continue;
        const double gap = known == index_.end() ? INFINITY : nodes_[known->second].g - gu;
        const double w = cost(su, *t.primitive, gap);
        ++result.edges;
        if (!(w < INFINITY)) continue;
        relax(t.state, gu + w, top.node, t.primitive);
      }
    }
    result.vertices = nodes_.size();
    if (sink_parent == kNone) return result;
    result.cost = sink_g;
    result.goal = goal_of_.at(nodes_[sink_parent].state);
    for (std::size_t v = sink_parent; v != kNone; v = nodes_[v].parent) {
      result.states.push_back(nodes_[v].state);
      if (nodes_[v].via) result.primitives.push_back(nodes_[v].via);
    }
    std::reverse(result.states.begin(), result.states.end());
    std::reverse(result.primitives.begin(), result.primitives.end());
    return result;
  }

 private:
  double heuristic(const LatticeState& s) const {
    if (scale_ == 0.0) return 0.0;
    const Eigen::Vector2d p = lattice_.pose(s).position();
    double h = INFINITY;
    for (const auto& [q, terminal] : goal_points_)
      h = std::min(h, (p - q).norm() * scale_ + terminal);
    return h;
  }

  void relax(const LatticeState& s, double g, std::size_t parent, const LatticePrimitive* via) {
    auto [it, added] = index_.emplace(s, nodes_.size());
    if (added) nodes_.push_back({s});
    Node& n = nodes_[it->second];
    if (n.closed || !(g < n.g)) return;
    n.g = g, n.parent = parent, n.via = via;
    open_.push({g + heuristic(s), seq_++, it->second, g});
  }

  const StateLattice& lattice_;
  double scale_;
  std::unordered_map<LatticeState, std::size_t, LatticeStateHash> goal_of_;
  std::vector<std::pair<Eigen::Vector2d, double>> goal_points_;
  std::unordered_map<LatticeState, std::size_t, LatticeStateHash> index_;
  std::vector<Node> nodes_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open_;
  std::size_t seq_ = 0;
};

}  // namespace

LatticeOracleResult latticeAStar(const StateLattice& lattice, const LatticeEdgeCost& cost,
                                 const LatticeState& start, const std::vector<LatticeGoal>& goals,
                                 const LatticeRegion& region, double metres_per_unit_cost) {
  return LazyAStar(lattice, goals, metres_per_unit_cost)
      .run([&](const LatticeState& s, const LatticePrimitive& p, double) { return cost(s, p); },
           start, goals, region);
}

LatticeOracleResult latticeAStar(const StateLattice& lattice, const EdgeEvaluator& evaluator,
                                 const LatticeState& start, const std::vector<LatticeGoal>& goals,
                                 const LatticeRegion& region) {
  return LazyAStar(lattice, goals, 1.0)
      .run([&](const LatticeState& s, const LatticePrimitive& p,
               double limit) { return evaluator.evaluate(lattice.motion(s, p), limit).cost; },
           start, goals, region);
}

}  // namespace tp::search

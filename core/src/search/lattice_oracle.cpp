#include "tp/search/lattice_oracle.hpp"

#include <cmath>
#include <unordered_map>

#include "explicit_dijkstra.hpp"

namespace tp::search {

namespace {

struct ExplicitLattice {
  std::vector<LatticeState> states;
  std::unordered_map<LatticeState, std::size_t, LatticeStateHash> ids;
  std::vector<detail::WeightedEdge> edges;
  std::vector<const LatticePrimitive*> edge_primitive;  // parallel to edges; null = to the sink

  std::size_t id(const LatticeState& s, std::vector<std::size_t>& frontier) {
    auto [it, added] = ids.emplace(s, states.size());
    if (added) states.push_back(s), frontier.push_back(it->second);
    return it->second;
  }
};

}  // namespace

LatticeOracleResult latticeDijkstra(const StateLattice& lattice, const LatticeEdgeCost& cost,
                                    const LatticeState& start,
                                    const std::vector<LatticeGoal>& goals,
                                    const LatticeRegion& region) {
  std::unordered_map<LatticeState, std::size_t, LatticeStateHash> goal_of;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    auto [it, added] = goal_of.emplace(goals[i].state, i);
    if (!added && goals[i].terminal < goals[it->second].terminal) it->second = i;
  }
  LatticeOracleResult result;
  if (!region(start)) return result;
  // Breadth-first over the region; goals get one edge to the sink and no successors.
  ExplicitLattice g;
  std::vector<std::size_t> frontier;
  g.id(start, frontier);
  std::vector<std::pair<std::size_t, std::size_t>> to_sink;  // (vertex, goal index)
  std::vector<LatticeTransition> next;
  for (std::size_t k = 0; k < frontier.size(); ++k) {
    const std::size_t u = frontier[k];
    const LatticeState su = g.states[u];
    if (auto it = goal_of.find(su); it != goal_of.end()) {
      to_sink.push_back({u, it->second});
      continue;
    }
    lattice.successors(su, next);
    for (const LatticeTransition& t : next) {
      if (!region(t.state)) continue;
      const double w = cost(su, *t.primitive);
      if (!(w < INFINITY)) continue;
      const std::size_t v = g.id(t.state, frontier);
      g.edges.push_back({u, v, w});
      g.edge_primitive.push_back(t.primitive);
    }
  }
  const std::size_t sink = g.states.size();
  for (auto [u, i] : to_sink) {
    g.edges.push_back({u, sink, goals[i].terminal});
    g.edge_primitive.push_back(nullptr);
  }
  result.vertices = sink;
  result.edges = g.edges.size();
  const detail::ShortestPaths sp = detail::explicitDijkstra(sink + 1, g.edges, 0);
  if (!(sp.distance[sink] < INFINITY)) return result;
  result.cost = sp.distance[sink];
  std::vector<std::size_t> chain;
  for (std::size_t v = sp.predecessor[sink]; v != 0; v = sp.predecessor[v]) chain.push_back(v);
  chain.push_back(0);
  result.goal = goal_of.at(g.states[chain.front()]);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) result.states.push_back(g.states[*it]);
  // The primitive of each step: the cheapest edge between the two states.
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
    const std::size_t v = chain[chain.size() - 2 - i], u = chain[chain.size() - 1 - i];
    const LatticePrimitive* best = nullptr;
    double best_w = INFINITY;
    for (std::size_t e = 0; e < g.edges.size(); ++e)
      if (g.edges[e].from == u && g.edges[e].to == v && g.edges[e].weight < best_w)
        best_w = g.edges[e].weight, best = g.edge_primitive[e];
    result.primitives.push_back(best);
  }
  return result;
}

LatticeOracleResult latticeDijkstra(const StateLattice& lattice, const EdgeEvaluator& evaluator,
                                    const LatticeState& start,
                                    const std::vector<LatticeGoal>& goals,
                                    const LatticeRegion& region) {
  return latticeDijkstra(
      lattice,
      [&](const LatticeState& s, const LatticePrimitive& p) {
        return evaluator.evaluate(lattice.motion(s, p)).cost;
      },
      start, goals, region);
}

}  // namespace tp::search

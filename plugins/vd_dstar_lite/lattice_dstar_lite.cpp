#include "lattice_dstar_lite.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tp::dstar {

LatticeDStarLite::LatticeDStarLite(const StateLattice& lattice, search::LatticeEdgeCost cost,
                                   SearchWindow window, const LatticeState& start,
                                   double heuristic_scale)
    : graph_(lattice, std::move(cost), window, heuristic_scale), engine_(graph_) {
  const auto v = graph_.vertex(start);
  if (!v) throw std::invalid_argument("the start of a lattice search must lie inside its window");
  engine_.reset(*v);
}

bool LatticeDStarLite::moveStart(const LatticeState& s) {
  const auto v = graph_.vertex(s);
  if (!v) return false;
  engine_.moveStart(*v);
  return true;
}

bool LatticeDStarLite::setGoal(const LatticeState& s, double terminal) {
  const auto v = terminal < LatticeSearchGraph::kInf ? graph_.vertex(s) : graph_.find(s);
  if (!v) return !(terminal < LatticeSearchGraph::kInf) && graph_.contains(s);
  if (engine_.terminal(*v) != terminal) engine_.setTerminal(*v, terminal);
  return true;
}

void LatticeDStarLite::notify(Vertex u, Vertex v, double c_old, double c_new) {
  ++changed_edges_;
  engine_.edgeCostChanged(u, v, c_old, c_new);
}

std::size_t LatticeDStarLite::onCellsChanged(const std::vector<CellRegion>& changed,
                                             const LatticeSweepIndex& index) {
  // Each edge once, even when regions overlap (the cost model reports one region per layer).
  std::vector<std::pair<LatticeState, const LatticePrimitive*>> edges;
  std::vector<CellRegion> seen;
  for (const CellRegion& r : changed) {
    if (r.empty() || std::find(seen.begin(), seen.end(), r) != seen.end()) continue;
    seen.push_back(r);
    index.forEachEdgeTouching(r, [&](int ix, int iy, const LatticePrimitive& p) {
      const LatticeState s{ix, iy, p.start_heading};
      if (graph_.find(s)) edges.push_back({s, &p});
    });
  }
  if (seen.size() > 1) {
    auto key = [](const auto& e) {
      return std::make_tuple(e.first.ix, e.first.iy, e.first.heading, e.second);
    };
    std::sort(edges.begin(), edges.end(), [&](auto& a, auto& b) { return key(a) < key(b); });
    edges.erase(
        std::unique(edges.begin(), edges.end(), [&](auto& a, auto& b) { return key(a) == key(b); }),
        edges.end());
  }
  return onEdgesChanged(edges);
}

std::size_t LatticeDStarLite::onEdgesChanged(
    const std::vector<std::pair<LatticeState, const LatticePrimitive*>>& edges) {
  std::size_t n = 0;
  for (const auto& [s, p] : edges)
    n += graph_.refresh(
        s, *p, [&](Vertex u, Vertex v, double c_old, double c_new) { notify(u, v, c_old, c_new); });
  return n;
}

LatticeRoute LatticeDStarLite::route() {
  LatticeRoute r;
  r.cost = engine_.startCost();
  const std::vector<Vertex> path = engine_.extractPath();
  for (std::size_t i = 0; i < path.size(); ++i) {
    r.states.push_back(graph_.state(path[i]));
    if (i > 0) r.primitives.push_back(graph_.primitiveBetween(path[i - 1], path[i]));
  }
  return r;
}

}  // namespace tp::dstar

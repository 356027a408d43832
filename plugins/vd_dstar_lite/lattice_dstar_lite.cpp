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

bool LatticeDStarLite::canDefer(Vertex u, Vertex v, double c_old) const {
  // The search reads c(u, v) only through rhs(u) = min over u's successors of c + g (a goal's rhs
  // is its terminal). The new cost need not be known now when the edge was not the minimum
  // (c_old + g(v) > rhs(u)) and cannot become it (c + g(v) >= h(u, v) + g(v) > rhs(u), the
  // heuristic being a lower bound of every edge cost; shrunk by 1e-6 against rounding): rhs(u)
  // is right whatever the new cost is. Every later event that could make it matter reads the
  // edge first and so re-prices it: a change of g(v) (an expansion walks v's predecessors) and a
  // rise of rhs(u) (recomputed from all successors). A stale edge changed again is therefore not
  // the minimum either (c_old = +inf stands for "not the minimum"), and the engine's decrease
  // branch is the right update for it when it is re-priced.
  if (engine_.isGoal(u)) return true;
  const double gv = engine_.g(v);
  if (!(gv < LatticeSearchGraph::kInf)) return true;
  const double rhs = engine_.rhs(u);
  return c_old + gv > rhs && 0.999999 * graph_.heuristic(u, v) + gv > rhs;
}

std::size_t LatticeDStarLite::onEdgesChanged(
    const std::vector<std::pair<LatticeState, const LatticePrimitive*>>& edges) {
  std::size_t n = 0;
  for (const auto& [s, p] : edges) {
    const auto e = graph_.cachedEdge(s, *p);
    if (!e) continue;
    ++n;
    const double c_old = e->stale ? LatticeSearchGraph::kInf : e->cost;
    if (canDefer(e->u, e->v, c_old)) {
      if (!e->stale) ++stale_edges_;
      graph_.markStale(e->at);
      continue;
    }
    ++repriced_edges_;
    const double c_new = graph_.reprice(e->at);
    if (c_new != c_old) notify(e->u, e->v, c_old, c_new);
  }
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

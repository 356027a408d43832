#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "lattice_state_index.hpp"
#include "tp/motion/state_lattice.hpp"
#include "tp/search/lattice_oracle.hpp"

namespace tp::dstar {

// The disc of lattice positions a search may use (the repair window): memory stays bounded.
struct SearchWindow {
  double x = 0.0, y = 0.0;  // centre, m
  double radius = 30.0;     // m

  bool contains(double px, double py) const {
    return (px - x) * (px - x) + (py - y) * (py - y) <= radius * radius;
  }
};

// The state lattice inside a window as the graph D* Lite searches (tp/search/dstar_lite.hpp):
// states get dense ids on first sight (LatticeStateIndex over the window's bounding square);
// successors and predecessors come from the lattice (the configured primitive set); edge costs J(e)
// are evaluated on first need and cached until refresh() re-prices them; the walks hand D* Lite
// each edge unpriced, with J(e) >= heuristic_scale x the primitive's length as its lower bound, so
// that an edge is priced only when the search needs its cost. Each vertex also caches the ids of
// its neighbours, so an expansion looks nothing up once its neighbourhood is known.
class LatticeSearchGraph {
 public:
  using Vertex = std::uint32_t;
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  // An edge as the walks hand it to D* Lite (tp/search/dstar_lite.hpp's edgeCost): its cost is
  // read from the cache or priced on value().
  class Edge {
   public:
    Edge(LatticeSearchGraph& g, std::size_t at, double lower) : g_(&g), at_(at), lower_(lower) {}
    double lowerBound() const { return lower_; }
    double value() const { return g_->edgeCost(at_); }

   private:
    LatticeSearchGraph* g_;
    std::size_t at_;
    double lower_;
  };

  // heuristic_scale: a lower bound of the cost per metre (1 for J, whose integrand is >= 1).
  LatticeSearchGraph(const StateLattice& lattice, search::LatticeEdgeCost cost, SearchWindow window,
                     double heuristic_scale = 1.0);

  std::size_t vertexCount() const { return states_.size(); }
  const LatticeState& state(Vertex v) const { return states_[v]; }
  const StateLattice& lattice() const { return *lattice_; }
  const SearchWindow& window() const { return window_; }
  bool contains(const LatticeState& s) const;
  // The id of s, made on first sight; nullopt outside the window.
  std::optional<Vertex> vertex(const LatticeState& s);
  std::optional<Vertex> find(const LatticeState& s) const;

  template <class F>
  void forEachSuccessor(Vertex u, F&& f);
  template <class F>
  void forEachPredecessor(Vertex v, F&& f);
  double heuristic(Vertex a, Vertex b) const;

  // A cached edge (state s, primitive p) as OnMapUpdate sees it; nullopt when s is unknown or
  // the edge was never priced (nothing depends on its cost then: an unpriced edge holds no rhs,
  // tp/search/dstar_lite.hpp; its first pricing reads the map as it is).
  struct CachedEdge {
    Vertex u, v;
    std::size_t at;  // slot of the cache
    bool stale;      // marked stale: no cost known, the next read re-evaluates it
    double cost;     // the cached cost (NaN when stale)
  };
  std::optional<CachedEdge> cachedEdge(const LatticeState& s, const LatticePrimitive& p) const;
  // Evaluates the edge afresh and caches the result.
  double reprice(std::size_t at);
  // Forgets the cost; the next read of the edge re-evaluates it (lazy re-pricing).
  void markStale(std::size_t at);

  // The cheapest cached primitive from u to v (the path read-off), null if none.
  const LatticePrimitive* primitiveBetween(Vertex u, Vertex v) const;
  double cachedCost(Vertex u, const LatticePrimitive& p) const;
  std::uint64_t evaluations() const { return evaluations_; }

 private:
  static constexpr Vertex kUnknown = std::numeric_limits<Vertex>::max();
  static constexpr Vertex kOutside = kUnknown - 1;

  std::size_t index(const LatticePrimitive& p) const { return std::size_t(&p - prims_); }
  double edgeCost(std::size_t at);
  Vertex successorId(Vertex u, int slot);
  Vertex predecessorId(Vertex v, int slot);

  const StateLattice* lattice_;
  const LatticePrimitive* prims_;
  search::LatticeEdgeCost cost_fn_;
  SearchWindow window_;
  double heuristic_per_cell_;
  int max_out_ = 0, max_in_ = 0;
  std::vector<int> out_slot_;  // per primitive: its index among those departing its heading
  std::vector<double> lower_;  // per primitive: a lower bound of its J on any map
  LatticeStateIndex ids_;
  std::vector<LatticeState> states_;
  std::vector<double> cost_;  // vertex * max_out_ + slot; NaN = not evaluated yet, or stale
  std::vector<char> stale_;   // vertex * max_out_ + slot: read once, marked stale since
  std::vector<Vertex> succ_;  // vertex * max_out_ + slot
  std::vector<Vertex> pred_;  // vertex * max_in_ + slot
  std::uint64_t evaluations_ = 0;
};

template <class F>
void LatticeSearchGraph::forEachSuccessor(Vertex u, F&& f) {
  const auto& departing = lattice_->departing(states_[u].heading);
  for (int k = 0; k < int(departing.size()); ++k) {
    const Vertex v = successorId(u, k);
    if (v == kOutside) continue;
    f(v, Edge(*this, std::size_t(u) * max_out_ + k, lower_[index(*departing[k])]));
  }
}

template <class F>
void LatticeSearchGraph::forEachPredecessor(Vertex v, F&& f) {
  const auto& arriving = lattice_->arriving(states_[v].heading);
  for (int k = 0; k < int(arriving.size()); ++k) {
    const Vertex u = predecessorId(v, k);
    if (u == kOutside) continue;
    const std::size_t p = index(*arriving[k]);
    const std::size_t at = std::size_t(u) * max_out_ + out_slot_[p];
    succ_[at] = v;
    f(u, Edge(*this, at, lower_[p]));
  }
}

}  // namespace tp::dstar

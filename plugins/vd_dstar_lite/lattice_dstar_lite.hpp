#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "lattice_search_graph.hpp"
#include "lattice_sweep_index.hpp"
#include "tp/search/dstar_lite.hpp"

namespace tp::dstar {

// A path read off the search: states[0] = the start, states.back() = the goal it reaches.
struct LatticeRoute {
  std::vector<LatticeState> states;
  std::vector<const LatticePrimitive*> primitives;  // edge i: states[i] -> states[i + 1]
  double cost = LatticeSearchGraph::kInf;           // rhs(start): edges + the goal's terminal
};

// VD-D* Lite's engine (paper Algorithm 2): the optimised D* Lite of tp/search/dstar_lite.hpp on
// the state lattice inside a window, with edge costs from a cost function (J(e) of the edge
// evaluator in the plugin, anything in the tests), several goals with terminal costs, a start
// that moves (k_m), and OnMapUpdate through the sweep index.
class LatticeDStarLite {
 public:
  using Engine = search::DStarLite<LatticeSearchGraph>;
  using Vertex = LatticeSearchGraph::Vertex;

  // Throws std::invalid_argument when the start is outside the window.
  LatticeDStarLite(const StateLattice& lattice, search::LatticeEdgeCost cost, SearchWindow window,
                   const LatticeState& start, double heuristic_scale = 1.0);
  LatticeDStarLite(const LatticeDStarLite&) = delete;
  LatticeDStarLite& operator=(const LatticeDStarLite&) = delete;

  bool contains(const LatticeState& s) const { return graph_.contains(s); }
  // The vehicle moved (k_m grows by the heuristic of the move). False outside the window.
  bool moveStart(const LatticeState& s);
  // Makes s a goal with this terminal cost (+inf: no longer a goal). False outside the window.
  bool setGoal(const LatticeState& s, double terminal);

  // OnMapUpdate: the cached edges whose sweep meets a changed region are re-priced (and their
  // start vertices updated) or, where their cost cannot matter to the search now, marked stale
  // (re-priced when next read). Returns how many cached edges were affected.
  std::size_t onCellsChanged(const std::vector<CellRegion>& changed,
                             const LatticeSweepIndex& index);
  // The same for edges listed explicitly (a cost function that is not a map).
  std::size_t onEdgesChanged(
      const std::vector<std::pair<LatticeState, const LatticePrimitive*>>& edges);
  // Cumulative: edges whose cost changed, re-priced by OnMapUpdate, marked stale by it.
  std::size_t changedEdges() const { return changed_edges_; }
  std::size_t repricedEdges() const { return repriced_edges_; }
  std::size_t staleEdges() const { return stale_edges_; }

  // ComputeShortestPath; stop() is a budget polled during the search.
  template <class Stop>
  bool compute(Stop&& stop) {
    return engine_.computeShortestPath(std::forward<Stop>(stop));
  }
  bool compute() { return engine_.computeShortestPath(); }
  double cost() const { return engine_.startCost(); }
  // The path by cheapest successors; empty states when there is none.
  LatticeRoute route();

  Engine& engine() { return engine_; }
  const Engine& engine() const { return engine_; }
  LatticeSearchGraph& graph() { return graph_; }
  const LatticeSearchGraph& graph() const { return graph_; }

 private:
  void notify(Vertex u, Vertex v, double c_old, double c_new);
  bool canDefer(Vertex u, Vertex v, double c_old) const;

  LatticeSearchGraph graph_;
  Engine engine_;
  std::size_t changed_edges_ = 0, repriced_edges_ = 0, stale_edges_ = 0;
};

}  // namespace tp::dstar

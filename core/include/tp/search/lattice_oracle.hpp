#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "tp/cost/edge_evaluator.hpp"
#include "tp/motion/state_lattice.hpp"

namespace tp::search {

// A goal of a lattice search: reaching `state` ends the path and adds `terminal` to its cost
// (the backbone's cost-to-go from there, for a repair).
struct LatticeGoal {
  LatticeState state;
  double terminal = 0.0;
};

struct LatticeOracleResult {
  double cost = std::numeric_limits<double>::infinity();       // sum of J(e) + the goal's terminal
  std::vector<LatticeState> states;                            // start ... goal
  std::vector<const LatticePrimitive*> primitives;             // edge i: states[i] -> states[i + 1]
  std::size_t goal = std::numeric_limits<std::size_t>::max();  // index into the goals
  std::size_t vertices = 0;                                    // size of the graph built
  std::size_t edges = 0;

  bool found() const { return cost < std::numeric_limits<double>::infinity(); }
};

// The lattice states a search may visit (a repair window).
using LatticeRegion = std::function<bool(const LatticeState&)>;
// The weight of an edge: +inf (or NaN) leaves it out.
using LatticeEdgeCost = std::function<double(const LatticeState& from, const LatticePrimitive&)>;

// The reference for D* Lite (SPEC §5): builds the explicit graph of every lattice state reachable
// from `start` inside `region`, with the successors of the state lattice and the given weights,
// and runs Boost.Graph's dijkstra_shortest_paths on it from scratch. Goals absorb (a path ends
// at the first goal it reaches; its successors are not expanded), as in the repairer's search.
// A state listed twice as a goal keeps its smallest terminal cost. Independent of the D* Lite
// code: it shares only the lattice and the cost function.
LatticeOracleResult latticeDijkstra(const StateLattice& lattice, const LatticeEdgeCost& cost,
                                    const LatticeState& start,
                                    const std::vector<LatticeGoal>& goals,
                                    const LatticeRegion& region);

// The same with J(e) from the edge evaluator (inadmissible edges left out).
LatticeOracleResult latticeDijkstra(const StateLattice& lattice, const EdgeEvaluator& evaluator,
                                    const LatticeState& start,
                                    const std::vector<LatticeGoal>& goals,
                                    const LatticeRegion& region);

}  // namespace tp::search

#pragma once

#include "tp/search/lattice_oracle.hpp"

namespace tp::search {

// The simulator's oracle (the best lattice path on the true map): A* over the same lattice,
// region, goals and weights as latticeDijkstra, but lazy: an edge is priced only when its source
// is expanded, and the search stops when the cheapest way to a goal is settled. With the
// Euclidean heuristic (admissible and consistent because J(e) >= length(e) >= the chord, SPEC §3)
// it returns the same optimal cost as latticeDijkstra while pricing the edges of the states with
// g + h <= the optimum only, instead of every edge in the region. Edges into closed states are
// not priced at all, and the evaluator overload prices an edge into an open state with the gap
// to that state's g as its cost limit (EdgeEvaluator::evaluate(p, limit)).
//
// `metres_per_unit_cost` scales the heuristic: h(s) = min over goals of
// (|s goal| * scale + terminal). 1 is right for J(e); 0 makes it Dijkstra. Ties pop in the order
// the states were reached, so the result is deterministic. `vertices` counts the states reached,
// `edges` the edges priced.
LatticeOracleResult latticeAStar(const StateLattice& lattice, const LatticeEdgeCost& cost,
                                 const LatticeState& start, const std::vector<LatticeGoal>& goals,
                                 const LatticeRegion& region, double metres_per_unit_cost = 1.0);

// The same with J(e) from the edge evaluator (inadmissible edges left out).
LatticeOracleResult latticeAStar(const StateLattice& lattice, const EdgeEvaluator& evaluator,
                                 const LatticeState& start, const std::vector<LatticeGoal>& goals,
                                 const LatticeRegion& region);

}  // namespace tp::search

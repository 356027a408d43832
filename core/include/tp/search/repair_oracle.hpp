#pragma once

#include <cstddef>
#include <limits>

#include "tp/search/lattice_oracle.hpp"

namespace tp::search {

// What the optimal repair from backbone sample `from` costs, found from scratch: a lattice
// Dijkstra from that state to every later backbone sample on a lattice state, each with the
// backbone's J from there to its end as terminal cost (SPEC §5: "goal cost = backbone
// cost-to-go"), inside the disc of `horizon_m` around the start. States that cannot lie on a
// path cheaper than `bound` (|start s| + min over goals of |s g| + terminal, since J >= length)
// are left out, so a bound from a known repair keeps the graph small without changing the
// optimum below it.
LatticeOracleResult repairOracle(const StateLattice& lattice, const EdgeEvaluator& evaluator,
                                 const Path& backbone, std::size_t from, double horizon_m,
                                 double bound = std::numeric_limits<double>::infinity());

}  // namespace tp::search

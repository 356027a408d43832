#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "tp/map/cell_region.hpp"

namespace tp::search {

struct GridGoal {
  CellIndex cell;
  double terminal = 0.0;
};

struct GridOracleResult {
  double cost = std::numeric_limits<double>::infinity();  // path length + the goal's terminal
  std::vector<CellIndex> cells;                           // start ... goal
  std::size_t goal = std::numeric_limits<std::size_t>::max();

  bool found() const { return cost < std::numeric_limits<double>::infinity(); }
};

// The rules of the 8-connected grid baseline (paper §IV): a move to one of the 8 neighbours
// costs 1 or sqrt(2) cell sizes; it is forbidden into or out of a blocked cell, and a diagonal
// move is forbidden when either of the two orthogonal cells beside it is blocked (no corner
// cutting).
using CellPredicate = std::function<bool(CellIndex)>;

// Plain Dijkstra from scratch (Boost.Graph's dijkstra_shortest_paths on the explicit graph of
// the cells of `region` clipped to [0, nx) x [0, ny)) from `start` to the goals; goals absorb.
// The reference the grid D* Lite is tested against, independent of it.
GridOracleResult grid8Dijkstra(int nx, int ny, double cell_size, const CellPredicate& blocked,
                               CellIndex start, const std::vector<GridGoal>& goals,
                               const CellPredicate& region = {});

}  // namespace tp::search

#include "tp/search/grid8_oracle.hpp"

#include <cmath>
#include <map>

#include "explicit_dijkstra.hpp"

namespace tp::search {

GridOracleResult grid8Dijkstra(int nx, int ny, double cell_size, const CellPredicate& blocked,
                               CellIndex start, const std::vector<GridGoal>& goals,
                               const CellPredicate& region) {
  auto inside = [&](CellIndex c) {
    return c.ix >= 0 && c.iy >= 0 && c.ix < nx && c.iy < ny && (!region || region(c));
  };
  auto free = [&](CellIndex c) { return inside(c) && !blocked(c); };
  auto id = [&](CellIndex c) { return std::size_t(c.iy) * std::size_t(nx) + std::size_t(c.ix); };
  std::map<std::size_t, std::size_t> goal_of;  // cell id -> goal index with the least terminal
  for (std::size_t i = 0; i < goals.size(); ++i) {
    auto [it, added] = goal_of.emplace(id(goals[i].cell), i);
    if (!added && goals[i].terminal < goals[it->second].terminal) it->second = i;
  }
  GridOracleResult result;
  if (!free(start)) return result;
  const std::size_t sink = std::size_t(nx) * std::size_t(ny);
  std::vector<detail::WeightedEdge> edges;
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const CellIndex c{ix, iy};
      if (!free(c)) continue;
      if (auto g = goal_of.find(id(c)); g != goal_of.end()) {
        if (free(goals[g->second].cell)) edges.push_back({id(c), sink, goals[g->second].terminal});
        continue;  // a goal absorbs
      }
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const CellIndex n{ix + dx, iy + dy};
          if ((dx == 0 && dy == 0) || !free(n)) continue;
          const bool diagonal = dx != 0 && dy != 0;
          if (diagonal && (!free({ix + dx, iy}) || !free({ix, iy + dy}))) continue;
          edges.push_back({id(c), id(n), (diagonal ? std::sqrt(2.0) : 1.0) * cell_size});
        }
    }
  const detail::ShortestPaths sp = detail::explicitDijkstra(sink + 1, edges, id(start));
  if (!(sp.distance[sink] < INFINITY)) return result;
  result.cost = sp.distance[sink];
  std::vector<CellIndex> back;
  for (std::size_t v = sp.predecessor[sink];; v = sp.predecessor[v]) {
    back.push_back({int(v % std::size_t(nx)), int(v / std::size_t(nx))});
    if (v == id(start)) break;
  }
  result.goal = goal_of.at(id(back.front()));
  result.cells.assign(back.rbegin(), back.rend());
  return result;
}

}  // namespace tp::search

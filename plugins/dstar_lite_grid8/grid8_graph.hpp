#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>
#include <vector>

#include "tp/map/cell_region.hpp"
#include "tp/search/grid8_oracle.hpp"

namespace tp::grid8 {

// The 8-connected grid of the paper's baseline as the graph D* Lite searches
// (tp/search/dstar_lite.hpp): cells inside a disc (the repair window) hashed into dense ids on
// first sight, moves of 1 or sqrt(2) cell sizes, none into or out of a blocked cell and no
// diagonal past a blocked corner (tp/search/grid8_oracle.hpp states the same rules). The graph
// keeps the blocked state of every cell it has read, so that when the map changes it knows each
// affected edge's old cost.
class Grid8Graph {
 public:
  using Vertex = std::uint32_t;
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  // The window: cells within radius_cells of centre, clipped to [0, nx) x [0, ny).
  Grid8Graph(int nx, int ny, double cell_size, search::CellPredicate blocked, CellIndex centre,
             double radius_cells);

  std::size_t vertexCount() const { return cells_.size(); }
  CellIndex cell(Vertex v) const { return cells_[v]; }
  bool contains(CellIndex c) const;
  std::optional<Vertex> vertex(CellIndex c);
  std::optional<Vertex> find(CellIndex c) const;
  CellIndex centre() const { return centre_; }
  double radiusCells() const { return radius_; }

  template <class F>
  void forEachSuccessor(Vertex u, F&& f) {
    forEachNeighbour(u, f);  // the moves are symmetric: c(u, v) = c(v, u)
  }
  template <class F>
  void forEachPredecessor(Vertex v, F&& f) {
    forEachNeighbour(v, f);
  }
  double heuristic(Vertex a, Vertex b) const;  // octile distance: exact on a free grid

  // The map changed over `regions`: re-reads the blocked state of every known cell there and
  // calls notify(u, v, c_old, c_new) for each edge between known vertices whose cost changed.
  // Returns how many cells flipped.
  template <class Notify>
  std::size_t refresh(const std::vector<CellRegion>& regions, Notify&& notify);

 private:
  static constexpr std::uint8_t kUnread = 2;
  static std::uint64_t pack(CellIndex c) {
    return (std::uint64_t(std::uint32_t(c.iy)) << 32) | std::uint32_t(c.ix);
  }
  bool blocked(CellIndex c);  // from the snapshot, read on first use; outside = blocked
  double cost(CellIndex a, CellIndex b);
  template <class F>
  void forEachNeighbour(Vertex u, F& f);
  // Edges whose cost depends on cell c (into, out of, or diagonally past it).
  void edgesAround(CellIndex c, std::vector<std::pair<CellIndex, CellIndex>>& out) const;

  int nx_, ny_;
  double cell_size_;
  search::CellPredicate blocked_fn_;
  CellIndex centre_;
  double radius_;
  std::unordered_map<std::uint64_t, Vertex> ids_;
  std::vector<CellIndex> cells_;
  std::unordered_map<std::uint64_t, std::uint8_t> snapshot_;  // blocked state as last read
};

template <class F>
void Grid8Graph::forEachNeighbour(Vertex u, F& f) {
  const CellIndex c = cells_[u];
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      const CellIndex n{c.ix + dx, c.iy + dy};
      const auto v = vertex(n);
      if (!v) continue;
      f(*v, cost(c, n));
    }
}

template <class Notify>
std::size_t Grid8Graph::refresh(const std::vector<CellRegion>& regions, Notify&& notify) {
  std::vector<CellIndex> flipped;
  for (const CellRegion& r : regions)
    for (int iy = r.iy0; iy < r.iy1; ++iy)
      for (int ix = r.ix0; ix < r.ix1; ++ix) {
        auto it = snapshot_.find(pack({ix, iy}));
        if (it != snapshot_.end() && it->second != std::uint8_t(blocked_fn_({ix, iy})))
          flipped.push_back({ix, iy});
      }
  // Regions overlap (the cost model reports one per layer): each cell once.
  std::sort(flipped.begin(), flipped.end(),
            [](const CellIndex& a, const CellIndex& b) { return pack(a) < pack(b); });
  flipped.erase(std::unique(flipped.begin(), flipped.end()), flipped.end());
  std::vector<std::pair<CellIndex, CellIndex>> edges;
  for (const CellIndex& c : flipped) edgesAround(c, edges);
  auto key = [&](const std::pair<CellIndex, CellIndex>& e) {
    return std::pair{pack(e.first), pack(e.second)};
  };
  std::sort(edges.begin(), edges.end(), [&](auto& a, auto& b) { return key(a) < key(b); });
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<double> old_cost;
  for (const auto& [a, b] : edges) old_cost.push_back(cost(a, b));
  for (const CellIndex& c : flipped) snapshot_[pack(c)] = std::uint8_t(blocked_fn_(c));
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const double now = cost(edges[i].first, edges[i].second);
    const auto u = find(edges[i].first), v = find(edges[i].second);
    if (now != old_cost[i] && u && v) notify(*u, *v, old_cost[i], now);
  }
  return flipped.size();
}

}  // namespace tp::grid8

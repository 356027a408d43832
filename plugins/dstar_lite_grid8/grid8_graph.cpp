#include "grid8_graph.hpp"

#include <algorithm>

namespace tp::grid8 {

Grid8Graph::Grid8Graph(int nx, int ny, double cell_size, search::CellPredicate blocked,
                       CellIndex centre, double radius_cells)
    : nx_(nx),
      ny_(ny),
      cell_size_(cell_size),
      blocked_fn_(std::move(blocked)),
      centre_(centre),
      radius_(radius_cells) {}

bool Grid8Graph::contains(CellIndex c) const {
  if (c.ix < 0 || c.iy < 0 || c.ix >= nx_ || c.iy >= ny_) return false;
  const double dx = c.ix - centre_.ix, dy = c.iy - centre_.iy;
  return dx * dx + dy * dy <= radius_ * radius_;
}

std::optional<Grid8Graph::Vertex> Grid8Graph::find(CellIndex c) const {
  if (!contains(c)) return std::nullopt;
  auto it = ids_.find(pack(c));
  if (it == ids_.end()) return std::nullopt;
  return it->second;
}

std::optional<Grid8Graph::Vertex> Grid8Graph::vertex(CellIndex c) {
  if (!contains(c)) return std::nullopt;
  auto [it, added] = ids_.emplace(pack(c), Vertex(cells_.size()));
  if (added) cells_.push_back(c);
  return it->second;
}

bool Grid8Graph::blocked(CellIndex c) {
  if (!contains(c)) return true;
  auto [it, added] = snapshot_.emplace(pack(c), kUnread);
  if (added) it->second = std::uint8_t(blocked_fn_(c));
  return it->second != 0;
}

double Grid8Graph::cost(CellIndex a, CellIndex b) {
  const int dx = b.ix - a.ix, dy = b.iy - a.iy;
  if (blocked(a) || blocked(b)) return kInf;
  if (dx != 0 && dy != 0) {
    if (blocked({a.ix + dx, a.iy}) || blocked({a.ix, a.iy + dy})) return kInf;
    return std::sqrt(2.0) * cell_size_;
  }
  return cell_size_;
}

void Grid8Graph::edgesAround(CellIndex c, std::vector<std::pair<CellIndex, CellIndex>>& out) const {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      const CellIndex n{c.ix + dx, c.iy + dy};
      out.push_back({c, n});
      out.push_back({n, c});
    }
  // Diagonals that pass c's corner: between two of its orthogonal neighbours.
  const CellIndex e{c.ix + 1, c.iy}, w{c.ix - 1, c.iy}, nn{c.ix, c.iy + 1}, s{c.ix, c.iy - 1};
  for (const auto& [a, b] :
       {std::pair{e, nn}, std::pair{nn, w}, std::pair{w, s}, std::pair{s, e}}) {
    out.push_back({a, b});
    out.push_back({b, a});
  }
}

double Grid8Graph::heuristic(Vertex a, Vertex b) const {
  const double dx = std::abs(cells_[a].ix - cells_[b].ix),
               dy = std::abs(cells_[a].iy - cells_[b].iy);
  return cell_size_ * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
}

}  // namespace tp::grid8

#include "residual_grid.hpp"

#include <algorithm>
#include <cmath>

namespace tp::perception {

ResidualGrid::ResidualGrid(int nx, int ny, int spacing_cells, double prior_cells)
    : nx_(nx),
      ny_(ny),
      spacing_(spacing_cells),
      prior_cells_(prior_cells),
      nodes_x_(nx / spacing_cells + 2),
      nodes_y_(ny / spacing_cells + 2),
      nodes_(std::size_t(nodes_x_) * std::size_t(nodes_y_)),
      contributed_(nx, ny, kUnknown) {}

void ResidualGrid::add(CellIndex c, double r, double sign) {
  const int i = c.ix / spacing_, j = c.iy / spacing_;
  const double fx = double(c.ix % spacing_) / spacing_, fy = double(c.iy % spacing_) / spacing_;
  const double w[2][2] = {{(1 - fx) * (1 - fy), fx * (1 - fy)}, {(1 - fx) * fy, fx * fy}};
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 2; ++a) {
      if (w[b][a] == 0.0) continue;
      Node& n = node(i + a, j + b);
      n.weighted += sign * w[b][a] * r;
      n.weight += sign * w[b][a];
      if (!n.dirty) {
        n.dirty = true;
        dirty_.push_back(std::int32_t(std::size_t(j + b) * std::size_t(nodes_x_) + (i + a)));
      }
    }
}

void ResidualGrid::set(CellIndex c, float r) {
  float& old = contributed_[c];
  if (std::isnan(old) && std::isnan(r)) return;
  if (old == r) return;
  if (!std::isnan(old)) add(c, old, -1.0);
  if (!std::isnan(r)) add(c, r, +1.0);
  old = r;
}

float ResidualGrid::at(CellIndex c) const {
  const int i = c.ix / spacing_, j = c.iy / spacing_;
  const double fx = double(c.ix % spacing_) / spacing_, fy = double(c.iy % spacing_) / spacing_;
  const Node &n00 = node(i, j), &n10 = node(i + 1, j), &n01 = node(i, j + 1),
             &n11 = node(i + 1, j + 1);
  const double v = (1 - fx) * (1 - fy) * n00.taken + fx * (1 - fy) * n10.taken +
                   (1 - fx) * fy * n01.taken + fx * fy * n11.taken;
  return float(v);
}

void ResidualGrid::takeMoved(double epsilon, CellSet& cells) {
  for (const std::int32_t k : dirty_) {
    Node& n = nodes_[std::size_t(k)];
    n.dirty = false;
    // Removing every contribution leaves round-off: a node with no weight left is exactly 0.
    const float v = n.weight > 1e-9 ? value(n) : 0.0f;
    if (!(std::abs(double(v) - n.taken) > epsilon) && !(v == 0.0f && n.taken != 0.0f)) continue;
    n.taken = v;
    const int i = k % nodes_x_, j = k / nodes_x_;
    const int x0 = std::max(0, (i - 1) * spacing_ + 1), x1 = std::min(nx_, (i + 1) * spacing_);
    const int y0 = std::max(0, (j - 1) * spacing_ + 1), y1 = std::min(ny_, (j + 1) * spacing_);
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) cells.insert({x, y});
  }
  dirty_.clear();
}

}  // namespace tp::perception

#include "grid_components.hpp"

namespace tp::sim {

namespace {

// Flood fill with an explicit stack (a 1024 x 1024 patch would overflow recursion).
template <class InSet, class Joins>
GridComponents label(int nx, int ny, bool diagonal, InSet in_set, Joins joins) {
  GridComponents out;
  out.id.assign(std::size_t(nx) * std::size_t(ny), -1);
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < out.id.size(); ++seed) {
    if (out.id[seed] != -1 || !in_set(seed)) continue;
    const std::int32_t id = out.count++;
    out.id[seed] = id;
    stack.push_back(seed);
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      const int ix = int(c % std::size_t(nx)), iy = int(c / std::size_t(nx));
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || (!diagonal && dx != 0 && dy != 0)) continue;
          const int jx = ix + dx, jy = iy + dy;
          if (jx < 0 || jy < 0 || jx >= nx || jy >= ny) continue;
          const std::size_t n = std::size_t(jy) * std::size_t(nx) + std::size_t(jx);
          if (out.id[n] != -1 || !joins(c, n)) continue;
          out.id[n] = id;
          stack.push_back(n);
        }
    }
  }
  return out;
}

}  // namespace

GridComponents soilPatches(const LabelLayer& soil) {
  const std::vector<std::int32_t>& v = soil.data();
  return label(
      soil.nx(), soil.ny(), false, [](std::size_t) { return true; },
      [&](std::size_t a, std::size_t b) { return v[a] == v[b]; });
}

GridComponents obstacleComponents(const FloatLayer& occupancy) {
  const std::vector<float>& v = occupancy.data();
  auto occupied = [&](std::size_t c) { return v[c] >= 0.5f; };
  return label(occupancy.nx(), occupancy.ny(), true, occupied,
               [&](std::size_t, std::size_t b) { return occupied(b); });
}

}  // namespace tp::sim

#include "terrain_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tp::rrt {

TerrainSampler::TerrainSampler(const FloatLayer& c, const FloatLayer& lethal)
    : nx_(c.nx()),
      ny_(c.ny()),
      bnx_((c.nx() + kBlock - 1) / kBlock),
      bny_((c.ny() + kBlock - 1) / kBlock),
      blocks_(std::size_t(bnx_) * bny_),
      stale_(blocks_.size(), 0) {
  for (int by = 0; by < bny_; ++by)
    for (int bx = 0; bx < bnx_; ++bx) buildBlock(c, lethal, bx, by);
  buildTop();
}

void TerrainSampler::update(const FloatLayer& c, const FloatLayer& lethal,
                            const CellRegion& changed) {
  markChanged(changed);
  refresh(c, lethal);
}

void TerrainSampler::markChanged(const CellRegion& changed) {
  const CellRegion r = changed.intersected({0, 0, nx_, ny_});
  if (r.empty()) return;
  for (int by = r.iy0 / kBlock; by <= (r.iy1 - 1) / kBlock && by < bny_; ++by)
    for (int bx = r.ix0 / kBlock; bx <= (r.ix1 - 1) / kBlock && bx < bnx_; ++bx)
      stale_[std::size_t(by) * bnx_ + bx] = 1;
  any_stale_ = true;
}

void TerrainSampler::refresh(const FloatLayer& c, const FloatLayer& lethal) {
  if (!any_stale_) return;
  for (int by = 0; by < bny_; ++by)
    for (int bx = 0; bx < bnx_; ++bx)
      if (std::exchange(stale_[std::size_t(by) * bnx_ + bx], 0)) buildBlock(c, lethal, bx, by);
  buildTop();
  any_stale_ = false;
}

void TerrainSampler::buildBlock(const FloatLayer& c, const FloatLayer& lethal, int bx, int by) {
  std::vector<double> w;
  w.reserve(kBlock * kBlock);
  for (int j = 0; j < kBlock; ++j)
    for (int i = 0; i < kBlock; ++i) {
      const int ix = bx * kBlock + i, iy = by * kBlock + j;
      if (ix >= nx_ || iy >= ny_ || lethal(ix, iy) > 0.5f) {
        w.push_back(0.0);
        continue;
      }
      const float v = c(ix, iy);
      w.push_back(std::isfinite(v) ? 1.0 / (1.0 + std::max(0.0f, v)) : 0.0);
    }
  blocks_[std::size_t(by) * bnx_ + bx] = AliasTable(w);
}

void TerrainSampler::buildTop() {
  std::vector<double> w;
  for (const auto& b : blocks_) w.push_back(b.total());
  top_ = AliasTable(w);
}

CellIndex TerrainSampler::draw(double u1, double u2, double u3, double u4) const {
  const std::size_t b = top_.draw(u1, u2);
  const std::size_t k = blocks_[b].draw(u3, u4);
  const int bx = int(b % bnx_), by = int(b / bnx_);
  return {bx * kBlock + int(k % kBlock), by * kBlock + int(k / kBlock)};
}

}  // namespace tp::rrt

#include "cell_hits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace tp::perception {

CellHits::CellHits(double cell_size, int nx, int ny)
    : tree_(cell_size), nx_(nx), ny_(ny), spans_(std::size_t(nx) * std::size_t(ny)) {}

bool CellHits::insert(const octomap::point3d& p) {
  octomap::OcTreeKey key;
  if (!tree_.coordToKeyChecked(p, key) || tree_.search(key)) return false;
  tree_.updateNode(key, true, true);  // lazy: inner nodes are never read
  const int ix = int(key[0]) - 32768, iy = int(key[1]) - 32768, iz = int(key[2]) - 32768;
  if (ix >= 0 && iy >= 0 && ix < nx_ && iy < ny_) {
    Span& s = spans_[std::size_t(iy) * std::size_t(nx_) + ix];
    if (s.lowest > s.highest) {
      s.lowest = s.highest = std::int16_t(iz);
    } else {
      s.lowest = std::min(s.lowest, std::int16_t(iz));
      s.highest = std::max(s.highest, std::int16_t(iz));
    }
  }
  return true;
}

bool CellHits::any(CellIndex cell, double z_lo, double z_hi) const {
  if (cell.ix < 0 || cell.iy < 0 || cell.ix >= nx_ || cell.iy >= ny_) return false;
  const Span& s = spans_[std::size_t(cell.iy) * std::size_t(nx_) + cell.ix];
  const int lo = std::max(bandLow(z_lo), int(s.lowest)),
            hi = std::min(bandHigh(z_hi), int(s.highest));
  for (int iz = lo; iz <= hi; ++iz) {
    if (std::abs(iz) >= 32767) continue;  // outside the key space: never hit
    const octomap::OcTreeKey key(octomap::key_type(cell.ix + 32768),
                                 octomap::key_type(cell.iy + 32768), octomap::key_type(iz + 32768));
    if (tree_.search(key)) return true;
  }
  return false;
}

int CellHits::bandLow(double z_lo) const {
  return int(std::ceil(z_lo / tree_.getResolution() - 0.5));
}

int CellHits::bandHigh(double z_hi) const {
  return int(std::floor(z_hi / tree_.getResolution() - 0.5));
}

}  // namespace tp::perception

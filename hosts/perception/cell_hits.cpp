#include "cell_hits.hpp"

#include <cmath>
#include <cstdlib>

namespace tp::perception {

CellHits::CellHits(double cell_size) : tree_(cell_size) {}

bool CellHits::insert(const octomap::point3d& p) {
  octomap::OcTreeKey key;
  if (!tree_.coordToKeyChecked(p, key) || tree_.search(key)) return false;
  tree_.updateNode(key, true, true);  // lazy: inner nodes are never read
  return true;
}

bool CellHits::any(CellIndex cell, double z_lo, double z_hi) const {
  for (int iz = bandLow(z_lo), top = bandHigh(z_hi); iz <= top; ++iz) {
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

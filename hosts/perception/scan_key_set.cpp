#include "scan_key_set.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>

namespace tp::perception {

void ScanKeySet::reset(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi) {
  keys_.clear();
  outside_.clear();
  for (int a = 0; a < 3; ++a) {
    lo_[a] = std::min(lo[a], hi[a]);
    size_[a] = std::abs(int(hi[a]) - int(lo[a])) + 1;
  }
  // Halve the longest side around its middle until the window fits.
  while (windowVoxels() > kMaxWindowVoxels) {
    const int a = int(std::max_element(size_, size_ + 3) - size_);
    lo_[a] += size_[a] / 4;
    size_[a] -= size_[a] / 2;
  }
  if (stamps_.size() < windowVoxels()) {
    stamps_.assign(windowVoxels(), 0);
    generation_ = 0;
  }
  if (generation_ == std::numeric_limits<std::uint32_t>::max()) {
    std::fill(stamps_.begin(), stamps_.end(), 0);
    generation_ = 0;
  }
  ++generation_;
}

bool ScanKeySet::insertOutside(const octomap::OcTreeKey& key) {
  if (!outside_.insert(key).second) return false;
  keys_.push_back(key);
  return true;
}

}  // namespace tp::perception

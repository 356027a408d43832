#include "scan_key_set.hpp"

#include <algorithm>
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

std::size_t ScanKeySet::slot(const octomap::OcTreeKey& key) const {
  const unsigned x = unsigned(int(key[0]) - lo_[0]), y = unsigned(int(key[1]) - lo_[1]),
                 z = unsigned(int(key[2]) - lo_[2]);
  // One unsigned comparison per axis: a key below the window wraps to a large value.
  if (x >= unsigned(size_[0]) || y >= unsigned(size_[1]) || z >= unsigned(size_[2])) return npos;
  return (std::size_t(z) * std::size_t(size_[1]) + y) * std::size_t(size_[0]) + x;
}

bool ScanKeySet::insert(const octomap::OcTreeKey& key) {
  const std::size_t s = slot(key);
  if (s == npos) {
    if (!outside_.insert(key).second) return false;
  } else {
    if (stamps_[s] == generation_) return false;
    stamps_[s] = generation_;
  }
  keys_.push_back(key);
  return true;
}

bool ScanKeySet::contains(const octomap::OcTreeKey& key) const {
  const std::size_t s = slot(key);
  return s == npos ? outside_.count(key) != 0 : stamps_[s] == generation_;
}

}  // namespace tp::perception

#pragma once

#include <octomap/OcTreeKey.h>

#include <cstdint>
#include <vector>

namespace tp::perception {

// The distinct octree keys of one scan, in first-insertion order (so that what is done with
// them is deterministic). A scan's rays cross ~200 000 keys of which ~20 000 are distinct
// (docs/performance.md, session 14); a hash set paid a hash and a bucket walk for each. Here a
// dense window of generation stamps over the box the caller says the keys lie in answers in
// one load, and reset() costs nothing: it moves to the next generation. A box larger than
// kMaxWindowVoxels is cut down around its centre, and keys outside the window (or outside the
// box) go to a hash set, so the memory stays bounded whatever the scan.
class ScanKeySet {
 public:
  static constexpr std::size_t kMaxWindowVoxels = std::size_t(1) << 22;  // 16 MiB of stamps

  // Empties the set for keys expected in lo..hi (inclusive on each axis).
  void reset(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi);
  // False if the key was in already. Inline: a scan calls these ~400 000 times.
  bool insert(const octomap::OcTreeKey& key) {
    const std::size_t s = slot(key);
    if (s == npos) return insertOutside(key);
    if (stamps_[s] == generation_) return false;
    stamps_[s] = generation_;
    keys_.push_back(key);
    return true;
  }
  bool contains(const octomap::OcTreeKey& key) const {
    const std::size_t s = slot(key);
    return s == npos ? outside_.count(key) != 0 : stamps_[s] == generation_;
  }

  const std::vector<octomap::OcTreeKey>& keys() const { return keys_; }
  std::size_t size() const { return keys_.size(); }
  bool empty() const { return keys_.empty(); }

  // The window's voxel count (for the tests: how much is answered densely).
  std::size_t windowVoxels() const { return std::size_t(size_[0]) * size_[1] * size_[2]; }

 private:
  static constexpr std::size_t npos = ~std::size_t(0);
  // The stamp's index, or npos when the key lies outside the window.
  std::size_t slot(const octomap::OcTreeKey& key) const {
    // One unsigned comparison per axis: a key below the window wraps to a large value.
    const unsigned x = unsigned(int(key[0]) - lo_[0]), y = unsigned(int(key[1]) - lo_[1]),
                   z = unsigned(int(key[2]) - lo_[2]);
    if (x >= unsigned(size_[0]) || y >= unsigned(size_[1]) || z >= unsigned(size_[2])) return npos;
    return (std::size_t(z) * std::size_t(size_[1]) + y) * std::size_t(size_[0]) + x;
  }
  bool insertOutside(const octomap::OcTreeKey& key);

  int lo_[3] = {0, 0, 0};
  int size_[3] = {0, 0, 0};
  std::vector<std::uint32_t> stamps_;
  std::uint32_t generation_ = 0;
  octomap::KeySet outside_;
  std::vector<octomap::OcTreeKey> keys_;
};

}  // namespace tp::perception

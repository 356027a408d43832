#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tp/map/cell_region.hpp"

namespace tp {

// The cells that changed, as a few rectangles. A moving LiDAR changes thin arcs up to 30 m away
// whose single bounding box holds ~30x more cells than the arcs; every consumer (cost terms, the
// fused raster, the planners' re-pricing) works per rectangle, so a handful of tight ones is
// that much cheaper. A rectangle that overlaps another is merged with it when their bounding box
// holds at most kMergeSlack times their cells; otherwise it adds only its uncovered part (up to
// four pieces per overlap). The rectangles are disjoint; past kMaxRegions the two whose union
// grows least are merged (with whatever that union overlaps).
class RegionSet {
 public:
  static constexpr std::size_t kMaxRegions = 32;
  static constexpr double kMergeSlack = 1.25;

  RegionSet() = default;
  RegionSet(const CellRegion& r) { add(r); }  // NOLINT(google-explicit-constructor): one rect

  void add(const CellRegion& r);
  void add(const RegionSet& o);
  bool empty() const { return rects_.empty(); }
  const std::vector<CellRegion>& regions() const { return rects_; }
  CellRegion bounds() const;
  std::int64_t cellCount() const;  // the rectangles are disjoint: no cell counted twice
  bool contains(CellIndex c) const;
  // Every rectangle grown by `cells` and clipped to `limit`, merged again.
  RegionSet grown(int cells, const CellRegion& limit) const;

  bool operator==(const RegionSet& o) const { return rects_ == o.rects_; }

 private:
  void mergeCheapestPair();

  std::vector<CellRegion> rects_;
};

// Per layer, what a map update changed.
using RegionChanges = std::map<std::string, RegionSet>;

}  // namespace tp

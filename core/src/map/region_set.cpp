#include "tp/map/region_set.hpp"

#include <algorithm>
#include <limits>

namespace tp {

namespace {

bool overlap(const CellRegion& a, const CellRegion& b) { return !a.intersected(b).empty(); }

}  // namespace

void RegionSet::add(const CellRegion& r) {
  if (r.empty()) return;
  CellRegion merged = r;
  // A merge can make the grown rectangle overlap others: repeat until none does.
  for (bool again = true; again;) {
    again = false;
    for (std::size_t i = 0; i < rects_.size(); ++i)
      if (overlap(rects_[i], merged)) {
        merged = merged.united(rects_[i]);
        rects_.erase(rects_.begin() + std::ptrdiff_t(i));
        again = true;
        break;
      }
  }
  rects_.push_back(merged);
  if (rects_.size() > kMaxRegions) mergeCheapestPair();
}

void RegionSet::add(const RegionSet& o) {
  for (const CellRegion& r : o.rects_) add(r);
}

void RegionSet::mergeCheapestPair() {
  std::size_t bi = 0, bj = 1;
  std::int64_t best = std::numeric_limits<std::int64_t>::max();
  for (std::size_t i = 0; i < rects_.size(); ++i)
    for (std::size_t j = i + 1; j < rects_.size(); ++j) {
      const std::int64_t growth =
          rects_[i].united(rects_[j]).cellCount() - rects_[i].cellCount() - rects_[j].cellCount();
      if (growth < best) best = growth, bi = i, bj = j;
    }
  const CellRegion u = rects_[bi].united(rects_[bj]);
  rects_.erase(rects_.begin() + std::ptrdiff_t(bj));
  rects_.erase(rects_.begin() + std::ptrdiff_t(bi));
  add(u);  // the union may now overlap others
}

CellRegion RegionSet::bounds() const {
  CellRegion b;
  for (const CellRegion& r : rects_) b = b.united(r);
  return b;
}

std::int64_t RegionSet::cellCount() const {
  std::int64_t n = 0;
  for (const CellRegion& r : rects_) n += r.cellCount();
  return n;
}

bool RegionSet::contains(CellIndex c) const {
  return std::any_of(rects_.begin(), rects_.end(),
                     [&](const CellRegion& r) { return r.contains(c); });
}

RegionSet RegionSet::grown(int cells, const CellRegion& limit) const {
  RegionSet out;
  for (const CellRegion& r : rects_) out.add(r.grown(cells).intersected(limit));
  return out;
}

}  // namespace tp

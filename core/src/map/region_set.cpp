#include "tp/map/region_set.hpp"

#include <algorithm>
#include <limits>

namespace tp {

namespace {

bool overlap(const CellRegion& a, const CellRegion& b) { return !a.intersected(b).empty(); }

// Appends p minus e as at most four disjoint rectangles: the strips below and above e, then
// those left and right of it within e's rows.
void subtract(const CellRegion& p, const CellRegion& e, std::vector<CellRegion>& out) {
  const CellRegion c = p.intersected(e);
  if (c.empty()) {
    out.push_back(p);
    return;
  }
  const CellRegion strips[] = {{p.ix0, p.iy0, p.ix1, c.iy0},
                               {p.ix0, c.iy1, p.ix1, p.iy1},
                               {p.ix0, c.iy0, c.ix0, c.iy1},
                               {c.ix1, c.iy0, p.ix1, c.iy1}};
  for (const CellRegion& s : strips)
    if (!s.empty()) out.push_back(s);
}

}  // namespace

void RegionSet::add(const CellRegion& r) {
  if (r.empty()) return;
  // An overlapping rectangle whose union with r covers few cells more than both is merged
  // (two views of one scan: one pass over their box is cheaper than the pieces); the others
  // keep r's uncovered part as pieces (neighbouring tiles, which a union would chain into one
  // box the size of the scan).
  CellRegion merged = r;
  for (bool again = true; again;) {
    again = false;
    for (std::size_t i = 0; i < rects_.size(); ++i) {
      const CellRegion& e = rects_[i];
      const std::int64_t common = merged.intersected(e).cellCount();
      if (common == 0) continue;
      const std::int64_t exact = merged.cellCount() + e.cellCount() - common;
      const CellRegion u = merged.united(e);
      if (double(u.cellCount()) > kMergeSlack * double(exact)) continue;
      merged = u;
      rects_.erase(rects_.begin() + std::ptrdiff_t(i));
      again = true;
      break;
    }
  }
  std::vector<CellRegion> pieces{merged}, rest;
  for (const CellRegion& e : rects_) {
    rest.clear();
    for (const CellRegion& p : pieces) subtract(p, e, rest);
    pieces.swap(rest);
    if (pieces.empty()) return;
  }
  rects_.insert(rects_.end(), pieces.begin(), pieces.end());
  while (rects_.size() > kMaxRegions) mergeCheapestPair();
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
  // The union swallows every rectangle it overlaps (and what the grown union then overlaps), so
  // the count drops by at least one and the rectangles stay disjoint.
  CellRegion u = rects_[bi].united(rects_[bj]);
  rects_.erase(rects_.begin() + std::ptrdiff_t(bj));
  rects_.erase(rects_.begin() + std::ptrdiff_t(bi));
  for (bool again = true; again;) {
    again = false;
    for (std::size_t i = 0; i < rects_.size(); ++i)
      if (overlap(rects_[i], u)) {
        u = u.united(rects_[i]);
        rects_.erase(rects_.begin() + std::ptrdiff_t(i));
        again = true;
        break;
      }
  }
  rects_.push_back(u);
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

#pragma once

#include <algorithm>
#include <cstdint>

namespace tp {

struct CellIndex {
  int ix = 0;
  int iy = 0;
  bool operator==(const CellIndex& o) const { return ix == o.ix && iy == o.iy; }
  bool operator!=(const CellIndex& o) const { return !(*this == o); }
};

// A half-open rectangle of cells [ix0, ix1) x [iy0, iy1). Empty when either extent is <= 0.
struct CellRegion {
  int ix0 = 0, iy0 = 0, ix1 = 0, iy1 = 0;

  static CellRegion cell(CellIndex c) { return {c.ix, c.iy, c.ix + 1, c.iy + 1}; }
  int width() const { return std::max(0, ix1 - ix0); }
  int height() const { return std::max(0, iy1 - iy0); }
  bool empty() const { return width() == 0 || height() == 0; }
  std::int64_t cellCount() const { return std::int64_t(width()) * height(); }
  bool contains(CellIndex c) const {
    return c.ix >= ix0 && c.ix < ix1 && c.iy >= iy0 && c.iy < iy1;
  }

  // Smallest region covering both; the empty region is the identity.
  CellRegion united(const CellRegion& o) const;
  CellRegion intersected(const CellRegion& o) const;
  // Grown by `cells` on every side (a stencil's reach), not clipped.
  CellRegion grown(int cells) const { return {ix0 - cells, iy0 - cells, ix1 + cells, iy1 + cells}; }
  bool operator==(const CellRegion& o) const;
};

}  // namespace tp

#include "tp/map/cell_region.hpp"

namespace tp {

CellRegion CellRegion::united(const CellRegion& o) const {
  if (empty()) return o;
  if (o.empty()) return *this;
  return {std::min(ix0, o.ix0), std::min(iy0, o.iy0), std::max(ix1, o.ix1), std::max(iy1, o.iy1)};
}

CellRegion CellRegion::intersected(const CellRegion& o) const {
  CellRegion r{std::max(ix0, o.ix0), std::max(iy0, o.iy0), std::min(ix1, o.ix1),
               std::min(iy1, o.iy1)};
  return r.empty() ? CellRegion{} : r;
}

bool CellRegion::operator==(const CellRegion& o) const {
  if (empty() && o.empty()) return true;
  return ix0 == o.ix0 && iy0 == o.iy0 && ix1 == o.ix1 && iy1 == o.iy1;
}

}  // namespace tp

#include "height_mipmap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "tp/diagnostics.hpp"

namespace tp::sim {

namespace {

constexpr float kNoSurface = -std::numeric_limits<float>::infinity();

HeightMipmap::Level baseLevel(const FloatLayer& surface) {
  HeightMipmap::Level base{surface.nx(), surface.ny(), 1.0, surface.data()};
  for (float& h : base.max)
    if (std::isnan(h)) h = kNoSurface;
  return base;
}

HeightMipmap::Level coarser(const HeightMipmap::Level& fine) {
  HeightMipmap::Level c{(fine.nx + 1) / 2, (fine.ny + 1) / 2, 2.0 * fine.cells, {}};
  c.max.assign(std::size_t(c.nx) * c.ny, kNoSurface);
  for (int iy = 0; iy < fine.ny; ++iy)
    for (int ix = 0; ix < fine.nx; ++ix) {
      float& m = c.max[std::size_t(iy / 2) * c.nx + ix / 2];
      m = std::max(m, fine.at(ix, iy));
    }
  return c;
}

}  // namespace

HeightMipmap::HeightMipmap(const GridGeometry& geometry, const FloatLayer& surface)
    : geometry_(geometry) {
  if (surface.nx() != geometry.nx() || surface.ny() != geometry.ny())
    throw InputError("height mipmap: surface layer is " + std::to_string(surface.nx()) + " x " +
                     std::to_string(surface.ny()) + " cells but the geometry is " +
                     std::to_string(geometry.nx()) + " x " + std::to_string(geometry.ny()));
  levels_.push_back(baseLevel(surface));
  while (levels_.back().nx > 1 || levels_.back().ny > 1) levels_.push_back(coarser(levels_.back()));
}

}  // namespace tp::sim

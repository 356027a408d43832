#include "tp/cost/lethal_neighbourhood.hpp"

#include <algorithm>

namespace tp {

LethalNeighbourhood::LethalNeighbourhood(int nx, int ny, int reach)
    : nx_(nx), ny_(ny), reach_(reach), counts_(std::size_t(nx) * ny, 0) {}

void LethalNeighbourhood::update(const FloatLayer& lethal, const CellRegion& changed) {
  const CellRegion full{0, 0, nx_, ny_};
  const CellRegion out = changed.grown(reach_).intersected(full);
  if (out.empty()) return;
  const int w = out.width(), y0 = std::max(0, out.iy0 - reach_),
            y1 = std::min(ny_, out.iy1 + reach_);
  // Separable box sum: a sliding window along each row, then one down each column.
  std::vector<std::uint32_t> rows(std::size_t(y1 - y0) * w);
  for (int iy = y0; iy < y1; ++iy) {
    const float* row = lethal.row(iy);
    auto is_lethal = [&](int ix) -> std::uint32_t {
      return ix >= 0 && ix < nx_ && !(row[ix] < 0.5f);
    };
    std::uint32_t run = 0;
    for (int ix = out.ix0 - reach_; ix <= out.ix0 + reach_; ++ix) run += is_lethal(ix);
    std::uint32_t* sums = &rows[std::size_t(iy - y0) * w];
    for (int k = 0; k < w; ++k) {
      sums[k] = run;
      const int ix = out.ix0 + k;
      run = run + is_lethal(ix + reach_ + 1) - is_lethal(ix - reach_);
    }
  }
  std::vector<std::uint32_t> column(w, 0);
  auto add_row = [&](int iy, bool add) {
    if (iy < y0 || iy >= y1) return;
    const std::uint32_t* sums = &rows[std::size_t(iy - y0) * w];
    for (int k = 0; k < w; ++k) column[k] = add ? column[k] + sums[k] : column[k] - sums[k];
  };
  for (int iy = out.iy0 - reach_; iy < out.iy0 + reach_; ++iy) add_row(iy, true);
  for (int iy = out.iy0; iy < out.iy1; ++iy) {
    add_row(iy + reach_, true);
    std::uint32_t* dst = &counts_[std::size_t(iy) * nx_ + out.ix0];
    for (int k = 0; k < w; ++k) dst[k] = column[k];
    add_row(iy - reach_, false);
  }
}

}  // namespace tp

#include "lattice_sweep_index.hpp"

#include <algorithm>
#include <cmath>

#include "tp/motion/primitive_sampler.hpp"

namespace tp::dstar {

LatticeSweepIndex::LatticeSweepIndex(const StateLattice& lattice, const GridGeometry& geometry,
                                     const FootprintTable& footprint)
    : lattice_(&lattice), geometry_(geometry) {
  const double ratio = lattice.resolution() / geometry.resolution();
  const bool aligned = std::abs(ratio - std::round(ratio)) < 1e-9;
  const int margin = aligned ? 1 : 2;
  for (const LatticePrimitive& p : lattice.primitives())
    sweeps_.push_back(build(p, footprint, margin));
}

CellIndex LatticeSweepIndex::startCell(int ix, int iy) const {
  const double r = lattice_->resolution();
  return geometry_.cellAtUnchecked(Eigen::Vector2d(ix * r, iy * r));
}

void LatticeSweepIndex::latticeRange(int c0, int c1, double origin, int& i0, int& i1) const {
  // Cell c covers world [origin + c res, origin + (c + 1) res); one lattice step of slack each
  // side, the exact test is the summed-area query.
  const double res = geometry_.resolution(), r = lattice_->resolution();
  i0 = int(std::floor((origin + c0 * res) / r)) - 1;
  i1 = int(std::ceil((origin + (c1 + 1) * res) / r)) + 1;
}

LatticeSweepIndex::Sweep LatticeSweepIndex::build(const LatticePrimitive& p,
                                                  const FootprintTable& footprint,
                                                  int margin) const {
  const LatticeState origin{0, 0, p.start_heading};
  const CellIndex c0 = startCell(0, 0);
  const Path samples = samplePrimitive(lattice_->motion(origin, p), 0.25 * geometry_.resolution());
  std::vector<CellIndex> cells;
  const int bins = footprint.headingBins();
  for (const PathSample& q : samples) {
    const CellIndex c = geometry_.cellAtUnchecked(q.pose.position());
    // Both bins around the sample's yaw: the evaluator rounds the yaw of every sub-interval.
    const double b = wrapAngle(q.pose.yaw) / footprint.binWidth();
    for (int k : {int(std::floor(b)), int(std::ceil(b))})
      for (const CellIndex& o : footprint.bin(((k % bins) + bins) % bins))
        cells.push_back({c.ix - c0.ix + o.ix, c.iy - c0.iy + o.iy});
  }
  Sweep s;
  int x1 = 0, y1 = 0;
  s.x0 = s.y0 = 1 << 30;
  x1 = y1 = -(1 << 30);
  for (const CellIndex& c : cells) {
    s.x0 = std::min(s.x0, c.ix), s.y0 = std::min(s.y0, c.iy);
    x1 = std::max(x1, c.ix), y1 = std::max(y1, c.iy);
  }
  s.x0 -= margin, s.y0 -= margin;
  s.w = x1 + margin - s.x0 + 1, s.h = y1 + margin - s.y0 + 1;
  std::vector<char> bitmap(std::size_t(s.w) * s.h, 0);
  for (const CellIndex& c : cells)
    for (int dy = -margin; dy <= margin; ++dy)
      for (int dx = -margin; dx <= margin; ++dx)
        bitmap[std::size_t(c.iy + dy - s.y0) * s.w + (c.ix + dx - s.x0)] = 1;
  s.sat.assign(std::size_t(s.w + 1) * (s.h + 1), 0);
  for (int y = 0; y < s.h; ++y)
    for (int x = 0; x < s.w; ++x)
      s.sat[std::size_t(y + 1) * (s.w + 1) + x + 1] =
          bitmap[std::size_t(y) * s.w + x] + s.sat[std::size_t(y) * (s.w + 1) + x + 1] +
          s.sat[std::size_t(y + 1) * (s.w + 1) + x] - s.sat[std::size_t(y) * (s.w + 1) + x];
  return s;
}

int LatticeSweepIndex::Sweep::count(int ax0, int ay0, int ax1, int ay1) const {
  ax0 = std::max(ax0 - x0, 0), ay0 = std::max(ay0 - y0, 0);
  ax1 = std::min(ax1 - x0, w), ay1 = std::min(ay1 - y0, h);
  if (ax0 >= ax1 || ay0 >= ay1) return 0;
  auto at = [&](int x, int y) { return sat[std::size_t(y) * (w + 1) + x]; };
  return at(ax1, ay1) - at(ax0, ay1) - at(ax1, ay0) + at(ax0, ay0);
}

bool LatticeSweepIndex::sweeps(const LatticePrimitive& p, int dx, int dy) const {
  const Sweep& s = sweeps_[std::size_t(&p - lattice_->primitives().data())];
  return s.count(dx, dy, dx + 1, dy + 1) > 0;
}

std::size_t LatticeSweepIndex::entries() const {
  std::size_t n = 0;
  for (const Sweep& s : sweeps_) n += std::size_t(s.count(s.x0, s.y0, s.x0 + s.w, s.y0 + s.h));
  return n;
}

}  // namespace tp::dstar

namespace tp::dstar {

int LatticeSweepIndex::reach() const {
  int r = 0;
  for (const Sweep& s : sweeps_) r = std::max({r, -s.x0, -s.y0, s.x0 + s.w - 1, s.y0 + s.h - 1});
  return r;
}

}  // namespace tp::dstar

#include "column_ray_cast.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tp::sim {

namespace {

// Stands in for 1/0 on an axis the ray does not move along: finite, so that the exit times on
// that axis are huge but never 0 * inf = NaN.
constexpr double kHugeInverse = 1e300;

// One horizontal axis of the ray in level-0 cell units: position(t) = start + t * rate, t the
// distance along the ray [m].
struct Axis {
  double start = 0;
  double rate = 0;
  double inverse = kHugeInverse;  // t per cell; huge when the ray does not move along the axis
  int step = 1;                   // the neighbour the ray moves to: +1 or -1

  Axis(double s, double r) : start(s), rate(r) {
    if (r != 0) inverse = 1.0 / r;
    if (r < 0) step = -1;
  }
  double timeAt(double face) const { return (face - start) * inverse; }
  // The cell holding the ray at position u; on a boundary, the cell it moves into.
  int cellAt(double u) const {
    const double f = std::floor(u);
    return int(f) - (step < 0 && f == u ? 1 : 0);
  }
  // Narrows [t0, t1] to the times the ray is inside [0, n); false when that is empty.
  bool clip(int n, double& t0, double& t1) const {
    if (rate == 0) return start >= 0 && start < n;
    double a = -start * inverse, b = (n - start) * inverse;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    return t0 < t1;
  }
};

// Per axis, the current block's index and the face the ray leaves it through, in level-0 cell
// units. Faces are integers, so every update is exact and a face's exit time is the same number
// at every level: ties between the axes (corners) stay ties.
struct Block {
  int i = 0;
  double face = 0;

  Block(const Axis& a, int cell, int k, double cells)
      : i(cell >> k), face(((cell >> k) + (a.step > 0)) * cells) {}

  // Onward to the neighbour along the axis.
  void step(const Axis& a, double cells) {
    i += a.step;
    face += a.step * cells;
  }
  // Into the half that holds the ray just after t: the near half when the ray crosses the
  // block's middle after t. An upper half beyond the map's edge (the ray grazing the edge, a
  // rounding matter) gives way to the lower one.
  void descend(const Axis& a, double half, int child_count, double t) {
    const double parent_face = face;
    const double mid = face - a.step * half;
    const bool near = t < a.timeAt(mid);
    i = 2 * i + (near != (a.step > 0));
    if (near) face = mid;
    if (i >= child_count) {
      --i;
      face = a.step > 0 ? mid : parent_face;
    }
  }
  // Up to the parent: its face is this block's when this is the parent's far half.
  void climb(const Axis& a, double cells) {
    if ((i & 1) != (a.step > 0)) face += a.step * cells;
    i >>= 1;
  }
};

// The level to start at from cell (i0, j0) at height z: below the blocks holding the cell that
// reach up to z, which the march would only descend through. Those blocks only grow higher
// going up, so counting them is the same as walking down, without a data-dependent exit.
ColumnRayCaster::Start startAt(const HeightMipmap& m, int i0, int j0, double z) {
  const int top = m.levelCount() - 1;
  int reaching = 0;
  for (int k = 1; k <= top; ++k) reaching += m.level(k).at(i0 >> k, j0 >> k) >= z;
  return {i0, j0, top - reaching};
}

ColumnRayCaster::Start startOf(const HeightMipmap& m, const Axis& u, const Axis& v, double z,
                               double t0) {
  const int i0 = std::clamp(u.cellAt(u.start + t0 * u.rate), 0, m.level(0).nx - 1);
  const int j0 = std::clamp(v.cellAt(v.start + t0 * v.rate), 0, m.level(0).ny - 1);
  return startAt(m, i0, j0, z);
}

// Max-mipmap march over [t0, t1] (on the map) from `start`.
std::optional<double> march(const HeightMipmap& m, const Axis& u, const Axis& v, double z0,
                            double dz, double t0, double t1, ColumnRayCaster::Start start) {
  const int top = m.levelCount() - 1;
  double t = t0;
  double z_in = z0 + t0 * dz;
  int k = start.k;
  Block bu(u, start.i, k, m.level(k).cells), bv(v, start.j, k, m.level(k).cells);
  // Each step moves a face forward and each descent lowers k, so a march ends well within this
  // many iterations; running out means a bug, which must not become a hang.
  const long budget = 4L * (top + 2) * (m.level(0).nx + m.level(0).ny + 2);
  for (long n = 0;; ++n) {
    if (n > budget) throw std::logic_error("castRay: the mipmap march did not end");
    const HeightMipmap::Level& level = m.level(k);
    const double tu = u.timeAt(bu.face), tv = v.timeAt(bv.face);
    const double t_out = std::min(std::min(tu, tv), t1);
    const double z_out = z0 + t_out * dz;
    const float h = level.at(bu.i, bv.i);
    // The ray is straight, so its lowest point over the block is at the entry or the exit.
    if (std::min(z_in, z_out) <= h) {
      if (k == 0) return z_in <= h ? t : t + (z_in - h) / -dz;
      const HeightMipmap::Level& child = m.level(--k);
      bu.descend(u, child.cells, child.nx, t);
      bv.descend(v, child.cells, child.ny, t);
      continue;
    }
    if (t_out >= t1) return std::nullopt;
    t = t_out;
    z_in = z_out;
    const int parent_u = bu.i >> 1, parent_v = bv.i >> 1;
    const bool step_u = tu <= tv, step_v = tv <= tu;  // both at a corner
    if (step_u) bu.step(u, level.cells);
    if (step_v) bv.step(v, level.cells);
    if (unsigned(bu.i) >= unsigned(level.nx) || unsigned(bv.i) >= unsigned(level.ny))
      return std::nullopt;
    // One level up on entering another parent, which may be skipped whole. (Climbing further
    // at once measured slower: coarse blocks near the ground mostly send the ray back down.)
    if (k < top && ((bu.i >> 1) != parent_u || (bv.i >> 1) != parent_v)) {
      bu.climb(u, level.cells);
      bv.climb(v, level.cells);
      ++k;
    }
  }
}

}  // namespace

std::optional<double> castRay(const HeightMipmap& mipmap, const Eigen::Vector3d& origin,
                              const Eigen::Vector3d& direction, double max_range_m) {
  return ColumnRayCaster(mipmap, origin).cast(direction, max_range_m);
}

ColumnRayCaster::ColumnRayCaster(const HeightMipmap& mipmap, const Eigen::Vector3d& origin)
    : mipmap_(mipmap), origin_(origin) {
  const GridGeometry& g = mipmap.geometry();
  u0_ = (origin.x() - g.origin().x()) * g.inverseResolution();
  v0_ = (origin.y() - g.origin().y()) * g.inverseResolution();
  on_map_ = origin.allFinite() && u0_ >= 0 && u0_ < g.nx() && v0_ >= 0 && v0_ < g.ny();
  if (!on_map_) return;
  for (int s = 0; s < 4; ++s) {
    const Axis u(u0_, s & 1 ? 1.0 : -1.0), v(v0_, s & 2 ? 1.0 : -1.0);
    starts_[s] = startOf(mipmap, u, v, origin.z(), 0.0);
  }
}

std::optional<double> ColumnRayCaster::cast(const Eigen::Vector3d& direction,
                                            double max_range_m) const {
  const double length = direction.norm();
  if (!(length > 0) || !origin_.allFinite() || !(max_range_m >= 0)) return std::nullopt;
  const GridGeometry& g = mipmap_.geometry();
  const double per_metre = g.inverseResolution() / length;
  const Axis u(u0_, direction.x() * per_metre), v(v0_, direction.y() * per_metre);
  const double dz = direction.z() / length;
  double t0 = 0, t1 = max_range_m;
  if (!u.clip(g.nx(), t0, t1) || !v.clip(g.ny(), t0, t1)) return std::nullopt;
  const Start start = on_map_ ? starts_[(u.step > 0) + 2 * (v.step > 0)]
                              : startOf(mipmap_, u, v, origin_.z() + t0 * dz, t0);
  return march(mipmap_, u, v, origin_.z(), dz, t0, t1, start);
}

}  // namespace tp::sim

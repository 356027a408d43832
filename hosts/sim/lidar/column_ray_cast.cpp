#include "column_ray_cast.hpp"

#include <algorithm>
#include <cmath>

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

  // Onward to the neighbour along the axis, if `go` (a select, not a branch: which axis the
  // ray leaves a block through is as good as random).
  void step(const Axis& a, double cells, bool go) {
    i += go ? a.step : 0;
    face += go ? a.step * cells : 0.0;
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
  // Up to the parent, if `go`: its face is this block's when this is the parent's far half.
  void climb(const Axis& a, double cells, bool go) {
    face += go && (i & 1) != (a.step > 0) ? a.step * cells : 0.0;
    i >>= int(go);
  }
};

// Max-mipmap march from t0 (on the map) to t1.
std::optional<double> march(const HeightMipmap& m, const Axis& u, const Axis& v, double z0,
                            double dz, double t0, double t1) {
  const int top = m.levelCount() - 1;
  const int i0 = std::clamp(u.cellAt(u.start + t0 * u.rate), 0, m.level(0).nx - 1);
  const int j0 = std::clamp(v.cellAt(v.start + t0 * v.rate), 0, m.level(0).ny - 1);
  double t = t0;
  double z_in = z0 + t0 * dz;
  // A block around the start that reaches up to the ray can only send it down: skip those.
  // The blocks holding one point only grow higher going up, so counting them is the same as
  // walking down, without a data-dependent loop exit.
  int reaching = 0;
  for (int k = 1; k <= top; ++k) reaching += m.level(k).at(i0 >> k, j0 >> k) >= z_in;
  int k = top - reaching;
  Block bu(u, i0, k, m.level(k).cells), bv(v, j0, k, m.level(k).cells);
  for (;;) {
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
    bu.step(u, level.cells, tu <= tv);  // both at a corner
    bv.step(v, level.cells, tv <= tu);
    if (unsigned(bu.i) >= unsigned(level.nx) || unsigned(bv.i) >= unsigned(level.ny))
      return std::nullopt;
    // One level up on entering another parent, which may be skipped whole. (Climbing further
    // at once measured slower: coarse blocks near the ground mostly send the ray back down.)
    const bool up = k < top && ((bu.i >> 1) != parent_u || (bv.i >> 1) != parent_v);
    bu.climb(u, level.cells, up);
    bv.climb(v, level.cells, up);
    k += up;
  }
}

}  // namespace

std::optional<double> castRay(const HeightMipmap& mipmap, const Eigen::Vector3d& origin,
                              const Eigen::Vector3d& direction, double max_range_m) {
  const double length = direction.norm();
  if (!(length > 0) || !origin.allFinite() || !(max_range_m >= 0)) return std::nullopt;
  const GridGeometry& g = mipmap.geometry();
  const double inv_res = g.inverseResolution();
  const double per_metre = inv_res / length;
  const Axis u((origin.x() - g.origin().x()) * inv_res, direction.x() * per_metre);
  const Axis v((origin.y() - g.origin().y()) * inv_res, direction.y() * per_metre);
  double t0 = 0, t1 = max_range_m;
  if (!u.clip(g.nx(), t0, t1) || !v.clip(g.ny(), t0, t1)) return std::nullopt;
  return march(mipmap, u, v, origin.z(), direction.z() / length, t0, t1);
}

}  // namespace tp::sim

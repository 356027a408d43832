#include "ground_model.hpp"

#include <algorithm>
#include <limits>

namespace tp::perception {

GroundModel::GroundModel(const ElevationMosaic& mosaic, const CellHits& hits, FloatLayer prior,
                         const MappingParams& params)
    : mosaic_(mosaic),
      hits_(hits),
      prior_(std::move(prior)),
      counted_(prior_.nx(), prior_.ny(), kUnknown),
      stands_(std::size_t(prior_.nx()) * std::size_t(prior_.ny()), 0),
      ground_(stands_.size(), 0),
      grid_(
          prior_.nx(), prior_.ny(),
          std::max(1, int(std::lround(params.residual_spacing_m / mosaic.geometry().resolution()))),
          params.residual_prior_cells),
      step_(float(params.ground_step_m)),
      band_low_(params.obstacle_min_height_m),
      band_high_(params.obstacle_max_height_m),
      radius_(int(std::floor(params.ground_radius_m / mosaic.geometry().resolution() + 1e-9))),
      nx_(prior_.nx()),
      ny_(prior_.ny()) {
  const double res = mosaic.geometry().resolution();
  for (int dy = -radius_; dy <= radius_; ++dy)
    for (int dx = -radius_; dx <= radius_; ++dx) {
      const double d = res * std::hypot(dx, dy);
      if ((dx == 0 && dy == 0) || d > params.ground_radius_m + 1e-9) continue;
      offsets_.push_back({dx, dy, float(params.ground_step_m + params.ground_slope * d)});
    }
  // Nearest first; ties in a fixed order, so that every loop over the window is deterministic.
  std::stable_sort(offsets_.begin(), offsets_.end(),
                   [](const Offset& a, const Offset& b) { return a.allowance < b.allowance; });
}

GroundModel::Neighbourhood GroundModel::neighbourhood(CellIndex c) const {
  Neighbourhood n{std::numeric_limits<float>::infinity(), false, false, false};
  const bool own = mosaic_.observed(c);
  const float r = own ? residual(c) : 0.0f;
  for (const Offset& o : offsets_) {
    const CellIndex q{c.ix + o.dx, c.iy + o.dy};
    if (!onMap(q) || !mosaic_.observed(q)) continue;
    const float rq = residual(q);
    n.bound = std::min(n.bound, rq + o.allowance - step_);
    n.any = true;
    if (stands(q)) {
      n.standing = true;
    } else if (own && std::abs(rq - r) <= o.allowance) {
      n.support = true;
    }
  }
  return n;
}

bool GroundModel::isGround(CellIndex c, const Neighbourhood& n) const {
  return mosaic_.observed(c) && n.any && residual(c) <= n.bound + step_ &&
         (n.support || !stands(c));
}

bool GroundModel::isGround(CellIndex c) const { return isGround(c, neighbourhood(c)); }

std::optional<double> GroundModel::bandGround(CellIndex c) const {
  const Neighbourhood n = neighbourhood(c);
  if (!n.any) return std::nullopt;
  if (isGround(c, n)) return mosaic_.mean(c);
  // Off the ground: no higher than any neighbour allows, nor than its own lowest return.
  const float own = mosaic_.observed(c) ? residual(c) : n.bound;
  return double(priorOrZero(c)) + std::min(n.bound, own);
}

float GroundModel::elevation(CellIndex c) const {
  if (ground_[index(c)]) return mosaic_.mean(c);
  const float correction = grid_.at(c);
  return correction == 0.0f ? prior_[c] : prior_[c] + correction;  // NaN stays unknown
}

void GroundModel::classify(const CellSet& affected, double epsilon, CellSet& elevation_cells) {
  for (const CellIndex& c : affected.cells()) {
    const Neighbourhood n = neighbourhood(c);
    const bool ground = isGround(c, n);
    ground_[index(c)] = ground;
    // Only ground well clear of anything standing teaches the prior's error: a face seen before
    // the ground around it passes for ground, and would spread its height over the gaps.
    const bool clear = ground && !stands(c) && !n.standing && !std::isnan(prior_[c]);
    grid_.set(c, clear ? residual(c) : kUnknown);
    elevation_cells.insert(c);
  }
  grid_.takeMoved(epsilon, elevation_cells);
}

bool GroundModel::computeStands(CellIndex c) const {
  const double m = mosaic_.mean(c);
  return hits_.any(c, m + band_low_, m + band_high_);
}

void GroundModel::addWindow(CellIndex c, CellSet& affected) const {
  affected.insert(c);
  for (const Offset& o : offsets_) {
    const CellIndex q{c.ix + o.dx, c.iy + o.dy};
    if (onMap(q)) affected.insert(q);
  }
}

void GroundModel::collectAffected(const CellSet& touched, double threshold, CellSet& affected) {
  for (const CellIndex& c : touched.cells()) {
    const float m = mosaic_.mean(c);
    float& counted = counted_[c];
    if (std::abs(double(m) - counted) <= threshold) continue;  // NaN (first sighting) goes on
    counted = m;
    stands_[index(c)] = computeStands(c);
    addWindow(c, affected);
  }
}

void GroundModel::hitAdded(CellIndex c, CellSet& affected) {
  if (!mosaic_.observed(c)) return;
  const bool now = computeStands(c);
  if (now == stands(c)) return;
  stands_[index(c)] = now;
  addWindow(c, affected);
}

}  // namespace tp::perception

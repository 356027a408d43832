#include "ground_model.hpp"

#include <algorithm>
#include <limits>

namespace tp::perception {

GroundModel::GroundModel(const ElevationMosaic& mosaic, const CellHits& hits, FloatLayer prior,
                         const MappingParams& params)
    : mosaic_(mosaic),
      hits_(hits),
      prior_(std::move(prior)),
      residual_(prior_.nx(), prior_.ny(), kUnknown),
      band_(prior_.nx(), prior_.ny(), kUnknown),
      stands_(std::size_t(prior_.nx()) * std::size_t(prior_.ny()), 0),
      ground_(stands_.size(), 0),
      grid_(
          prior_.nx(), prior_.ny(),
          std::max(1, int(std::lround(params.residual_spacing_m / mosaic.geometry().resolution()))),
          params.residual_prior_cells),
      step_(float(params.ground_step_m)),
      residual_max_(float(params.residual_max_m)),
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
      offsets_.push_back({dx, dy, std::ptrdiff_t(dy) * nx_ + dx,
                          float(params.ground_step_m + params.ground_slope * d)});
    }
  // Nearest first; ties in a fixed order, so that every loop over the window is deterministic.
  std::stable_sort(offsets_.begin(), offsets_.end(),
                   [](const Offset& a, const Offset& b) { return a.allowance < b.allowance; });
}

template <bool kChecked>
GroundModel::Neighbourhood GroundModel::neighbourhood(CellIndex c) const {
  Neighbourhood n{std::numeric_limits<float>::infinity(), false, false, false};
  const float r = residual_[c];  // NaN where unobserved: then no neighbour supports it
  // By linear index: away from the edges every neighbour is on the map.
  const float* residual = residual_.data().data() + index(c);
  const std::uint8_t* stands = stands_.data() + index(c);
  for (const Offset& o : offsets_) {
    if (kChecked && !onMap({c.ix + o.dx, c.iy + o.dy})) continue;
    const float rq = residual[o.linear];
    if (std::isnan(rq)) continue;
    n.bound = std::min(n.bound, rq + o.allowance - step_);
    n.any = true;
    if (stands[o.linear] != 0) {
      n.standing = true;
    } else if (std::abs(rq - r) <= o.allowance) {
      n.support = true;
    }
  }
  return n;
}

float GroundModel::elevation(CellIndex c) const {
  return ground_[index(c)] ? mosaic_.mean(c) : groundAround(c);
}

float GroundModel::groundAround(CellIndex c) const {
  const float correction = grid_.at(c);
  return correction == 0.0f ? prior_[c] : prior_[c] + correction;  // NaN stays unknown
}

bool GroundModel::level(CellIndex c) const {
  if (!mosaic_.observed(c) || std::isnan(prior_[c])) return false;
  return std::abs(double(mosaic_.mean(c)) - prior_[c] - grid_.at(c)) < band_low_;
}

void GroundModel::classify(const CellSet& affected, double epsilon, CellSet& band_moved,
                           CellSet& elevation_cells) {
  for (const CellIndex& c : affected.cells()) {
    const bool inside =
        c.ix >= radius_ && c.iy >= radius_ && c.ix < nx_ - radius_ && c.iy < ny_ - radius_;
    const Neighbourhood n = inside ? neighbourhood<false>(c) : neighbourhood<true>(c);
    const float r = residual_[c];
    const bool observed = !std::isnan(r);
    const bool ground = observed && n.any && r <= n.bound + step_ && (n.support || !stands(c));
    ground_[index(c)] = ground;

    float band = kUnknown;
    if (ground) {
      band = mosaic_.mean(c);
    } else if (n.any) {
      band = priorOrZero(c) + (observed ? std::min(n.bound, r) : n.bound);
    }
    float& cached = band_[c];
    if (std::isnan(band) != std::isnan(cached) || std::abs(band - cached) > epsilon)
      band_moved.insert(c);
    cached = band;

    // Only ground well clear of anything standing teaches the prior's error: a face seen before
    // the ground around it passes for ground, and would spread its height over the gaps.
    const bool teaches = ground && !stands(c) && !n.standing && !std::isnan(prior_[c]) &&
                         std::abs(r) <= residual_max_;
    grid_.set(c, teaches ? r : kUnknown);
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
    float& r = residual_[c];
    const float now = m - priorOrZero(c);
    if (std::abs(double(now) - r) <= threshold) continue;  // NaN (first sighting) goes on
    r = now;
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

#include "tp/geometry/grid_crossings.hpp"

#include <algorithm>
#include <cmath>

namespace tp {

namespace {

// Grid lines origin + k * res strictly between a and b.
template <class F>
void forLinesBetween(double a, double b, double origin, double res, F&& f) {
  const double lo = std::min(a, b), hi = std::max(a, b);
  for (double k = std::floor((lo - origin) / res) + 1.0; origin + k * res < hi; k += 1.0)
    if (origin + k * res > lo) f(origin + k * res);
}

void straightCrossings(const Pose2& p, double length, const GridGeometry& g,
                       std::vector<double>& out) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  const double ex = p.x + length * c, ey = p.y + length * s;
  forLinesBetween(p.x, ex, g.origin().x(), g.resolution(),
                  [&](double X) { out.push_back(std::abs((X - p.x) / c)); });
  forLinesBetween(p.y, ey, g.origin().y(), g.resolution(),
                  [&](double Y) { out.push_back(std::abs((Y - p.y) / s)); });
}

// Extremes of sin (or cos, with shift = pi/2) over the heading interval [a, b].
std::pair<double, double> trigRange(double a, double b, double shift) {
  auto f = [&](double v) { return std::sin(v + shift); };
  double lo = std::min(f(a), f(b)), hi = std::max(f(a), f(b));
  const double peak = M_PI / 2 - shift;  // f = 1 at peak + 2 pi k, -1 at peak + pi + 2 pi k
  if (std::ceil((a - peak) / (2 * M_PI)) <= std::floor((b - peak) / (2 * M_PI))) hi = 1.0;
  if (std::ceil((a - peak - M_PI) / (2 * M_PI)) <= std::floor((b - peak - M_PI) / (2 * M_PI)))
    lo = -1.0;
  return {lo, hi};
}

// Headings psi in [a, b] with psi = base + 2 pi k or psi = mirror - base + 2 pi k.
template <class F>
void forHeadings(double base, double mirror, double a, double b, F&& f) {
  for (double root : {base, mirror - base})
    for (double k = std::ceil((a - root) / (2 * M_PI)); root + 2 * M_PI * k <= b; k += 1.0)
      f(root + 2 * M_PI * k);
}

void arcCrossings(const Pose2& p, double kappa, double length, const GridGeometry& g,
                  std::vector<double>& out) {
  const double th0 = p.yaw, th1 = p.yaw + kappa * length;
  const double a = std::min(th0, th1), b = std::max(th0, th1);
  const double s0 = std::sin(th0), c0 = std::cos(th0);
  auto emit = [&](double psi) {
    const double t = std::abs((psi - th0) / kappa);
    if (t > 0.0 && t < std::abs(length)) out.push_back(t);
  };
  // x(psi) = x0 + (sin psi - sin th0) / kappa
  const auto [sin_lo, sin_hi] = trigRange(a, b, 0.0);
  forLinesBetween(p.x + (sin_lo - s0) / kappa, p.x + (sin_hi - s0) / kappa, g.origin().x(),
                  g.resolution(), [&](double X) {
                    const double v = std::clamp(s0 + kappa * (X - p.x), -1.0, 1.0);
                    forHeadings(std::asin(v), M_PI, a, b, emit);
                  });
  // y(psi) = y0 - (cos psi - cos th0) / kappa
  const auto [cos_lo, cos_hi] = trigRange(a, b, M_PI / 2);
  forLinesBetween(p.y - (cos_hi - c0) / kappa, p.y - (cos_lo - c0) / kappa, g.origin().y(),
                  g.resolution(), [&](double Y) {
                    const double w = std::clamp(c0 - kappa * (Y - p.y), -1.0, 1.0);
                    forHeadings(std::acos(w), 0.0, a, b, emit);
                  });
}

}  // namespace

void appendGridCrossings(const Pose2& start, double kappa, double length, const GridGeometry& g,
                         std::vector<double>& out) {
  if (std::abs(kappa * length) < 1e-12)
    straightCrossings(start, length, g, out);
  else
    arcCrossings(start, kappa, length, g, out);
}

}  // namespace tp

#include "tp/motion/heading_set.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "tp/diagnostics.hpp"
#include "tp/motion/angle.hpp"

namespace tp {

namespace {

using motion::kPi;
using motion::kTwoPi;

// Headings that agree this closely are the same heading (files store 16 digits or fewer).
constexpr double kSameAngle = 1e-9;

double angularGap(double a, double b) {
  const double d = std::abs(std::fmod(a - b, kTwoPi));
  return std::min(d, kTwoPi - d);
}

std::optional<std::array<int, 2>> latticeDirection(double angle) {
  for (int n = 1; n <= 16; ++n)  // by growing max(|dx|, |dy|): the shortest step wins
    for (int a = -n; a <= n; ++a)
      for (int b = -n; b <= n; ++b) {
        if (std::max(std::abs(a), std::abs(b)) != n || std::gcd(a, b) != 1) continue;
        if (angularGap(std::atan2(double(b), double(a)), angle) < kSameAngle)
          return std::array<int, 2>{a, b};
      }
  return std::nullopt;
}

}  // namespace

HeadingSet::HeadingSet(std::vector<double> angles) : angles_(std::move(angles)) {
  for (double a : angles_) directions_.push_back(latticeDirection(a));
  for (double a : angles_) {
    int opposite = -1;
    for (int j = 0; j < size(); ++j)
      if (angularGap(angles_[j], a + kPi) < kSameAngle) opposite = j;
    opposites_.push_back(opposite);
  }
}

HeadingSet HeadingSet::gridAligned(int bins) {
  if (bins < 8 || bins > 64 || bins % 8 != 0)
    throw InputError("heading_bins " + std::to_string(bins) +
                     " is not allowed; a multiple of 8 in [8, 64] (16 or 32 are typical)");
  const int m = bins / 8;
  std::vector<double> angles;
  for (int a = -m; a <= m; ++a)
    for (int b = -m; b <= m; ++b)
      if (std::max(std::abs(a), std::abs(b)) == m)
        angles.push_back(motion::mod2Pi(std::atan2(double(b), double(a)), 0.0));
  std::sort(angles.begin(), angles.end());
  return HeadingSet(std::move(angles));
}

HeadingSet HeadingSet::fromAngles(const std::vector<double>& angles) {
  if (angles.size() < 4)
    throw InputError("a lattice needs at least 4 headings, got " + std::to_string(angles.size()));
  std::vector<double> mapped;
  for (double a : angles) {
    if (!std::isfinite(a))
      throw InputError("heading angle " + std::to_string(a) + " is not finite");
    mapped.push_back(motion::mod2Pi(a, kSameAngle));
  }
  for (std::size_t i = 1; i < mapped.size(); ++i)
    if (!(mapped[i] > mapped[i - 1] + kSameAngle))
      throw InputError("heading angles must increase strictly within [0, 2 pi); heading " +
                       std::to_string(i) + " (" + std::to_string(angles[i]) +
                       " rad) does not follow heading " + std::to_string(i - 1) + " (" +
                       std::to_string(angles[i - 1]) + " rad)");
  return HeadingSet(std::move(mapped));
}

int HeadingSet::nearest(double yaw) const {
  int best = 0;
  for (int i = 1; i < size(); ++i)
    if (angularGap(angles_[i], yaw) < angularGap(angles_[best], yaw)) best = i;
  return best;
}

bool HeadingSet::hasOpposites() const {
  return std::all_of(opposites_.begin(), opposites_.end(), [](int j) { return j >= 0; });
}

}  // namespace tp

#pragma once

// State pairs for the steering tests: random ones at several scales, and the degenerate and
// tangent-aligned ones that break naive solvers.

#include <cmath>
#include <random>
#include <vector>

#include "tp/geometry/arc_motion.hpp"
#include "tp/geometry/pose.hpp"

namespace tp::test {

// The radii and the number of random pairs each steering solver is checked on against OMPL.
inline constexpr double kRadii[] = {0.5, 1.5, 3.0, 10.0};
inline constexpr std::size_t kPairsPerRadius = 25000;  // 100 000 in all

// Random pairs must agree with the references to 1e-9. Degenerate ones sit where rounding of
// the inputs decides between a tiny path and a full loop (a goal 1e-12 m to the side), or
// where two circles touch and the length has a square-root singularity (an input rounded by
// 1e-16 moves it by 1e-8): there ours must be a valid path (it ends on the goal to 1e-9) that no
// reference beats by more than that conditioning, 1e-7.
enum class Strictness { equal, no_longer };
inline constexpr double kTangencySlack = 1e-7;

struct StatePair {
  Pose2 from, to;
};

// n pairs for radius r: a third far apart (a 100 m square), a third within 4 r, a third
// within r / 10 (distance << R_min). Deterministic in `seed`.
inline std::vector<StatePair> randomPairs(std::size_t n, double r, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 100.0), yaw(-M_PI, M_PI), unit(-1.0, 1.0);
  std::vector<StatePair> out;
  for (std::size_t i = 0; i < n; ++i) {
    const Pose2 a{pos(rng), pos(rng), yaw(rng)};
    const double spread = i % 3 == 0 ? -1.0 : i % 3 == 1 ? 4.0 * r : 0.1 * r;
    const Pose2 b = spread < 0
                        ? Pose2{pos(rng), pos(rng), yaw(rng)}
                        : Pose2{a.x + spread * unit(rng), a.y + spread * unit(rng), yaw(rng)};
    out.push_back({a, b});
  }
  return out;
}

// Goals reached by driving an exact word with arcs of exactly 0, pi/2 or pi and straights of
// exactly 0, so that the goal lies on a tangent or a circle of the start (the cases where
// rounding decides between an arc of 0 and one of 2 pi); plus coincident states, goals
// straight ahead and behind, beside, and the pair from issue 4.
inline std::vector<StatePair> specialPairs(double r, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 100.0), yaw(-M_PI, M_PI), len(0.0, 10.0);
  std::vector<StatePair> out;
  const double arcs[] = {0.0, 0.5 * M_PI, M_PI, 1.5 * M_PI};
  for (int k = 0; k < 400; ++k) {
    Pose2 a{pos(rng), pos(rng), yaw(rng)};
    const double k1 = (k % 2 ? 1.0 : -1.0) / r, k2 = (k % 4 < 2 ? 1.0 : -1.0) / r;
    const double t = arcs[(k / 4) % 4] * r, q = arcs[(k / 16) % 4] * r;
    const double s = (k / 64) % 2 ? 0.0 : len(rng);
    Pose2 b = advanceAlongArc(advanceAlongArc(advanceAlongArc(a, k1, t), 0.0, s), k2, q);
    out.push_back({a, b});
  }
  for (int k = 0; k < 50; ++k) {
    const Pose2 a{pos(rng), pos(rng), yaw(rng)};
    const double d = std::pow(10.0, -(k % 10)) * r;
    const double c = std::cos(a.yaw), s = std::sin(a.yaw);
    out.push_back({a, a});                                         // coincident
    out.push_back({a, {a.x + d * c, a.y + d * s, a.yaw}});         // straight ahead
    out.push_back({a, {a.x - d * c, a.y - d * s, a.yaw}});         // straight behind
    out.push_back({a, {a.x - d * s, a.y + d * c, a.yaw}});         // beside, parallel
    out.push_back({a, {a.x + d * c, a.y + d * s, a.yaw + M_PI}});  // ahead, facing back
    out.push_back({a, {a.x + 1e-12, a.y, a.yaw + 1e-12}});         // coincident up to rounding
  }
  // Nearly straight ahead, the direction and heading off by up to 1e-6 rad: where OMPL 1.5.2
  // snaps an arc of 2 pi - 3e-7 to 0 and then fails its own assertion on the endpoint.
  const double offsets[] = {-1e-6, -5e-7, -3e-7, -1e-7, -3e-8, 0.0, 3e-8, 1e-7, 3e-7, 1e-6};
  std::uniform_real_distribution<double> far(5.0 * r, 60.0 * r);
  for (int k = 0; k < 200; ++k) {
    const Pose2 a{pos(rng), pos(rng), yaw(rng)};
    const double d = far(rng), off = offsets[k % 10], turn = offsets[(k / 10) % 10];
    out.push_back(
        {a, {a.x + d * std::cos(a.yaw + off), a.y + d * std::sin(a.yaw + off), a.yaw + turn}});
  }
  out.push_back({{51.7337, 69.9635, -1.00543}, {84.6670, 22.6961, 2.98928}});
  return out;
}

inline double relativeGap(double a, double b, double scale) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), scale});
}

}  // namespace tp::test

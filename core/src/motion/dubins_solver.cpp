#include "tp/motion/dubins_solver.hpp"

#include "tp/motion/same_state.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "tp/diagnostics.hpp"
#include "tp/motion/angle.hpp"
#include "tp/motion/paired_trig.hpp"

namespace tp {

namespace {

using motion::kSameState;
using motion::kTwoPi;
using motion::mod2Pi;
using motion::Pair;
using motion::PairMask;
using motion::sameState;

// Two circles closer than this (in radii) count as touching: an inner tangent of length 0.
constexpr double kTangentSlack = 1e-10;
constexpr double kNoWord = std::numeric_limits<double>::infinity();

// The problem in Dubins' normal form, unit radius: start at the origin with heading alpha, goal
// at (d, 0) with heading beta. Only the unit heading vectors are kept; turn_left is the
// counter-clockwise turn from alpha to beta and turn_right the clockwise one, both in [0, 2 pi).
struct NormalForm {
  double d;
  double ca, sa, cb, sb;
  double turn_left, turn_right;
};

NormalForm normalForm(const Pose2& from, const Pose2& to, double radius) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double dist = std::sqrt(dx * dx + dy * dy);
  // Coincident positions have no direction; 0 (the +x axis) is as good as any.
  const double ux = dist > 0 ? dx / dist : 1.0, uy = dist > 0 ? dy / dist : 0.0;
  const motion::SinCosPair h = motion::pairedSinCos(Pair{from.yaw, to.yaw});
  const double s1 = h.sin[0], c1 = h.cos[0], s2 = h.sin[1], c2 = h.cos[1];
  return {dist / radius,     c1 * ux + s1 * uy,         s1 * ux - c1 * uy,        c2 * ux + s2 * uy,
          s2 * ux - c2 * uy, mod2Pi(to.yaw - from.yaw), mod2Pi(from.yaw - to.yaw)};
}

Pair both(double v) { return Pair{v, v}; }
Pair where(PairMask m, Pair a) { return Pair((PairMask)a & m); }  // a, or 0 outside m
Pair select(PairMask m, Pair a, Pair b) {
  return Pair((PairMask)where(m, a) | (PairMask)where(~m, b));
}

// motion::mod2Pi (snap 1e-12) for arguments in (-2 pi, 4 pi), which is all that the formulas
// below produce from atan2 values in [-pi, pi] and turns in [0, 2 pi): one shift, no branch.
Pair wrap(Pair a) {
  const Pair one{1.0, 1.0};
  const Pair r = a + kTwoPi * (where(a < 0.0, one) - where(a >= kTwoPi, one));
  return where(r < kTwoPi - 1e-12, r);
}

// The three segments of two words at once (one per lane) and their lengths; a word that does
// not exist has length infinity.
struct WordPair {
  Pair t, p, q, length;
};

WordPair finish(Pair t, Pair p, Pair q, PairMask exists) {
  return {t, p, q, select(exists, (t + p) + q, Pair{kNoWord, kNoWord})};
}

// All six words, solved exactly rather than pruned by bounds: the pairs of queries a planner
// asks come in random order, so a pruning decision mispredicts about as often as it saves
// work, while the six words need just three two-lane atan2 and three two-lane square roots.
// The one branch skips the CCC kernel when neither pair of outer circles is within 4 radii
// (far goals): measured, it saves more than its mispredictions cost even in random order.
// Lanes: the two words with a left (lane 0) and a right (lane 1) first arc.
enum WordFamily { kSame, kInner, kCcc };  // LSL | RSR, LSR | RSL, LRL | RLR
struct Words {
  WordPair family[3];
};

Words solveWords(const NormalForm& n) {
  const Pair turns{n.turn_left, n.turn_right};
  const Pair side{1.0, -1.0};  // lane 1 is lane 0's formula in the mirrored frame
  const Pair sa = n.sa * side, sb = n.sb * side;
  // Centre-to-centre vectors (unit radius), mirrored in lane 1: LL | RR and LR | RL.
  const Pair same_x = n.d + sa - sb, same_y = both(n.cb - n.ca);
  const Pair inner_x = n.d + sa + sb, inner_y = both(-n.ca - n.cb);
  const Pair same_sq = same_x * same_x + same_y * same_y;
  const Pair inner_sq = inner_x * inner_x + inner_y * inner_y;

  // CSC: a left-left path drives its straight along the centre vector, a left-right one along
  // the centre vector turned by atan2(2, p) (a complex product instead of two atan2). t is the
  // left turn from alpha to the straight's direction (the mirrored frame's is the right turn).
  const Pair p_same = motion::pairedSqrt(same_sq);
  const Pair p_inner = motion::pairedSqrt(select(inner_sq > 4.0, inner_sq - 4.0, Pair{}));
  const Pair w_x = inner_x * p_inner - 2.0 * inner_y, w_y = 2.0 * inner_x + inner_y * p_inner;
  const Pair heading =
      motion::pairedAtan2(n.ca * same_y - sa * same_x, n.ca * same_x + sa * same_y);
  const Pair t_same = wrap(heading);
  const Pair t_inner = wrap(motion::pairedAtan2(n.ca * w_y - sa * w_x, n.ca * w_x + sa * w_y));
  // Circles that coincide (p ~ 0) have no tangent direction: the path is one arc.
  const PairMask one_arc = p_same < 1e-12;
  const Pair t_ss = where(~one_arc, t_same), p_ss = where(~one_arc, p_same);

  // LSL and RSR always exist; the inner tangents need centres at least 2 radii apart.
  Words out{{finish(t_ss, p_ss, select(one_arc, turns, wrap(turns - t_ss)), PairMask{-1, -1}),
             finish(t_inner, p_inner, wrap(t_inner - turns), inner_sq >= 4.0 - kTangentSlack),
             {Pair{}, Pair{}, Pair{}, Pair{kNoWord, kNoWord}}}};
  if (!(same_sq[0] <= 16.0 || same_sq[1] <= 16.0)) return out;  // no CCC word exists

  // CCC: the outer circles are D = |c| <= 4 apart and the middle circle touches both, so the
  // middle arc is 2 pi - acos(1 - D^2 / 8) (it exceeds pi on an optimal path, Dubins 1957);
  // acos as atan2(sin, cos) with 64 sin^2 = D^2 (16 - D^2). The first arc turns to the centre
  // vector and on by half the middle arc.
  const PairMask ccc_exists = same_sq <= 16.0;
  const Pair d2 = select(ccc_exists, same_sq, Pair{16.0, 16.0});
  const Pair p_ccc = kTwoPi - motion::pairedAtan2(motion::pairedSqrt(d2 * (16.0 - d2)), 8.0 - d2);
  const Pair t_ccc = wrap(t_same + 0.5 * p_ccc);
  out.family[kCcc] = finish(t_ccc, p_ccc, wrap((turns - t_ccc) + p_ccc), ccc_exists);
  return out;
}

// The shortest word in OMPL's order (LSL, RSR, RSL, LSR, RLR, LRL); a later word must be
// strictly shorter, so ties resolve the same way every time. Branch-free (the winner is random
// from query to query): the minimum, then the first word that attains it.
struct Slot {
  WordFamily family;
  int lane;
  DubinsWord word;
};
constexpr Slot kOrder[6] = {{kSame, 0, DubinsWord::LSL},  {kSame, 1, DubinsWord::RSR},
                            {kInner, 1, DubinsWord::RSL}, {kInner, 0, DubinsWord::LSR},
                            {kCcc, 1, DubinsWord::RLR},   {kCcc, 0, DubinsWord::LRL}};

const Slot& pick(const Words& w) {
  double length[6];
  for (int i = 0; i < 6; ++i) length[i] = w.family[kOrder[i].family].length[kOrder[i].lane];
  double shortest = length[0];
  for (int i = 1; i < 6; ++i) shortest = std::min(shortest, length[i]);
  unsigned attained = 0;
  for (int i = 0; i < 6; ++i) attained |= unsigned(length[i] == shortest) << i;
  return kOrder[std::countr_zero(attained | unsigned(attained == 0))];  // NaN input: LSL
}

}  // namespace

const char* toString(DubinsWord word) {
  switch (word) {
    case DubinsWord::LSL:
      return "LSL";
    case DubinsWord::RSR:
      return "RSR";
    case DubinsWord::RSL:
      return "RSL";
    case DubinsWord::LSR:
      return "LSR";
    case DubinsWord::RLR:
      return "RLR";
    case DubinsWord::LRL:
      return "LRL";
  }
  return "?";
}

std::array<char, 3> segmentTypes(DubinsWord word) {
  const char* s = toString(word);
  return {s[0], s[1], s[2]};
}

DubinsSolver::DubinsSolver(double turning_radius_m) : radius_(turning_radius_m) {
  if (!std::isfinite(radius_) || radius_ <= 0.0)
    throw InputError("Dubins turning radius must be a finite number > 0 m, got " +
                     std::to_string(radius_) + " m");
}

// A goal straight ahead up to rounding (heading and lateral offset within kSameState) is
// reached by the straight: nothing can be shorter than the distance, and the solver's algebra
// would resolve the sign of a 1e-11 rad offset by noise, and then loop.
std::optional<double> straightAhead(const NormalForm& n, double radius) {
  if (std::min(n.turn_left, n.turn_right) > kSameState || n.ca <= 0.0) return std::nullopt;
  if (std::abs(n.sa) * n.d * radius > kSameState) return std::nullopt;
  return n.d * n.ca;
}

DubinsPath DubinsSolver::shortestPath(const Pose2& from, const Pose2& to) const {
  if (sameState(from, to)) return {DubinsWord::LSL, {0.0, 0.0, 0.0}};
  const NormalForm n = normalForm(from, to, radius_);
  if (const auto s = straightAhead(n, radius_)) return {DubinsWord::LSL, {0.0, *s, 0.0}};
  const Words words = solveWords(n);
  const Slot& best = pick(words);
  const WordPair& w = words.family[best.family];
  return {best.word, {w.t[best.lane], w.p[best.lane], w.q[best.lane]}};
}

double DubinsSolver::distance(const Pose2& from, const Pose2& to) const {
  if (sameState(from, to)) return 0.0;
  const NormalForm n = normalForm(from, to, radius_);
  if (const auto s = straightAhead(n, radius_)) return radius_ * *s;
  const Words words = solveWords(n);
  const Slot& best = pick(words);
  return radius_ * words.family[best.family].length[best.lane];
}

Primitive DubinsSolver::primitive(const Pose2& from, const Pose2& to) const {
  return toPrimitive(from, shortestPath(from, to));
}

Primitive DubinsSolver::toPrimitive(const Pose2& from, const DubinsPath& path) const {
  Primitive p;
  p.start = from;
  p.word = toString(path.word);
  const auto types = segmentTypes(path.word);
  for (int i = 0; i < 3; ++i) {
    const double curvature = types[i] == 'L'   ? 1.0 / radius_
                             : types[i] == 'R' ? -1.0 / radius_
                                               : 0.0;
    p.segments.push_back({types[i], curvature, path.lengths[i] * radius_});
  }
  return p;
}

}  // namespace tp

#include "tp/motion/reeds_shepp_solver.hpp"

#include "tp/motion/same_state.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "tp/diagnostics.hpp"
#include "tp/motion/angle.hpp"
#include "tp/motion/paired_trig.hpp"

namespace tp {

namespace {

using motion::kPi;
using motion::kSameState;
using motion::sameState;
using motion::wrapPi;

constexpr double kNoCandidate = std::numeric_limits<double>::infinity();
constexpr double kHalfPi = 0.5 * kPi;
// A segment whose sign test fails by less than this is a zero-length segment rounded the wrong
// way; the formulas' sign conditions accept it.
constexpr double kZero = 10.0 * std::numeric_limits<double>::epsilon();

// The goal in the start's frame with unit radius, and sin/cos of its heading phi, so that the
// symmetries below need no new trigonometry.
struct Frame {
  double x, y, phi, s, c;
};

Frame timeflip(const Frame& f) { return {-f.x, f.y, -f.phi, -f.s, f.c}; }
Frame reflect(const Frame& f) { return {f.x, -f.y, -f.phi, -f.s, f.c}; }
Frame backwards(const Frame& f) {
  return {f.x * f.c + f.y * f.s, f.x * f.s - f.y * f.c, f.phi, f.s, f.c};
}

// A word as a base formula writes it (first segment L, driven forward) and its length.
struct Word {
  std::array<char, 5> types{};
  std::array<double, 5> lengths{};
  int size = 0;
  double length = kNoCandidate;
};

Word word3(const char* t, double a, double b, double c) {
  return {{t[0], t[1], t[2]}, {a, b, c}, 3, std::abs(a) + std::abs(b) + std::abs(c)};
}
Word word4(const char* t, double a, double b, double c, double d) {
  return {{t[0], t[1], t[2], t[3]},
          {a, b, c, d},
          4,
          std::abs(a) + std::abs(b) + std::abs(c) + std::abs(d)};
}

// Each base formula returns true and fills `w` when its word exists for frame f and is
// strictly shorter than `bound`. Names follow the paper: p/m = forward/reverse, u = cusp.
// Before its atan2 each checks a lower bound: the arcs of a word must turn the heading by phi,
// so |t| + |v| is at least the smallest |phi + c + 2 pi k| for the word's fixed turn c.
double turnBound(double phi_plus_fixed) { return std::abs(wrapPi(phi_plus_fixed)); }

bool LpSpLp(const Frame& f, double bound, Word& w) {  // 8.1
  const double xi = f.x - f.s, eta = f.y - 1.0 + f.c;
  const double u = std::sqrt(xi * xi + eta * eta);
  if (u + std::abs(f.phi) >= bound) return false;                // t + v = phi (mod 2 pi)
  if (eta < 0 && !(xi > 0 && -eta <= kZero * xi)) return false;  // atan2 would be < -kZero
  const double t = motion::branchFreeAtan2(eta, xi);
  if (t < -kZero) return false;
  const double v = wrapPi(f.phi - t);
  if (v < -kZero) return false;
  w = word3("LSL", t, u, v);
  return w.length < bound;
}

bool LpSpRp(const Frame& f, double bound, Word& w) {  // 8.2
  const double xi = f.x + f.s, eta = f.y - 1.0 - f.c;
  const double u1sq = xi * xi + eta * eta;
  if (u1sq < 4.0) return false;
  const double u = std::sqrt(u1sq - 4.0);
  if (u + std::abs(f.phi) >= bound) return false;  // t - v = phi
  // atan2(eta, xi) + atan2(2, u) as one complex product
  const double t = motion::branchFreeAtan2(2.0 * xi + eta * u, xi * u - 2.0 * eta);
  const double v = wrapPi(t - f.phi);
  if (t < -kZero || v < -kZero) return false;
  w = word3("LSR", t, u, v);
  return w.length < bound;
}

bool LpRmL(const Frame& f, double bound, Word& w) {  // 8.3 and 8.4
  const double xi = f.x - f.s, eta = f.y - 1.0 + f.c;
  const double u1sq = xi * xi + eta * eta;
  if (u1sq > 16.0) return false;
  // asin(u1 / 4) = atan2(u1, sqrt(16 - u1^2)), in one kernel call with atan2(eta, xi)
  const motion::Pair roots = motion::pairedSqrt(motion::Pair{u1sq, 16.0 - u1sq});
  const motion::Pair angles =
      motion::pairedAtan2(motion::Pair{roots[0], eta}, motion::Pair{roots[1], xi});
  const double u = -2.0 * angles[0];
  if (-u + turnBound(f.phi + u) >= bound) return false;  // t + v = phi + u
  const double t = wrapPi(angles[1] + 0.5 * u + kPi);
  const double v = wrapPi(f.phi - t + u);
  if (t < -kZero || u > kZero) return false;
  w = word3("LRL", t, u, v);
  return w.length < bound;
}

// sqrt(1 - c^2) for c in [0, 1], factored so that it stays accurate near c = 1; with c it gives
// acos(c) as an atan2, which the branch-free kernel computes faster than std::acos.
double sineOf(double c) { return std::sqrt((1.0 - c) * (1.0 + c)); }

// Reeds & Shepp's tau and omega (the first and last arcs of the CCCC words) from u and the
// middle turn delta = u - v, given their sines and cosines.
void tauOmega(double u, double v, double su, double cu, double sdelta, double cdelta, double cv,
              double xi, double eta, double phi, double& tau, double& omega) {
  const double a = su - sdelta, b = cu - cdelta - 1.0;
  const double t1 = motion::branchFreeAtan2(eta * a - xi * b, xi * a + eta * b);
  const double t2 = 2.0 * (cdelta - cv - cu) + 3.0;
  tau = t2 < 0 ? wrapPi(t1 + kPi) : wrapPi(t1);
  omega = wrapPi(tau - u + v - phi);
}

bool LpRupLumRm(const Frame& f, double bound, Word& w) {  // 8.7
  const double xi = f.x + f.s, eta = f.y - 1.0 - f.c;
  const double rho = 0.25 * (2.0 + std::sqrt(xi * xi + eta * eta));
  if (rho > 1.0) return false;
  const double cu = rho, su = sineOf(rho);
  const double u = motion::branchFreeAtan2(su, cu);                 // acos(rho)
  if (2.0 * u + turnBound(f.phi + 2.0 * u) >= bound) return false;  // t - v = phi + 2u
  double t, v;                                                      // delta = 2u
  tauOmega(u, -u, su, cu, 2.0 * su * cu, cu * cu - su * su, cu, xi, eta, f.phi, t, v);
  if (t < -kZero || v > kZero) return false;
  w = word4("LRLR", t, u, -u, v);
  return w.length < bound;
}

bool LpRumLumRp(const Frame& f, double bound, Word& w) {  // 8.8
  const double xi = f.x + f.s, eta = f.y - 1.0 - f.c;
  const double rho = (20.0 - xi * xi - eta * eta) / 16.0;
  if (rho < 0.0 || rho > 1.0) return false;
  const double cu = rho, su = -sineOf(rho);
  const double u = motion::branchFreeAtan2(su, cu);       // -acos(rho), in [-pi/2, 0]
  if (-2.0 * u + std::abs(f.phi) >= bound) return false;  // t - v = phi
  double t, v;                                            // delta = 0
  tauOmega(u, u, su, cu, 0.0, 1.0, cu, xi, eta, f.phi, t, v);
  if (t < -kZero || v < -kZero) return false;
  w = word4("LRLR", t, u, u, v);
  return w.length < bound;
}

bool LpRmSmLm(const Frame& f, double bound, Word& w) {  // 8.9
  const double xi = f.x - f.s, eta = f.y - 1.0 + f.c;
  const double rho2 = xi * xi + eta * eta;
  if (rho2 < 4.0) return false;
  const double r = std::sqrt(rho2 - 4.0);
  const double u = 2.0 - r;
  if (u > kZero || kHalfPi - u + turnBound(f.phi - kHalfPi) >= bound) return false;
  // atan2(eta, xi) + atan2(r, -2) as one complex product
  const double t = motion::branchFreeAtan2(xi * r - 2.0 * eta, -2.0 * xi - eta * r);
  const double v = wrapPi(f.phi - kHalfPi - t);
  if (t < -kZero || v > kZero) return false;
  w = word4("LRSL", t, -kHalfPi, u, v);
  return w.length < bound;
}

bool LpRmSmRm(const Frame& f, double bound, Word& w) {  // 8.10
  const double xi = f.x + f.s, eta = f.y - 1.0 - f.c;
  const double rho = std::sqrt(xi * xi + eta * eta);
  if (rho < 2.0) return false;
  const double u = 2.0 - rho;
  if (kHalfPi - u + turnBound(f.phi - kHalfPi) >= bound) return false;  // t - v = phi - pi/2
  const double t = motion::branchFreeAtan2(xi, -eta);
  const double v = wrapPi(t + kHalfPi - f.phi);
  if (t < -kZero || v > kZero) return false;
  w = word4("LRSR", t, -kHalfPi, u, v);
  return w.length < bound;
}

bool LpRmSLmRp(const Frame& f, double bound, Word& w) {  // 8.11
  const double xi = f.x + f.s, eta = f.y - 1.0 - f.c;
  const double rho2 = xi * xi + eta * eta;
  if (rho2 < 4.0) return false;
  const double u = 4.0 - std::sqrt(rho2 - 4.0);
  if (u > kZero || kPi - u + std::abs(f.phi) >= bound) return false;  // t - v = phi
  const double t =
      wrapPi(motion::branchFreeAtan2((4.0 - u) * xi - 2.0 * eta, -2.0 * xi + (u - 4.0) * eta));
  const double v = wrapPi(t - f.phi);
  if (t < -kZero || v < -kZero) return false;
  w = {{'L', 'R', 'S', 'L', 'R'}, {t, -kHalfPi, u, -kHalfPi, v}, 5, 0.0};
  w.length = std::abs(t) + kPi + std::abs(u) + std::abs(v);
  return w.length < bound;
}

// The shortest candidate so far. A candidate found in a transformed frame is mapped back:
// time-flip negates every length, reflection swaps L and R, backwards reverses the order.
class Shortest {
 public:
  template <class Formula>
  void tryEverySymmetry(const Frame& f, Formula formula, bool reversed) {
    tryOne(f, formula, false, false, reversed);
    tryOne(timeflip(f), formula, true, false, reversed);
    tryOne(reflect(f), formula, false, true, reversed);
    tryOne(timeflip(reflect(f)), formula, true, true, reversed);
  }

  double length() const { return length_; }
  const ReedsSheppPath& path() const { return path_; }

 private:
  template <class Formula>
  void tryOne(const Frame& f, Formula formula, bool flip, bool mirror, bool reversed) {
    Word w;
    if (!formula(f, length_, w)) return;
    length_ = w.length;
    path_.size = w.size;
    // All five slots, so that the copy is a fixed-size one (a variable-length loop becomes a
    // memcpy call); those past the word's size are zero.
    for (int i = 0; i < 5; ++i) {
      const int j = reversed && i < w.size ? w.size - 1 - i : i;
      char type = w.types[j];
      if (mirror) type = type == 'L' ? 'R' : type == 'R' ? 'L' : type;
      path_.types[i] = type;
      path_.lengths[i] = flip ? -w.lengths[j] : w.lengths[j];
    }
  }

  double length_ = kNoCandidate;
  ReedsSheppPath path_;
};

ReedsSheppPath solve(const Frame& f) {
  Shortest best;
  best.tryEverySymmetry(f, LpSpLp, false);  // CSC
  best.tryEverySymmetry(f, LpSpRp, false);
  const Frame b = backwards(f);
  best.tryEverySymmetry(f, LpRmL, false);  // CCC
  best.tryEverySymmetry(b, LpRmL, true);
  best.tryEverySymmetry(f, LpRupLumRm, false);  // CCCC
  best.tryEverySymmetry(f, LpRumLumRp, false);
  best.tryEverySymmetry(f, LpRmSmLm, false);  // CCSC
  best.tryEverySymmetry(f, LpRmSmRm, false);
  best.tryEverySymmetry(b, LpRmSmLm, true);
  best.tryEverySymmetry(b, LpRmSmRm, true);
  best.tryEverySymmetry(f, LpRmSLmRp, false);  // CCSCC
  // The family is sufficient (Reeds & Shepp 1990, Theorem 1): some word always exists.
  if (best.length() == kNoCandidate)
    throw std::logic_error("Reeds-Shepp: no word fits; this is a bug");
  return best.path();
}

Frame frameOf(const Pose2& from, const Pose2& to, double radius) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double phi = wrapPi(to.yaw - from.yaw);
  const motion::SinCosPair h = motion::pairedSinCos(motion::Pair{from.yaw, phi});
  const double s1 = h.sin[0], c1 = h.cos[0];
  return {(c1 * dx + s1 * dy) / radius, (-s1 * dx + c1 * dy) / radius, phi, h.sin[1], h.cos[1]};
}

}  // namespace

double ReedsSheppPath::length() const {
  double l = 0.0;
  for (int i = 0; i < size; ++i) l += std::abs(lengths[i]);
  return l;
}

std::string ReedsSheppPath::word() const {
  std::string w;
  for (int i = 0; i < size; ++i) {
    w += types[i];
    w += lengths[i] < 0 ? '-' : '+';
  }
  return w;
}

ReedsSheppSolver::ReedsSheppSolver(double turning_radius_m) : radius_(turning_radius_m) {
  if (!std::isfinite(radius_) || radius_ <= 0.0)
    throw InputError("Reeds-Shepp turning radius must be a finite number > 0 m, got " +
                     std::to_string(radius_) + " m");
}

namespace {

// A goal straight ahead or behind up to rounding is reached by the straight; the formulas
// would reject its arcs of -1e-9 (noise over a tiny distance) and pick a cusp word instead.
bool straightLine(const Frame& f, double radius) {
  return std::abs(f.phi) <= kSameState && std::abs(f.y) * radius <= kSameState;
}

}  // namespace

ReedsSheppPath ReedsSheppSolver::shortestPath(const Pose2& from, const Pose2& to) const {
  if (sameState(from, to)) return {{'L', 'S', 'L'}, {0.0, 0.0, 0.0}, 3};
  const Frame f = frameOf(from, to, radius_);
  if (straightLine(f, radius_)) return {{'S'}, {f.x}, 1};
  return solve(f);
}

double ReedsSheppSolver::distance(const Pose2& from, const Pose2& to) const {
  return radius_ * shortestPath(from, to).length();
}

Primitive ReedsSheppSolver::primitive(const Pose2& from, const Pose2& to) const {
  return toPrimitive(from, shortestPath(from, to));
}

Primitive ReedsSheppSolver::toPrimitive(const Pose2& from, const ReedsSheppPath& path) const {
  Primitive p;
  p.start = from;
  p.word = path.word();
  for (int i = 0; i < path.size; ++i) {
    const char type = path.types[i];
    const double curvature = type == 'L' ? 1.0 / radius_ : type == 'R' ? -1.0 / radius_ : 0.0;
    p.segments.push_back({type, curvature, path.lengths[i] * radius_});
  }
  return p;
}

}  // namespace tp

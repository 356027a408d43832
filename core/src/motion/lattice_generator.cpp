#include "tp/motion/lattice_generator.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "tp/diagnostics.hpp"
#include "tp/motion/angle.hpp"
#include "tp/motion/single_turn.hpp"

namespace tp {

namespace {

using motion::kPi;

// Above this the length of a single turn is no longer increasing in both tangent lengths,
// which the window's stopping rule relies on.
constexpr double kMaxTurn = 120.0 * kPi / 180.0;

struct Candidate {
  int ix, iy;
  SingleTurn turn;
};

bool better(const Candidate& a, const Candidate& b) {
  const double la = a.turn.length(), lb = b.turn.length();
  if (la != lb) return la < lb;
  const long long na = 1LL * a.ix * a.ix + 1LL * a.iy * a.iy;
  const long long nb = 1LL * b.ix * b.ix + 1LL * b.iy * b.iy;
  if (na != nb) return na < nb;
  return a.ix != b.ix ? a.ix < b.ix : a.iy < b.iy;
}

// The best lattice end among points whose two tangent lengths lie in [b0, b0 + window], b0
// being the tangent length of the tightest allowed turn.
std::optional<Candidate> scanWindow(double start_yaw, double end_yaw, double res, double r_min,
                                    double b0, double window) {
  const double sx = std::cos(start_yaw), sy = std::sin(start_yaw);
  const double ex = std::cos(end_yaw), ey = std::sin(end_yaw);
  double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
  for (double a : {b0, b0 + window})
    for (double b : {b0, b0 + window}) {
      const double x = a * sx + b * ex, y = a * sy + b * ey;
      lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
      lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
    }
  std::optional<Candidate> best;
  for (int ix = int(std::floor(lo_x / res)); ix <= int(std::ceil(hi_x / res)); ++ix)
    for (int iy = int(std::floor(lo_y / res)); iy <= int(std::ceil(hi_y / res)); ++iy) {
      const auto turn = singleTurn(start_yaw, end_yaw, ix * res, iy * res);
      if (!turn || turn->radius < r_min) continue;
      const Candidate c{ix, iy, *turn};
      if (!best || better(c, *best)) best = c;
    }
  return best;
}

// Longest tangent part a + b(turn/t - 1) of a single turn beyond its tightest version: the
// window must reach it for no point outside to be shorter.
double reachNeeded(const SingleTurn& turn, double b0, double abs_turn) {
  const double t = std::tan(0.5 * abs_turn);
  const double near = turn.radius * t - b0;            // the shorter tangent, beyond b0
  const double far = near + turn.before + turn.after;  // the longer one
  return far + near * (abs_turn / t - 1.0);
}

LatticePrimitive bestTurn(const HeadingSet& headings, int from, int to, double res, double r_min) {
  const double start_yaw = headings.angle(from), end_yaw = headings.angle(to);
  const double abs_turn = std::abs(motion::wrapPi(end_yaw - start_yaw));
  const double b0 = r_min * std::tan(0.5 * abs_turn);
  // A window this wide holds a lattice point (its inscribed circle is wider than a cell).
  double window = 2.0 * res / std::sin(abs_turn);
  std::optional<Candidate> best = scanWindow(start_yaw, end_yaw, res, r_min, b0, window);
  for (int round = 0; round < 12 && !best; ++round) {
    window *= 2.0;
    best = scanWindow(start_yaw, end_yaw, res, r_min, b0, window);
  }
  if (!best) throw std::logic_error("lattice generator: no lattice end found; this is a bug");
  // Every point outside the window is longer than `window` + the tightest turn; widen once if
  // the winner is not shorter than that.
  if (const double need = reachNeeded(best->turn, b0, abs_turn); need > window)
    best = scanWindow(start_yaw, end_yaw, res, r_min, b0, need);
  LatticePrimitive p;
  p.start_heading = from;
  p.end_heading = to;
  p.dx = best->ix;
  p.dy = best->iy;
  p.motion = toPrimitive(best->turn, start_yaw);
  return p;
}

LatticePrimitive straight(const HeadingSet& headings, int h, double res) {
  const auto& dir = headings.direction(h);
  if (!dir)
    throw InputError("heading " + std::to_string(h) + " (" + std::to_string(headings.angle(h)) +
                     " rad) points at no lattice cell, so no straight primitive can end on the "
                     "lattice; use grid-aligned headings");
  LatticePrimitive p;
  p.start_heading = p.end_heading = h;
  p.dx = (*dir)[0];
  p.dy = (*dir)[1];
  p.motion.start = {0.0, 0.0, headings.angle(h)};
  p.motion.word = "S";
  p.motion.segments.push_back({'S', 0.0, res * std::hypot(p.dx, p.dy)});
  return p;
}

}  // namespace

std::vector<LatticePrimitive> generateForwardPrimitives(const HeadingSet& headings,
                                                        double resolution_m,
                                                        double min_turning_radius_m,
                                                        int max_turn_bins) {
  const int n = headings.size();
  if (max_turn_bins < 0 || 2 * max_turn_bins >= n)
    throw InputError("lattice_max_turn_bins " + std::to_string(max_turn_bins) +
                     " is not allowed; allowed [0, " + std::to_string((n - 1) / 2) + "] for " +
                     std::to_string(n) + " headings");
  std::vector<LatticePrimitive> out;
  for (int h = 0; h < n; ++h) {
    for (int delta = -max_turn_bins; delta <= max_turn_bins; ++delta) {
      if (delta == 0) {
        out.push_back(straight(headings, h, resolution_m));
        continue;
      }
      const int to = ((h + delta) % n + n) % n;
      const double turn = std::abs(motion::wrapPi(headings.angle(to) - headings.angle(h)));
      if (turn > kMaxTurn)
        throw InputError("lattice_max_turn_bins " + std::to_string(max_turn_bins) +
                         " turns by up to " + std::to_string(turn * 180.0 / kPi) +
                         " degrees in one primitive; allowed up to 120 degrees");
      out.push_back(bestTurn(headings, h, to, resolution_m, min_turning_radius_m));
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) out[i].id = int(i);
  return out;
}

std::vector<LatticePrimitive> withReverseTwins(const HeadingSet& headings,
                                               std::vector<LatticePrimitive> forward,
                                               bool allows_reverse) {
  if (allows_reverse && !headings.hasOpposites())
    throw InputError("a lattice that reverses needs the opposite of every heading");
  std::vector<LatticePrimitive> out = forward;
  if (allows_reverse) {
    for (const auto& f : forward) {
      // Backing up from the opposite heading traces the same curve: same cell step, headings
      // flipped, curvature and length negated (so an L arc becomes an R one).
      LatticePrimitive r = f;
      r.start_heading = headings.opposite(f.start_heading);
      r.end_heading = headings.opposite(f.end_heading);
      r.motion.start.yaw = headings.angle(r.start_heading);
      r.motion.word.clear();
      for (auto& s : r.motion.segments) {
        s.curvature = -s.curvature;
        s.length = -s.length;
        s.type = s.type == 'L' ? 'R' : s.type == 'R' ? 'L' : 'S';
        r.motion.word += s.type;
        r.motion.word += '-';
      }
      out.push_back(std::move(r));
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) out[i].id = int(i);
  return out;
}

StateLattice generateLattice(const LatticeSpec& spec, double min_turning_radius_m,
                             bool allows_reverse) {
  HeadingSet headings = HeadingSet::gridAligned(spec.heading_bins);
  auto forward = generateForwardPrimitives(headings, spec.resolution_m, min_turning_radius_m,
                                           spec.max_turn_bins);
  auto all = withReverseTwins(headings, std::move(forward), allows_reverse);
  return StateLattice(spec.resolution_m, std::move(headings), min_turning_radius_m, allows_reverse,
                      std::move(all));
}

}  // namespace tp

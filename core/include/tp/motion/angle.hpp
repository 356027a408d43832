#pragma once

#include <cmath>

namespace tp::motion {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

// Maps an angle into [0, 2 pi). A result within `snap` below 2 pi is returned as 0: such values
// are 0 up to rounding, and for an arc length 0 is the shorter, equally exact reading.
inline double mod2Pi(double a, double snap = 1e-12) {
  // Solvers call this with values in (-2 pi, 4 pi) almost always, with random signs: one
  // branch-free shift handles them (a mispredicted branch costs more than the arithmetic, and
  // floor is a library call on baseline x86-64); the general case is the rare fallback.
  double r = a + kTwoPi * (double(a < 0.0) - double(a >= kTwoPi));
  if (!(r >= 0.0 && r < kTwoPi)) r = a - kTwoPi * std::floor(a / kTwoPi);
  return r >= kTwoPi - snap ? 0.0 : r;
}

// Maps an angle into [-pi, pi] (Reeds & Shepp's convention for arc angles).
inline double wrapPi(double a) { return a - kTwoPi * std::nearbyint(a / kTwoPi); }

}  // namespace tp::motion

#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace tp::motion {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

// Maps an angle into [0, 2 pi). A result within `snap` below 2 pi is returned as 0: such values
// are 0 up to rounding, and for an arc length 0 is the shorter, equally exact reading.
inline double mod2Pi(double a, double snap = 1e-12) {
  // Solvers call this with values in (-2 pi, 4 pi) almost always, with random signs: one
  // branch-free shift handles them (a mispredicted branch costs more than the arithmetic, and
  // floor is a library call on baseline x86-64); the general case is the rare fallback. The
  // shift is 2 pi masked by the comparison: GCC compiles double(a < 0) to a branch.
  const auto twoPiIf = [](bool c) {
    return std::bit_cast<double>(-std::uint64_t(c) & std::bit_cast<std::uint64_t>(kTwoPi));
  };
  double r = a + (twoPiIf(a < 0.0) - twoPiIf(a >= kTwoPi));
  if (!(r >= 0.0 && r < kTwoPi)) r = a - kTwoPi * std::floor(a / kTwoPi);
  return r >= kTwoPi - snap ? 0.0 : r;
}

// std::nearbyint in the default rounding mode (ties to even), without its library call
// (baseline x86-64 has no roundsd): below 2^51, adding 1.5 * 2^52 leaves no fraction bits.
inline double nearestInteger(double x) {
  constexpr double kShift = 6755399441055744.0;
  return std::abs(x) < 0x1p51 ? (x + kShift) - kShift : std::nearbyint(x);
}

// Maps an angle into [-pi, pi] (Reeds & Shepp's convention for arc angles).
inline double wrapPi(double a) { return a - kTwoPi * nearestInteger(a / kTwoPi); }

}  // namespace tp::motion

#pragma once

// sin/cos, atan2 and sqrt of two arguments at once, for the steering solvers' inner loop. Each
// lane is accurate to a few 1e-16 absolute (fdlibm's polynomials, which glibc's libm descends
// from too; measured against long double: sin, cos <= 1.2e-16, atan2 <= 3.5e-16), with no
// branch on the data: a solver that needs four angles pays for two kernel calls instead of four
// library calls and their mispredicted branches. The lanes are a GCC vector type (Clang has
// it too), which baseline x86-64 (SSE2) runs as one instruction per operation without any -m
// flag. Without FMA every x86-64 machine rounds alike, so results are deterministic; the
// rounding tricks need IEEE arithmetic as compiled by default (no -ffast-math).
//
// Reduction: Cody & Waite (1980) with pi/2 split in two (fdlibm's pio2_1, pio2_1t). Arguments
// beyond kReducedRange, and non-finite ones, go to the C library (a rare, well predicted branch).
//
// The polynomial coefficients and the split constants are fdlibm's (k_sin.c, k_cos.c, s_atan.c,
// e_rem_pio2.c), which carry this notice:
//   Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//   Developed at SunSoft, a Sun Microsystems, Inc. business.
//   Permission to use, copy, modify, and distribute this software is freely granted, provided
//   that this notice is preserved.

#include <cmath>
#include <cstdint>

namespace tp::motion {

using Pair = double __attribute__((vector_size(16)));
using PairMask = std::int64_t __attribute__((vector_size(16)));

struct SinCosPair {
  Pair sin, cos;
};

namespace paired_trig_detail {

inline Pair select(PairMask m, Pair a, Pair b) {
  return Pair(((PairMask)a & m) | ((PairMask)b & ~m));
}
inline Pair absolute(Pair x) { return Pair((PairMask)x & PairMask{~INT64_MIN, ~INT64_MIN}); }
inline Pair signOf(Pair x) { return Pair((PairMask)x & PairMask{INT64_MIN, INT64_MIN}); }
inline Pair flipSign(Pair x, PairMask sign_bits) { return Pair((PairMask)x ^ sign_bits); }

// |x| up to this is reduced to 2e-20 absolute: k = round(x 2/pi) < 2^17, so k pio2_1 (33
// significant bits) is exact and k times pio2_1t's own rounding (6e-27) stays negligible.
inline constexpr double kReducedRange = 1e5;

// sin(r) and cos(r) on |r| <= pi/4: fdlibm's __kernel_sin and __kernel_cos (error < 2^-58
// relative for the polynomials; cos keeps the rounding of 1 - r^2/2 as a correction term).
// Estrin's scheme instead of Horner's: the same terms in half the dependency depth, since the
// kernels sit on the critical path of a query and each step waits out a multiply's latency.
inline Pair sinKernel(Pair r, Pair z) {
  const Pair z2 = z * z;
  const Pair p = (8.33333333332248946124e-03 + z * -1.98412698298579493134e-04) +
                 z2 * ((2.75573137070700676789e-06 + z * -2.50507602534068634195e-08) +
                       z2 * 1.58969099521155010221e-10);
  return r + (z * r) * (-1.66666666666666324348e-01 + z * p);
}

inline Pair cosKernel(Pair z) {
  const Pair z2 = z * z;
  const Pair p = z * ((4.16666666666666019037e-02 + z * -1.38888888888741095749e-03) +
                      z2 * ((2.48015872894767294178e-05 + z * -2.75573143513906633035e-07) +
                            z2 * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)));
  const Pair hz = 0.5 * z, w = 1.0 - hz;
  return w + (((1.0 - w) - hz) + z * p);
}

// atan(x) on |x| <= tan(pi/8) < 7/16: fdlibm's s_atan.c polynomial (odd and even terms in two
// chains, as there), each chain by Estrin's scheme.
inline Pair atanKernel(Pair x) {
  const Pair z = x * x, w = z * z, w2 = w * w;
  const Pair s1 = z * ((3.33333333333329318027e-01 + w * 1.42857142725034663711e-01) +
                       w2 * ((9.09088713343650656196e-02 + w * 6.66107313738753120669e-02) +
                             w2 * (4.97687799461593236017e-02 + w * 1.62858201153657823623e-02)));
  const Pair s2 = w * ((-1.99999999998764832476e-01 + w * -1.11111104054623557880e-01) +
                       w2 * ((-7.69187620504482999495e-02 + w * -5.83357013379057348645e-02) +
                             w2 * -3.65315727442169155270e-02));
  return x - x * (s1 + s2);
}

}  // namespace paired_trig_detail

// Square roots of both lanes (correctly rounded, like std::sqrt).
inline Pair pairedSqrt(Pair x) {
#if defined(__SSE2__)
  return __builtin_ia32_sqrtpd(x);
#else
  return Pair{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}

// sin and cos of both lanes of x.
inline SinCosPair pairedSinCos(Pair x) {
  using namespace paired_trig_detail;
  if (!(std::abs(x[0]) <= kReducedRange && std::abs(x[1]) <= kReducedRange)) {
    return {Pair{std::sin(x[0]), std::sin(x[1])}, Pair{std::cos(x[0]), std::cos(x[1])}};
  }
  constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  const Pair shifted = x * 6.36619772367581382433e-01 + kShift;  // round(x 2/pi) + shift
  const Pair k = shifted - kShift;
  // Exact subtraction (Sterbenz), then the tail of pi/2: |r| <= pi/4 within 2e-20 + 1 ulp.
  const Pair r = (x - k * 1.57079632673412561417e+00) - k * 6.07710050650619224932e-11;
  const Pair z = r * r;
  const Pair s = sinKernel(r, z), c = cosKernel(z);
  // The quadrant k mod 4 sits in the low bits of `shifted`: odd swaps sin and cos, and the
  // signs follow sin(r + k pi/2).
  const PairMask q = (PairMask)shifted;
  const PairMask swap = -(q & 1);
  const PairMask sin_sign = (q & 2) << 62, cos_sign = ((q + 1) & 2) << 62;
  return {flipSign(select(swap, c, s), sin_sign), flipSign(select(swap, s, c), cos_sign)};
}

// atan2(y, x) of both lanes, in [-pi, pi], within 4e-16 of the true angle of the rounded
// inputs (one rounding of the final sum on top of the polynomial's). atan2(0, 0) is 0 (the C
// library's +-0 or +-pi are as arbitrary for a null vector).
inline Pair pairedAtan2(Pair y, Pair x) {
  using namespace paired_trig_detail;
  const Pair ax = absolute(x), ay = absolute(y);
  const PairMask steep = ay > ax, behind = x < 0.0;
  const Pair hi = select(steep, ay, ax), lo = select(steep, ax, ay);
  // Above tan(pi/8): atan(lo / hi) = pi/4 + atan((lo - hi) / (lo + hi)), so the polynomial
  // only ever sees |t| <= tan(pi/8); one division either way.
  const PairMask upper = lo > 0.41421356237309503 * hi;
  const Pair num = select(upper, lo - hi, lo);
  const Pair den = select(upper, lo + hi, select(hi > 0.0, hi, Pair{1.0, 1.0}));
  const Pair t = num / den;
  // The angle is n pi/4 +- atan(t) for an octant count n in 0..4 (steep: pi/2 - ..., behind
  // the y axis: pi - ...). The double pi/4 has 50 significant bits, so n pi/4 is exact and
  // the sum is rounded once; kPi4Lo is the rest of pi/4.
  constexpr double kPi4 = 7.85398163397448278999e-01, kPi4Lo = 3.06161699786838301793e-17;
  const Pair one{1.0, 1.0}, two{2.0, 2.0};
  const Pair n0 = Pair((PairMask)one & upper) + Pair((PairMask)two & (steep & ~upper));
  const Pair n = n0 + Pair((PairMask)(4.0 - 2.0 * n0) & behind);
  const Pair a = flipSign(atanKernel(t), (steep ^ behind) & PairMask{INT64_MIN, INT64_MIN});
  const Pair angle = n * kPi4 + (a + n * kPi4Lo);
  return Pair((PairMask)angle | (PairMask)signOf(y));
}

// pairedAtan2 for one argument: the same value, for code with one angle at a time.
inline double branchFreeAtan2(double y, double x) {
  return pairedAtan2(Pair{y, 0.0}, Pair{x, 1.0})[0];
}

}  // namespace tp::motion

#include "gaussian_draws.hpp"

#include <array>
#include <cmath>

namespace tp::sim {

namespace {

constexpr int kLayers = 128;
// Doornik (2005), "An improved ziggurat method to generate normal random samples": where the
// tail starts, and the area of each layer (times sqrt(2 pi)).
constexpr double kTailStart = 3.442619855899;
constexpr double kLayerArea = 9.91256303526217e-3;

double density(double x) { return std::exp(-0.5 * x * x); }  // unnormalised

struct Ziggurat {
  std::array<double, kLayers + 1> x;  // right edge of each layer; x[0] is the base's equivalent
  std::array<double, kLayers> ratio;  // x[i + 1] / x[i]: below it a point is inside the curve

  Ziggurat() {
    double f = density(kTailStart);
    x[0] = kLayerArea / f;
    x[1] = kTailStart;
    x[kLayers] = 0;
    for (int i = 2; i < kLayers; ++i) {
      x[i] = std::sqrt(-2 * std::log(kLayerArea / x[i - 1] + f));
      f = density(x[i]);
    }
    for (int i = 0; i < kLayers; ++i) ratio[i] = x[i + 1] / x[i];
  }
};

const Ziggurat& ziggurat() {
  static const Ziggurat z;
  return z;
}

}  // namespace

double GaussianDraws::normal() {
  const Ziggurat& z = ziggurat();
  for (;;) {
    const std::uint64_t bits = rng_();
    const double u = double(bits >> 11) * 0x1.0p-52 - 1.0;  // [-1, 1) from the top 53 bits
    const int layer = int(bits & (kLayers - 1));            // from bits the uniform leaves out
    if (std::abs(u) < z.ratio[layer]) return u * z.x[layer];
    if (layer == 0) return tail(u < 0);
    const double x = u * z.x[layer];
    const double f0 = std::exp(-0.5 * (z.x[layer] * z.x[layer] - x * x));
    const double f1 = std::exp(-0.5 * (z.x[layer + 1] * z.x[layer + 1] - x * x));
    if (f1 + uniform() * (f0 - f1) < 1.0) return x;
  }
}

// Marsaglia's exact sampler for |x| > kTailStart.
double GaussianDraws::tail(bool negative) {
  double x, y;
  do {
    x = std::log(1.0 - uniform()) / kTailStart;  // 1 - uniform() is in (0, 1]
    y = std::log(1.0 - uniform());
  } while (-2 * y < x * x);
  return negative ? x - kTailStart : kTailStart - x;
}

}  // namespace tp::sim

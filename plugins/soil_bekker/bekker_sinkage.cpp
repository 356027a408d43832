#include "bekker_sinkage.hpp"

#include <algorithm>
#include <cmath>

namespace tp::soil {

std::optional<SinkageModel> sinkageModelFromString(const std::string& s) {
  if (s == "paper") return SinkageModel::paper;
  if (s == "bekker") return SinkageModel::bekker;
  if (s == "exact") return SinkageModel::exact;
  return std::nullopt;
}

std::optional<std::string> checkSoil(const BekkerSoil& soil, double b) {
  if (!std::isfinite(soil.k_c) || !std::isfinite(soil.k_phi) || !std::isfinite(soil.n))
    return "parameters must be finite";
  if (soil.k_c < 0.0 || soil.k_phi < 0.0) return "k_c and k_phi must not be negative";
  if (!(soil.n > 0.0) || soil.n >= 2.0)
    return "n must be in (0, 2): the rigid-wheel model diverges at n = 2 (got n = " +
           std::to_string(soil.n) + ")";
  if (soil.k_c + b * soil.k_phi <= 0.0) return "k_c + b k_phi must be positive";
  return std::nullopt;
}

namespace {
// sqrt(pi) Gamma(n+1) / (2 Gamma(n+3/2)), i.e. B(n+1, 1/2) / 2, via lgamma for stability.
double rimIntegral(double n) {
  return 0.5 * std::sqrt(M_PI) * std::exp(std::lgamma(n + 1.0) - std::lgamma(n + 1.5));
}
}  // namespace

double sinkage(const BekkerSoil& s, const RigidWheel& w, SinkageModel model) {
  const double stiffness = s.k_c + w.width * s.k_phi;  // (k_c/b + k_phi) b
  const double d = 2.0 * w.radius;
  const double exponent = 1.0 / (s.n + 0.5);
  switch (model) {
    case SinkageModel::paper:
      return std::pow(w.load / (stiffness * std::sqrt(d)), exponent);
    case SinkageModel::bekker:
      return std::pow(3.0 * w.load / ((3.0 - s.n) * stiffness * std::sqrt(d)), exponent);
    case SinkageModel::exact:
      return std::pow(w.load / (rimIntegral(s.n) * stiffness * std::sqrt(d)), exponent);
  }
  return NAN;
}

double soilCost(double z, double radius) { return std::min(1.0, z / radius); }

std::array<BekkerSoil, 8> marginCorners(const BekkerSoil& s, const SoilMargins& m) {
  std::array<BekkerSoil, 8> out;
  for (int i = 0; i < 8; ++i)
    out[i] = {s.k_c * (i & 1 ? 1.0 + m.k_c : 1.0 - m.k_c),
              s.k_phi * (i & 2 ? 1.0 + m.k_phi : 1.0 - m.k_phi),
              s.n * (i & 4 ? 1.0 + m.n : 1.0 - m.n)};
  return out;
}

double worstCaseSinkage(const BekkerSoil& soil, const RigidWheel& wheel, SinkageModel model,
                        const SoilMargins& margins) {
  double worst = 0.0;
  for (const BekkerSoil& c : marginCorners(soil, margins)) {
    // A corner outside the model's domain cannot be evaluated; n >= 2 means unbounded sinkage.
    if (checkSoil(c, wheel.width)) return INFINITY;
    worst = std::max(worst, sinkage(c, wheel, model));
  }
  return worst;
}

}  // namespace tp::soil

#pragma once

#include <array>
#include <optional>
#include <string>

namespace tp::soil {

// Bekker pressure-sinkage parameters, SI: p = (k_c / b + k_phi) z^n with k_c in N/m^(n+1),
// k_phi in N/m^(n+2). Any consistent unit system works (the cost z/R is dimensionless).
struct BekkerSoil {
  double k_c = 0.0;
  double k_phi = 0.0;
  double n = 1.0;
};

struct RigidWheel {
  double load = 0.0;    // W, per wheel [N]
  double radius = 0.0;  // R [m]
  double width = 0.0;   // b [m]
};

// How the static rigid-wheel sinkage is computed (SPEC §3):
//  paper:  z = [W / ((k_c/b + k_phi) b sqrt(2R))]^(1/(n+1/2))    (peak pressure over the chord)
//  bekker: z = [3W / ((3-n)(k_c + b k_phi) sqrt(D))]^(2/(2n+1))   (classical, Bekker/Wong)
//  exact:  the rim integral, I(n) = sqrt(pi) Gamma(n+1) / (2 Gamma(n+3/2)) in place of (3-n)/3
enum class SinkageModel { paper, bekker, exact };

std::optional<SinkageModel> sinkageModelFromString(const std::string& s);

// Empty when the soil is usable, otherwise why not (n >= 2, negative moduli, k_c + b k_phi <= 0).
std::optional<std::string> checkSoil(const BekkerSoil& soil, double tyre_width);

// Static sinkage z [m]. Precondition: checkSoil() passed and the wheel is positive.
double sinkage(const BekkerSoil& soil, const RigidWheel& wheel, SinkageModel model);

// C_soil = min(1, z / R).
double soilCost(double z, double radius);

// Relative margins of the +-box around the nominal parameters (SPEC §3: 0.2 each).
struct SoilMargins {
  double k_c = 0.2;
  double k_phi = 0.2;
  double n = 0.2;
};

// The 8 corners of the margin box. Corners with n >= 2 (outside the model) are skipped by the
// caller.
std::array<BekkerSoil, 8> marginCorners(const BekkerSoil& soil, const SoilMargins& m);

// The worst (largest) sinkage over the corners of the margin box: the UCB of SPEC §3. The
// maximum of C_soil over the box sits at a corner because C_soil is monotone in each parameter.
double worstCaseSinkage(const BekkerSoil& soil, const RigidWheel& wheel, SinkageModel model,
                        const SoilMargins& margins);

}  // namespace tp::soil

#pragma once

namespace tp::sim {

// Static sinkage z of a rigid wheel (radius R, width b, load W) in a Bekker soil
// (k_c, k_phi, n), the `exact` model of SPEC §3: the pressure (k_c/b + k_phi) z(x)^n integrated
// over the front half of the contact chord, z(x) = z - x^2 / D, gives
// W = (k_c + b k_phi) sqrt(D) I(n) z^(n + 1/2), I(n) = sqrt(pi) Gamma(n+1) / (2 Gamma(n+3/2)).
// The judge's own implementation: the planner's soil plugin is not linked into the judge.
// Returns +inf outside the model's domain (n <= 0 or n >= 2, or no stiffness).
double rigidWheelSinkage(double load_n, double radius_m, double width_m, double k_c, double k_phi,
                         double n);

}  // namespace tp::sim

#include "rigid_wheel_sinkage.hpp"

#include <cmath>
#include <limits>

namespace tp::sim {

double rigidWheelSinkage(double load_n, double radius_m, double width_m, double k_c, double k_phi,
                         double n) {
  const double stiffness = k_c + width_m * k_phi;
  if (!(n > 0.0 && n < 2.0) || !(stiffness > 0.0)) return std::numeric_limits<double>::infinity();
  const double rim = std::sqrt(M_PI) * std::tgamma(n + 1.0) / (2.0 * std::tgamma(n + 1.5));
  const double diameter = 2.0 * radius_m;
  return std::pow(load_n / (stiffness * std::sqrt(diameter) * rim), 1.0 / (n + 0.5));
}

}  // namespace tp::sim

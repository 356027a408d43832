#include "tp/geometry/pose.hpp"

#include <cmath>

namespace tp {

double wrapAngle(double a) {
  const double two_pi = 2.0 * M_PI;
  double r = std::fmod(a + M_PI, two_pi);
  if (r < 0) r += two_pi;
  return r - M_PI;
}

}  // namespace tp

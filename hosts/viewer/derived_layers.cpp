#include "derived_layers.hpp"

#include <algorithm>
#include <cmath>

#include "rigid_wheel_sinkage.hpp"
#include "sim_world.hpp"

namespace tp::viewer {

namespace {

// dh/di along one axis at cell i of n, with the spacing of the difference taken.
double derivative(double before, double here, double after, int i, int n, double spacing) {
  if (n < 2) return 0.0;
  if (i == 0) return (after - here) / spacing;
  if (i == n - 1) return (here - before) / spacing;
  return (after - before) / (2.0 * spacing);
}

}  // namespace

FloatLayer slopeAngle(const TerrainMap& map) {
  const FloatLayer& h = map.floatLayer(layers::kElevation);
  const int nx = h.nx(), ny = h.ny();
  const double d = map.geometry().resolution();
  FloatLayer slope(nx, ny, kUnknown);
  auto at = [&](int ix, int iy) {
    return double(h(std::clamp(ix, 0, nx - 1), std::clamp(iy, 0, ny - 1)));
  };
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const double gx = derivative(at(ix - 1, iy), at(ix, iy), at(ix + 1, iy), ix, nx, d);
      const double gy = derivative(at(ix, iy - 1), at(ix, iy), at(ix, iy + 1), iy, ny, d);
      // Unknown ground has no slope; NaN also propagates through the differences.
      if (std::isnan(h(ix, iy))) continue;
      slope(ix, iy) = float(std::atan(std::hypot(gx, gy)));
    }
  return slope;
}

FloatLayer trueSinkageRatio(const TerrainMap& truth, const Vehicle& vehicle) {
  const FloatLayer& k_c = truth.floatLayer(layers::kTrueKc);
  const FloatLayer& k_phi = truth.floatLayer(layers::kTrueKphi);
  const FloatLayer& n = truth.floatLayer(layers::kTrueN);
  FloatLayer ratio(k_c.nx(), k_c.ny(), kUnknown);
  const double load = vehicle.wheelLoadN(), radius = vehicle.wheel_radius_m;
  // Soil patches are contiguous, so neighbouring cells mostly repeat the last parameters.
  float last[3] = {kUnknown, kUnknown, kUnknown};
  float last_ratio = kUnknown;
  for (std::size_t i = 0; i < ratio.data().size(); ++i) {
    const float p[3] = {k_c.data()[i], k_phi.data()[i], n.data()[i]};
    if (std::isnan(p[0]) || std::isnan(p[1]) || std::isnan(p[2])) continue;
    if (p[0] != last[0] || p[1] != last[1] || p[2] != last[2]) {
      last_ratio = float(
          sim::rigidWheelSinkage(load, radius, vehicle.tyre_width_m, p[0], p[1], p[2]) / radius);
      std::copy(p, p + 3, last);
    }
    ratio.data()[i] = last_ratio;
  }
  return ratio;
}

}  // namespace tp::viewer

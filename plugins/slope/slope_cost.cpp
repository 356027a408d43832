#include "slope_cost.hpp"

#include <cmath>

#include "tp/plugins/plugin_export.hpp"

namespace tp::plugins {

namespace {
constexpr const char* kLethalLayer = "lethal_slope";

// d h / d(axis) at index i of a line of n samples spaced `step`: centred where both neighbours
// are known, one-sided where only one is, NaN where neither is.
template <class At>
double derivative(At at, int i, int n, double step) {
  const double here = at(i);
  const double prev = i > 0 ? at(i - 1) : NAN;
  const double next = i + 1 < n ? at(i + 1) : NAN;
  if (!std::isnan(prev) && !std::isnan(next)) return (next - prev) / (2.0 * step);
  if (!std::isnan(next)) return (next - here) / step;
  if (!std::isnan(prev)) return (here - prev) / step;
  return NAN;
}
}  // namespace

ParamSchema SlopeCost::schema() {
  return {
      numberParam("tau_slope", 1.0, "1", 1e-6, 100.0,
                  "saturation of the slope cost: c_slope = min(|grad h|, tau_slope)"),
      numberParam("lethal_slope_rad", 0.7, "rad", 0.0, 1.5,
                  "a cell steeper than this is lethal (atan |grad h| > lethal_slope_rad)"),
  };
}

void SlopeCost::configure(const PluginContext& context) {
  tau_ = context.params.number("tau_slope");
  lethal_gradient_ = std::tan(context.params.number("lethal_slope_rad"));
}

CostTermLayers SlopeCost::layers() const {
  // fuse weight alpha_fuse = 1.5 (SPEC §3): c_total = 1.5 c_slope + c_soil
  return {{layers::kElevation}, {layers::kCSlope, kLethalLayer}, kLethalLayer, layers::kCSlope, 1.5};
}

void SlopeCost::update(TerrainMap& map, const CellRegion& region) {
  const FloatLayer& h = map.floatLayer(layers::kElevation);
  FloatLayer& cost = map.addFloatLayer(layers::kCSlope);
  FloatLayer& lethal = map.addFloatLayer(kLethalLayer, 0.0f);
  const double step = map.geometry().resolution();
  const int nx = h.nx(), ny = h.ny();
  for (int iy = region.iy0; iy < region.iy1; ++iy) {
    for (int ix = region.ix0; ix < region.ix1; ++ix) {
      if (std::isnan(h(ix, iy))) {
        cost(ix, iy) = kUnknown;
        lethal(ix, iy) = 0.0f;
        continue;
      }
      const double gx = derivative([&](int i) { return double(h(i, iy)); }, ix, nx, step);
      const double gy = derivative([&](int j) { return double(h(ix, j)); }, iy, ny, step);
      // With no known neighbour along an axis the slope is not observable: unknown, not flat.
      const double g = std::hypot(gx, gy);
      if (std::isnan(g)) {
        cost(ix, iy) = kUnknown;
        lethal(ix, iy) = 0.0f;
        continue;
      }
      cost(ix, iy) = float(std::min(g, tau_));
      lethal(ix, iy) = g > lethal_gradient_ ? 1.0f : 0.0f;
    }
  }
}

}  // namespace tp::plugins

TP_PLUGIN(tp::CostTerm, tp::plugins::SlopeCost, "slope", "1.0.0",
          "slope magnitude from centred differences, saturated at tau_slope")

// A complete cost-term plugin: terrain roughness as the absolute deviation of each cell's
// elevation from the mean of its 3x3 neighbourhood, saturated at `saturation_m`.
// docs/writing-a-plugin.md walks through it line by line.
#include <cmath>

#include "tp/plugins/plugin_export.hpp"

namespace example {

class RoughnessCost final : public tp::CostTerm {
 public:
  // The parameters users may set in YAML, with unit, range and a one-line doc. The host checks
  // them before configure() is called, so configure() can trust them.
  static tp::ParamSchema schema() {
    return {tp::numberParam("saturation_m", 0.05, "m", 1e-4, 10.0,
                            "deviation from the local mean that costs 1")};
  }

  void configure(const tp::PluginContext& context) override {
    saturation_ = context.params.number("saturation_m");
  }

  // What it reads and writes: the host orders terms by this and recomputes only what changed.
  tp::CostTermLayers layers() const override { return {{"elevation"}, {"c_roughness"}, ""}; }
  int reach() const override { return 1; }  // a 3x3 stencil

  void update(tp::TerrainMap& map, const tp::CellRegion& region) override {
    const tp::FloatLayer& h = map.floatLayer("elevation");
    tp::FloatLayer& out = map.addFloatLayer("c_roughness");
    for (int iy = region.iy0; iy < region.iy1; ++iy)
      for (int ix = region.ix0; ix < region.ix1; ++ix) out(ix, iy) = cost(h, ix, iy);
  }

 private:
  float cost(const tp::FloatLayer& h, int ix, int iy) const {
    double sum = 0;
    int n = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = ix + dx, y = iy + dy;
        if (x < 0 || y < 0 || x >= h.nx() || y >= h.ny() || std::isnan(h(x, y))) continue;
        sum += h(x, y), ++n;
      }
    if (std::isnan(h(ix, iy))) return tp::kUnknown;  // unknown stays unknown
    return float(std::min(1.0, std::abs(h(ix, iy) - sum / n) / saturation_));
  }

  double saturation_ = 0.05;
};

}  // namespace example

TP_PLUGIN(tp::CostTerm, example::RoughnessCost, "roughness", "0.1.0",
          "deviation of the elevation from its 3x3 mean")

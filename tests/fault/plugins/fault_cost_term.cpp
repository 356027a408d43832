// A cost term that fails in the way its `fault` parameter names: it throws in configure(),
// writes NaN costs, returns NaN from a per-pose evaluation, or throws on a map change (an
// update of less than the whole map, i.e. after the pipeline was assembled).
#include <cmath>
#include <stdexcept>

#include "tp/plugins/plugin_export.hpp"

namespace {

constexpr const char* kLayer = "c_fault";

class FaultCostTerm final : public tp::CostTerm {
 public:
  static tp::ParamSchema schema() {
    return {tp::stringParam(
        "fault", std::string("none"), "how this term fails",
        {"none", "throw_configure", "nan_cost", "nan_pose_cost", "throw_map_change"})};
  }
  void configure(const tp::PluginContext& c) override {
    fault_ = c.params.string("fault");
    if (fault_ == "throw_configure") throw std::runtime_error("fault_cost_term: injected fault");
  }
  tp::CostTermLayers layers() const override {
    return {{tp::layers::kElevation}, {kLayer}, "", kLayer, 1.0};
  }
  void update(tp::TerrainMap& map, const tp::CellRegion& region) override {
    if (fault_ == "throw_map_change" && region != map.geometry().full())
      throw std::runtime_error("fault_cost_term: injected fault on a map change");
    tp::FloatLayer& cost = map.addFloatLayer(kLayer, 0.0f);
    const float v = fault_ == "nan_cost" ? NAN : 0.0f;
    for (int iy = region.iy0; iy < region.iy1; ++iy)
      for (int ix = region.ix0; ix < region.ix1; ++ix) cost(ix, iy) = v;
  }
  bool isPoseTerm() const override { return fault_ == "nan_pose_cost"; }
  tp::PoseTermResult evaluatePose(const tp::TerrainMap&, const tp::OrientedPose&) const override {
    return {NAN, false, ""};
  }

 private:
  std::string fault_;
};

}  // namespace

TP_PLUGIN(tp::CostTerm, FaultCostTerm, "fault_cost_term", "0.0.1", "fails on purpose (tests)")

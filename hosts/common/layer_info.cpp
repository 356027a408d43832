#include "layer_info.hpp"

#include <map>

#include "tp/cost/cost_model.hpp"
#include "tp/map/terrain_map.hpp"

namespace tp::hosts {

std::string LayerInfo::label() const {
  return unit.empty() ? meaning + " [unit not known]" : meaning + " [" + unit + "]";
}

LayerInfo layerInfo(const std::string& layer) {
  // The standard layers (SPEC §2-3) and the lethal masks of the built-in cost terms.
  static const std::map<std::string, LayerInfo> known{
      {layers::kElevation, {"elevation", "m"}},
      {layers::kOccupancy, {"occupancy: 1 obstacle, 0 free", "1"}},
      {layers::kSoilLabel, {"soil class", ""}},
      {layers::kCSoil, {"soil cost C_soil = min(1, z/R), nominal", "1"}},
      {layers::kCSoilUcb, {"soil cost C_soil, upper bound over the ± margin box", "1"}},
      {layers::kCSlope, {"slope cost C_slope = min(|∇h|, τ_slope)", "1"}},
      {layers::kCTotal, {"fused cost C_total = Σ fuse weight · term cost", "1"}},
      {kLethalLayer, {"lethal: 1 = cell inadmissible", "1"}},
      {"lethal_soil", {"soil lethal: UCB z/R ≥ sinkage_limit", "1"}},
      {"lethal_slope", {"slope lethal: slope > lethal_slope_rad", "1"}},
  };
  auto it = known.find(layer);
  return it != known.end() ? it->second : LayerInfo{layer, ""};
}

}  // namespace tp::hosts

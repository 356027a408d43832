#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tp/map/terrain_map.hpp"
#include "tp/plugins/cost_term.hpp"

namespace tp {

struct CostTermInstance {
  std::string name;
  double weight = 1.0;       // lambda in J(e)
  double fuse_weight = 1.0;  // factor in c_total
  std::shared_ptr<CostTerm> term;
};

// How the term layers are fused into `c_total` and the `lethal` mask (SPEC §3).
struct FusionParams {
  double c_high = 1.0;        // c_total >= c_high is lethal
  double unknown_cost = 0.5;  // c_total of a cell whose cost terms are unknown (NaN)
};

inline constexpr const char* kLethalLayer = "lethal";

// The cost terms of a pipeline, run in dependency order (a term after every term that writes a
// layer it reads) over only what a map change touches: Nav2's bounds-then-costs pass, with the
// layer graph of mesh_navigation's layer manager.
class CostModel {
 public:
  CostModel() = default;
  // Throws InputError on a dependency cycle, a layer written by two terms, or an input layer
  // that neither the map nor an earlier term provides.
  CostModel(std::vector<CostTermInstance> terms, const TerrainMap& map, FusionParams fusion = {});

  const std::vector<CostTermInstance>& terms() const { return terms_; }  // in run order
  // Layers that some term's lethal test writes (their union is the lethal mask).
  std::vector<std::string> lethalLayers() const;

  const FusionParams& fusion() const { return fusion_; }
  // Raster terms (not pose terms) with the layer each contributes to J(e).
  std::vector<const CostTermInstance*> rasterTerms() const;
  std::vector<const CostTermInstance*> poseTerms() const;
  const CostTermLayers& layersOf(std::size_t term_index) const { return layers_[term_index]; }

  // Recomputes every term whose inputs are dirty, over the dirty region grown by its reach,
  // then fuses c_total = sum(fuse_weight * cost layer) (+inf on obstacles) and the lethal mask
  // (any term's lethal test, an obstacle, or c_total >= c_high) over what changed, rectangle by
  // rectangle. Returns, per written layer, the regions that were recomputed. Dirty records of
  // the layers involved are consumed.
  RegionChanges update(TerrainMap& map);
  // Recomputes everything (a new map).
  RegionChanges updateAll(TerrainMap& map);

 private:
  void fuse(TerrainMap& map, const CellRegion& region) const;

  std::vector<CostTermInstance> terms_;
  std::vector<CostTermLayers> layers_;  // parallel to terms_
  FusionParams fusion_;
};

}  // namespace tp

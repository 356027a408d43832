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
  double weight = 1.0;
  std::shared_ptr<CostTerm> term;
};

// The cost terms of a pipeline, run in dependency order (a term after every term that writes a
// layer it reads) over only what a map change touches: Nav2's bounds-then-costs pass, with the
// layer graph of mesh_navigation's layer manager.
class CostModel {
 public:
  CostModel() = default;
  // Throws InputError on a dependency cycle, a layer written by two terms, or an input layer
  // that neither the map nor an earlier term provides.
  CostModel(std::vector<CostTermInstance> terms, const TerrainMap& map);

  const std::vector<CostTermInstance>& terms() const { return terms_; }  // in run order
  // Layers that some term's lethal test writes (their union is the lethal mask).
  std::vector<std::string> lethalLayers() const;

  // Recomputes every term whose inputs are dirty, over the dirty region grown by its reach, and
  // returns, per written layer, the region that was recomputed. Dirty records of the layers
  // involved are consumed.
  std::map<std::string, CellRegion> update(TerrainMap& map);
  // Recomputes everything (a new map).
  std::map<std::string, CellRegion> updateAll(TerrainMap& map);

 private:
  std::vector<CostTermInstance> terms_;
  std::vector<CostTermLayers> layers_;  // parallel to terms_
};

}  // namespace tp

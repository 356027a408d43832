#pragma once

#include <string>
#include <vector>

#include "tp/geometry/pose.hpp"
#include "tp/map/terrain_map.hpp"
#include "tp/plugins/plugin_context.hpp"

namespace tp {

// The layers a cost term reads and writes. The cost model orders terms so that a term runs after
// every term that writes what it reads (mesh_navigation's layer manager), and rejects cycles and
// inputs nobody provides at wiring time.
struct CostTermLayers {
  std::vector<std::string> reads;
  std::vector<std::string> writes;
  std::string lethal;  // layer (1 = lethal, 0 = not) this term writes its hard test to; "" none
  std::string cost;    // layer whose value enters J(e) (times the term's weight) and c_total
  double fuse_weight = 1.0;  // its factor in c_total (alpha_fuse = 1.5 for slope, SPEC §3)
};

// The result of a heading-dependent term (attitude) at one pose.
struct PoseTermResult {
  double cost = 0.0;
  bool lethal = false;
  std::string reason;  // why lethal, e.g. "pitch 0.61 rad > pitch_limit 0.52 rad"
};

// A term of the terrain cost (soil, slope, attitude, ...). Lifecycle, after Nav2's costmap
// Layer: configure() once with validated parameters; then, for each map change, the cost model
// grows the dirty region by reach() (bounds) and calls update() on it (costs); pose terms are
// then bound to the map (bindMap) and evaluated per pose.
class CostTerm {
 public:
  virtual ~CostTerm();  // out of line: the vtable lives in tp_core

  virtual void configure(const PluginContext& context) = 0;
  virtual CostTermLayers layers() const = 0;
  // How far (in cells) an output cell depends on its inputs: 1 for a 3x3 stencil.
  virtual int reach() const { return 0; }
  // Recompute every layer in writes() over `region` (already clipped to the map).
  virtual void update(TerrainMap& map, const CellRegion& region) = 0;

  // Problems worth telling the user that are not errors (e.g. sinkage outside the model's
  // small-sinkage range). The host prints them once after an update.
  virtual std::vector<std::string> warnings() const { return {}; }

  // Heading-dependent terms are evaluated per pose by the edge evaluator, not as a raster.
  virtual bool isPoseTerm() const { return false; }
  // Called by the cost model after each update, before any evaluatePose() on `map`: a pose term
  // may keep references to the layers it reads (a per-pose layer lookup by name would dominate
  // its cost). The map outlives the binding until the next bindMap().
  virtual void bindMap(const TerrainMap& /*map*/) {}
  virtual PoseTermResult evaluatePose(const TerrainMap& /*map*/,
                                      const OrientedPose& /*pose*/) const {
    return {};
  }
};

}  // namespace tp

#pragma once

// A flat, obstacle-free 40 m x 24 m world with the Jackal on the Dubins lattice, assembled
// from a config whose plugin sections the fault tests choose; the registry holds the build's
// plugins and the fault plugins (tests/fault/plugins).
#include <cmath>
#include <string>

#include "test_support.hpp"
#include "tp/pipeline/hybrid_pipeline.hpp"

namespace tp::fault {

inline void addFaultPluginDirs(PluginRegistry& registry) {
  registry.addDirectory(test::pluginDir());
  registry.addDirectory(TP_FAULT_PLUGIN_DIR);
}

// `sections`: cost_terms:, global_planner: and local_repairer: lines.
inline std::string faultConfig(const std::string& sections) {
  return "seed: 7\nvehicle: {include: " + test::sourceDir() +
         "/configs/vehicles/jackal.yaml}\n"
         "map: {type: synthetic, cells_x: 400, cells_y: 240, resolution_m: 0.1, "
         "amplitude_m: 0.0, obstacle_density: 0.0}\n"
         "primitives: {type: dubins, lattice_resolution_m: 0.5, heading_bins: 16}\n" +
         sections;
}

struct FaultWorld {
  test::TempDir dir;
  std::filesystem::path file;
  AssembledPipeline p;
  explicit FaultWorld(const std::string& sections) {
    file = dir.write("fault.yaml", faultConfig(sections));
    PluginRegistry registry;
    addFaultPluginDirs(registry);
    p = assemblePipeline(loadPipelineConfig(file, registry), registry);
  }
  // Marks the cells within `radius` of (x, y) occupied; returns the change.
  MapChange post(double x, double y, double radius) {
    FloatLayer& occ = p.map->floatLayer(layers::kOccupancy);
    const GridGeometry& g = p.map->geometry();
    CellRegion touched;
    for (int iy = 0; iy < g.ny(); ++iy)
      for (int ix = 0; ix < g.nx(); ++ix) {
        const Eigen::Vector2d c = g.cellCenter({ix, iy});
        if (std::hypot(c.x() - x, c.y() - y) > radius + 0.5 * g.resolution()) continue;
        occ(ix, iy) = 1.0f;
        touched = touched.united(CellRegion::cell({ix, iy}));
      }
    return {layers::kOccupancy, touched};
  }
  // Raises the elevation of one cell by 1 mm: a map change that every term reading
  // elevation recomputes.
  MapChange bump(int ix, int iy) {
    p.map->floatLayer(layers::kElevation)(ix, iy) += 0.001f;
    return {layers::kElevation, CellRegion::cell({ix, iy})};
  }
};

inline const Pose2 kStart{3, 12, 0}, kGoal{37, 12, 0};

// Budgets no test machine can run out of: what happens must not depend on its speed.
inline HybridParams generousBudgets() {
  HybridParams p;
  p.repair_time_s = p.reseed_time_s = p.repair_slice_s = 60.0;
  return p;
}

inline double minDistance(const Path& path, double x, double y) {
  double d = INFINITY;
  for (const auto& q : path) d = std::min(d, std::hypot(q.pose.x - x, q.pose.y - y));
  return d;
}

}  // namespace tp::fault

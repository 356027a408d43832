#include "tp/cost/lattice_edge_costs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "test_support.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"

namespace tp {
namespace {

// A 40 m x 40 m synthetic world with relief, soil patches and posts (2 % of the cells), all
// three cost terms (soil, slope, attitude), the Jackal and the 0.5 m x 16 heading Dubins
// lattice.
// `origin`: the map's, as YAML ("[0, 0]" puts lattice states on exactly represented corners).
AssembledPipeline assemble(const test::TempDir& dir, double map_resolution,
                           const std::string& origin = "[0, 0]") {
  dir.write("vehicle.yaml", test::fileText(std::filesystem::path(test::sourceDir()) / "configs" /
                                           "vehicles" / "jackal.yaml"));
  const int cells = int(std::lround(40.0 / map_resolution));
  const auto file = dir.write(
      "config.yaml",
      "seed: 5\nvehicle: {include: vehicle.yaml}\n"
      "map: {type: synthetic, origin: " +
          origin + ", cells_x: " + std::to_string(cells) + ", cells_y: " + std::to_string(cells) +
          ", resolution_m: " + std::to_string(map_resolution) +
          ", amplitude_m: 0.5, wavelength_m: 20.0, obstacle_density: 0.02}\n"
          "cost_terms: [{type: soil_bekker, table: " +
          test::sourceDir() +
          "/configs/soils/paper.yaml}, {type: slope}, {type: attitude}]\n"
          "primitives: {type: dubins, lattice_resolution_m: 0.5, heading_bins: 16}\n");
  PluginRegistry registry;
  registry.addDirectory(test::pluginDir());
  return assemblePipeline(loadPipelineConfig(file, registry), registry);
}

// Random lattice edges anywhere on the map (the border and the posts included): the stencil's
// J must be the evaluator's to 1e-12 relative, +inf exactly when the evaluator rejects.
void expectSameAsEvaluator(const AssembledPipeline& p, const LatticeEdgeCosts& costs, int edges,
                           std::uint64_t seed) {
  const StateLattice& l = p.primitives->lattice();
  const GridGeometry& g = p.map->geometry();
  std::mt19937_64 rng(seed);
  const int x0 = int(std::floor(g.origin().x() / l.resolution())),
            y0 = int(std::floor(g.origin().y() / l.resolution()));
  const int nx = int(g.nx() * g.resolution() / l.resolution());
  const int ny = int(g.ny() * g.resolution() / l.resolution());
  std::uniform_int_distribution<int> ix(x0 - 1, x0 + nx + 1), iy(y0 - 1, y0 + ny + 1);
  std::uniform_int_distribution<std::size_t> prim(0, l.primitives().size() - 1);
  int finite = 0, lethal = 0;
  for (int i = 0; i < edges; ++i) {
    const LatticePrimitive& pr = l.primitives()[prim(rng)];
    const LatticeState s{ix(rng), iy(rng), pr.start_heading};
    const double expect = p.evaluator->evaluate(l.motion(s, pr)).cost;
    const double got = costs.cost(s, pr);
    if (std::isinf(expect)) {
      ++lethal;
      ASSERT_TRUE(std::isinf(got)) << "primitive " << pr.id << " at " << s.ix << ", " << s.iy;
      continue;
    }
    ++finite;
    ASSERT_NEAR(got, expect, 1e-12 * expect)
        << "primitive " << pr.id << " at " << s.ix << ", " << s.iy;
  }
  EXPECT_GT(finite, edges / 4);
  EXPECT_GT(lethal, edges / 50);  // the border and the posts are exercised
}

TEST(LatticeEdgeCosts, EqualsTheEvaluatorOnRandomEdgesOfARealisticWorld) {
  test::TempDir dir;
  AssembledPipeline p = assemble(dir, 0.1);
  const LatticeEdgeCosts costs(p.primitives->lattice(), *p.evaluator);
  ASSERT_TRUE(costs.commensurate());
  std::printf("%zu of %zu primitives have a stencil\n", costs.stencilPrimitives(),
              p.primitives->lattice().primitives().size());
  // Lattice states are cell corners: the primitives along grid lines or tangent to them at
  // their ends (those starting or ending at an axis-parallel heading) have stencils too, since
  // cellSpans makes their partition position-independent.
  EXPECT_GE(costs.stencilPrimitives(), p.primitives->lattice().primitives().size() * 9 / 10);
  expectSameAsEvaluator(p, costs, 20000, 1);
  EXPECT_GT(costs.fastEvaluations(), 20000u / 4);
}

TEST(LatticeEdgeCosts, EqualsTheEvaluatorWhereTheMapsCornersCarryRounding) {
  // -20.3 and -7.1 are whole numbers of cells from 0, so lattice states are still corners, but
  // no binary fraction: a corner's world coordinates, and so which side of a grid line a path
  // along it falls on, are rounding. The stencil, built at one corner, must hold at all.
  test::TempDir dir;
  AssembledPipeline p = assemble(dir, 0.1, "[-20.3, -7.1]");
  const LatticeEdgeCosts costs(p.primitives->lattice(), *p.evaluator);
  ASSERT_TRUE(costs.commensurate());
  EXPECT_GE(costs.stencilPrimitives(), p.primitives->lattice().primitives().size() * 9 / 10);
  expectSameAsEvaluator(p, costs, 20000, 4);
}

TEST(LatticeEdgeCosts, FollowsMapChanges) {
  test::TempDir dir;
  AssembledPipeline p = assemble(dir, 0.1);
  LatticeEdgeCosts costs(p.primitives->lattice(), *p.evaluator);
  // New posts and a raised hill in the middle of the map, through the pipeline's update.
  const GridGeometry& g = p.map->geometry();
  const CellRegion r = g.regionOf({15.0, 15.0}, {25.0, 25.0});
  auto& occ = p.map->floatLayer(layers::kOccupancy);
  auto& h = p.map->floatLayer(layers::kElevation);
  for (int iy = r.iy0; iy < r.iy1; ++iy)
    for (int ix = r.ix0; ix < r.ix1; ++ix) {
      if ((ix * 7 + iy * 13) % 97 == 0) occ(ix, iy) = 1.0f;
      h(ix, iy) += 0.02f * float(ix - r.ix0);
    }
  p.map->markDirty(layers::kOccupancy, r);
  p.map->markDirty(layers::kElevation, r);
  applyMapChanges(p);
  costs.refreshLayers();
  expectSameAsEvaluator(p, costs, 5000, 2);
}

TEST(LatticeEdgeCosts, FallsBackWhenTheResolutionsAreNotCommensurate) {
  test::TempDir dir;
  AssembledPipeline p = assemble(dir, 0.2);  // 0.5 m lattice on 0.2 m cells: 2.5 cells
  const LatticeEdgeCosts costs(p.primitives->lattice(), *p.evaluator);
  EXPECT_FALSE(costs.commensurate());
  EXPECT_EQ(costs.stencilPrimitives(), 0u);
  expectSameAsEvaluator(p, costs, 2000, 3);
  EXPECT_EQ(costs.fastEvaluations(), 0u);
}

}  // namespace
}  // namespace tp

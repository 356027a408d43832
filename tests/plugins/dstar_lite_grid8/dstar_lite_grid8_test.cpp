#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "grid8_graph.hpp"
#include "test_support.hpp"
#include "tp/motion/primitive_sampler.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"
#include "tp/search/dstar_lite.hpp"
#include "tp/search/grid8_oracle.hpp"

namespace tp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct RandomGrid {
  int nx, ny;
  std::vector<char> cells;
  bool blocked(CellIndex c) const {
    return c.ix < 0 || c.iy < 0 || c.ix >= nx || c.iy >= ny || cells[c.iy * nx + c.ix];
  }
};

// The path the engine reads off must be a legal 8-connected path (no corner cutting) of its cost.
void checkPath(search::DStarLite<grid8::Grid8Graph>& d, grid8::Grid8Graph& g,
               const RandomGrid& grid, const std::map<std::pair<int, int>, double>& goals,
               double expect, double cell, const std::string& where) {
  const auto path = d.extractPath();
  if (!(expect < kInf)) {
    ASSERT_TRUE(path.empty()) << where;
    return;
  }
  ASSERT_FALSE(path.empty()) << where;
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const CellIndex a = g.cell(path[i]), b = g.cell(path[i + 1]);
    const int dx = b.ix - a.ix, dy = b.iy - a.iy;
    ASSERT_TRUE(std::abs(dx) <= 1 && std::abs(dy) <= 1 && (dx || dy)) << where;
    ASSERT_FALSE(grid.blocked(a) || grid.blocked(b)) << where;
    if (dx && dy) {
      ASSERT_FALSE(grid.blocked({a.ix + dx, a.iy}) || grid.blocked({a.ix, a.iy + dy}))
          << where << ": corner cut";
    }
    sum += (dx && dy ? std::sqrt(2.0) : 1.0) * cell;
  }
  const CellIndex last = g.cell(path.back());
  ASSERT_TRUE(goals.count({last.ix, last.iy})) << where;
  EXPECT_NEAR(sum + goals.at({last.ix, last.iy}), expect, 1e-9 * expect) << where;
}

TEST(DStarLiteGrid8, AgreesWithPlainDijkstraOnRandomGridsAfterChanges) {
  std::mt19937 rng(8);
  int checked = 0, reachable = 0;
  for (int trial = 0; trial < 400; ++trial) {
    RandomGrid grid;
    grid.nx = std::uniform_int_distribution<int>(3, 24)(rng);
    grid.ny = std::uniform_int_distribution<int>(3, 24)(rng);
    const double density = std::uniform_real_distribution<double>(0.0, 0.4)(rng);
    for (int i = 0; i < grid.nx * grid.ny; ++i)
      grid.cells.push_back(std::bernoulli_distribution(density)(rng));
    std::uniform_int_distribution<int> cx(0, grid.nx - 1), cy(0, grid.ny - 1);
    auto freeCell = [&]() -> CellIndex {
      for (int k = 0; k < 1000; ++k) {
        const CellIndex c{cx(rng), cy(rng)};
        if (!grid.blocked(c)) return c;
      }
      grid.cells[0] = 0;
      return {0, 0};
    };
    const double cell = 0.1;
    // A window that covers the grid (a smaller one in every third trial).
    const double radius = trial % 3 ? 100.0 : std::uniform_real_distribution<double>(2, 12)(rng);
    const CellIndex start = freeCell();
    grid8::Grid8Graph g(
        grid.nx, grid.ny, cell, [&](CellIndex c) { return grid.blocked(c); }, start, radius);
    search::DStarLite<grid8::Grid8Graph> d(g);
    d.reset(*g.vertex(start));
    std::map<std::pair<int, int>, double> goals;
    auto setGoal = [&](CellIndex c, double t) {
      const auto v = g.vertex(c);
      if (!v) return;
      if (t < kInf)
        goals[{c.ix, c.iy}] = t;
      else
        goals.erase({c.ix, c.iy});
      d.setTerminal(*v, t);
    };
    for (int k = 0; k < 2; ++k) setGoal(freeCell(), 0.1 * double(rng() % 20));
    for (int batch = 0; batch < 5; ++batch) {
      const std::string where =
          "trial " + std::to_string(trial) + " batch " + std::to_string(batch);
      d.computeShortestPath();
      std::vector<search::GridGoal> og;
      for (const auto& [c, t] : goals)
        if (!grid.blocked({c.first, c.second})) og.push_back({{c.first, c.second}, t});
      const CellIndex s = g.cell(d.start());
      const auto o = search::grid8Dijkstra(
          grid.nx, grid.ny, cell, [&](CellIndex c) { return grid.blocked(c); }, s, og,
          [&](CellIndex c) { return g.contains(c); });
      // A goal on a blocked cell is unreachable for both; a blocked start reaches nothing.
      const double expect = grid.blocked(s) ? kInf : o.cost;
      if (expect < kInf)
        ASSERT_NEAR(d.startCost(), expect, 1e-9 * expect) << where;
      else
        ASSERT_EQ(d.startCost(), kInf) << where;
      auto live = goals;
      for (auto it = live.begin(); it != live.end();)
        it = grid.blocked({it->first.first, it->first.second}) ? live.erase(it) : std::next(it);
      checkPath(d, g, grid, live, expect, cell, where);
      ++checked;
      reachable += expect < kInf;
      // Move to a free cell nearby or along the path, then flip some cells.
      const auto path = d.extractPath();
      CellIndex next = path.size() > 1 && rng() % 2 ? g.cell(path[1]) : freeCell();
      if (auto v = g.vertex(next)) d.moveStart(*v);
      std::vector<CellRegion> changed;
      for (int k = std::uniform_int_distribution<int>(1, 6)(rng); k > 0; --k) {
        const CellIndex c{cx(rng), cy(rng)};
        if (c == g.cell(d.start())) continue;
        grid.cells[c.iy * grid.nx + c.ix] ^= 1;
        changed.push_back(CellRegion::cell(c));
        // Overlapping regions (one per layer from the cost model) must not confuse it.
        if (rng() % 2) changed.push_back(CellRegion::cell(c).grown(1));
      }
      g.refresh(changed,
                [&](auto u, auto v, double a, double b) { d.edgeCostChanged(u, v, a, b); });
      if (rng() % 4 == 0) setGoal(freeCell(), 0.1 * double(rng() % 20));
    }
  }
  EXPECT_GT(reachable, checked / 4);
  EXPECT_LT(reachable, checked);
}

using test::kVehicle;

AssembledPipeline assembleGrid8Pipeline(const test::TempDir& dir, const std::string& extra = "") {
  dir.write("vehicle.yaml", kVehicle);
  const auto file = dir.write(
      "config.yaml",
      "seed: 3\nvehicle: {include: vehicle.yaml}\n"
      "map: {type: synthetic, cells_x: 200, cells_y: 200, resolution_m: 0.1, amplitude_m: 0.0, "
      "obstacle_density: 0.02}\n"
      "cost_terms: [{type: slope}]\n"
      "local_repairer: {type: dstar_lite_grid8, horizon_m: 6" +
          extra + "}\n");
  PluginRegistry registry;
  registry.addDirectory(test::pluginDir());
  return assemblePipeline(loadPipelineConfig(file, registry), registry);
}

TEST(DStarLiteGrid8, PluginRepairsAroundANewObstacleLikeTheOracle) {
  test::TempDir dir;
  AssembledPipeline p = assembleGrid8Pipeline(dir);
  const GridGeometry& g = p.map->geometry();
  auto& occ = p.map->floatLayer(layers::kOccupancy);
  // Clear a corridor for the backbone, y = 10 m, from x = 2 m to 18 m.
  for (int ix = 0; ix < 200; ++ix)
    for (int iy = 95; iy < 105; ++iy) occ(ix, iy) = 0.0f;
  p.map->markDirty(layers::kOccupancy, g.full());
  applyMapChanges(p);
  const Path backbone = samplePrimitive({{2.0, 10.0, 0.0}, "S", {{'S', 0.0, 16.0}}, 0.0}, 0.05);
  p.local_repairer->setBackbone(backbone, backbone.back().pose);
  const Pose2 vehicle{4.0, 10.0, 0.0};
  ASSERT_TRUE(p.local_repairer->repair({vehicle, {}}).status.ok());
  // A 0.5 m obstacle on the backbone 3 m ahead.
  const CellRegion post = g.regionOf({6.8, 9.8}, {7.2, 10.2});
  for (int iy = post.iy0; iy < post.iy1; ++iy)
    for (int ix = post.ix0; ix < post.ix1; ++ix) occ(ix, iy) = 1.0f;
  p.map->markDirty(layers::kOccupancy, post);
  const std::vector<CellRegion> changed = distinctRegions(applyMapChanges(p));
  p.local_repairer->onMapUpdate(changed);
  const RepairResult r = p.local_repairer->repair({vehicle, {}});
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.stats.at("restarted"), 0.0);
  EXPECT_GT(r.stats.at("updated_cells"), 0.0);  // the first search read the backbone's cells
  // The oracle on the same rules, from the map's layers directly.
  const auto& lethal = p.map->floatLayer(kLethalLayer);
  auto blocked = [&](CellIndex c) { return occ[c] >= 0.5f || lethal[c] >= 0.5f; };
  const CellIndex start = *g.cellAt(vehicle.position());
  std::vector<search::GridGoal> goals;
  bool clear = true;
  for (std::size_t i = backbone.size(); i-- > 40;) {  // sample 40 is x = 4 m
    const CellIndex c = g.cellAtUnchecked(backbone[i].pose.position());
    clear = clear && !blocked(c);
    if (clear) goals.push_back({c, backbone.back().s - backbone[i].s});
  }
  const double radius = 6.0 / g.resolution();  // horizon_m in cells, as the plugin's window
  const auto o = search::grid8Dijkstra(g.nx(), g.ny(), g.resolution(), blocked, start, goals,
                                       [&](CellIndex c) {
                                         const double dx = c.ix - start.ix, dy = c.iy - start.iy;
                                         return dx * dx + dy * dy <= radius * radius;
                                       });
  ASSERT_TRUE(o.found());
  EXPECT_NEAR(r.stats.at("total_cost"), o.cost, 1e-9 * o.cost);
  // The detour: cell centres, each step to a free 8-neighbour without corner cutting, headings
  // along the segments, ending on the backbone beyond the post.
  double len = 0.0;
  for (std::size_t i = 0; i + 1 < r.detour.size(); ++i) {
    const CellIndex a = g.cellAtUnchecked(r.detour[i].pose.position());
    const CellIndex b = g.cellAtUnchecked(r.detour[i + 1].pose.position());
    ASSERT_LE(std::max(std::abs(a.ix - b.ix), std::abs(a.iy - b.iy)), 1);
    EXPECT_FALSE(blocked(a) || blocked(b));
    if (a.ix != b.ix && a.iy != b.iy) {
      EXPECT_FALSE(blocked({b.ix, a.iy}) || blocked({a.ix, b.iy}));
    }
    const double d = (r.detour[i + 1].pose.position() - r.detour[i].pose.position()).norm();
    EXPECT_NEAR(r.detour[i].pose.yaw,
                std::atan2(r.detour[i + 1].pose.y - r.detour[i].pose.y,
                           r.detour[i + 1].pose.x - r.detour[i].pose.x),
                1e-12);
    len += d;
  }
  EXPECT_NEAR(len, r.cost, 1e-9 * r.cost);
  EXPECT_GT(backbone[r.rejoin_index].pose.x, 7.2);
  EXPECT_EQ(g.cellAtUnchecked(r.detour.back().pose.position()),
            g.cellAtUnchecked(backbone[r.rejoin_index].pose.position()));
}

TEST(DStarLiteGrid8, TypedOutcomesAndBadParameters) {
  test::TempDir dir;
  AssembledPipeline p = assembleGrid8Pipeline(dir);
  EXPECT_EQ(p.local_repairer->repair({{5, 10, 0}, {}}).status.outcome, PlanOutcome::invalid_input);
  const Path backbone = samplePrimitive({{2.0, 10.0, 0.0}, "S", {{'S', 0.0, 16.0}}, 0.0}, 0.05);
  p.local_repairer->setBackbone(backbone, backbone.back().pose);
  EXPECT_EQ(p.local_repairer->repair({{-1, 10, 0}, {}}).status.outcome, PlanOutcome::start_off_map);
  try {
    assembleGrid8Pipeline(dir, ", inflation_m: -1");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inflation_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tp

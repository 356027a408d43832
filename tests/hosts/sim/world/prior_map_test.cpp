#include "prior_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <set>

#include "world_test_util.hpp"

namespace tp::sim {
namespace {

using test::expectInputError;

// Mean of the true elevation over the block [bx k, ...) x [by k, ...), straight from the layer.
double blockMean(const FloatLayer& z, int k, int bx, int by) {
  double sum = 0.0;
  int cells = 0;
  for (int iy = by * k; iy < std::min(z.ny(), (by + 1) * k); ++iy)
    for (int ix = bx * k; ix < std::min(z.nx(), (bx + 1) * k); ++ix, ++cells) sum += z(ix, iy);
  return sum / cells;
}

PriorParams prior(double resolution_m, double fraction = 0.5) {
  PriorParams p;
  p.resolution_m = resolution_m;
  p.obstacle_fraction = fraction;
  return p;
}

TEST(PriorMap, ElevationEqualsTheBlockMeanAtBlockCentres) {
  const SimWorld w = test::makeWorld(test::smallWorld(2), 1);  // 203 x 151: partial blocks
  const FloatLayer& z = w.map().floatLayer(layers::kElevation);
  const int k = 5;  // 0.5 m blocks: odd, so every block centre is a cell centre
  const TerrainMap m = makePriorMap(w, prior(0.5), 1);
  const FloatLayer& p = m.floatLayer(layers::kElevation);
  for (int by = 0; by * k < z.ny(); ++by)
    for (int bx = 0; bx * k < z.nx(); ++bx) {
      const int x1 = std::min(z.nx(), (bx + 1) * k), y1 = std::min(z.ny(), (by + 1) * k);
      if ((x1 - bx * k) % 2 == 0 || (y1 - by * k) % 2 == 0) continue;  // centre between cells
      const int cx = (bx * k + x1 - 1) / 2, cy = (by * k + y1 - 1) / 2;
      ASSERT_NEAR(p(cx, cy), blockMean(z, k, bx, by), 1e-5) << bx << "," << by;
    }
}

TEST(PriorMap, ElevationIsSmoothWithoutBlockSteps) {
  const SimWorld w = test::makeWorld(test::smallWorld(2), 1);
  const FloatLayer& z = w.map().floatLayer(layers::kElevation);
  const int k = 20;  // the default 2 m at 0.1 m
  const TerrainMap m = makePriorMap(w, PriorParams{}, 1);
  const FloatLayer& p = m.floatLayer(layers::kElevation);
  // Largest jump between neighbouring block means: what a block-constant map would step by.
  double block_step = 0.0;
  const int nbx = (z.nx() + k - 1) / k, nby = (z.ny() + k - 1) / k;
  for (int by = 0; by < nby; ++by)
    for (int bx = 0; bx < nbx; ++bx) {
      if (bx + 1 < nbx)
        block_step =
            std::max(block_step, std::abs(blockMean(z, k, bx + 1, by) - blockMean(z, k, bx, by)));
      if (by + 1 < nby)
        block_step =
            std::max(block_step, std::abs(blockMean(z, k, bx, by + 1) - blockMean(z, k, bx, by)));
    }
  ASSERT_GT(block_step, 0.05);
  // Bilinear between centres at least (k + last block) / 2 cells apart: steps of at most
  // block_step / that spacing (the last blocks here are 3 and 11 cells wide).
  const double min_spacing = (k + 3) / 2.0;
  double cell_step = 0.0;
  for (int iy = 0; iy < z.ny(); ++iy)
    for (int ix = 0; ix < z.nx(); ++ix) {
      if (ix + 1 < z.nx())
        cell_step = std::max(cell_step, double(std::abs(p(ix + 1, iy) - p(ix, iy))));
      if (iy + 1 < z.ny())
        cell_step = std::max(cell_step, double(std::abs(p(ix, iy + 1) - p(ix, iy))));
    }
  EXPECT_LE(cell_step, block_step / min_spacing + 1e-5);
  EXPECT_LT(cell_step, 0.25 * block_step);
  // Even blocks have their centre between four cells: bilinear there is the mean, up to the
  // kink of the interpolant over half a cell.
  for (int by = 0; by + 1 < nby; ++by)
    for (int bx = 0; bx + 1 < nbx; ++bx) {
      const Eigen::Vector2d c =
          w.geometry().cellCenter({bx * k, by * k}) +
          Eigen::Vector2d::Constant((k - 1) * 0.5 * w.geometry().resolution());
      ASSERT_NEAR(m.sampleBilinear(layers::kElevation, c), blockMean(z, k, bx, by),
                  block_step / k + 1e-5);
    }
}

TEST(PriorMap, SoilIsTheBlockMajorityAndOnlyPriorLayersExist) {
  const SimWorld w = test::makeWorld(test::smallWorld(4), 1);
  const LabelLayer& truth = w.map().labelLayer(layers::kSoilLabel);
  const int k = 10;
  const TerrainMap m = makePriorMap(w, prior(1.0), 1);
  EXPECT_EQ(m.layerNames(), (std::vector<std::string>{"elevation", "occupancy", "soil_label"}));
  EXPECT_EQ(m.geometry(), w.geometry());
  const LabelLayer& soil = m.labelLayer(layers::kSoilLabel);
  EXPECT_EQ(soil.legend, truth.legend);
  std::set<std::int32_t> seen;
  for (int by = 0; by * k < truth.ny(); ++by)
    for (int bx = 0; bx * k < truth.nx(); ++bx) {
      std::vector<int> count(truth.legend.size(), 0);
      for (int iy = by * k; iy < std::min(truth.ny(), (by + 1) * k); ++iy)
        for (int ix = bx * k; ix < std::min(truth.nx(), (bx + 1) * k); ++ix) ++count[truth(ix, iy)];
      const std::int32_t label = soil(bx * k, by * k);
      seen.insert(label);
      ASSERT_EQ(count[label], *std::max_element(count.begin(), count.end()));
      for (int iy = by * k; iy < std::min(truth.ny(), (by + 1) * k); ++iy)
        for (int ix = bx * k; ix < std::min(truth.nx(), (bx + 1) * k); ++ix)
          ASSERT_EQ(soil(ix, iy), label);
    }
  EXPECT_GE(seen.size(), 3u);
}

// 8-connected obstacles by union-find: an implementation independent of the library's.
struct Obstacles {
  std::vector<int> root;  // per cell, -1 if free
  int count = 0;
};

Obstacles unionFind(const FloatLayer& occ) {
  const int nx = occ.nx(), ny = occ.ny();
  std::vector<int> parent(std::size_t(nx) * ny);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int a) {
    return parent[a] == a ? a : parent[a] = find(parent[a]);
  };
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      if (occ(ix, iy) != 1.0f) continue;
      for (auto [dx, dy] : {std::pair{1, 0}, {-1, 1}, {0, 1}, {1, 1}}) {
        const int jx = ix + dx, jy = iy + dy;
        if (jx < 0 || jx >= nx || jy >= ny || occ(jx, jy) != 1.0f) continue;
        parent[find(iy * nx + ix)] = find(jy * nx + jx);
      }
    }
  Obstacles out;
  out.root.assign(parent.size(), -1);
  for (int c = 0; c < int(parent.size()); ++c)
    if (occ.data()[c] == 1.0f) {
      out.root[c] = find(c);
      out.count += out.root[c] == c ? 1 : 0;
    }
  return out;
}

TEST(PriorMap, KeepsTheConfiguredFractionOfWholeObstacles) {
  const SimWorld w = test::makeWorld(test::smallWorld(7), 1);
  const FloatLayer& truth = w.map().floatLayer(layers::kOccupancy);
  const Obstacles all = unionFind(truth);
  ASSERT_GE(all.count, 30);
  for (double fraction : {0.0, 0.3, 0.5, 1.0}) {
    const TerrainMap m = makePriorMap(w, prior(2.0, fraction), 5);
    const FloatLayer& occ = m.floatLayer(layers::kOccupancy);
    // Each true obstacle is either wholly in the prior or not at all.
    std::map<int, std::set<float>> by_obstacle;
    for (std::size_t c = 0; c < truth.data().size(); ++c) {
      if (all.root[c] < 0) {
        ASSERT_EQ(occ.data()[c], 0.0f) << "no obstacle where the truth has none";
      } else {
        by_obstacle[all.root[c]].insert(occ.data()[c]);
      }
    }
    int kept = 0;
    for (const auto& [root, values] : by_obstacle) {
      ASSERT_EQ(values.size(), 1u) << "obstacle split between known and unknown";
      kept += *values.begin() == 1.0f ? 1 : 0;
    }
    EXPECT_EQ(kept, int(std::llround(fraction * all.count))) << fraction;
  }
}

TEST(PriorMap, ObstacleChoiceFollowsTheSeed) {
  const SimWorld w = test::makeWorld(test::smallWorld(7), 1);
  auto occupancy = [&](std::uint64_t run_seed, std::int64_t seed = -1) {
    PriorParams p;
    p.seed = seed;
    return makePriorMap(w, p, run_seed).floatLayer(layers::kOccupancy).data();
  };
  EXPECT_EQ(occupancy(1), occupancy(1));
  EXPECT_NE(occupancy(1), occupancy(2));
  EXPECT_EQ(occupancy(1, 9), occupancy(2, 9));  // its own seed overrides the run's
}

TEST(PriorMap, BadParametersAreNamed) {
  const SimWorld w = test::makeWorld(test::smallWorld(1, 60, 40), 1);
  expectInputError([&] { makePriorMap(w, prior(0.25), 1); },
                   {"prior.resolution_m", "whole multiple", "0.1"});
  expectInputError([&] { makePriorMap(w, prior(2.0, 1.5), 1); }, {"obstacle_fraction"});
  Diagnostics diags;
  const PriorParams d = PriorParams::fromParams(test::section("{}", PriorParams::schema(), diags));
  EXPECT_DOUBLE_EQ(d.resolution_m, 2.0);
  EXPECT_DOUBLE_EQ(d.obstacle_fraction, 0.5);
  EXPECT_EQ(d.seed, -1);
  test::section("{obstacle_fraction: 1.5}", PriorParams::schema(), diags);
  test::section("{resolution: 2.0}", PriorParams::schema(), diags);
  ASSERT_EQ(diags.size(), 2u);
  EXPECT_NE(diags.errors()[0].str().find("obstacle_fraction"), std::string::npos) << diags.str();
  EXPECT_NE(diags.errors()[1].str().find("resolution_m"), std::string::npos) << diags.str();
}

}  // namespace
}  // namespace tp::sim

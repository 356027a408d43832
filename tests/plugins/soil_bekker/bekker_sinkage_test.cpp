#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bekker_sinkage.hpp"

namespace tp::soil {
namespace {

struct Case {
  BekkerSoil soil;
  RigidWheel wheel;
};

// Random but physically sensible soils and wheels (sinkage well below 1 m).
std::vector<Case> randomCases(int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> kc(0.0, 5e4), kphi(2e5, 5e6), n(0.3, 1.5);
  std::uniform_real_distribution<double> load(20.0, 3000.0), radius(0.08, 0.5), width(0.03, 0.35);
  std::vector<Case> out;
  for (int i = 0; i < count; ++i)
    out.push_back({{kc(rng), kphi(rng), n(rng)}, {load(rng), radius(rng), width(rng)}});
  return out;
}

TEST(BekkerSinkage, ClassicalEqualsTheRimIntegralAtNEqualsOne) {
  for (auto c : randomCases(500, 1)) {
    c.soil.n = 1.0;
    const double b = sinkage(c.soil, c.wheel, SinkageModel::bekker);
    EXPECT_NEAR(sinkage(c.soil, c.wheel, SinkageModel::exact), b, 1e-12 * b);
  }
}

TEST(BekkerSinkage, PaperOverClassicalIsTheClosedFormFactor) {
  for (const auto& c : randomCases(500, 2)) {
    const double ratio = sinkage(c.soil, c.wheel, SinkageModel::paper) /
                         sinkage(c.soil, c.wheel, SinkageModel::bekker);
    EXPECT_NEAR(ratio, std::pow((3.0 - c.soil.n) / 3.0, 1.0 / (c.soil.n + 0.5)), 1e-12);
  }
  const BekkerSoil loam{1e3, 1.8e6, 1.0};
  const RigidWheel w{41.7, 0.098, 0.04};
  EXPECT_NEAR(sinkage(loam, w, SinkageModel::paper) / sinkage(loam, w, SinkageModel::bekker), 0.763,
              1e-3);  // SPEC §3: "0.76 at n = 1"
}

// The worked values of ../shared/data/terramechanics/values.md §E (computed there from the
// closed form by someone else): dry sand (LLL) under W = 5000 N, D = 0.8 m, b = 0.25 m.
TEST(BekkerSinkage, MatchesTheIndependentlyComputedWorkedExamples) {
  const BekkerSoil dry_sand{0.99e3, 1528.43e3, 1.1}, lete{102e3, 5301e3, 0.79};
  EXPECT_NEAR(sinkage(dry_sand, {5000, 0.4, 0.25}, SinkageModel::bekker), 0.094744, 1e-6);
  EXPECT_NEAR(sinkage(dry_sand, {1000, 0.25, 0.15}, SinkageModel::bekker), 0.055166, 1e-6);
  EXPECT_NEAR(sinkage(lete, {5000, 0.4, 0.25}, SinkageModel::bekker), 0.017256, 1e-6);
  EXPECT_NEAR(sinkage({1.37e3, 8.14e5, 1.0}, {64.68, 0.09, 0.11}, SinkageModel::bekker), 0.018496,
              1e-6);
}

TEST(BekkerSinkage, MonotoneInEveryParameter) {
  for (auto model : {SinkageModel::paper, SinkageModel::bekker, SinkageModel::exact})
    for (const auto& c : randomCases(300, 3)) {
      const double z = sinkage(c.soil, c.wheel, model);
      const double cost = soilCost(z, c.wheel.radius);
      auto with = [&](auto edit) {
        Case d = c;
        edit(d);
        return sinkage(d.soil, d.wheel, model);
      };
      EXPECT_LT(with([](Case& d) { d.soil.k_c = d.soil.k_c * 1.1 + 1.0; }), z);
      EXPECT_LT(with([](Case& d) { d.soil.k_phi *= 1.1; }), z);
      EXPECT_LT(with([](Case& d) { d.wheel.width *= 1.1; }), z);
      EXPECT_GT(with([](Case& d) { d.wheel.load *= 1.1; }), z);
      EXPECT_GT(with([](Case& d) { d.soil.n *= 1.05; }), z);
      Case bigger = c;
      bigger.wheel.radius *= 1.1;
      EXPECT_LT(sinkage(bigger.soil, bigger.wheel, model), z);
      if (cost < 1.0) {
        EXPECT_LT(soilCost(sinkage(bigger.soil, bigger.wheel, model), bigger.wheel.radius), cost);
      }
    }
}

TEST(BekkerSinkage, ScalingLaws) {
  for (const auto& c : randomCases(300, 4)) {
    const double n = c.soil.n, z = sinkage(c.soil, c.wheel, SinkageModel::bekker);
    for (double lambda : {0.5, 2.0, 3.7}) {
      RigidWheel heavy = c.wheel, big = c.wheel;
      heavy.load *= lambda;
      big.radius *= lambda;
      EXPECT_NEAR(sinkage(c.soil, heavy, SinkageModel::bekker),
                  z * std::pow(lambda, 2 / (2 * n + 1)), 1e-12 * z * lambda);
      EXPECT_NEAR(sinkage(c.soil, big, SinkageModel::bekker),
                  z * std::pow(lambda, -1 / (2 * n + 1)), 1e-12 * z);
    }
  }
}

TEST(BekkerSinkage, TheCostIsTheSameInMillimetres) {
  for (const auto& c : randomCases(300, 5)) {
    const double n = c.soil.n;
    // k_c [N/m^(n+1)] -> [N/mm^(n+1)], k_phi [N/m^(n+2)] -> [N/mm^(n+2)], lengths in mm.
    const BekkerSoil mm{c.soil.k_c * std::pow(1e-3, n + 1), c.soil.k_phi * std::pow(1e-3, n + 2),
                        n};
    const RigidWheel wheel_mm{c.wheel.load, c.wheel.radius * 1e3, c.wheel.width * 1e3};
    for (auto model : {SinkageModel::paper, SinkageModel::bekker, SinkageModel::exact}) {
      const double si = soilCost(sinkage(c.soil, c.wheel, model), c.wheel.radius);
      EXPECT_NEAR(soilCost(sinkage(mm, wheel_mm, model), wheel_mm.radius), si, 1e-12);
    }
  }
}

TEST(BekkerSinkage, CostIsBoundedAndTheUpperBoundDominates) {
  for (const auto& c : randomCases(500, 6)) {
    for (auto model : {SinkageModel::paper, SinkageModel::bekker, SinkageModel::exact}) {
      const double z = sinkage(c.soil, c.wheel, model);
      const double cost = soilCost(z, c.wheel.radius);
      EXPECT_GE(cost, 0.0);
      EXPECT_LE(cost, 1.0);
      EXPECT_GE(worstCaseSinkage(c.soil, c.wheel, model, {}), z);
    }
  }
}

TEST(BekkerSinkage, TheMaximumOverTheMarginBoxSitsAtTheSoftCorner) {
  for (const auto& c : randomCases(40, 7)) {
    double best = -1;
    int bi = -1, bj = -1, bk = -1;
    for (int i = 0; i <= 10; ++i)
      for (int j = 0; j <= 10; ++j)
        for (int k = 0; k <= 10; ++k) {
          const BekkerSoil s{c.soil.k_c * (0.8 + 0.04 * i), c.soil.k_phi * (0.8 + 0.04 * j),
                             c.soil.n * (0.8 + 0.04 * k)};
          const double z = sinkage(s, c.wheel, SinkageModel::bekker);
          if (z > best) best = z, bi = i, bj = j, bk = k;
        }
    EXPECT_EQ(bi, 0);   // 0.8 k_c
    EXPECT_EQ(bj, 0);   // 0.8 k_phi
    EXPECT_EQ(bk, 10);  // 1.2 n
    EXPECT_NEAR(worstCaseSinkage(c.soil, c.wheel, SinkageModel::bekker, {}), best, 1e-12 * best);
  }
}

TEST(BekkerSinkage, RejectsSoilsOutsideTheModel) {
  EXPECT_TRUE(checkSoil({1e3, 1e6, 2.0}, 0.1));
  EXPECT_TRUE(checkSoil({-1.0, 1e6, 1.0}, 0.1));
  EXPECT_TRUE(checkSoil({1e3, -1e6, 1.0}, 0.1));
  EXPECT_TRUE(checkSoil({0.0, 0.0, 1.0}, 0.1));
  EXPECT_FALSE(checkSoil({0.0, 5e5, 1.0}, 0.1));  // gravel: k_c = 0 is fine
  // A margin box that reaches n >= 2 has no finite upper bound.
  EXPECT_TRUE(
      std::isinf(worstCaseSinkage({1e3, 1e6, 1.8}, {50, 0.1, 0.05}, SinkageModel::bekker, {})));
}

}  // namespace
}  // namespace tp::soil

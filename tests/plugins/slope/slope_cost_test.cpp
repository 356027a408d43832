#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp {
namespace {

class SlopeCostTest : public ::testing::Test {
 protected:
  std::shared_ptr<CostTerm> make(double tau = 1.0, double lethal = 0.7) {
    registry_.addDirectory(test::pluginDir());
    auto t = registry_.create<CostTerm>("slope");
    PluginContext c;
    c.params = ParamValues::defaultsOf(registry_.find(PluginKind::cost_term, "slope")->params);
    c.params.set("tau_slope", tau);
    c.params.set("lethal_slope_rad", lethal);
    t->configure(c);
    return t;
  }

  template <class F>
  static TerrainMap terrain(double res, int n, F height) {
    TerrainMap m(GridGeometry({-n * res / 2, -n * res / 2}, res, n, n));
    auto& h = m.addFloatLayer(layers::kElevation);
    for (int iy = 0; iy < n; ++iy)
      for (int ix = 0; ix < n; ++ix) {
        const auto p = m.geometry().cellCenter({ix, iy});
        h(ix, iy) = float(height(p.x(), p.y()));
      }
    return m;
  }

  PluginRegistry registry_;
};

TEST_F(SlopeCostTest, ExactOnPlanesIncludingBordersAndSaturates) {
  auto slope = make(10.0);
  for (auto [a, b] : {std::pair{0.1, -0.2}, {0.5, 0.3}, {-0.05, 0.0}}) {
    TerrainMap m = terrain(0.5, 20, [&](double x, double y) { return a * x + b * y; });
    slope->update(m, m.geometry().full());
    for (float v : m.floatLayer(layers::kCSlope).data()) EXPECT_NEAR(v, std::hypot(a, b), 2e-5);
  }
  auto saturating = make(0.2);
  TerrainMap m = terrain(0.5, 10, [](double x, double) { return 0.5 * x; });
  saturating->update(m, m.geometry().full());
  for (float v : m.floatLayer(layers::kCSlope).data()) EXPECT_FLOAT_EQ(v, 0.2f);
}

TEST_F(SlopeCostTest, CentredErrorOnAGaussianHillShrinksFourfoldPerHalving) {
  auto slope = make(100.0);
  auto hill = [](double x, double y) { return 2.0 * std::exp(-(x * x + y * y) / 8.0); };
  auto gradNorm = [](double x, double y) {
    const double h = 2.0 * std::exp(-(x * x + y * y) / 8.0);
    return std::hypot(-x / 4.0 * h, -y / 4.0 * h);
  };
  // Error at the same interior world points (away from borders, where one-sided differences
  // are only first order) for cell sizes 0.4 and 0.2 m.
  auto maxError = [&](double res) {
    const int n = int(std::lround(16.0 / res));
    TerrainMap m = terrain(res, n, hill);
    slope->update(m, m.geometry().full());
    double err = 0;
    for (int iy = n / 4; iy < 3 * n / 4; ++iy)
      for (int ix = n / 4; ix < 3 * n / 4; ++ix) {
        const auto p = m.geometry().cellCenter({ix, iy});
        err =
            std::max(err, std::abs(m.floatLayer(layers::kCSlope)(ix, iy) - gradNorm(p.x(), p.y())));
      }
    return err;
  };
  const double ratio = maxError(0.4) / maxError(0.2);
  EXPECT_NEAR(ratio, 4.0, 0.2) << "second-order convergence expected";
}

TEST_F(SlopeCostTest, OneSidedNextToUnknownAndUnknownWhereUnobservable) {
  auto slope = make(10.0);
  TerrainMap m = terrain(1.0, 8, [](double x, double y) { return 0.3 * x + 0.1 * y; });
  auto& h = m.floatLayer(layers::kElevation);
  h(4, 4) = kUnknown;
  slope->update(m, m.geometry().full());
  const auto& c = m.floatLayer(layers::kCSlope);
  EXPECT_TRUE(std::isnan(c(4, 4)));
  EXPECT_NEAR(c(3, 4), std::hypot(0.3, 0.1), 1e-5);  // one-sided in x next to the hole
  EXPECT_NEAR(c(4, 3), std::hypot(0.3, 0.1), 1e-5);
}

TEST_F(SlopeCostTest, LethalAboveTheSlopeLimit) {
  auto slope = make(1.0, std::atan(0.4));
  TerrainMap m = terrain(1.0, 10, [](double x, double) { return x < 0 ? 0.2 * x : 0.6 * x; });
  slope->update(m, m.geometry().full());
  const auto& lethal = m.floatLayer("lethal_slope");
  EXPECT_EQ(lethal(1, 5), 0.0f);
  EXPECT_EQ(lethal(8, 5), 1.0f);
}

}  // namespace
}  // namespace tp
